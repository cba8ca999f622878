// The policy-graph execution loops that ece::app compiles in its planners' units (which the
// fuzz build does not compile: they hold every solver). Only these are needed by
// src/app/execute_problem.cpp, the part of `ece execute` the execute target runs.
#include "ece/app/instances.hpp"

ECE_APP_EXECUTE_POLICY(template, ::ece::robot::PlanarGripper);
ECE_APP_EXECUTE_POLICY(template, ::ece::robot::BarrettWam);

// The policy-graph execution loops and the one-particle simulation they step with, which
// ece::app compiles in its planners' units (the fuzz build does not compile those: they hold
// every solver). Only these are needed by src/app/execute_problem.cpp, the part of
// `ece execute` the execute target runs; app/instances.hpp declares them extern.
#include "ece/app/instances.hpp"

ECE_APP_EXECUTE_POLICY(template, ::ece::robot::PlanarGripper);
ECE_APP_EXECUTE_POLICY(template, ::ece::robot::BarrettWam);
ECE_APP_SIMULATE_PARTICLE(template, ::ece::robot::PlanarGripper);
ECE_APP_SIMULATE_PARTICLE(template, ::ece::robot::BarrettWam);

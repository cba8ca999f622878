// ece/app/execute_problem.hpp — `ece execute`: a plan or policy JSON run in a loaded problem.
//
// Usage (link ece::app):
//   ece::app::checkPlanMatches(problem, plan);        // robot, problem, status, goal
//   ece::app::applyExecutionModel(plan, problem);     // the noise the plan was made for
//   auto r = ece::app::executePlanOrPolicy(problem, plan, o);  // either kind of plan file
//   std::printf("%d/%d\n", r.successes, r.trials);
//
// The trials run through app/execution.hpp's loop with the problem's start, σ_init, goal, noise
// model and the execution settings of its parameters.
#pragma once

#include "ece/app/execution.hpp"
#include "ece/planning/plan_io.hpp"
#include "ece/scene/problem.hpp"

namespace ece::app {

/// What `ece execute` needs to reproduce the noise a plan was made for (the problem file's,
/// after command-line overrides; for the "rrt" baseline the noise it is judged under).
planning::Json executionModelJson(const scene::Problem& p);
/// Apply a plan's "execution_model" (if any) to the problem it is executed in.
void applyExecutionModel(const planning::Json& plan, scene::Problem& p);
/// Reject a plan that is not a solved plan of this problem; names the offending field.
void checkPlanMatches(const scene::Problem& p, const planning::Json& plan);
/// True when a plan JSON is a contingent policy (has "policy").
bool isPolicyPlan(const planning::Json& plan);
/// Execute a conformant plan JSON ("steps") in a loaded problem.
ExecutionReport executePlan(const scene::Problem& problem, const planning::Json& plan,
                            const ExecuteOptions& o);
/// Execute a contingent plan JSON ("policy") in a loaded problem.
ExecutionReport executePolicyJson(const scene::Problem& problem, const planning::Json& plan,
                                  const ExecuteOptions& o);
/// executePolicyJson for a policy, executePlan for a conformant plan.
ExecutionReport executePlanOrPolicy(const scene::Problem& problem, const planning::Json& plan,
                                    const ExecuteOptions& o);

}  // namespace ece::app

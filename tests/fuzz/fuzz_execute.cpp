// Fuzz target: what `ece execute` does with a plan file (examples/cli/cmd_execute.cpp): the
// plan is matched against the bundled problem it names ("robot": "wam" picks wam_wall, else
// gripper_pomdp), its execution model applied, and it is executed for 2 trials (a sequence or
// a policy graph). Only LoadError and std::invalid_argument may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ece/app/execute_problem.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ece::fuzz::guarded([&] {
    const auto plan = ece::fuzz::planDocument(ece::fuzz::text(data, size));
    const bool wam = plan.is_object() && plan.contains("robot") && plan["robot"] == "wam";
    ece::scene::Problem p = ece::fuzz::bundled(wam ? "wam" : "gripper");
    ece::app::checkPlanMatches(p, plan);
    ece::app::applyExecutionModel(plan, p);
    ece::app::ExecuteOptions o;
    o.trials = 2;  // enough to run every branch of the loop; 10^5 inputs must fit in minutes
    o.seed = 1;
    if (ece::app::isPolicyPlan(plan))
      (void)ece::app::executePolicyJson(p, plan, o);
    else
      (void)ece::app::executePlan(p, plan, o);
  });
  return 0;
}

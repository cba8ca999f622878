// The execution check: a CERRT plan executed under fresh noise succeeds far more often than the
// uncertainty-unaware baseline's; runs are deterministic per seed; bad plans are rejected.
#include <catch2/catch.hpp>

#include "ece/app/execute_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace {
using ece::planning::Json;

// As in test_cerrt: the original's gain-error noise σ = 0.1 (the bundled paper noise has no
// conformant solution within ε_goal, docs/planning.md).
ece::scene::Problem load(const char* name) {
  auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
  p.noise = ece::scene::NoiseKind::GainError;
  p.sigma_motion.setConstant(0.1);
  return p;
}

Json solve(const ece::scene::Problem& p, const char* planner, std::uint64_t seed) {
  ece::app::SolveOptions o;
  o.planner = planner;
  o.seed = seed;
  o.time_limit = 1e9;  // bounded by iterations, not time
  o.max_iterations = 20000;
  auto r = ece::app::solveProblem(p, o);
  REQUIRE(r.status == ece::planning::PlannerStatus::EXACT_SOLUTION);
  return r.plan;
}

ece::app::ExecuteOptions trials(int m, std::uint64_t seed) {
  ece::app::ExecuteOptions o;
  o.trials = m;
  o.seed = seed;
  return o;
}

const ece::scene::Problem& pomdp() {
  static const auto p = load("gripper_pomdp");
  return p;
}
const Json& cerrtPlan() {
  static const Json plan = solve(pomdp(), "cerrt", 1);
  return plan;
}
}  // namespace

TEST_CASE("a CERRT plan succeeds under fresh noise - the baseline's clearly less often") {
  const auto& p = pomdp();
  const auto cerrt = ece::app::executePlan(p, cerrtPlan(), trials(1000, 7));
  const auto rrt = ece::app::executePlan(p, solve(p, "rrt", 1), trials(1000, 7));
  INFO("cerrt " << cerrt.toJson().dump() << "\nrrt " << rrt.toJson().dump());
  CHECK(cerrt.trials == 1000);
  CHECK(cerrt.interval.low > 0.8);
  CHECK(cerrt.interval.low <= cerrt.rate());
  CHECK(cerrt.rate() <= cerrt.interval.high);
  CHECK(rrt.rate() < cerrt.rate() - 0.3);
  CHECK(rrt.interval.high < cerrt.interval.low);
  int sum = 0;
  for (const auto& [name, n] : rrt.outcomes) sum += n;
  CHECK(sum == rrt.trials);
}

TEST_CASE("same seed gives the same outcome - another seed other draws") {
  const auto& p = pomdp();
  const auto a = ece::app::executePlan(p, cerrtPlan(), trials(200, 3));
  const auto b = ece::app::executePlan(p, cerrtPlan(), trials(200, 3));
  CHECK(a.toJson().dump() == b.toJson().dump());
  const auto c = ece::app::executePlan(p, cerrtPlan(), trials(200, 4));
  CHECK(c.mean_tool_error != a.mean_tool_error);
}

TEST_CASE("noise-free execution of the noise-free baseline plan reaches the goal every time") {
  auto p = pomdp();
  p.sigma_motion.setZero();
  p.start.sigma_init.setZero();
  const auto r = ece::app::executePlan(p, solve(p, "rrt", 2), trials(5, 1));
  CHECK(r.successes == 5);
}

TEST_CASE("an observation with no branch fails the trial at that step") {
  const auto& p = pomdp();
  Json plan = cerrtPlan();
  REQUIRE(plan["steps"].size() >= 2);
  // Expect a contact on body 0 after the first action, which the plan never makes there.
  auto& obs = plan["steps"][0]["expected_observation"]["bodies"];
  obs = obs.empty() ? Json::array({0, 1, 2, 3}) : Json::array();
  const auto r = ece::app::executePlan(p, plan, trials(20, 1));
  CHECK(r.successes == 0);
  CHECK(r.outcomes.at("no_branch") + r.outcomes.at("invalid") == 20);
  CHECK(r.outcomes.at("no_branch") > 0);
  CHECK(r.failures_by_node.at(0) > 0);
}

TEST_CASE("bad plans are rejected with the field named") {
  const auto& p = pomdp();
  auto fails_with = [&](Json plan, const std::string& field) {
    CAPTURE(field);
    try {
      ece::app::executePlan(p, plan, trials(5, 1));
      FAIL("accepted a bad plan");
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains(field));
    }
  };
  Json plan = cerrtPlan();
  {
    Json b = plan;
    b["robot"] = "wam";
    fails_with(b, "plan/robot");
  }
  {
    Json b = plan;
    b["problem"] = "gripper_maze";
    fails_with(b, "plan/problem");
  }
  {
    Json b = plan;
    b["goal"]["configuration"][0] = 0.5;
    fails_with(b, "plan/goal/configuration/0");
  }
  {
    Json b = plan;
    b["status"] = "TIMEOUT";
    fails_with(b, "plan/status");
  }
  {
    Json b = plan;
    b["steps"][0]["action"] = "teleport";
    fails_with(b, "plan/steps/0/action");
  }
  {
    Json b = plan;
    b["steps"][0]["target"] = Json::array({1.0});
    fails_with(b, "plan/steps/0/target");
  }
  {
    Json b = plan;
    b["steps"][0]["from"][1] = 1e12;
    fails_with(b, "plan/steps/0/from/1");
  }
  {
    Json b = plan;
    b["steps"][0]["expected_observation"]["sensor"] = "force";
    fails_with(b, "plan/steps/0/expected_observation/sensor");
  }
  {
    Json b = plan;
    b["steps"][0]["ends_with"] = "explosion";
    fails_with(b, "plan/steps/0/ends_with");
  }
  {
    Json b = plan;
    b["steps"][0]["action"] = "slide";
    b["steps"][0]["slide"] = {{"body", 99},
                              {"obstacle", 0},
                              {"surface", -1},
                              {"plane_normal", {0, 1, 0}},
                              {"plane_point", {0, 0, 0}},
                              {"contact_local", {0, 0, 0}}};
    fails_with(b, "plan/steps/0/slide/body");
  }
  fails_with(Json::array(), "plan");
  fails_with(Json{{"schema_version", 2}}, "plan/schema_version");
  CHECK_THROWS_WITH(ece::app::executePlan(p, plan, trials(0, 1)), Catch::Contains("--trials"));
}

TEST_CASE("the execution model recorded in a plan is applied on execution") {
  auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
  Json plan;
  plan["execution_model"] = ece::app::executionModelJson(pomdp());
  ece::app::applyExecutionModel(plan, p);
  CHECK(p.noise == ece::scene::NoiseKind::GainError);
  CHECK(p.sigma_motion.isApprox(pomdp().sigma_motion));
  plan["execution_model"]["noise"] = "cosmic";
  CHECK_THROWS_WITH(ece::app::applyExecutionModel(plan, p),
                    Catch::Contains("plan/execution_model/noise"));
}

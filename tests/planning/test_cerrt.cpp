// CERRT end to end on the bundled gripper problem: solves, is deterministic, reports statuses.
#include <catch2/catch.hpp>

#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace {
// Gain-error noise at σ 0.1 (the original plan file's value) keeps these runs short; the bundled
// σ 0.2 is measured by bench_planning_cerrt (docs/planning.md, "Bundled problem settings").
ece::scene::Problem load(const char* name) {
  auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
  p.noise = ece::scene::NoiseKind::GainError;
  p.sigma_motion.setConstant(0.1);
  return p;
}
ece::app::SolveOptions opts(std::uint64_t seed) {
  ece::app::SolveOptions o;
  o.seed = seed;
  o.time_limit = 1e9;  // not timed: bounded by iterations
  o.max_iterations = 20000;
  return o;
}
}  // namespace

TEST_CASE("CERRT solves gripper_pomdp within bounded iterations - all particles end in goal") {
  auto p = load("gripper_pomdp");
  auto r = ece::app::solveProblem(p, opts(1));
  REQUIRE(r.status == ece::planning::PlannerStatus::EXACT_SOLUTION);
  CHECK(r.iterations <= 20000);
  REQUIRE(r.plan["steps"].size() >= 1);
  CHECK(r.final_max_tool_error <= p.goal.tolerance);
  CHECK(r.plan["steps"].back()["belief"]["particles"] == p.params.particles);
}

TEST_CASE("same seed gives the same plan byte for byte") {
  auto p = load("gripper_pomdp");
  auto a = ece::app::solveProblem(p, opts(5));
  auto b = ece::app::solveProblem(p, opts(5));
  CHECK(a.plan.dump() == b.plan.dump());
  CHECK(a.iterations == b.iterations);
  CHECK(a.tree_size == b.tree_size);
}

TEST_CASE("statuses: invalid start, invalid goal, zero time budget") {
  auto p = load("gripper_pomdp");
  auto bad_start = p;
  bad_start.start.mean = Eigen::Vector2d(0.08, -2.3);  // palm inside the block
  bad_start.start.sigma_init = Eigen::Vector2d::Zero();
  CHECK(ece::app::solveProblem(bad_start, opts(1)).status ==
        ece::planning::PlannerStatus::INVALID_START);
  auto out_of_limits = p;
  out_of_limits.start.mean = Eigen::Vector2d(3.0, 0.0);
  out_of_limits.start.sigma_init = Eigen::Vector2d::Zero();
  CHECK(ece::app::solveProblem(out_of_limits, opts(1)).status ==
        ece::planning::PlannerStatus::INVALID_START);
  auto bad_goal = p;
  bad_goal.goal.configuration = Eigen::Vector2d(0.08, -2.3);
  CHECK(ece::app::solveProblem(bad_goal, opts(1)).status ==
        ece::planning::PlannerStatus::INVALID_GOAL);
  auto o = opts(1);
  o.time_limit = 0.0;
  auto r = ece::app::solveProblem(p, o);
  CHECK(r.status == ece::planning::PlannerStatus::TIMEOUT);
  CHECK(r.plan["steps"].empty());
}

TEST_CASE("gripper_maze with the paper's sigma_init 0.2 grows past the root (seeds 2-4)") {
  // Start particles whose fingertips were sunk into the inner wall used to be admitted; they
  // can never leave that contact conformantly, so the root never expanded (58k iterations).
  auto p = load("gripper_maze");
  p.start.sigma_init.setConstant(0.2);
  for (std::uint64_t seed : {2, 3, 4}) {
    auto o = opts(seed);
    o.max_iterations = 3000;
    const auto r = ece::app::solveProblem(p, o);
    CHECK(r.tree_size > 20);
  }
}

// app/contingent_fallback.hpp: a contingent planner with its conformant counterpart first never
// delivers less than that counterpart's plan, which is the standalone conformant planner's own.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "ece/app/contingent_fallback.hpp"
#include "ece/app/execute_problem.hpp"
#include "ece/app/verified_solve.hpp"
#include "ece/io/problem_io.hpp"

using namespace ece;

namespace {

const std::string kData = ECE_DATA_DIR;

/// gripper_pomdp under gain error σ 0.3, where ConCERRT's policies alone executed 0.27 against
/// CERRT's 0.60 (docs/contingent.md): the case the fallback is for.
scene::Problem noisyPomdp() {
  scene::Problem p = io::loadProblem(kData + "/problems/gripper_pomdp.json");
  p.sigma_motion.setConstant(0.3);
  return p;
}

/// Iteration budgets (and a time limit that never binds) make every run byte-reproducible.
app::SolveOptions budget(const std::string& planner, std::uint64_t seed, std::int64_t iterations) {
  app::SolveOptions o;
  o.planner = planner;
  o.seed = seed;
  o.time_limit = 600;
  o.max_iterations = iterations;
  return o;
}

}  // namespace

TEST_CASE("each contingent planner has its conformant counterpart, others are refused") {
  CHECK(app::conformantCounterpart("concerrt") == "cerrt");
  CHECK(app::conformantCounterpart("concerrt_strict") == "cerrt");
  CHECK(app::conformantCounterpart("concet") == "cet");
  CHECK(app::conformantCounterpart("conceet") == "ceet");
  CHECK_THROWS_WITH(app::conformantCounterpart("cerrt"), Catch::Contains("\"cerrt\" is not"));
  const scene::Problem p = io::loadProblem(kData + "/problems/gripper_pomdp.json");
  const auto o = budget("concerrt", 1, 100);
  for (double bad : {0.0, 1.0, -0.5, std::nan("")})
    CHECK_THROWS_WITH(app::solveWithFallback(p, o, {bad, 10}),
                      Catch::Contains("--conformant-share: expected a share in (0, 1)"));
  CHECK_THROWS_WITH(app::solveWithFallback(p, o, {0.5, 0}), Catch::Contains("got 0"));
  CHECK_THROWS_WITH(app::solveWithFallback(p, budget("ceet", 1, 100), {0.5, 10}),
                    Catch::Contains("\"ceet\" is not contingent"));
}

TEST_CASE("the fallback never delivers less than the standalone conformant plan on its share") {
  const scene::Problem p = noisyPomdp();
  const int trials = 300;
  int conformant_delivered = 0;
  // Seed 2: CERRT solves after 5111 iterations, inside its half; seed 3: it does not.
  for (std::uint64_t seed : {2u, 3u}) {
    CAPTURE(seed);
    const auto o = budget("concerrt", seed, 12000);
    const auto r = app::solveWithFallback(p, o, {0.5, trials});
    // The conformant search is the standalone CERRT with half the iterations: the same plan.
    const auto alone = app::solveProblem(p, budget("cerrt", seed, 6000));
    REQUIRE(r.conformant);
    CHECK(r.conformant->plan == alone.plan);
    if (alone.status != planning::PlannerStatus::EXACT_SOLUTION) {
      CHECK(!r.conformant_delivered);  // nothing conformant to fall back on
      continue;
    }
    // The policy search spent what the conformant search left of the iterations.
    REQUIRE(r.contingent);
    CHECK(r.conformant->iterations + r.contingent->iterations <= 12000);
    // The better executed candidate is delivered (selection on the same streams).
    CHECK(r.conformant_delivered == (r.conformant_rate > r.contingent_rate));
    CHECK(r.delivered.plan == (r.conformant_delivered ? alone.plan : r.contingent->plan));
    conformant_delivered += r.conformant_delivered ? 1 : 0;
    // And on streams neither selection used, it executes no worse than the conformant plan
    // does there (beyond sampling error: the conformant rate inside the delivered's interval
    // or below it).
    app::ExecuteOptions eo;
    eo.trials = trials;
    eo.seed = app::verificationSeed(~seed);
    const double conformant_fresh = app::executePlan(p, alone.plan, eo).rate();
    CHECK(r.report.trials == trials);
    CHECK(r.report.interval.high >= conformant_fresh);
    if (r.conformant_delivered) CHECK(r.report.rate() == conformant_fresh);
  }
  // Under σ 0.3 the conformant plan is the better one at least once (else this case tests
  // nothing of the fallback: seed 2's plan executes ~0.76 against the policy's ~0.19).
  CHECK(conformant_delivered >= 1);
}

TEST_CASE(
    "without a conformant plan within its share the policy is delivered, and is the "
    "contingent planner's own on the rest of the budget") {
  const scene::Problem p = io::loadProblem(kData + "/problems/gripper_pomdp.json");
  const auto o = budget("concerrt", 2, 1500);
  const auto r = app::solveWithFallback(p, o, {0.002, 50});  // 3 conformant iterations
  REQUIRE(r.conformant);
  REQUIRE(r.conformant->status != planning::PlannerStatus::EXACT_SOLUTION);
  CHECK(r.conformant_rate < 0.0);
  REQUIRE(r.contingent);
  CHECK(!r.conformant_delivered);
  const auto alone = app::solveProblem(p, budget("concerrt", 2, 1500 - r.conformant->iterations));
  CHECK(r.contingent->plan == alone.plan);
  CHECK(r.delivered.plan == alone.plan);
  const auto j = app::fallbackJson(r, {0.002, 50});
  CHECK(j["delivered"] == "contingent");
  CHECK(j["conformant"]["status"] != "EXACT_SOLUTION");
  CHECK(j["contingent"]["ran"] == true);
}

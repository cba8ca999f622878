// app/verified_solve.hpp: a conformant plan's verified success is M fresh executions of b_0 on a
// stream of its own, and with a target the restarts keep the best plan.
#include <catch2/catch.hpp>
#include <string>

#include "ece/app/execute_problem.hpp"
#include "ece/app/verified_solve.hpp"
#include "ece/io/problem_io.hpp"

using namespace ece;

namespace {
const std::string kData = ECE_DATA_DIR;
}

TEST_CASE("a verified plan's rate is that of independent executions of the plan it returns") {
  const scene::Problem p = io::loadProblem(kData + "/problems/gripper_pomdp.json");
  app::SolveOptions o;
  o.seed = 1;
  o.time_limit = 60;
  const app::VerifyOptions v{200, 0.0};
  const auto r = app::solveVerified(p, o, v);
  REQUIRE(r.best);
  REQUIRE(r.attempts.size() == 1);
  CHECK(r.best_report.trials == 200);
  CHECK(r.attempts[0].verified == r.best_report.rate());
  // The same plan, the same streams: executePlan reproduces the count exactly.
  app::ExecuteOptions eo;
  eo.trials = 200;
  eo.seed = app::verificationSeed(1);
  CHECK(app::executePlan(p, r.best->plan, eo).successes == r.best_report.successes);
  // Its streams are not those `ece execute --seed 1` (the default) would use.
  CHECK(app::verificationSeed(1) != 1);
  CHECK(app::verificationSeed(1) != app::verificationSeed(2));
  // Deterministic: the same call gives the same plan and the same verified count.
  const auto again = app::solveVerified(p, o, v);
  CHECK(again.best->plan == r.best->plan);
  CHECK(again.best_report.successes == r.best_report.successes);
}

TEST_CASE("with a target the restarts run seed after seed and keep the best verified plan") {
  const scene::Problem p = io::loadProblem(kData + "/problems/gripper_pomdp.json");
  app::SolveOptions o;
  o.seed = 5;
  o.time_limit = 4;
  const app::VerifyOptions v{100, 1.0};  // met only by a plan with no failed execution
  const auto r = app::solveVerified(p, o, v);
  REQUIRE(!r.attempts.empty());
  double best = -1.0;
  for (std::size_t k = 0; k < r.attempts.size(); ++k) {
    CHECK(r.attempts[k].seed == 5 + k);
    best = std::max(best, r.attempts[k].verified);
  }
  int verified = 0;
  for (const auto& a : r.attempts) verified += a.verified >= 0.0 ? 1 : 0;
  if (r.best) {
    // Selected by its first verification; reported from a fresh one when there was a choice.
    CHECK(r.reverified == (verified > 1));
    CHECK((r.reverified ? r.selection_rate : r.best_report.rate()) == best);
    CHECK(r.best_report.trials == 100);
    CHECK(r.target_reached == (best >= 1.0));
  }
  // Stopped by the target or by the time: never a further attempt after either.
  if (!r.target_reached) CHECK(r.time >= 4.0);
  const auto j = app::verificationJson(r, v);
  CHECK(j["attempts"].size() == r.attempts.size());
}

TEST_CASE("solveVerified refuses contingent planners and absurd options, naming them") {
  const scene::Problem p = io::loadProblem(kData + "/problems/gripper_pomdp.json");
  app::SolveOptions o;
  o.planner = "conceet";
  CHECK_THROWS_WITH(app::solveVerified(p, o, {}), Catch::Contains("\"conceet\" is contingent"));
  o.planner = "cerrt";
  CHECK_THROWS_WITH(app::solveVerified(p, o, {0, 0.0}), Catch::Contains("got 0"));
  CHECK_THROWS_WITH(app::solveVerified(p, o, {10, 1.5}), Catch::Contains("--success-target"));
}

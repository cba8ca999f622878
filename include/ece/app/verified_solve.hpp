// ece/app/verified_solve.hpp — a conformant plan with a verified success probability, and an
// anytime mode that keeps planning until the verified success reaches a target.
//
// Usage (link ece::app):
//   ece::app::VerifyOptions v;  v.trials = 1000;  v.target = 0.95;
//   auto r = ece::app::solveVerified(problem, solve_options, v);
//   if (r.best) use(r.best->plan, r.best_report.rate());   // rate: fresh executions of b_0
//
// A conformant planner reports P = 1 for any plan it returns (paper §8), yet its N particles are
// a sample: executed plans succeed less often (gripper_maze ~0.7). Here every plan is executed
// M times from fresh draws of b_0 under the problem's noise (streams independent of the planner
// and of `ece execute`'s), and that rate is what is reported. With a target, planning restarts
// with the next seed (seed + 1, seed + 2, ...) on the remaining time until a plan's verified
// rate reaches it; the best plan found is kept and, since the best of several is an optimistic
// estimate of itself, executed M times more on streams no attempt used: that rate is reported
// (the selection rate beside it). Time limit: an attempt only starts with time
// left, and a started verification runs to the end (a cut one would measure nothing), so the
// total may exceed the budget by one verification; `time` reports all of it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ece/app/execution.hpp"
#include "ece/app/solve.hpp"
#include "ece/scene/problem.hpp"

namespace ece::app {

struct VerifyOptions {
  int trials = 1000;    ///< M fresh executions per plan
  double target = 0.0;  ///< keep planning until a plan's verified rate >= target (0: one attempt)
};

struct VerifiedAttempt {
  std::uint64_t seed = 0;
  planning::PlannerStatus status = planning::PlannerStatus::UNKNOWN;
  double time = 0.0;       ///< planning seconds
  double verified = -1.0;  ///< verified rate (-1: no plan to verify)
};

struct VerifiedSolveResult {
  std::optional<SolveResult> best;  ///< the solved attempt with the highest verified rate
  ExecutionReport best_report;      ///< its verification (the re-verification when reverified)
  bool reverified = false;          ///< more than one plan was verified: best_report is fresh
  double selection_rate = -1.0;     ///< when reverified: the rate it was selected by
  std::vector<VerifiedAttempt> attempts;
  SolveResult last;   ///< the last attempt (when none solved: why)
  double time = 0.0;  ///< planning and verification, all attempts
  bool target_reached = false;
};

/// The seed of plan seed s's verification streams (never a seed `ece execute` defaults to).
std::uint64_t verificationSeed(std::uint64_t plan_seed);

/// Solve (conformant planners and the rrt baseline), verify, and with a target restart until it
/// is met or the time limit is spent. Throws std::invalid_argument on a contingent planner
/// (P(π) is verified already), trials <= 0 or a target outside [0, 1].
VerifiedSolveResult solveVerified(const scene::Problem& problem, const SolveOptions& o,
                                  const VerifyOptions& v);

/// The attempts and the verification as JSON (`ece plan --verify`'s "verification").
nlohmann::ordered_json verificationJson(const VerifiedSolveResult& r, const VerifyOptions& v);

}  // namespace ece::app

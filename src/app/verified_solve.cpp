// Conformant plans verified by fresh executions, and restarts toward a verified target.
#include "ece/app/verified_solve.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include "ece/app/execute_problem.hpp"

namespace ece::app {

std::uint64_t verificationSeed(std::uint64_t plan_seed) {
  // splitmix64 of the seed with a tag: a stream family of its own for every plan seed.
  std::uint64_t z = plan_seed ^ 0x7665726966790000ull;  // "verify"
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

VerifiedSolveResult solveVerified(const scene::Problem& problem, const SolveOptions& o,
                                  const VerifyOptions& v) {
  if (!isKnownPlanner(o.planner) || o.planner.rfind("con", 0) == 0)
    throw std::invalid_argument("--verify: planner \"" + o.planner +
                                "\" is contingent or unknown; a policy's P(pi) is verified "
                                "already (conformant planners: cerrt, cet, ceet, rrt)");
  if (v.trials <= 0)
    throw std::invalid_argument("--verify: expected a positive number of executions, got " +
                                std::to_string(v.trials));
  if (!(v.target >= 0.0 && v.target <= 1.0))
    throw std::invalid_argument("--success-target: expected a probability in [0, 1], got " +
                                std::to_string(v.target));
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const double budget = o.time_limit.value_or(problem.params.time_limit);
  const std::uint64_t seed0 = o.seed.value_or(problem.params.seed);
  VerifiedSolveResult out;
  for (std::uint64_t k = 0;; ++k) {
    SolveOptions so = o;
    so.seed = seed0 + k;
    so.time_limit = budget - elapsed();
    SolveResult r = solveProblem(problem, so);
    VerifiedAttempt a{*so.seed, r.status, r.time, -1.0};
    const bool solved = r.status == planning::PlannerStatus::EXACT_SOLUTION;
    if (solved) {
      ExecuteOptions eo;
      eo.trials = v.trials;
      eo.seed = verificationSeed(*so.seed);
      eo.interrupt = o.interrupt;
      ExecutionReport rep = executePlan(problem, r.plan, eo);
      a.verified = rep.rate();
      if (!out.best || rep.rate() > out.best_report.rate()) {
        out.best = r;
        out.best_report = rep;
      }
    }
    out.attempts.push_back(a);
    const planning::StopReason why = r.stop_reason;
    out.last = std::move(r);
    out.target_reached = out.best && out.best_report.rate() >= v.target;
    // One attempt without a target; else until it is met, the time is up, the run was
    // interrupted, or the problem refused its start or goal (another seed would not help).
    if (v.target <= 0.0 || out.target_reached || elapsed() >= budget) break;
    if (why == planning::StopReason::Interrupted || (o.interrupt && o.interrupt->load())) break;
    if (out.last.status == planning::PlannerStatus::INVALID_START ||
        out.last.status == planning::PlannerStatus::INVALID_GOAL)
      break;
  }
  // The best of several is an optimistic estimate of itself (and the stop at the target adds to
  // that): the plan kept is executed again on streams no attempt used, and that is its rate.
  int verified_plans = 0;
  for (const auto& a : out.attempts) verified_plans += a.verified >= 0.0 ? 1 : 0;
  if (out.best && verified_plans > 1) {
    out.selection_rate = out.best_report.rate();
    ExecuteOptions eo;
    eo.trials = v.trials;
    eo.seed = verificationSeed(~out.best->seed);
    eo.interrupt = o.interrupt;
    out.best_report = executePlan(problem, out.best->plan, eo);
    out.reverified = true;
  }
  out.time = elapsed();
  return out;
}

nlohmann::ordered_json verificationJson(const VerifiedSolveResult& r, const VerifyOptions& v) {
  nlohmann::ordered_json j;
  j["trials"] = v.trials;
  j["target"] = v.target;
  j["target_reached"] = r.target_reached;
  j["time"] = r.time;
  if (r.best) {
    j["seed"] = r.best->seed;
    j["report"] = r.best_report.toJson();
    j["reverified"] = r.reverified;
    if (r.reverified) j["selection_rate"] = r.selection_rate;
  }
  j["attempts"] = nlohmann::ordered_json::array();
  for (const auto& a : r.attempts)
    j["attempts"].push_back({{"seed", a.seed},
                             {"status", std::string(planning::statusName(a.status))},
                             {"time", a.time},
                             {"verified", a.verified}});
  return j;
}

}  // namespace ece::app

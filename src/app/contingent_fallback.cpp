// A contingent planner with its conformant counterpart first: the better executed one is
// delivered (contingent_fallback.hpp says why).
#include "ece/app/contingent_fallback.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ece/app/execute_problem.hpp"
#include "ece/app/verified_solve.hpp"

namespace ece::app {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

ExecutionReport executeResult(const scene::Problem& problem, const SolveResult& r, int trials,
                              std::uint64_t seed, const std::atomic<bool>* interrupt) {
  ExecuteOptions eo;
  eo.trials = trials;
  eo.seed = seed;
  eo.interrupt = interrupt;
  return executePlanOrPolicy(problem, r.plan, eo);
}

bool interrupted(const SolveOptions& o, const SolveResult& r) {
  return r.stop_reason == planning::StopReason::Interrupted || (o.interrupt && o.interrupt->load());
}

}  // namespace

std::string conformantCounterpart(const std::string& contingent_planner) {
  if (contingent_planner == "concerrt" || contingent_planner == "concerrt_strict") return "cerrt";
  if (contingent_planner == "concet") return "cet";
  if (contingent_planner == "conceet") return "ceet";
  if (contingent_planner == "concesrt") return "cesrt";
  throw std::invalid_argument(
      "--conformant-share: planner \"" + contingent_planner +
      "\" is not contingent (concerrt, concerrt_strict, concet, conceet, concesrt)");
}

FallbackResult solveWithFallback(const scene::Problem& problem, const SolveOptions& o,
                                 const FallbackOptions& f) {
  const std::string conformant = conformantCounterpart(o.planner);
  if (!(f.conformant_share > 0.0 && f.conformant_share < 1.0))
    throw std::invalid_argument("--conformant-share: expected a share in (0, 1), got " +
                                std::to_string(f.conformant_share));
  if (f.trials <= 0)
    throw std::invalid_argument("--verify: expected a positive number of executions, got " +
                                std::to_string(f.trials));
  const auto t0 = Clock::now();
  const double budget = o.time_limit.value_or(problem.params.time_limit);
  const std::int64_t cap = o.max_iterations.value_or(problem.params.max_iterations);
  const bool capped = cap < std::numeric_limits<std::int64_t>::max();
  const std::uint64_t seed = o.seed.value_or(problem.params.seed);
  FallbackResult out;

  SolveOptions co = o;  // the conformant counterpart, same seed, its share of the budget
  co.planner = conformant;
  co.seed = seed;
  co.time_limit = f.conformant_share * budget;
  if (capped) co.max_iterations = static_cast<std::int64_t>(f.conformant_share * double(cap));
  out.conformant = solveProblem(problem, co);
  double reserve = 0.0;
  if (out.conformant->status == planning::PlannerStatus::EXACT_SOLUTION) {
    const auto tv = Clock::now();
    out.conformant_rate =
        executeResult(problem, *out.conformant, f.trials, verificationSeed(seed), o.interrupt)
            .rate();
    reserve = 2.5 * since(tv);
  }

  SolveOptions po = o;  // the policy search on what is left
  po.seed = seed;
  po.time_limit = budget - since(t0) - reserve;
  if (capped) po.max_iterations = std::max<std::int64_t>(0, cap - out.conformant->iterations);
  if (!interrupted(o, *out.conformant) && *po.time_limit > 0.0 &&
      (!capped || *po.max_iterations > 0)) {
    out.contingent = solveProblem(problem, po);
    if (out.contingent->p_pi > 0.0)
      out.contingent_rate =
          executeResult(problem, *out.contingent, f.trials, verificationSeed(seed), o.interrupt)
              .rate();
  }

  // The better executed candidate; a tie goes to the policy (the planner that was asked for).
  out.conformant_delivered =
      out.conformant_rate >= 0.0 && out.conformant_rate > out.contingent_rate;
  out.delivered = out.conformant_delivered || !out.contingent ? *out.conformant : *out.contingent;
  if (out.conformant_rate >= 0.0 || out.contingent_rate >= 0.0)
    out.report =
        executeResult(problem, out.delivered, f.trials, verificationSeed(~seed), o.interrupt);
  out.time = since(t0);
  out.delivered.time = out.time;
  if (out.contingent) {  // the run's budget was spent by both searches
    out.delivered.iterations = out.conformant->iterations + out.contingent->iterations;
    if (out.conformant_delivered) out.delivered.stop_reason = out.contingent->stop_reason;
  }
  return out;
}

nlohmann::ordered_json fallbackJson(const FallbackResult& r, const FallbackOptions& f) {
  nlohmann::ordered_json j;
  auto candidate = [](const std::optional<SolveResult>& s, double rate) {
    nlohmann::ordered_json c;
    if (!s) return c = {{"ran", false}};
    c["ran"] = true;
    c["planner"] = s->plan.value("planner", "");
    c["status"] = std::string(planning::statusName(s->status));
    c["time"] = s->time;
    c["iterations"] = s->iterations;
    c["p_pi"] = s->p_pi;
    c["selection_rate"] = rate;
    return c;
  };
  j["conformant_share"] = f.conformant_share;
  j["trials"] = f.trials;
  j["delivered"] = r.conformant_delivered ? "conformant" : "contingent";
  j["conformant"] = candidate(r.conformant, r.conformant_rate);
  j["contingent"] = candidate(r.contingent, r.contingent_rate);
  j["report"] = r.report.toJson();
  j["time"] = r.time;
  return j;
}

}  // namespace ece::app

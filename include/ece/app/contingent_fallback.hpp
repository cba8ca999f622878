// ece/app/contingent_fallback.hpp — a contingent planner that never delivers less than its
// conformant counterpart: the conformant plan is searched first on a share of the budget, the
// policy on the rest, and the one that executes better is delivered.
//
// Usage (link ece::app):
//   ece::app::SolveOptions o;  o.planner = "concerrt";  o.time_limit = 30;
//   ece::app::FallbackOptions f;  f.conformant_share = 0.5;  f.trials = 1000;
//   auto r = ece::app::solveWithFallback(problem, o, f);
//   write(r.delivered.plan);            // a policy ("policy") or the conformant plan ("steps")
//   double p = r.report.rate();         // fresh executions of what was delivered
//
// Why: the contingent search (paper §5, Algorithm 2) splits the budget over many open beliefs
// and, once a tree has connected, never revisits its first split, so on problems a conformant
// plan solves it can deliver less (gripper_pomdp, gain error σ 0.3, seed 2, 20 s: ConCERRT's
// policy executes 0.185 where CERRT's plan executes 0.741; docs/contingent.md). A conformant plan
// is a policy with one outcome per step, so choosing it is a valid contingent answer. The
// conformant counterpart (ConCERRT → CERRT, ConCET → CET, ConCEET → CEET) stops at its first plan,
// so with the same seed it finds the very plan the standalone conformant planner would, whenever
// that takes no more than the share. Both candidates are executed M times on the same fresh
// streams; the better is delivered and, since the better of two estimates is an optimistic estimate
// of itself, executed M times more on streams neither selection used: that rate is reported. Time:
// the policy search gets what is left after the conformant search, less a reserve of 2.5× the
// conformant plan's execution time for the two executions still to come.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ece/app/execution.hpp"
#include "ece/app/solve.hpp"
#include "ece/scene/problem.hpp"

namespace ece::app {

struct FallbackOptions {
  double conformant_share = 0.5;  ///< of the time (and iteration) budget, in (0, 1)
  int trials = 1000;              ///< M executions per candidate, and M for the one delivered
};

struct FallbackResult {
  SolveResult delivered;  ///< the plan or policy handed out (time: the whole run)
  bool conformant_delivered = false;
  std::optional<SolveResult> conformant;  ///< the conformant search's result
  std::optional<SolveResult> contingent;  ///< the policy search's (none: no time was left)
  double conformant_rate = -1.0;          ///< selection executions (-1: nothing to execute)
  double contingent_rate = -1.0;
  ExecutionReport report;  ///< fresh executions of the delivered plan or policy
  double time = 0.0;       ///< searches and executions
};

/// "cerrt" for "concerrt" and "concerrt_strict", "cet" for "concet", "ceet" for "conceet".
/// Throws std::invalid_argument for any other name.
std::string conformantCounterpart(const std::string& contingent_planner);

/// Run o.planner (contingent) with its conformant counterpart first; throws
/// std::invalid_argument on a conformant planner, a share outside (0, 1) or trials <= 0.
FallbackResult solveWithFallback(const scene::Problem& problem, const SolveOptions& o,
                                 const FallbackOptions& f);

/// The candidates, their selection rates and the fresh report (`ece plan`'s "fallback").
nlohmann::ordered_json fallbackJson(const FallbackResult& r, const FallbackOptions& f);

}  // namespace ece::app

// ece/app/execution.hpp — the execution check: run a plan many times under fresh noise.
//
// Usage:
//   auto report = ece::app::executePlan(problem, plan_json, {.trials = 1000, .seed = 1});
//   std::printf("%d/%d, 95%% CI [%.3f, %.3f]\n", report.successes, report.trials,
//               report.interval.low, report.interval.high);
//
//   // Any policy graph (e.g. a contingent plan) runs through the same loop:
//   struct MyPolicy { int start() const; const Action<R>& action(int node) const;
//                     int next(int node, const Obs& o) const; };   // kPlanEnd / kNoBranch
//   auto r = ece::app::executePolicy(ctx, sensor, my_policy, task, options);
//
// Each trial draws its own start from N(q0, σ_init) truncated at 2σ (the planner's b_0 sampler),
// then follows the policy: the node's action is simulated on that one configuration with the
// problem's noise and local policy (so it ends at its own contact event), the sensor observes the
// contacts, and the policy picks the next node from the observation. A trial fails when it
// becomes invalid (collision with a non-sensor, limits, guarded cap), when the observation has no
// branch, or when the final tool position is further than ε_goal from the goal's. Trial i has its
// own generator seeded from (seed, "exec", i), independent of the planner's stream; trial i
// starts from the same draw whatever the plan, so plans are compared on common random numbers.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/planning/policy_graph.hpp"
#include "ece/planning/settings.hpp"
#include "ece/policy/local_policy.hpp"
#include "ece/sensing/sensor_model.hpp"
#include "ece/stats/wilson.hpp"

namespace ece::app {

using planning::PlannerSettings;
using planning::PlanningProblem;

/// next(): the policy is finished (test the goal); the observation has no branch (fail).
inline constexpr int kPlanEnd = -1;
inline constexpr int kNoBranch = -2;

/// A plan as a graph of actions keyed by observations. start() is the first node (kPlanEnd for
/// an empty plan); next(node, o) is the node after `node`'s action was observed to end in `o`.
template <class P, class R, class Obs>
concept ExecutionPolicy = requires(const P& p, int node, const Obs& o) {
  { p.start() } -> std::convertible_to<int>;
  { p.action(node) } -> std::convertible_to<const policy::Action<R>&>;
  { p.next(node, o) } -> std::convertible_to<int>;
};

/// CERRT's conformant plan: actions in order, each with the observation it must end in.
template <robot::Robot R, sensing::SensorModel S>
class LinearPlan {
 public:
  using Observation = typename S::Observation;
  struct Step {
    policy::Action<R> action;
    Observation expected{};
    policy::StopEvent ends_with = policy::StopEvent::Target;
  };

  /// check_observations = false: open loop, every action in order whatever is observed.
  LinearPlan(S sensor, std::vector<Step> steps, bool check_observations = true)
      : sensor_(std::move(sensor)), steps_(std::move(steps)), check_(check_observations) {}

  int start() const { return steps_.empty() ? kPlanEnd : 0; }
  const policy::Action<R>& action(int node) const {
    return steps_[static_cast<std::size_t>(node)].action;
  }
  /// The last step is the goal connect, which needs no common observation (Alg. 1 lines
  /// 11–16): the goal test decides it.
  int next(int node, const Observation& o) const {
    if (node + 1 >= static_cast<int>(steps_.size())) return kPlanEnd;
    if (!check_ || sensor_.same(o, steps_[static_cast<std::size_t>(node)].expected))
      return node + 1;
    return kNoBranch;
  }
  const std::vector<Step>& steps() const { return steps_; }
  const S& sensor() const { return sensor_; }

 private:
  S sensor_;
  std::vector<Step> steps_;
  bool check_ = true;
};

enum class TrialResult { Success, InvalidStart, Invalid, NoBranch, MissedGoal, TooLong };

inline const char* trialResultName(TrialResult r) {
  constexpr const char* names[] = {"success",   "invalid_start", "invalid",
                                   "no_branch", "missed_goal",   "too_long"};
  return names[static_cast<int>(r)];
}

struct TrialOutcome {
  TrialResult result = TrialResult::Success;
  int node = -1;    ///< the node whose action failed or whose observation had no branch
  int actions = 0;  ///< actions executed
  policy::StopEvent event = policy::StopEvent::Target;  ///< how the last action ended
  double tool_error = -1.0;                             ///< final distance to the goal tool
};

struct ExecuteOptions {
  int trials = 1000;        ///< M
  std::uint64_t seed = 1;   ///< seeds the trials' streams (not the planner's)
  int max_actions = 10000;  ///< per trial, against cyclic policy graphs
  int start_attempts = 1000;
  bool check_observations = true;  ///< false: open loop (plan files only), judged by the goal
  /// When set and true, no further trial starts: the report covers the trials finished.
  const std::atomic<bool>* interrupt = nullptr;
};

struct ExecutionReport {
  int trials = 0;  ///< trials run (fewer than requested when interrupted)
  int trials_requested = 0;
  bool interrupted = false;
  int successes = 0;
  stats::Interval interval;  ///< Wilson 95 %
  std::uint64_t seed = 0;
  bool check_observations = true;
  std::map<std::string, int> outcomes;  ///< trials per TrialResult name
  std::map<int, int> failures_by_node;  ///< failed trials per node where they failed
  double mean_tool_error = 0.0;         ///< over trials that finished the policy

  double rate() const { return trials > 0 ? static_cast<double>(successes) / trials : 0.0; }

  nlohmann::ordered_json toJson() const {
    nlohmann::ordered_json j;
    j["trials"] = trials;
    j["trials_requested"] = trials_requested;
    j["interrupted"] = interrupted;
    j["successes"] = successes;
    j["success_rate"] = rate();
    j["wilson95"] = {interval.low, interval.high};
    j["seed"] = seed;
    j["check_observations"] = check_observations;
    j["outcomes"] = outcomes;
    nlohmann::ordered_json f = nlohmann::ordered_json::object();
    for (const auto& [node, n] : failures_by_node) f[std::to_string(node)] = n;
    j["failures_by_step"] = std::move(f);
    j["mean_final_tool_error"] = mean_tool_error;
    return j;
  }
};

/// Trial i's generator: a stream of its own, independent of the planner's Rng(seed).
inline belief::Rng trialRng(std::uint64_t seed, int trial) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    0x65786563u /* "exec" */, static_cast<std::uint32_t>(trial)};
  return belief::Rng(seq);
}

/// The planner's simulation settings (step, margin, guarded cap) without the planning-only
/// minimum extension length: an executed motion may end after any number of steps.
inline policy::SimulationSettings executionSettings(const PlannerSettings& s) {
  policy::SimulationSettings out;
  out.step = s.step;
  out.margin = s.margin;
  out.min_steps = 0;
  out.certified_steps = s.certified_steps;
  out.max_steps = s.guarded_max_length > 0.0
                      ? static_cast<int>(std::ceil(s.guarded_max_length / s.step))
                      : static_cast<int>(std::ceil(10.0 / s.step));
  return out;
}

/// One trial: sample a start, follow the policy, test the goal.
template <class Ctx, sensing::SensorModel S, class Policy>
requires ExecutionPolicy<Policy, typename Ctx::Robot, typename S::Observation> TrialOutcome
executeTrial(const Ctx& ctx, const S& sensor, const Policy& pol,
             const PlanningProblem<typename Ctx::Configuration>& task, belief::Rng& rng,
             int max_actions = 10000, int start_attempts = 1000) {
  TrialOutcome out;
  const auto& robot = ctx.robot();
  auto b0 = belief::sampleInitialBelief(
      robot, task.start, task.sigma_init, 1, rng, [&](auto& p) { return ctx.detector().admit(p); },
      start_attempts, task.start_distribution);
  if (!b0) {
    out.result = TrialResult::InvalidStart;
    return out;
  }
  auto particle = b0->particles.front();
  int node = pol.start();
  while (node >= 0) {
    if (out.actions >= max_actions) {
      out.result = TrialResult::TooLong;
      out.node = node;
      return out;
    }
    auto sim = policy::simulateParticle(ctx, particle, pol.action(node), rng);
    ++out.actions;
    out.event = sim.event;
    if (!sim.particle.valid) {
      out.result = TrialResult::Invalid;
      out.node = node;
      return out;
    }
    particle = sim.particle;
    const int next = pol.next(node, sensor.observe(particle.contacts));
    if (next == kNoBranch) {
      out.result = TrialResult::NoBranch;
      out.node = node;
      return out;
    }
    node = next;
  }
  const geometry::Vec3 goal_tool = robot.toolPose(task.goal).translation();
  out.tool_error = (robot.toolPose(particle.q).translation() - goal_tool).norm();
  out.result =
      out.tool_error <= task.goal_tolerance ? TrialResult::Success : TrialResult::MissedGoal;
  if (out.result == TrialResult::MissedGoal) out.node = kPlanEnd;
  return out;
}

/// M trials of a policy; the success rate with its Wilson 95 % interval.
template <class Ctx, sensing::SensorModel S, class Policy>
requires ExecutionPolicy<Policy, typename Ctx::Robot, typename S::Observation> ExecutionReport
executePolicy(const Ctx& ctx, const S& sensor, const Policy& pol,
              const PlanningProblem<typename Ctx::Configuration>& task, const ExecuteOptions& o) {
  if (o.trials <= 0)
    throw std::invalid_argument("--trials: expected a positive number, got " +
                                std::to_string(o.trials));
  ExecutionReport r;
  r.trials_requested = o.trials;
  r.seed = o.seed;
  for (int k = 0; k <= static_cast<int>(TrialResult::TooLong); ++k)
    r.outcomes[trialResultName(static_cast<TrialResult>(k))] = 0;
  int finished = 0;
  double error_sum = 0.0;
  for (int i = 0; i < o.trials; ++i) {
    if (o.interrupt && o.interrupt->load(std::memory_order_relaxed)) {
      r.interrupted = true;
      break;
    }
    ++r.trials;
    belief::Rng rng = trialRng(o.seed, i);
    const TrialOutcome t =
        executeTrial(ctx, sensor, pol, task, rng, o.max_actions, o.start_attempts);
    ++r.outcomes[trialResultName(t.result)];
    if (t.result == TrialResult::Success)
      ++r.successes;
    else
      ++r.failures_by_node[t.node];
    if (t.tool_error >= 0.0) {
      ++finished;
      error_sum += t.tool_error;
    }
  }
  // No trial ran (interrupted before the first): nothing is known, the whole unit interval.
  r.interval = r.trials > 0 ? stats::wilsonInterval(r.successes, r.trials) : stats::Interval{0, 1};
  r.mean_tool_error = finished > 0 ? error_sum / finished : 0.0;
  return r;
}

static_assert(kPlanEnd == planning::kPolicyEnd && kNoBranch == planning::kPolicyNoBranch,
              "PolicyGraph::next must speak the execution loop's node codes");

/// M noisy executions of a contingent planner's policy, in the planner's own problem.
template <class Pl>
ExecutionReport executeContingent(const Pl& planner, const ExecuteOptions& o) {
  static_assert(Pl::kContingent, "executeContingent: a contingent planner");
  using Ctx = typename Pl::Context;
  const Ctx& pc = planner.context();
  const Ctx ctx(pc.robot(), pc.scene(), pc.noise(), executionSettings(planner.settings()));
  return executePolicy(ctx, planner.sensor(), planner.policy(), planner.problem(), o);
}

}  // namespace ece::app

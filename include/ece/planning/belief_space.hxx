// ece/planning/belief_space.hxx — BeliefSpace's member definitions (declared in belief_space.hpp).
// Out of the class so that `extern template class BeliefSpace<T>` (app/instances.hpp) keeps
// translation units that use a compiled instance from instantiating them again.
#pragma once

#include <algorithm>
#include <cmath>

#include "ece/planning/belief_space.hpp"

namespace ece::planning {

template <class T>
BeliefSpace<T>::BeliefSpace(const Robot& robot, const scene::Scene& scene, Sensor sensor,
                            typename T::Noise noise, Problem problem, PlannerSettings settings)
    : ctx_(robot, scene, std::move(noise), simulationSettings(settings)),
      sensor_(std::move(sensor)),
      problem_(std::move(problem)),
      settings_(settings),
      rng_(problem_.seed) {}

template <class T>
policy::SimulationSettings BeliefSpace<T>::simulationSettings(const PlannerSettings& s) {
  policy::SimulationSettings out;
  out.step = s.step;
  out.margin = s.margin;
  out.min_steps = s.min_steps;
  out.certified_steps = s.certified_steps;
  out.max_steps = s.guarded_max_length > 0.0
                      ? static_cast<int>(std::ceil(s.guarded_max_length / s.step))
                      : static_cast<int>(std::ceil(10.0 / s.step));
  return out;
}

template <class T>
std::optional<PlannerStatus> BeliefSpace<T>::begin(PlannerTerminationCondition& ptc) {
  rng_.seed(problem_.seed);
  ctx_.setTermination(&ptc);
  ptc_ = &ptc;
  status_ = PlannerStatus::UNKNOWN;
  iterations_ = 0;
  time_ = 0.0;
  // The start's particles are redrawn until admissible, so only its mean can be refused here.
  const auto& det = ctx_.detector();
  belief::ContactList scratch;
  if (det.classify(problem_.goal, scratch) == sensing::ContactStatus::Invalid)
    return PlannerStatus::INVALID_GOAL;
  goal_tool_ = ctx_.robot().toolPose(problem_.goal).translation();
  if (det.classify(problem_.start, scratch) == sensing::ContactStatus::Invalid)
    return PlannerStatus::INVALID_START;
  return std::nullopt;
}

template <class T>
auto BeliefSpace<T>::sampleInitialBelief(int n) -> std::optional<Belief> {
  const auto& det = ctx_.detector();
  return belief::sampleInitialBelief(
      ctx_.robot(), problem_.start, problem_.sigma_init, n, rng_,
      [&](auto& p) { return det.admit(p); }, settings_.start_attempts, problem_.start_distribution);
}

template <class T>
auto BeliefSpace<T>::firstObservation(const Belief& b) const -> Observation {
  return sensor_.observe(b.particles[0].contacts);
}

template <class T>
auto BeliefSpace<T>::referenceObservation(const Belief& b) const -> Observation {
  return sensor_.observe(
      b.particles[static_cast<std::size_t>(std::max(0, b.reference()))].contacts);
}

template <class T>
bool BeliefSpace<T>::simulate(const Belief& b, const Action& u, Belief& out, bool extension,
                              bool conformant) {
  const int allowed_invalid = allowedInvalid(static_cast<int>(b.particles.size()));
  int invalid = 0;
  bool have_ref = false;
  Observation ref{};
  events_.clear();
  auto keep_going = [&](int, const policy::Simulated<Robot>& s) {
    if (!s.particle.valid) return ++invalid <= allowed_invalid;
    if (conformant && extension) {
      const auto o = sensor_.observe(s.particle.contacts);
      if (!have_ref) {
        ref = o;
        have_ref = true;
      } else if (!sensor_.same(ref, o)) {
        return false;
      }
    }
    return true;
  };
  ctx_.settings().min_steps = extension ? settings_.min_steps : 0;
  const bool ok = policy::simulateBelief(ctx_, b, u, rng_, keep_going, out, &events_);
  last_event_ = majorityEvent();
  return ok;
}

template <class T>
bool BeliefSpace<T>::simulateAll(const Belief& b, const Action& u, Belief& out,
                                 const PlannerTerminationCondition* deadline) {
  bool cut = false;
  auto keep_going = [&](int, const auto&) { return !(cut = deadline && deadline->outOfTime()); };
  policy::simulateBelief(ctx_, b, u, rng_, keep_going, out, nullptr);
  return !cut;
}

template <class T>
bool BeliefSpace<T>::goalConnect(const Belief& b, Action& u, Belief& out) {
  u = Action{};
  u.type = policy::ActionType::Connect;
  u.from = b.mean;
  u.target = problem_.goal;
  if (!nominalMayReachGoal(u.from)) return false;
  const int allowed_invalid = allowedInvalid(static_cast<int>(b.size()));
  int invalid = 0;
  auto keep_going = [&](int, const policy::Simulated<Robot>& s) {
    if (!s.particle.valid) return ++invalid <= allowed_invalid;
    return toolError(s.particle.q) <= problem_.goal_tolerance;
  };
  ctx_.settings().min_steps = 0;
  events_.clear();
  if (!policy::simulateBelief(ctx_, b, u, rng_, keep_going, out, &events_)) return false;
  last_event_ = majorityEvent();
  return inGoal(out);
}

/// Probes the nominal line from q at spacing 2δ in bisection order (a blocked line is usually
/// found in a few probes) and rejects when a sample touches or is infeasible while its tool is
/// still beyond 2ε_goal of the goal tool, since every particle would stop short there. Samples
/// within the escape steps of a start in contact are skipped. Draws no random numbers.
template <class T>
bool BeliefSpace<T>::nominalMayReachGoal(const Configuration& q) const {
  const Configuration d = problem_.goal - q;
  const double len = d.norm();
  const double step = settings_.step;
  const int n = static_cast<int>(std::ceil(len / (2.0 * step)));
  if (n < 2) return true;
  const double skip = (ctx_.settings().escape_steps + 1) * step;
  for (int level = 1; (1 << (level - 1)) < n; ++level) {
    const int parts = 1 << level;
    for (int i = 1; i < parts; i += 2) {
      const double s = static_cast<double>(i) / parts;
      if (s * len < skip) continue;
      const Configuration x = q + s * d;
      if (ctx_.detector().probe(x) != sensing::Probe::Free &&
          toolError(x) > 2.0 * problem_.goal_tolerance)
        return false;
    }
  }
  return true;
}

template <class T>
bool BeliefSpace<T>::inGoal(const Belief& b) const {
  int valid = 0;
  for (const auto& p : b.particles) {
    if (!p.valid) continue;
    ++valid;
    if (toolError(p.q) > problem_.goal_tolerance) return false;
  }
  const int n = static_cast<int>(b.particles.size());
  return valid > 0 && n - valid <= allowedInvalid(n);
}

template <class T>
double BeliefSpace<T>::toolError(const Configuration& q) const {
  return (ctx_.robot().toolPose(q).translation() - goal_tool_).norm();
}

template <class T>
int BeliefSpace<T>::allowedInvalid(int n) const {
  // Eq. 1: valid fraction > 1 − ε, i.e. invalid < ε·n.
  if (settings_.epsilon <= 0.0) return 0;
  const double limit = settings_.epsilon * n;
  return std::max(0, static_cast<int>(std::ceil(limit)) - 1);
}

template <class T>
PlannerStatus BeliefSpace<T>::finish(PlannerStatus s) {
  status_ = s;
  time_ = ptc_ ? ptc_->elapsed() : 0.0;
  ctx_.setTermination(nullptr);
  return s;
}

template <class T>
policy::StopEvent BeliefSpace<T>::majorityEvent() const {
  int counts[6] = {0, 0, 0, 0, 0, 0};
  for (auto e : events_) ++counts[static_cast<int>(e)];
  int best = 0;
  for (int i = 1; i < 6; ++i)
    if (counts[i] > counts[best]) best = i;
  return static_cast<policy::StopEvent>(best);
}

}  // namespace ece::planning

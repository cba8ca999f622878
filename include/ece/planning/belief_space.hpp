// ece/planning/belief_space.hpp — what Algorithms 1 and 2 share: the belief space they search.
//
// Usage (the solvers own one; a new algorithm over the same space does too):
//   ece::planning::BeliefSpace<T> space(robot, scene, sensor, noise, problem, settings);
//   if (auto bad = space.begin(ptc)) return space.finish(*bad);   // INVALID_START / _GOAL
//   auto b0 = space.sampleInitialBelief(settings.particles);       // b_0 (Alg. 1 line 1)
//   typename T::Belief b_new;
//   bool ok = space.simulate(b0->belief, u, b_new, /*extension=*/true, /*conformant=*/true);
//   bool done = space.inGoal(b_new);
//
// One object holds the simulation context (robot, scene, noise, scratch), the sensor, the task
// (q0, σ_init, q_goal, ε_goal, seed), the settings and the one generator every draw of a solve
// comes from. SIMULATE, the goal test, the nominal goal filter and GOAL_CONNECT's simulation
// live here once; the conformant loop (conformant_solver.hpp) and the contingent loop
// (contingent_solver.hpp) differ only in what they do with the beliefs.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ece/geometry/shapes.hpp"
#include "ece/planning/settings.hpp"
#include "ece/planning/status.hpp"
#include "ece/planning/tree.hpp"
#include "ece/policy/local_policy.hpp"

namespace ece::planning {

template <class T>
class BeliefSpace {
 public:
  using Robot = typename T::Robot;
  using Configuration = typename T::Configuration;
  using Belief = typename T::Belief;
  using Context = typename T::Context;
  using Sensor = typename T::Sensor;
  using Observation = typename T::Observation;
  using Action = typename T::Action;
  using Problem = PlanningProblem<Configuration>;

  BeliefSpace(const Robot& robot, const scene::Scene& scene, Sensor sensor, typename T::Noise noise,
              Problem problem, PlannerSettings settings);

  /// Start a solve: reseed the generator from the task's seed, attach `ptc` to the simulations,
  /// reset the record; INVALID_GOAL / INVALID_START when the goal or the start mean collides.
  std::optional<PlannerStatus> begin(PlannerTerminationCondition& ptc);
  /// n particles of b_0 ~ N(q0, σ_init) truncated at 2σ, each redrawn until admissible.
  std::optional<Belief> sampleInitialBelief(int n);
  /// The observation of a belief's particle 0 (every particle of b_0 shares the start state).
  Observation firstObservation(const Belief& b) const;
  /// The observation of the reference particle (the first valid one).
  Observation referenceObservation(const Belief& b) const;

  /// SIMULATE (Alg. 1 line 7): propagate every particle; stops early once `out` cannot be valid
  /// (Eq. 1), and for a conformant extension once two particles observe differently.
  bool simulate(const Belief& b, const Action& u, Belief& out, bool extension, bool conformant);
  /// Every particle of b runs u to its own end, none stops early (verification draws; no
  /// events are recorded and min_steps is the caller's). With a `deadline`, false as soon as
  /// it is out of time (checked per particle; `out` is then partial).
  bool simulateAll(const Belief& b, const Action& u, Belief& out,
                   const PlannerTerminationCondition* deadline = nullptr);
  /// GOAL_CONNECT's motion (Alg. 1 lines 11–16): a noisy connect from b's mean toward q_goal;
  /// true when every particle's tool ends within ε_goal of the goal's (u, out: the attempt).
  bool goalConnect(const Belief& b, Action& u, Belief& out);
  /// Every valid particle's tool within ε_goal of the goal tool, and Eq. 1 holds.
  bool inGoal(const Belief& b) const;
  /// Noise-free filter before simulating N particles (the original's nominal connect).
  bool nominalMayReachGoal(const Configuration& q) const;
  /// Distance of q's tool position to the goal's.
  double toolError(const Configuration& q) const;
  /// Eq. 1: the most particles that may be invalid in a belief of n (ε = 0: none).
  int allowedInvalid(int n) const;
  /// How most particles' last simulated motion ended.
  policy::StopEvent lastEvent() const { return last_event_; }

  /// One iteration of the outer loop (counted in the record and in `ptc`).
  void countIteration() {
    ptc_->countIteration();
    ++iterations_;
  }
  /// End a solve with status `s`: the record keeps it and the planning time.
  PlannerStatus finish(PlannerStatus s);
  /// Detach the termination condition for bounded work that must not be cut (verification).
  void suspendTermination() { ctx_.setTermination(nullptr); }
  void resumeTermination() { ctx_.setTermination(ptc_); }

  Context& context() { return ctx_; }
  const Context& context() const { return ctx_; }
  const Sensor& sensor() const { return sensor_; }
  const Problem& problem() const { return problem_; }
  const PlannerSettings& settings() const { return settings_; }
  belief::Rng& rng() { return rng_; }
  /// The condition of the solve in progress (nullptr outside solve).
  const PlannerTerminationCondition* termination() const { return ptc_; }
  PlannerStatus status() const { return status_; }
  std::int64_t iterations() const { return iterations_; }
  double planningTime() const { return time_; }

 private:
  static policy::SimulationSettings simulationSettings(const PlannerSettings& s);
  policy::StopEvent majorityEvent() const;

  Context ctx_;
  Sensor sensor_;
  Problem problem_;
  PlannerSettings settings_;
  belief::Rng rng_;
  geometry::Vec3 goal_tool_ = geometry::Vec3::Zero();
  PlannerTerminationCondition* ptc_ = nullptr;
  std::vector<policy::StopEvent> events_;
  policy::StopEvent last_event_ = policy::StopEvent::Target;
  PlannerStatus status_ = PlannerStatus::UNKNOWN;
  std::int64_t iterations_ = 0;
  double time_ = 0.0;
};

}  // namespace ece::planning

#include "ece/planning/belief_space.hxx"

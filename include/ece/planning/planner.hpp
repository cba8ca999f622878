// ece/planning/planner.hpp — the contact-exploiting belief-space planner template (paper Alg. 1).
//
// Usage:
//   using T = ece::planning::PlannerTraits<R, ece::sensing::TactileSensor,
//   ece::policy::AnyNoise<2>>; ece::planning::Cerrt<T> planner(robot, scene, sensor, noise,
//   problem, settings); auto status =
//   planner.solve(ece::planning::PlannerTerminationCondition(10.0)); if (status ==
//   ece::planning::PlannerStatus::EXACT_SOLUTION) use(planner.solutionPath());
//
// One template composes the variants at compile time: Expand picks (b_near, u, q_rand) and
// Partition decides validity and splitting. CERRT = Planner<T, RandomExpand, NoPartition>; the
// contingent ContactPartition and the workspace-guided CET/CEET expansions plug in through the
// ExpandPolicy and PartitionPolicy concepts without changing this class.
#pragma once

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "ece/planning/detail/contingent_solve.hpp"
#include "ece/planning/expand.hpp"
#include "ece/planning/partition.hpp"
#include "ece/planning/status.hpp"
#include "ece/planning/termination.hpp"
#include "ece/policy/local_policy.hpp"

namespace ece::planning {

template <class T, template <class> class Expand = RandomExpand,
          template <class> class Partition = NoPartition>
class Planner {
 public:
  using Robot = typename T::Robot;
  using Configuration = typename T::Configuration;
  using Belief = typename T::Belief;
  using Context = typename T::Context;
  using ExpandType = Expand<T>;
  using PartitionType = Partition<T>;
  static_assert(ExpandPolicy<ExpandType, T>, "Expand must model ExpandPolicy");
  static_assert(PartitionPolicy<PartitionType, T>, "Partition must model PartitionPolicy");

  Planner(const Robot& robot, const scene::Scene& scene, typename T::Sensor sensor,
          typename T::Noise noise, PlanningProblem<Configuration> problem, PlannerSettings settings)
      : ctx_(robot, scene, std::move(noise), simulationSettings(settings)),
        sensor_(std::move(sensor)),
        problem_(std::move(problem)),
        settings_(settings),
        rng_(problem_.seed) {}

  /// Run Algorithm 1 until a solution is found or `ptc` fires.
  PlannerStatus solve(PlannerTerminationCondition& ptc) {
    if constexpr (!PartitionType::kConformant) return contingent_.solve(*this, ptc);  // Alg. 2
    tree_.clear();
    goal_vertex_ = -1;
    rng_.seed(problem_.seed);
    expand_.emplace(ctx_, problem_, settings_);
    ctx_.setTermination(&ptc);
    ptc_ = &ptc;
    const auto& det = ctx_.detector();
    if (const auto bad = checkEndpoints()) return finish(*bad);
    auto b0 = belief::sampleInitialBelief(
        ctx_.robot(), problem_.start, problem_.sigma_init, settings_.particles, rng_,
        [&](auto& p) { return det.admit(p); }, settings_.start_attempts);
    if (!b0) return finish(PlannerStatus::INVALID_START);
    Vertex<T> root;  // V ← b_0 (Alg. 1 line 1)
    root.belief = std::move(*b0);
    root.observation = sensor_.observe(root.belief.particles[0].contacts);
    const int r = addVertex(std::move(root));
    if (inGoal(tree_[r].belief)) return solved(r);
    if (ptc()) return finish(PlannerStatus::TIMEOUT);
    double last_report = 0.0;
    std::vector<Cell<T>> cells;
    while (!ptc()) {  // Alg. 1 line 3
      ptc.countIteration();
      ++iterations_;
      if (settings_.verbose && ptc.elapsed() - last_report >= settings_.progress_period) {
        last_report = ptc.elapsed();
        std::fprintf(stderr, "[cerrt] %.2fs iterations %lld tree %zu\n", last_report,
                     static_cast<long long>(iterations_), tree_.size());
      }
      auto prop = expand_->propose(tree_, ctx_, rng_);  // lines 4–6
      if (!prop) continue;
      Belief b_new;
      if (!simulate(tree_[prop->vertex].belief, prop->action, b_new, true)) {  // line 7
        ++tree_[prop->vertex].failures;
        feedback(prop->vertex, -1, 0);
        continue;
      }
      if (!isValid(b_new, cells)) {  // line 8
        ++tree_[prop->vertex].failures;
        feedback(prop->vertex, -1, 0);
        continue;
      }
      const int group = cells.size() > 1 ? next_group_++ : -1;
      const int first_added = static_cast<int>(tree_.size());
      for (auto& c : cells) {
        Vertex<T> v;  // lines 9–10
        v.belief = std::move(c.belief);
        v.belief.computeStatistics(ctx_.robot());
        v.observation = c.observation;
        v.parent = prop->vertex;
        v.action = prop->action;
        v.event = last_event_;
        v.probability = c.probability;
        v.sibling_group = group;
        const int id = addVertex(std::move(v));
        if (inGoal(tree_[id].belief)) return solved(id);
        if (goalConnect(id)) return solved(goal_vertex_);  // lines 11–16
      }
      feedback(prop->vertex, first_added, static_cast<int>(cells.size()));
    }
    return finish(PlannerStatus::TIMEOUT);
  }

  PlannerStatus solve(PlannerTerminationCondition&& ptc) { return solve(ptc); }

  /// SIMULATE (Alg. 1 line 7): propagate every particle; stops early once b_new cannot be valid.
  bool simulate(const Belief& b, const typename T::Action& u, Belief& out, bool extension) {
    const int allowed_invalid = allowedInvalid(static_cast<int>(b.particles.size()));
    int invalid = 0;
    bool have_ref = false;
    typename T::Observation ref{};
    events_.clear();
    auto keep_going = [&](int, const policy::Simulated<Robot>& s) {
      if (!s.particle.valid) return ++invalid <= allowed_invalid;
      if (PartitionType::kConformant && extension) {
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

  /// IS_VALID (Alg. 1 line 8, Eq. 1) through the Partition policy.
  bool isValid(Belief& b, std::vector<Cell<T>>& cells) const {
    partition_.split(sensor_, b, settings_.epsilon, cells);
    return !cells.empty();
  }

  /// GOAL_CONNECT (Alg. 1 lines 11–16): a noisy connect toward q_goal; success when every
  /// particle's tool ends within ε_goal of the goal's tool position.
  bool goalConnect(int v) {
    typename T::Action u;
    u.type = policy::ActionType::Connect;
    u.from = tree_[v].belief.mean;
    u.target = problem_.goal;
    if (!nominalMayReachGoal(u.from)) return false;
    const int allowed_invalid = allowedInvalid(static_cast<int>(tree_[v].belief.size()));
    int invalid = 0;
    auto keep_going = [&](int, const policy::Simulated<Robot>& s) {
      if (!s.particle.valid) return ++invalid <= allowed_invalid;
      return toolError(s.particle.q) <= problem_.goal_tolerance;
    };
    ctx_.settings().min_steps = 0;
    Belief b;
    events_.clear();
    if (!policy::simulateBelief(ctx_, tree_[v].belief, u, rng_, keep_going, b, &events_))
      return false;
    if (!inGoal(b)) return false;
    Vertex<T> g;
    g.belief = std::move(b);
    g.observation = sensor_.observe(
        g.belief.particles[static_cast<std::size_t>(std::max(0, g.belief.reference()))].contacts);
    g.parent = v;
    g.action = u;
    g.event = majorityEvent();
    g.is_goal = true;
    goal_vertex_ = addVertex(std::move(g));
    return true;
  }

  /// Noise-free filter before simulating N particles (the original's nominal connect, notes
  /// §2.8): probe the nominal line from q at spacing 2δ in bisection order (a blocked line is
  /// usually found in a few probes) and reject when a sample touches or is infeasible while its
  /// tool is still beyond 2ε_goal of the goal tool, since every particle would stop short there.
  /// Samples within the escape steps of a start in contact are skipped. Draws no random numbers.
  bool nominalMayReachGoal(const Configuration& q) const {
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

  /// Every valid particle's tool within ε_goal of the goal tool, and Eq. 1 holds.
  bool inGoal(const Belief& b) const {
    int valid = 0;
    for (const auto& p : b.particles) {
      if (!p.valid) continue;
      ++valid;
      if (toolError(p.q) > problem_.goal_tolerance) return false;
    }
    const int n = static_cast<int>(b.particles.size());
    return valid > 0 && n - valid <= allowedInvalid(n);
  }

  const Tree<T>& tree() const { return tree_; }
  /// Contingent variants: the forest, the policy π and P(π) (empty for conformant ones).
  const auto& contingent() const { return contingent_; }
  auto& contingent() { return contingent_; }
  PartitionType& partition() { return partition_; }
  /// The expansion policy of the last solve (its diagnostics, e.g. CEET's sphere frontier).
  const ExpandType& expansion() const { return *expand_; }
  const Context& context() const { return ctx_; }
  const typename T::Sensor& sensor() const { return sensor_; }
  const PlanningProblem<Configuration>& problem() const { return problem_; }
  const PlannerSettings& settings() const { return settings_; }
  PlannerStatus status() const { return status_; }
  std::int64_t iterations() const { return iterations_; }
  double planningTime() const { return time_; }
  /// Root → goal vertex indices (empty unless solved).
  std::vector<int> solutionPath() const {
    return goal_vertex_ >= 0 ? tree_.pathTo(goal_vertex_) : std::vector<int>{};
  }

 private:
  template <class, class, class>
  friend class ContingentSolver;
  struct NoContingency {};

  static policy::SimulationSettings simulationSettings(const PlannerSettings& s) {
    policy::SimulationSettings out;
    out.step = s.step;
    out.margin = s.margin;
    out.min_steps = s.min_steps;
    out.max_steps = s.guarded_max_length > 0.0
                        ? static_cast<int>(std::ceil(s.guarded_max_length / s.step))
                        : static_cast<int>(std::ceil(10.0 / s.step));
    return out;
  }

  int allowedInvalid(int n) const {
    // Eq. 1: valid fraction > 1 − ε, i.e. invalid < ε·n (ε = 0: none).
    if (settings_.epsilon <= 0.0) return 0;
    const double limit = settings_.epsilon * n;
    int k = static_cast<int>(std::ceil(limit)) - 1;
    return std::max(0, k);
  }

  double toolError(const Configuration& q) const {
    return (ctx_.robot().toolPose(q).translation() - goal_tool_).norm();
  }

  policy::StopEvent majorityEvent() const {
    int counts[6] = {0, 0, 0, 0, 0, 0};
    for (auto e : events_) ++counts[static_cast<int>(e)];
    int best = 0;
    for (int i = 1; i < 6; ++i)
      if (counts[i] > counts[best]) best = i;
    return static_cast<policy::StopEvent>(best);
  }

  void feedback(int near, int first, int count) {
    reportExpansion(*expand_, tree_, near, first, count);
  }

  int addVertex(Vertex<T> v) {
    v.d_sigma = v.belief.uncertainty(settings_.uncertainty_space);
    const int id = tree_.add(std::move(v));
    expand_->added(tree_, id);
    return id;
  }

  /// INVALID_GOAL / INVALID_START when the goal or the start mean is in collision (the start's
  /// particles are redrawn until admissible, so only the mean tells); sets the goal tool.
  std::optional<PlannerStatus> checkEndpoints() {
    const auto& det = ctx_.detector();
    belief::ContactList scratch;
    if (det.classify(problem_.goal, scratch) == sensing::ContactStatus::Invalid)
      return PlannerStatus::INVALID_GOAL;
    goal_tool_ = ctx_.robot().toolPose(problem_.goal).translation();
    if (det.classify(problem_.start, scratch) == sensing::ContactStatus::Invalid)
      return PlannerStatus::INVALID_START;
    return std::nullopt;
  }

  PlannerStatus solved(int v) {
    goal_vertex_ = v;
    tree_[v].is_goal = true;
    return finish(PlannerStatus::EXACT_SOLUTION);
  }

  PlannerStatus finish(PlannerStatus s) {
    status_ = s;
    time_ = ptc_ ? ptc_->elapsed() : 0.0;
    ctx_.setTermination(nullptr);
    return s;
  }

  Context ctx_;
  typename T::Sensor sensor_;
  PlanningProblem<Configuration> problem_;
  PlannerSettings settings_;
  belief::Rng rng_;
  std::optional<ExpandType> expand_;
  PartitionType partition_{};
  std::conditional_t<PartitionType::kConformant, NoContingency,
                     ContingentSolver<T, ExpandType, PartitionType>>
      contingent_;
  Tree<T> tree_;
  geometry::Vec3 goal_tool_ = geometry::Vec3::Zero();
  const PlannerTerminationCondition* ptc_ = nullptr;
  std::vector<policy::StopEvent> events_;
  policy::StopEvent last_event_ = policy::StopEvent::Target;
  PlannerStatus status_ = PlannerStatus::UNKNOWN;
  std::int64_t iterations_ = 0;
  int goal_vertex_ = -1;
  int next_group_ = 0;
  double time_ = 0.0;
};

/// CERRT (paper §4.2, Alg. 1): random expansion, conformant validity.
template <class T>
using Cerrt = Planner<T, RandomExpand, NoPartition>;

/// ConCERRT (paper §5, Alg. 2): random expansion, contact-partitioned contingencies.
template <class T>
using ConCerrt = Planner<T, RandomExpand, ContactPartition>;
/// ConCERRT whose partitions never drop mass (P(π) = 1 reachable; partition.hpp).
template <class T>
using ConCerrtStrict = Planner<T, RandomExpand, StrictContactPartition>;

}  // namespace ece::planning

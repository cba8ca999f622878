// ece/planning/expand.hpp — the Expand policy: which belief to extend, with which action, toward
// which configuration (paper Alg. 1 lines 4–6).
//
// Usage:
//   ece::planning::RandomExpand<T> expand(ctx, problem, settings);
//   expand.added(tree, root);                                 // keep its index current
//   if (auto prop = expand.propose(tree, ctx, rng)) simulate(tree[prop->vertex], prop->action);
//
// RandomExpand is CERRT's: goal-biased uniform sampling, the γ-weighted nearest neighbour over
// kd-tree candidates, and γ-biased action choice. The workspace-guided policies (CET, CEET,
// paper §6) replace sampling and neighbour selection behind the same concept.
#pragma once

#include <algorithm>
#include <concepts>
#include <limits>
#include <optional>
#include <vector>

#include "ece/planning/nearest_neighbors.hpp"
#include "ece/planning/settings.hpp"
#include "ece/planning/tree.hpp"
#include "ece/policy/slide.hpp"

namespace ece::planning {

template <class T>
struct Proposal {
  int vertex = -1;              ///< b_near
  typename T::Action action{};  ///< u (its target is q_rand)
};

/// What an Expand policy provides. Every hook is required, so a misspelt one is a compile error
/// rather than a feature silently off; a policy that wants no feedback says so with an empty one.
///  - propose: b_near, u and q_rand (Alg. 1 lines 4–6), or nothing this iteration;
///  - added: a vertex joined the tree (keep an index current);
///  - feedback: how the proposal from `near` ended: `count` vertices added from index `first`
///    (0: SIMULATE or IS_VALID failed); CEET's β, k_s and backtracking (Alg. 3 lines 11–24);
///  - excludeFailuresAbove: vertices with more failed expansions leave NEAREST_NEIGHBOUR
///    (−1: none); the contingent solver sets it from ContingentSettings::max_failures.
template <class E, class T>
concept ExpandPolicy = std::constructible_from < E,
        const typename T::Context&, const PlanningProblem<typename T::Configuration>
&, const PlannerSettings& > &&requires(E& e, const Tree<T>& tree, const typename T::Context& ctx,
                                       belief::Rng& rng, int v) {
  { e.propose(tree, ctx, rng) } -> std::same_as<std::optional<Proposal<T>>>;
  e.added(tree, v);
  e.feedback(tree, v, v, v);
  e.excludeFailuresAbove(v);
};

template <class T>
class RandomExpand {
 public:
  using Configuration = typename T::Configuration;
  static constexpr int kDof = T::Robot::kDof;

  RandomExpand(const typename T::Context& ctx, const PlanningProblem<Configuration>& problem,
               const PlannerSettings& settings)
      : goal_(problem.goal),
        lower_(ctx.robot().lowerLimits()),
        upper_(ctx.robot().upperLimits()),
        settings_(settings) {}

  void added(const Tree<T>& tree, int v) { nn_.add(tree[v].belief.mean); }
  /// CERRT's expansion is stateless: no feedback.
  void feedback(const Tree<T>&, int /*near*/, int /*first*/, int /*count*/) {}

  std::optional<Proposal<T>> propose(const Tree<T>& tree, const typename T::Context& ctx,
                                     belief::Rng& rng) {
    const Configuration q_rand = sampleConfiguration(rng);
    const int near = nearestNeighbour(tree, q_rand, max_failures_);
    if (near < 0) return std::nullopt;
    return Proposal<T>{near, selectAction(tree[near], q_rand, ctx, rng)};
  }

  /// Exclude vertices with more than n failed expansions from NN (−1, CERRT's default: none).
  void excludeFailuresAbove(int n) { max_failures_ = n; }

  /// RANDOM_CONFIG (Alg. 1 line 4): q_goal with probability goal_bias, else uniform in limits.
  Configuration sampleConfiguration(belief::Rng& rng) const {
    if (belief::uniform01(rng) < settings_.goal_bias) return goal_;
    Configuration q;
    for (int i = 0; i < kDof; ++i)
      q[i] = lower_[i] + (upper_[i] - lower_[i]) * belief::uniform01(rng);
    return q;
  }

  /// NEAREST_NEIGHBOUR (Alg. 1 line 5): argmin γ·d_Σ/max d_Σ + (1−γ)·d_q/max d_q over the
  /// k nearest vertices in joint distance (kd-tree), maxima guarded against zero.
  /// `max_failures` ≥ 0 (the guided planners) drops candidates that failed more often, unless
  /// every candidate did (excludeFailed); the default −1 is CERRT's unchanged query.
  int nearestNeighbour(const Tree<T>& tree, const Configuration& q_rand, int max_failures = -1) {
    // γ_nn = 0: the score is d_q / max, minimised by the joint-space nearest (no re-scoring).
    const int k =
        settings_.gamma_nn > 0.0 || max_failures >= 0 ? std::max(1, settings_.k_nearest) : 1;
    nn_.nearestK(q_rand, static_cast<std::size_t>(k), ids_);
    if (max_failures >= 0) excludeFailed(tree, max_failures, ids_);
    if (ids_.empty()) return -1;
    if (ids_.size() == 1) return static_cast<int>(ids_.front());
    dq_.clear();
    ds_.clear();
    double max_q = 0.0, max_s = 0.0;
    for (auto id : ids_) {
      const auto& v = tree[static_cast<int>(id)];
      dq_.push_back((v.belief.mean - q_rand).norm());
      ds_.push_back(nnUncertainty(v));
      max_q = std::max(max_q, dq_.back());
      max_s = std::max(max_s, ds_.back());
    }
    if (settings_.nn_normalization == NnNormalization::RunningMax) {
      run_max_q_ = max_q = std::max(run_max_q_, max_q);
      run_max_s_ = max_s = std::max(run_max_s_, max_s);
    }
    const double g = settings_.gamma_nn;
    int best = -1;
    double best_score = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      const double s = (max_s > 0.0 ? g * ds_[i] / max_s : 0.0) +
                       (max_q > 0.0 ? (1.0 - g) * dq_[i] / max_q : 0.0);
      if (s < best_score) {
        best_score = s;
        best = static_cast<int>(ids_[i]);
      }
    }
    return best;
  }

  /// Drop the ids whose vertex failed more than `max_failures` expansions, unless that drops all
  /// (the original ConCERRT excluded vertices with > 50 failures from NN).
  static void excludeFailed(const Tree<T>& tree, int max_failures,
                            std::vector<std::uint32_t>& ids) {
    const auto keep = std::count_if(ids.begin(), ids.end(), [&](std::uint32_t id) {
      return tree[static_cast<int>(id)].failures <= max_failures;
    });
    if (keep == 0) return;
    std::erase_if(
        ids, [&](std::uint32_t id) { return tree[static_cast<int>(id)].failures > max_failures; });
  }

  /// SELECT_ACTION (Alg. 1 line 6): in contact, slide with probability γ else connect; in free
  /// space, guarded move with probability γ else connect. A slide uses one of the reference
  /// particle's contacts, chosen uniformly. Without slides (settings.slides false) the contact
  /// action in contact is a guarded move too (it leaves the initial contact for the next one).
  typename T::Action selectAction(const Vertex<T>& near, const Configuration& q_rand,
                                  const typename T::Context& ctx, belief::Rng& rng) const {
    typename T::Action u;
    u.from = near.belief.mean;
    u.target = q_rand;
    const bool contact_action = belief::uniform01(rng) < settings_.gamma_action;
    if (!near.inContact() || !settings_.slides) {
      u.type = contact_action ? policy::ActionType::GuardedMove : policy::ActionType::Connect;
      return u;
    }
    if (!contact_action) {
      u.type = policy::ActionType::Connect;
      return u;
    }
    u.type = policy::ActionType::Slide;
    const auto& ref = near.belief.particles[static_cast<std::size_t>(near.belief.reference())];
    const auto& c = ref.contacts[static_cast<std::size_t>(
        belief::uniformIndex(rng, static_cast<int>(ref.contacts.size())))];
    policy::setSlideContact(ctx, ref.q, c, u);
    return u;
  }

 private:
  Configuration goal_, lower_, upper_;
  PlannerSettings settings_;
  NearestNeighbors<kDof> nn_;
  std::vector<std::uint32_t> ids_;
  std::vector<double> dq_, ds_;
  double run_max_q_ = 0.0, run_max_s_ = 0.0;
  int max_failures_ = -1;
};

}  // namespace ece::planning

// ece/sequencing/expand_sequence.hpp — the expansion guided by the ECE sequence Π (paper §3.1,
// sub-problem 2: "planning a motion through the selected sequence", in C_task).
//
// Usage:
//   ece::sequencing::Cesrt<T> planner(robot, scene, sensor, noise, problem, settings);
//   planner.solve(ptc);
//   nlohmann::ordered_json j = planner.expansion().guidanceJson();  // Π, or the fallback
//
// Built once per solve, inside the planning time: the ECE graph of the problem (build_graph.hpp),
// Π = its cheapest sequence (search.hpp), C_task = the tube around Π's joint polyline and Π's
// steps (task_space.hpp). Each proposal (Alg. 1 lines 4–6), one of two kinds:
// 1. NEXT_ECE (probability kSequenceBias): the frontier is the set of vertices at the furthest
//    step of Π whose precondition they meet (free; free at the approach; touching the node's
//    manifold with every particle); one of them, uniformly among those with ≤ 50 failed
//    expansions, takes that step's local policy: connect to the approach, guarded move along the
//    joint direction approach → contact (the manifold's normal motion), guarded slide into the
//    concave edge, slide or connect to the goal. The guards stop every particle at the contact
//    event, so the particles share the next ECE's funnel.
// 2. TASK_SAMPLE: RANDOM_CONFIG restricted to C_task (goal bias kept), CERRT's γ-weighted
//    nearest neighbour (excluding vertices with > 50 failures, as CET/CEET) and its action choice
//    (connect, guarded move, slide): exploration around Π where its own steps fail.
// Fallback: when no Π reaches the goal (gripper_maze, gripper_large_maze: the graph has no
// manifold → free space → manifold edges, docs/sequencing.md) the proposals are CEET's
// (workspace spheres), and guidanceJson() says "workspace_fallback": this is not Π guidance.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ece/planning/expand.hpp"
#include "ece/planning/expand_ceet.hpp"
#include "ece/sequencing/build_graph.hpp"
#include "ece/sequencing/search.hpp"
#include "ece/sequencing/task_space.hpp"

namespace ece::sequencing {

/// The largest σ of a motion model (the graph's uncertainty term); 0 for an unknown model.
template <class N>
double largestSigma(const N& noise) {
  if constexpr (requires { noise.model; })
    return std::visit([](const auto& m) { return largestSigma(m); }, noise.model);
  else if constexpr (requires { noise.sigma.maxCoeff(); })
    return noise.sigma.size() > 0 ? noise.sigma.maxCoeff() : 0.0;
  else
    return 0.0;
}

template <class T>
class SequenceExpand {
 public:
  using Configuration = typename T::Configuration;
  using Action = typename T::Action;
  static constexpr int kDefaultMaxFailures = 50;  ///< the original ConCERRT's NN exclusion
  static constexpr double kSequenceBias = 0.5;    ///< share of NEXT_ECE proposals
  /// Tube radius: kTubeBase + kTubeSpread·max σ_init (joint units), so C_task holds the start
  /// belief's spread around Π (gripper σ_init 0.2: 0.55; the WAM at σ_init 0: 0.15 rad).
  static constexpr double kTubeBase = 0.15, kTubeSpread = 2.0;

  SequenceExpand(const typename T::Context& ctx,
                 const planning::PlanningProblem<Configuration>& problem,
                 const planning::PlannerSettings& settings)
      : random_(ctx, problem, settings),
        lower_(ctx.robot().lowerLimits()),
        upper_(ctx.robot().upperLimits()),
        goal_(problem.goal),
        goal_bias_(settings.goal_bias) {
    graph_ = buildGraph(ctx, problem);
    pi_ = shortestSequence(graph_);
    for (int v : pi_.nodes)
      labels_.push_back(nodeLabel(graph_, v, ctx.scene(), ctx.robot().bodies()));
    if (!pi_.found) {
      fallback_.emplace(ctx, problem, settings);
      return;
    }
    const double radius = kTubeBase + kTubeSpread * problem.sigma_init.cwiseAbs().maxCoeff();
    task_ = buildTaskSpace(graph_, pi_, problem.start, problem.goal, radius);
    frontier_.resize(task_.steps.size());
    step_tries_.assign(task_.steps.size(), 0);
    step_added_.assign(task_.steps.size(), 0);
  }

  /// The ECE graph of `problem` (its start belief, goal and the context's motion noise).
  static EceGraph buildGraph(const typename T::Context& ctx,
                             const planning::PlanningProblem<Configuration>& problem) {
    SequencingTask<typename T::Robot> task{problem.start, problem.goal, problem.sigma_init,
                                           largestSigma(ctx.noise()), problem.goal_tolerance};
    return buildEceGraph(ctx, task, SequencingSettings{});
  }

  /// What a solve of `problem` is guided by, without solving (the contingent planners' root
  /// tree: each tree of their forest builds Π from its own start).
  static nlohmann::ordered_json describe(const typename T::Context& ctx,
                                         const planning::PlanningProblem<Configuration>& problem) {
    const EceGraph g = buildGraph(ctx, problem);
    const Sequence pi = shortestSequence(g);
    nlohmann::ordered_json j;
    j["kind"] = pi.found ? "sequence" : "workspace_fallback";
    j["scope"] = "root";
    j["graph"] = {{"nodes", g.nodes.size()}, {"edges", g.edges.size()}};
    if (!pi.found) {
      j["reason"] = kNoSequence;
      j["fallback"] = "ceet";
      return j;
    }
    std::vector<std::string> labels;
    for (int v : pi.nodes) labels.push_back(nodeLabel(g, v, ctx.scene(), ctx.robot().bodies()));
    j["sequence"] = {{"nodes", labels}, {"cost", pi.cost}};
    return j;
  }

  static constexpr const char* kNoSequence =
      "no ECE sequence reaches the goal (the graph has no manifold -> free space -> manifold "
      "edges)";

  /// True when Π guides the proposals; false: CEET's workspace guidance does (no Π).
  bool guided() const { return !fallback_; }
  const EceGraph& graph() const { return graph_; }
  const Sequence& sequence() const { return pi_; }
  const TaskSpace<Configuration>& taskSpace() const { return task_; }
  /// The furthest step of Π vertex v meets the precondition of (−1: none).
  int progress(int v) const { return progress_[static_cast<std::size_t>(v)]; }

  void excludeFailuresAbove(int n) {
    max_failures_ = n;
    if (fallback_) fallback_->excludeFailuresAbove(n);
  }

  void added(const planning::Tree<T>& tree, int v) {
    if (fallback_) return fallback_->added(tree, v);
    random_.added(tree, v);
    const int p = stepOf(tree[v]);
    if (progress_.size() <= static_cast<std::size_t>(v))
      progress_.resize(static_cast<std::size_t>(v) + 1, -1);
    progress_[static_cast<std::size_t>(v)] = p;
    if (p >= 0) frontier_[static_cast<std::size_t>(p)].push_back(v);
  }

  void feedback(const planning::Tree<T>& tree, int near, int first, int count) {
    if (fallback_) return fallback_->feedback(tree, near, first, count);
    if (last_step_ >= 0 && count > 0) ++step_added_[static_cast<std::size_t>(last_step_)];
  }

  std::optional<planning::Proposal<T>> propose(const planning::Tree<T>& tree,
                                               const typename T::Context& ctx, belief::Rng& rng) {
    if (fallback_) return fallback_->propose(tree, ctx, rng);
    last_step_ = -1;
    if (belief::uniform01(rng) < kSequenceBias)
      if (auto p = nextEce(tree, ctx, rng)) {
        ++step_tries_[static_cast<std::size_t>(last_step_)];
        return p;
      }
    ++task_proposals_;
    const Configuration q = sampleConfiguration(rng);
    const int near = random_.nearestNeighbour(tree, q, max_failures_);
    if (near < 0) return std::nullopt;
    return planning::Proposal<T>{near, random_.selectAction(tree[near], q, ctx, rng)};
  }

  /// RANDOM_CONFIG in C_task: q_goal with probability goal_bias, else uniform in the tube.
  Configuration sampleConfiguration(belief::Rng& rng) const {
    if (belief::uniform01(rng) < goal_bias_) return goal_;
    return task_.sample(rng, lower_, upper_);
  }

  /// What guided this solve, for the plan JSON ("guidance"): Π or the workspace fallback.
  nlohmann::ordered_json guidanceJson() const {
    nlohmann::ordered_json j;
    j["kind"] = guided() ? "sequence" : "workspace_fallback";
    j["graph"] = {{"nodes", graph_.nodes.size()}, {"edges", graph_.edges.size()}};
    if (!guided()) {
      j["reason"] = kNoSequence;
      j["fallback"] = "ceet";
      return j;
    }
    nlohmann::ordered_json steps = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < task_.steps.size(); ++k)
      steps.push_back({{"policy", stepKindName(task_.steps[k].kind)},
                       {"proposed", step_tries_[k]},
                       {"added", step_added_[k]}});
    j["sequence"] = {{"nodes", labels_}, {"cost", pi_.cost}};
    j["steps"] = std::move(steps);  // NEXT_ECE proposals per step of Π and how many succeeded
    j["tube_radius"] = task_.radius;
    j["task_samples"] = task_proposals_;
    return j;
  }

 private:
  /// True when every valid particle touches each (body, obstacle) pair of `at`.
  static bool touchesAll(const typename T::Belief& b, const std::vector<std::array<int, 2>>& at) {
    int valid = 0;
    for (const auto& p : b.particles) {
      if (!p.valid) continue;
      ++valid;
      for (const auto& c : at)
        if (!belief::hasPair(p.contacts, c[0], c[1])) return false;
    }
    return valid > 0;
  }

  /// The furthest step of Π whose precondition the vertex meets, or −1.
  int stepOf(const planning::Vertex<T>& v) const {
    const auto& steps = task_.steps;
    for (int k = static_cast<int>(steps.size()) - 1; k >= 0; --k) {
      const auto& s = steps[static_cast<std::size_t>(k)];
      if (!s.at.empty()) {
        if (touchesAll(v.belief, s.at)) return k;
        continue;
      }
      if (s.kind == StepKind::ConnectToGoal) return k;  // Start → Goal: from anywhere
      if (v.inContact()) continue;
      if (s.kind == StepKind::ConnectApproach) return k;
      // GuardedOnto: free and at the approach (within a quarter of the standoff's joint length).
      const double tol = std::max(0.02, 0.25 * (s.target - s.approach).norm());
      if ((v.belief.mean - s.approach).norm() <= tol) return k;
    }
    return -1;
  }

  /// NEXT_ECE: the furthest frontier's step from one of its vertices, or nothing.
  std::optional<planning::Proposal<T>> nextEce(const planning::Tree<T>& tree,
                                               const typename T::Context& ctx, belief::Rng& rng) {
    for (int k = static_cast<int>(frontier_.size()) - 1; k >= 0; --k) {
      ids_.clear();
      for (int v : frontier_[static_cast<std::size_t>(k)])
        if (max_failures_ < 0 || tree[v].failures <= max_failures_) ids_.push_back(v);
      if (ids_.empty()) continue;
      const int v =
          ids_[static_cast<std::size_t>(belief::uniformIndex(rng, static_cast<int>(ids_.size())))];
      if (auto u = stepAction(task_.steps[static_cast<std::size_t>(k)], tree[v], ctx)) {
        last_step_ = k;
        return planning::Proposal<T>{v, *u};
      }
    }
    return std::nullopt;
  }

  /// The local policy of step s from vertex `near` (sequence_plan.hpp realises Π the same way).
  std::optional<Action> stepAction(const SequenceStep<Configuration>& s,
                                   const planning::Vertex<T>& near,
                                   const typename T::Context& ctx) const {
    Action u;
    u.from = near.belief.mean;
    u.target = s.target;
    switch (s.kind) {
      case StepKind::ConnectApproach:
        u.type = policy::ActionType::Connect;
        return u;
      case StepKind::GuardedOnto:
        u.type = policy::ActionType::GuardedMove;
        u.target = u.from + 3.0 * (s.target - s.approach);  // the direction; the guard ends it
        return u;
      case StepKind::ConnectToGoal:
        u.type = policy::ActionType::Connect;
        return u;
      case StepKind::GuardedSlideInto:
      case StepKind::SlideToGoal: {
        const auto& ref = near.belief.particles[static_cast<std::size_t>(near.belief.reference())];
        for (const auto& c : ref.contacts)
          if (c.body == s.slide_body && c.obstacle == s.slide_obstacle) {
            policy::setSlideContact(ctx, ref.q, c, u);
            u.slide_surface = s.slide_surface;  // the face's plane, as Π's plan slides on it
            u.plane_normal = s.plane_normal;
            u.plane_point = s.plane_point;
            if (s.kind == StepKind::GuardedSlideInto) {
              u.type = policy::ActionType::GuardedSlide;
              u.target = u.from + 2.0 * (s.target - u.from);
            } else {
              u.type = policy::ActionType::Slide;
            }
            return u;
          }
        return std::nullopt;
      }
    }
    return std::nullopt;
  }

  planning::RandomExpand<T> random_;
  std::optional<planning::CeetExpand<T>> fallback_;
  Configuration lower_, upper_, goal_;
  double goal_bias_;
  EceGraph graph_;
  Sequence pi_;
  std::vector<std::string> labels_;
  TaskSpace<Configuration> task_;
  std::vector<int> progress_;
  std::vector<std::vector<int>> frontier_;  ///< vertices by the step they are at
  std::vector<int> ids_;
  int max_failures_ = kDefaultMaxFailures;
  int last_step_ = -1;  ///< the step of Π the last proposal took (−1: a C_task sample)
  std::vector<std::int64_t> step_tries_, step_added_;
  std::int64_t task_proposals_ = 0;
};

}  // namespace ece::sequencing

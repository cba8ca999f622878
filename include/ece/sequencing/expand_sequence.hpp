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
// Lazy repair (sequence_repair.hpp states the rule): a step of Π whose proposals keep failing to
// reach its next manifold is given up; its graph edge is disabled and the graph searched again
// (search.hpp's `disabled`), and a new Π, when there is one, replaces the old (C_task, steps and
// every vertex's progress rebuilt); without one, NEXT_ECE stops for that step and the steps
// before it, and C_task sampling takes every proposal. guidanceJson() lists the repairs.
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
#include "ece/sequencing/sequence_repair.hpp"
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
        start_(problem.start),
        goal_(problem.goal),
        goal_bias_(settings.goal_bias),
        robot_(&ctx.robot()),
        goal_tool_(ctx.robot().toolPose(problem.goal).translation()),
        goal_tolerance_(problem.goal_tolerance) {
    graph_ = buildGraph(ctx, problem);
    pi_ = shortestSequence(graph_);
    for (int v = 0; v < static_cast<int>(graph_.nodes.size()); ++v)
      node_labels_.push_back(nodeLabel(graph_, v, ctx.scene(), ctx.robot().bodies()));
    if (!pi_.found) {
      fallback_.emplace(ctx, problem, settings);
      return;
    }
    initial_ = pi_;
    disabled_.assign(graph_.edges.size(), 0);
    radius_ = kTubeBase + kTubeSpread * problem.sigma_init.cwiseAbs().maxCoeff();
    useSequence();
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
      "no ECE sequence reaches the goal (free-space edges are straight joint lines; free "
      "paths with a turn are not in the graph)";

  /// True when Π guides the proposals; false: CEET's workspace guidance does (no Π).
  bool guided() const { return !fallback_; }
  const EceGraph& graph() const { return graph_; }
  const Sequence& sequence() const { return pi_; }
  const TaskSpace<Configuration>& taskSpace() const { return task_; }
  /// The furthest step of Π vertex v meets the precondition of (−1: none; the number of steps:
  /// every valid particle's tool within the goal tolerance, past Π's last step).
  int progress(int v) const { return progress_[static_cast<std::size_t>(v)]; }
  /// The lazy repairs made so far (sequence_repair.hpp), in order.
  const std::vector<RepairRecord>& repairs() const { return repairs_; }
  /// True when NEXT_ECE no longer proposes step k of the current Π.
  bool stepDropped(int k) const { return ledger_.dropped(k); }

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
    if (p >= 0 && p < static_cast<int>(frontier_.size()))
      frontier_[static_cast<std::size_t>(p)].push_back(v);
  }

  void feedback(const planning::Tree<T>& tree, int near, int first, int count) {
    if (fallback_) return fallback_->feedback(tree, near, first, count);
    if (last_step_ < 0) return;
    const int k = last_step_;
    last_step_ = -1;
    bool reached = false;  // a new vertex at a later step of Π: the funnel worked
    for (int v = first; count > 0 && v < first + count; ++v) reached = reached || progress(v) > k;
    int eligible = 0;  // the vertices that could take step k now
    for (int v : frontier_[static_cast<std::size_t>(k)])
      eligible += max_failures_ < 0 || tree[v].failures <= max_failures_;
    // Steps from free space (connect to the approach, Start → Goal) are never given up: their
    // failures from arbitrary free vertices are about free paths, which C_task sampling explores.
    const auto& st = task_.steps[static_cast<std::size_t>(k)];
    const bool from_free = st.at.empty() && st.kind != StepKind::GuardedOnto;
    if (ledger_.record(k, near, count > 0, reached, eligible) && !from_free) repair(tree, k);
  }

  std::optional<planning::Proposal<T>> propose(const planning::Tree<T>& tree,
                                               const typename T::Context& ctx, belief::Rng& rng) {
    if (fallback_) return fallback_->propose(tree, ctx, rng);
    last_step_ = -1;
    ++proposals_;
    if (belief::uniform01(rng) < kSequenceBias)
      if (auto p = nextEce(tree, ctx, rng)) {
        ledger_.proposed(last_step_);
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
    j["sequence"] = {{"nodes", labelsOf(pi_)}, {"cost", pi_.cost}};  // the Π guiding at the end
    j["steps"] = ledger_.json(task_.steps);  // NEXT_ECE proposals per step of that Π
    j["tube_radius"] = task_.radius;
    j["task_samples"] = task_proposals_;
    nlohmann::ordered_json rs = nlohmann::ordered_json::array();
    for (const auto& r : repairs_) rs.push_back(r.json());
    j["repairs"] = std::move(rs);
    if (!repairs_.empty())
      j["initial_sequence"] = {{"nodes", labelsOf(initial_)}, {"cost", initial_.cost}};
    return j;
  }

 private:
  std::vector<std::string> labelsOf(const Sequence& pi) const {
    std::vector<std::string> out;
    for (int v : pi.nodes) out.push_back(node_labels_[static_cast<std::size_t>(v)]);
    return out;
  }

  /// C_task and the steps of the current Π, the ledger reset, the frontier emptied.
  void useSequence() {
    task_ = buildTaskSpace(graph_, pi_, start_, goal_, radius_);
    frontier_.assign(task_.steps.size(), {});
    ledger_.reset(task_.steps.size());
  }

  /// Lazy repair of Π (sequence_repair.hpp): step k is given up and its edge disabled; a new Π
  /// from the graph search replaces the old one, or, without one, NEXT_ECE stops for steps ≤ k.
  void repair(const planning::Tree<T>& tree, int k) {
    const auto& s = task_.steps[static_cast<std::size_t>(k)];
    const auto& led = ledger_[static_cast<std::size_t>(k)];
    RepairRecord r;
    r.step = k;
    r.policy = stepKindName(s.kind);
    r.edge = s.edge;
    r.from = node_labels_[static_cast<std::size_t>(s.from)];
    r.to = node_labels_[static_cast<std::size_t>(s.to)];
    r.proposed = led.proposed;
    r.run = led.run;
    r.vertices = static_cast<int>(led.run_vertices.size());
    r.iteration = proposals_;
    if (s.edge >= 0) disabled_[static_cast<std::size_t>(s.edge)] = 1;
    Sequence next = shortestSequence(graph_, disabled_);
    r.switched = next.found;
    if (next.found) {
      pi_ = std::move(next);
      r.nodes = labelsOf(pi_);
      r.cost = pi_.cost;
      useSequence();
      for (int v = 0; v < static_cast<int>(tree.size()); ++v) {  // progress under the new Π
        const int p = stepOf(tree[v]);
        progress_[static_cast<std::size_t>(v)] = p;
        if (p >= 0 && p < static_cast<int>(frontier_.size()))
          frontier_[static_cast<std::size_t>(p)].push_back(v);
      }
    } else {
      for (int j = 0; j <= k; ++j) ledger_.drop(j);  // they only lead into step k
    }
    repairs_.push_back(std::move(r));
  }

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

  /// True when every valid particle's tool is within the goal tolerance (the goal test without
  /// Eq. 1's allowance): the last step of Π reached its manifold.
  bool atGoal(const typename T::Belief& b) const {
    int valid = 0;
    for (const auto& p : b.particles) {
      if (!p.valid) continue;
      ++valid;
      if ((robot_->toolPose(p.q).translation() - goal_tool_).norm() > goal_tolerance_) return false;
    }
    return valid > 0;
  }

  /// The furthest step of Π whose precondition the vertex meets, or −1.
  int stepOf(const planning::Vertex<T>& v) const {
    const auto& steps = task_.steps;
    if (atGoal(v.belief)) return static_cast<int>(steps.size());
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
      if (ledger_.dropped(k)) continue;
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
  Configuration lower_, upper_, start_, goal_;
  double goal_bias_;
  double radius_ = 0.0;
  const typename T::Robot* robot_;  ///< the context's, which outlives the solve's Expand
  geometry::Vec3 goal_tool_;
  double goal_tolerance_;
  EceGraph graph_;
  Sequence pi_, initial_;  ///< the Π guiding now, and the first one (before any repair)
  std::vector<std::string> node_labels_;  ///< every graph node's label
  std::vector<char> disabled_;            ///< edges given up by the lazy repair
  std::vector<RepairRecord> repairs_;
  StepLedger ledger_;
  TaskSpace<Configuration> task_;
  std::vector<int> progress_;
  std::vector<std::vector<int>> frontier_;  ///< vertices by the step they are at
  std::vector<int> ids_;
  int max_failures_ = kDefaultMaxFailures;
  int last_step_ = -1;  ///< the step of Π the last proposal took (−1: a C_task sample)
  std::int64_t task_proposals_ = 0, proposals_ = 0;
};

}  // namespace ece::sequencing

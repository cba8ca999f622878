// ece/planning/detail/contingent_solve.hpp — the contingent solve loop (paper §5, Alg. 2).
//
// Usage (through the one planner template, never directly):
//   ece::planning::ConCerrt<T> planner(robot, scene, sensor, noise, problem, settings);
//   planner.solve(ptc);                                   // Planner::solve branches here
//   double p = planner.contingent().probability();        // P(π)
//   const auto& pi = planner.contingent().policy();       // the policy graph
//
// B_open holds one tree per unsolved belief (a forest), expanded in turn; B_connected starts as
// {b_g}. Every extension is partitioned by observation (Partition::split), each part refilled to
// N particles, and each new part tries to join B_connected: it is in the goal (ε_goal tool test),
// already inside a connected belief (Mahalanobis d_M < ε_M for every particle, same observation),
// or a noisy connect toward a connected belief's mean — partitioned as well — lands a part inside
// one. Then UPDATE: the tree's path joins the policy and B_connected, its unsolved siblings join
// B_open with trees of their own, and every transition probability of π is re-estimated from M
// fresh draws (verify). Stops when no branch is open (coverage 1) or when time is up.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "ece/planning/expand.hpp"
#include "ece/planning/partition.hpp"
#include "ece/planning/policy_graph.hpp"
#include "ece/planning/status.hpp"
#include "ece/planning/termination.hpp"
#include "ece/policy/local_policy.hpp"

namespace ece::planning {

struct ContingentSettings {
  double mahalanobis_epsilon = 2.0;  ///< ε_M (paper §5.2)
  double regularization = 0.0;       ///< λ added as λ²I to a connected Σ (0: the step δ)
  int max_connect_targets = 0;  ///< connected beliefs tried per new part, nearest first (0: all)
  int verification_particles = 1000;        ///< M draws of b_0 in verify (0: keep the N-shares)
  int final_verification_particles = 4000;  ///< M once more when solve ends (0: skip)
  /// Vertices with more failed expansions leave NN in every tree (the original's 50, notes §3.1).
  int max_failures = 50;
  /// A re-seeded open root keeps only the draws of its own observation (see reseed; off: with
  /// max_failures it gave no gain on gripper_pomdp σ 0.4 and lost the strict seed-1 solve).
  bool reseed_own_observation = false;
};

template <class T, class E, class P>
class ContingentSolver {
 public:
  using Belief = typename T::Belief;
  using Action = typename T::Action;
  using Node = PolicyNode<T>;
  static constexpr int kDof = T::Robot::kDof;

  ContingentSettings settings{};

  const PolicyGraph<T>& policy() const { return graph_; }
  /// The Partition limits of the last solve.
  const PartitionSettings& partitionSettings() const { return partition_settings_; }
  double probability() const { return graph_.probability(); }
  std::size_t treeCount() const { return forest_.size(); }
  const Tree<T>& tree(std::size_t i) const { return forest_[i]->tree; }
  std::size_t forestSize() const {
    std::size_t n = 0;
    for (const auto& e : forest_) n += e->tree.size();
    return n;
  }
  std::size_t openCount() const {
    std::size_t n = 0;
    for (const auto& e : forest_) n += e->solved ? 0 : 1;
    return n;
  }

  /// verify() once more on the final π with new draws (diagnostics: the estimate's own spread).
  template <class Pl>
  double reestimate(Pl& pl) {
    verify(pl, graph_.size(), settings.final_verification_particles);
    return graph_.probability();
  }

  /// The final P(π) from more draws (its own sampling error ≈ sqrt(P(1 − P)/M) shrinks), as
  /// many as the time left affords; with fewer than the in-loop M the last in-loop estimate,
  /// which covers all of π (every UPDATE ends with one), stands.
  template <class Pl>
  PlannerStatus done(Pl& pl, PlannerStatus s) {
    int m = settings.final_verification_particles;
    if (pl.ptc_ && verify_seconds_per_draw_ > 0.0) {
      const double left = pl.ptc_->timeLimit() - pl.ptc_->elapsed();
      const double affordable = left / (1.25 * verify_seconds_per_draw_);
      if (affordable < m) m = affordable >= settings.verification_particles ? int(affordable) : 0;
    }
    if (m > 0 && settings.verification_particles > 0) {
      verify(pl, graph_.size(), m);
      if (s == PlannerStatus::APPROXIMATE_SOLUTION && graph_.probability() <= 0.0)
        s = PlannerStatus::TIMEOUT;
    }
    return pl.finish(s);
  }

  /// Alg. 2. `pl` is the Planner (this class is its friend): its context, sensor, generator,
  /// SIMULATE and Partition are shared with the conformant loop.
  template <class Pl>
  PlannerStatus solve(Pl& pl, PlannerTerminationCondition& ptc) {
    forest_.clear();
    connected_.clear();
    next_group_ = 0;
    verify_seconds_per_draw_ = 0.0;
    partition_settings_ = pl.partition_.settings;
    pl.rng_.seed(pl.problem_.seed);
    pl.ctx_.setTermination(&ptc);
    pl.ptc_ = &ptc;
    graph_.clear(pl.sensor_);
    const auto& det = pl.ctx_.detector();
    if (const auto bad = pl.checkEndpoints()) return pl.finish(*bad);
    auto b0 = belief::sampleInitialBelief(
        pl.ctx_.robot(), pl.problem_.start, pl.problem_.sigma_init, pl.settings_.particles, pl.rng_,
        [&](auto& p) { return det.admit(p); }, pl.settings_.start_attempts);
    if (!b0) return pl.finish(PlannerStatus::INVALID_START);
    Vertex<T> v0;  // B_open ← {b_0}, B_connected ← {b_g} (Alg. 2 lines 1–5)
    v0.belief = std::move(*b0);
    v0.observation = pl.sensor_.observe(v0.belief.particles[0].contacts);
    graph_.setRoot(openNode(pl, v0, {}));
    if (std::as_const(graph_).node(graph_.root()).kind == PolicyNodeKind::Goal)
      return pl.finish(PlannerStatus::EXACT_SOLUTION);
    double last_report = 0.0;
    while (!timeUp(ptc)) {  // line 6: while P(π) < 1
      bool any = false;
      const std::size_t n = forest_.size();
      for (std::size_t i = 0; i < n && !timeUp(ptc); ++i) {  // line 7: every b ∈ B_open
        if (forest_[i]->solved) continue;
        any = true;
        ptc.countIteration();
        ++pl.iterations_;
        expand(pl, *forest_[i]);  // lines 8–11
        if (graph_.coverage() >= 1.0 - 1e-9) return done(pl, PlannerStatus::EXACT_SOLUTION);
      }
      if (!any) break;  // nothing open: the dropped mass cannot come back
      if (pl.settings_.verbose && ptc.elapsed() - last_report >= pl.settings_.progress_period) {
        last_report = ptc.elapsed();
        std::fprintf(stderr, "[concerrt] %.2fs iterations %lld P(pi) %.3f open %zu trees %zu\n",
                     last_report, static_cast<long long>(pl.iterations_), graph_.probability(),
                     openCount(), forest_.size());
      }
    }
    return done(pl, graph_.probability() > 0.0 ? PlannerStatus::APPROXIMATE_SOLUTION
                                               : PlannerStatus::TIMEOUT);
  }

 private:
  struct Entry {
    Tree<T> tree;
    std::unique_ptr<E> expand;
    int node = -1;  ///< the open policy node this tree solves
    bool solved = false;
    std::vector<char> forbidden;  ///< ancestors of `node`: other trees' UPDATEs add to them
    std::uint64_t forbidden_version = ~std::uint64_t{0};
  };

  /// The search stops early enough for the final verification to end within the time limit; its
  /// cost is extrapolated from the last in-loop verification (draws × seconds per draw, +25 %).
  bool timeUp(const PlannerTerminationCondition& ptc) const {
    if (ptc()) return true;
    if (settings.final_verification_particles <= 0 || settings.verification_particles <= 0)
      return false;
    const double reserve = 1.25 * verify_seconds_per_draw_ * settings.final_verification_particles;
    return ptc.elapsed() + reserve >= ptc.timeLimit();
  }

  /// A tree's Expand; RandomExpand drops vertices that failed too often from NN (a tree root
  /// that cannot be extended otherwise takes nearly every proposal).
  template <class Pl>
  std::unique_ptr<E> makeExpand(Pl& pl) const {
    auto x = std::make_unique<E>(pl.ctx_, pl.problem_, pl.settings_);
    if constexpr (requires { x->excludeFailuresAbove(0); })
      x->excludeFailuresAbove(settings.max_failures);
    return x;
  }

  /// How a new part joins B_connected.
  struct Connection {
    enum class Kind { InGoal, Inside, Connect } kind = Kind::InGoal;
    int target = -1;  ///< Inside: the connected node it lies in
    Action action{};  ///< Connect: the noisy connect, its parts, and where each part lies
    policy::StopEvent event = policy::StopEvent::Target;
    std::vector<Cell<T>> cells;
    std::vector<int> targets;  ///< per part: a node, or -1 (a new open contingency)
  };

  template <class Pl>
  void expand(Pl& pl, Entry& e) {
    auto prop = e.expand->propose(e.tree, pl.ctx_, pl.rng_);
    if (!prop) return;
    const int near = prop->vertex;
    Belief b_new;
    if (!pl.simulate(e.tree[near].belief, prop->action, b_new, true) ||
        !pl.isValid(b_new, cells_)) {  // Alg. 1 lines 7–8
      ++e.tree[near].failures;
      reportExpansion(*e.expand, std::as_const(e.tree), near, -1, 0);
      return;
    }
    const int branching = e.tree[near].branching + static_cast<int>(cells_.size()) - 1;
    if (branching > pl.partition_.settings.branching_limit) {
      ++e.tree[near].failures;
      reportExpansion(*e.expand, std::as_const(e.tree), near, -1, 0);
      return;
    }
    const int first = static_cast<int>(e.tree.size());
    addParts(pl, e, near, prop->action, pl.last_event_, branching, cells_);
    // ConCEET's β and k_s follow each tree's own progress, as CEET's do (Alg. 3 lines 11–24).
    reportExpansion(*e.expand, std::as_const(e.tree), near, first,
                    static_cast<int>(e.tree.size()) - first);
    std::vector<std::optional<Connection>> conn;
    int solved = -1;
    for (int id = first; id < static_cast<int>(e.tree.size()); ++id) {
      conn.push_back(tryConnect(pl, e, id));  // GOAL_CONNECT over B_connected
      if (conn.back() && solved < 0) solved = id;
    }
    if (solved >= 0) update(pl, e, solved, first, conn);
  }

  /// Add the parts as children of `near` (Alg. 1 lines 9–10 per part), refilled to N.
  template <class Pl>
  void addParts(Pl& pl, Entry& e, int near, const Action& u, policy::StopEvent event, int branching,
                std::vector<Cell<T>>& cells) {
    const int group = cells.size() > 1 ? next_group_++ : -1;
    double total = 0.0;
    std::vector<double> ds;
    for (auto& c : cells) {
      P::refill(c, pl.settings_.particles, pl.rng_);
      c.belief.computeStatistics(pl.ctx_.robot());
      ds.push_back(c.belief.uncertainty(pl.settings_.uncertainty_space));
      total += ds.back();
    }
    for (std::size_t k = 0; k < cells.size(); ++k) {
      Vertex<T> v;
      v.belief = std::move(cells[k].belief);
      v.observation = cells[k].observation;
      v.parent = near;
      v.action = u;
      v.event = event;
      v.probability = cells[k].probability;
      v.sibling_group = group;
      v.branching = branching;
      v.d_sigma = ds[k];
      v.sibling_d_sigma = total - ds[k];
      const int id = e.tree.add(std::move(v));
      e.expand->added(e.tree, id);
    }
  }

  /// Every particle within ε_M (Mahalanobis, regularised Σ) of connected node g, same observation.
  template <class Pl>
  bool inside(const Pl& pl, const Belief& b, const typename T::Observation& o, int g) const {
    const Node& n = std::as_const(graph_).node(g);
    if (n.kind != PolicyNodeKind::Connected || !pl.sensor_.same(o, n.observation)) return false;
    const double e2 = settings.mahalanobis_epsilon * settings.mahalanobis_epsilon;
    for (const auto& p : b.particles) {
      if (!p.valid) continue;
      const auto d = (p.q - n.belief.mean).eval();
      if (d.dot(n.precision * d) >= e2) return false;
    }
    return true;
  }

  static bool allowed(const std::vector<char>& forbidden, int g) {
    return g >= static_cast<int>(forbidden.size()) || !forbidden[static_cast<std::size_t>(g)];
  }
  bool allowed(const Entry& e, int g) const { return allowed(e.forbidden, g); }

  /// A connected node this belief lies in, other than the forbidden ones (the node's
  /// ancestors: a connection there would close a cycle), or -1.
  template <class Pl>
  int insideAny(const Pl& pl, const std::vector<char>& forbidden, const Belief& b,
                const typename T::Observation& o) const {
    for (int g : connected_)
      if (allowed(forbidden, g) && inside(pl, b, o, g)) return g;
    return -1;
  }

  template <class Pl>
  std::optional<Connection> tryConnect(Pl& pl, Entry& e, int v) {
    if (e.forbidden_version != graph_.version()) {
      e.forbidden = graph_.ancestors(e.node);
      e.forbidden_version = graph_.version();
    }
    const Vertex<T>& x = e.tree[v];
    if (pl.inGoal(x.belief)) return Connection{};
    if (const int g = insideAny(pl, e.forbidden, x.belief, x.observation); g >= 0) {
      Connection c;
      c.kind = Connection::Kind::Inside;
      c.target = g;
      return c;
    }
    // Candidates: b_g and every allowed connected belief, nearest mean first.
    std::vector<std::pair<double, int>> cand{{(pl.problem_.goal - x.belief.mean).norm(), 0}};
    for (int g : connected_)
      if (allowed(e, g))
        cand.push_back({(std::as_const(graph_).node(g).belief.mean - x.belief.mean).norm(), g});
    std::sort(cand.begin(), cand.end());
    if (settings.max_connect_targets > 0 &&
        static_cast<int>(cand.size()) > settings.max_connect_targets)
      cand.resize(static_cast<std::size_t>(settings.max_connect_targets));
    for (const auto& [dist, g] : cand) {
      if (pl.ptc_ && (*pl.ptc_)()) break;
      Connection c;
      c.kind = Connection::Kind::Connect;
      c.action.type = policy::ActionType::Connect;
      c.action.from = x.belief.mean;
      c.action.target = g == 0 ? pl.problem_.goal : std::as_const(graph_).node(g).belief.mean;
      Belief out;
      if (!pl.simulate(x.belief, c.action, out, false) || !pl.isValid(out, c.cells)) continue;
      c.event = pl.last_event_;
      if (x.branching + static_cast<int>(c.cells.size()) - 1 >
          pl.partition_.settings.branching_limit)
        continue;
      bool any = false;  // partition during goal connect (paper §5.2)
      for (auto& cell : c.cells) {
        cell.belief.computeStatistics(pl.ctx_.robot());
        int t = pl.inGoal(cell.belief) ? PolicyGraph<T>::kGoalNode
                                       : insideAny(pl, e.forbidden, cell.belief, cell.observation);
        c.targets.push_back(t);
        any = any || t >= 0;
      }
      if (any) return c;
    }
    return std::nullopt;
  }

  /// A new policy node for a part; it is open (with a tree of its own) unless it already lies
  /// in the goal or inside a connected belief, in which case that node is returned instead.
  template <class Pl>
  int openNode(Pl& pl, const Vertex<T>& x, const std::vector<char>& forbidden) {
    Node n;
    n.has_belief = true;
    n.belief = x.belief;
    n.observation = x.observation;
    n.branching = x.branching;
    if (pl.inGoal(x.belief)) {
      n.kind = PolicyNodeKind::Goal;
      return graph_.addNode(std::move(n));
    }
    if (const int g = insideAny(pl, forbidden, x.belief, x.observation); g >= 0) return g;
    const int id = graph_.addNode(std::move(n));
    auto e = std::make_unique<Entry>();
    e->node = id;
    e->expand = makeExpand(pl);
    Vertex<T> root;
    root.belief = x.belief;
    root.observation = x.observation;
    root.branching = x.branching;
    root.d_sigma = root.belief.uncertainty(pl.settings_.uncertainty_space);
    e->tree.add(std::move(root));
    e->expand->added(e->tree, 0);
    forest_.push_back(std::move(e));
    return id;
  }

  /// Make node `id` connected: its action and the precision for later Mahalanobis tests.
  template <class Pl>
  void connect(Pl& pl, int id, const Action& u) {
    Node& n = graph_.node(id);
    n.kind = PolicyNodeKind::Connected;
    n.action = u;
    const double lambda =
        settings.regularization > 0.0 ? settings.regularization : pl.settings_.step;
    const typename Node::Precision s =
        n.belief.covariance + lambda * lambda * Node::Precision::Identity();
    n.precision = s.ldlt().solve(Node::Precision::Identity());
    connected_.push_back(id);
  }

  /// The node a tree vertex becomes once it has a connection (InGoal, Inside or Connect).
  template <class Pl>
  int resolve(Pl& pl, const Vertex<T>& x, Connection& c, const std::vector<char>& forbidden) {
    if (c.kind == Connection::Kind::Inside) return c.target;
    Node n;
    n.has_belief = true;
    n.belief = x.belief;
    n.observation = x.observation;
    n.branching = x.branching;
    n.kind = c.kind == Connection::Kind::InGoal ? PolicyNodeKind::Goal : PolicyNodeKind::Open;
    const int id = graph_.addNode(std::move(n));
    if (c.kind == Connection::Kind::Connect) {
      auto f = forbidden;  // the parts of its connect must not come back to it either
      f.resize(graph_.size(), 0);
      f[static_cast<std::size_t>(id)] = 1;
      linkConnect(pl, id, x.branching, c, f);
    }
    return id;
  }

  template <class Pl>
  void linkConnect(Pl& pl, int id, int branching, Connection& c,
                   const std::vector<char>& forbidden) {
    connect(pl, id, c.action);
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
      int t = c.targets[k];
      if (t < 0) {
        P::refill(c.cells[k], pl.settings_.particles, pl.rng_);
        Vertex<T> part;
        part.belief = std::move(c.cells[k].belief);
        part.belief.computeStatistics(pl.ctx_.robot());
        part.observation = c.cells[k].observation;
        part.branching = branching + static_cast<int>(c.cells.size()) - 1;
        t = openNode(pl, part, forbidden);
      }
      graph_.addOutcome(
          id, {c.cells[k].observation, c.cells[k].probability, c.cells[k].probability, t, c.event});
    }
  }

  /// UPDATE (Alg. 2 lines 9–11): the path root → `end` joins π and B_connected; siblings of its
  /// vertices join B_open, unless they connected in this same extension.
  template <class Pl>
  void update(Pl& pl, Entry& e, int end, int first, std::vector<std::optional<Connection>>& conn) {
    const int fresh = graph_.size();
    const Tree<T>& tree = e.tree;
    const auto path = tree.pathTo(end);
    std::vector<int> node_of(path.size(), -1);
    node_of[0] = e.node;
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      Node n;
      n.has_belief = true;
      n.belief = tree[path[i]].belief;
      n.observation = tree[path[i]].observation;
      n.branching = tree[path[i]].branching;
      node_of[i] = graph_.addNode(std::move(n));
    }
    node_of.back() =
        resolve(pl, tree[end], *conn[static_cast<std::size_t>(end - first)], e.forbidden);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Vertex<T>& child = tree[path[i + 1]];
      connect(pl, node_of[i], child.action);
      const auto anc = graph_.ancestors(node_of[i]);  // the path so far and e's ancestors
      for (int w = 0; w < static_cast<int>(tree.size()); ++w) {
        const Vertex<T>& s = tree[w];
        const bool sibling = w == path[i + 1] || (child.sibling_group >= 0 && s.parent == path[i] &&
                                                  s.sibling_group == child.sibling_group);
        if (!sibling) continue;
        int t = node_of[i + 1];
        if (w != path[i + 1]) {
          auto* c = w >= first ? &conn[static_cast<std::size_t>(w - first)] : nullptr;
          t = c && *c ? resolve(pl, s, **c, anc) : openNode(pl, s, anc);
        }
        graph_.addOutcome(node_of[i], {s.observation, s.probability, s.probability, t, s.event});
      }
    }
    e.solved = true;
    if (settings.verification_particles > 0) verify(pl, fresh, settings.verification_particles);
  }

  using Particles = std::vector<belief::Particle<typename T::Robot>>;

  /// Re-estimate every p(b_i | b, u) of π from m fresh draws of b_0 (contingent_verify.hpp).
  template <class Pl>
  void verify(Pl& pl, int fresh, int m);
  /// An open node's belief (and its tree's root) from real draws (contingent_verify.hpp).
  template <class Pl>
  void reseed(Pl& pl, int id, Particles ps);

  std::vector<std::unique_ptr<Entry>> forest_;
  std::vector<int> connected_;  ///< B_connected without b_g (node ids)
  PolicyGraph<T> graph_;
  std::vector<Cell<T>> cells_;
  int next_group_ = 0;
  double verify_seconds_per_draw_ = 0.0;  ///< measured by the last verify (timeUp's reserve)
  PartitionSettings partition_settings_{};
};

}  // namespace ece::planning

#include "ece/planning/detail/contingent_verify.hpp"

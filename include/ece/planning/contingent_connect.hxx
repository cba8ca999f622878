// ece/planning/contingent_connect.hxx — how a new part joins B_connected (paper §5.2): the goal,
// inside a connected belief, or a partitioned noisy connect toward one; and the policy nodes
// that a connection creates.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "ece/planning/contingent_solver.hpp"

namespace ece::planning {

/// Every particle within ε_M (Mahalanobis, regularised Σ) of connected node g, same observation.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
bool ContingentSolver<T, E, P>::inside(const Belief& b, const typename T::Observation& o,
                                       int g) const {
  const Node& n = std::as_const(graph_).node(g);
  if (n.kind != PolicyNodeKind::Connected || !space_.sensor().same(o, n.observation)) return false;
  const double e2 = settings_.mahalanobis_epsilon * settings_.mahalanobis_epsilon;
  for (const auto& p : b.particles) {
    if (!p.valid) continue;
    const auto d = (p.q - n.belief.mean).eval();
    if (d.dot(n.precision * d) >= e2) return false;
  }
  return true;
}

namespace detail {
inline bool allowedTarget(const std::vector<char>& forbidden, int g) {
  return g >= static_cast<int>(forbidden.size()) || !forbidden[static_cast<std::size_t>(g)];
}
}  // namespace detail

/// A connected node this belief lies in, other than the forbidden ones (the node's ancestors:
/// a connection there would close a cycle), or -1.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
int ContingentSolver<T, E, P>::insideAny(const Forbidden& forbidden, const Belief& b,
                                         const typename T::Observation& o) const {
  for (int g : connected_)
    if (detail::allowedTarget(forbidden, g) && inside(b, o, g)) return g;
  return -1;
}

/// GOAL_CONNECT over B_connected for vertex v of tree e: in the goal, inside a connected
/// belief, or a connect toward b_g or a connected mean (nearest first) with a part landing in one.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
auto ContingentSolver<T, E, P>::tryConnect(Entry& e, int v) -> std::optional<Connection> {
  if (e.forbidden_version != graph_.version()) {
    e.forbidden = graph_.ancestors(e.node);
    e.forbidden_version = graph_.version();
  }
  const Vertex<T>& x = e.tree[v];
  if (space_.inGoal(x.belief)) return Connection{};
  if (const int g = insideAny(e.forbidden, x.belief, x.observation); g >= 0) {
    Connection c;
    c.kind = Connection::Kind::Inside;
    c.target = g;
    return c;
  }
  std::vector<std::pair<double, int>> cand{{(space_.problem().goal - x.belief.mean).norm(), 0}};
  for (int g : connected_)
    if (detail::allowedTarget(e.forbidden, g))
      cand.push_back({(std::as_const(graph_).node(g).belief.mean - x.belief.mean).norm(), g});
  std::sort(cand.begin(), cand.end());
  if (settings_.max_connect_targets > 0 &&
      static_cast<int>(cand.size()) > settings_.max_connect_targets)
    cand.resize(static_cast<std::size_t>(settings_.max_connect_targets));
  for (const auto& [dist, g] : cand) {
    if (const auto* ptc = space_.termination(); ptc && (*ptc)()) break;
    Connection c;
    if (connectToward(x, e.forbidden, g, c)) return c;
  }
  return std::nullopt;
}

/// A noisy connect from x's mean toward node g (0: b_g), partitioned (paper §5.2); true when at
/// least one part lands in the goal or inside an allowed connected belief.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
bool ContingentSolver<T, E, P>::connectToward(const Vertex<T>& x, const Forbidden& forbidden, int g,
                                              Connection& c) {
  c.kind = Connection::Kind::Connect;
  c.action.type = policy::ActionType::Connect;
  c.action.from = x.belief.mean;
  c.action.target = g == 0 ? space_.problem().goal : std::as_const(graph_).node(g).belief.mean;
  Belief out;
  if (!space_.simulate(x.belief, c.action, out, false, false) || !isValid(out, c.cells))
    return false;
  c.event = space_.lastEvent();
  if (x.branching + static_cast<int>(c.cells.size()) - 1 > partition_.settings.branching_limit)
    return false;
  bool any = false;
  for (auto& cell : c.cells) {
    cell.belief.computeStatistics(space_.context().robot());
    const int t = space_.inGoal(cell.belief) ? PolicyGraph<T>::kGoalNode
                                             : insideAny(forbidden, cell.belief, cell.observation);
    c.targets.push_back(t);
    any = any || t >= 0;
  }
  return any;
}

/// A new policy node for a part; it is open (with a tree of its own) unless it already lies in
/// the goal or inside a connected belief, in which case that node is returned instead.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
int ContingentSolver<T, E, P>::openNode(const Vertex<T>& x, const Forbidden& forbidden) {
  Node n;
  n.has_belief = true;
  n.belief = x.belief;
  n.observation = x.observation;
  n.branching = x.branching;
  if (space_.inGoal(x.belief)) {
    n.kind = PolicyNodeKind::Goal;
    return graph_.addNode(std::move(n));
  }
  if (const int g = insideAny(forbidden, x.belief, x.observation); g >= 0) return g;
  const int id = graph_.addNode(std::move(n));
  auto e = std::make_unique<Entry>();
  e->node = id;
  e->expand = makeExpand();
  Vertex<T> root;
  root.belief = x.belief;
  root.observation = x.observation;
  root.branching = x.branching;
  root.d_sigma = root.belief.uncertainty(space_.settings().uncertainty_space);
  e->tree.add(std::move(root));
  e->expand->added(e->tree, 0);
  forest_.push_back(std::move(e));
  return id;
}

/// Make node `id` connected: its action and the precision for later Mahalanobis tests.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::connect(int id, const Action& u) {
  Node& n = graph_.node(id);
  n.kind = PolicyNodeKind::Connected;
  n.action = u;
  const double lambda =
      settings_.regularization > 0.0 ? settings_.regularization : space_.settings().step;
  const typename Node::Precision s =
      n.belief.covariance + lambda * lambda * Node::Precision::Identity();
  n.precision = s.ldlt().solve(Node::Precision::Identity());
  connected_.push_back(id);
}

/// The node a tree vertex becomes once it has a connection (InGoal, Inside or Connect).
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
int ContingentSolver<T, E, P>::resolve(const Vertex<T>& x, Connection& c,
                                       const Forbidden& forbidden) {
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
    f.resize(static_cast<std::size_t>(graph_.size()), 0);
    f[static_cast<std::size_t>(id)] = 1;
    linkConnect(id, x.branching, c, f);
  }
  return id;
}

/// Node `id` runs the connect of c; each part is an outcome toward its target, or a new open
/// contingency (refilled to N) when it has none.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::linkConnect(int id, int branching, Connection& c,
                                            const Forbidden& forbidden) {
  connect(id, c.action);
  for (std::size_t k = 0; k < c.cells.size(); ++k) {
    int t = c.targets[k];
    if (t < 0) {
      P::refill(c.cells[k], space_.settings().particles, space_.rng());
      Vertex<T> part;
      part.belief = std::move(c.cells[k].belief);
      part.belief.computeStatistics(space_.context().robot());
      part.observation = c.cells[k].observation;
      part.branching = branching + static_cast<int>(c.cells.size()) - 1;
      t = openNode(part, forbidden);
    }
    graph_.addOutcome(
        id, {c.cells[k].observation, c.cells[k].probability, c.cells[k].probability, t, c.event});
  }
}

}  // namespace ece::planning

// ece/planning/contingent_verify.hxx — UPDATE of Algorithm 2 (paper §5): a solved path joins π,
// and every transition probability of π is re-estimated from fresh draws (verify).
#pragma once

#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

#include "ece/planning/contingent_solver.hpp"

namespace ece::planning {

/// UPDATE (Alg. 2 lines 9–11): the path root → `end` joins π and B_connected; siblings of its
/// vertices join B_open, unless they connected in this same extension.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::update(Entry& e, int end, int first,
                                       std::vector<std::optional<Connection>>& conn) {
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
  node_of.back() = resolve(tree[end], *conn[static_cast<std::size_t>(end - first)], e.forbidden);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vertex<T>& child = tree[path[i + 1]];
    connect(node_of[i], child.action);
    const auto anc = graph_.ancestors(node_of[i]);  // the path so far and e's ancestors
    for (int w = 0; w < static_cast<int>(tree.size()); ++w) {
      const Vertex<T>& s = tree[w];
      const bool sibling = w == path[i + 1] || (child.sibling_group >= 0 && s.parent == path[i] &&
                                                s.sibling_group == child.sibling_group);
      if (!sibling) continue;
      int t = node_of[i + 1];
      if (w != path[i + 1]) {
        auto* c = w >= first ? &conn[static_cast<std::size_t>(w - first)] : nullptr;
        t = c && *c ? resolve(s, **c, anc) : openNode(s, anc);
      }
      graph_.addOutcome(node_of[i], {s.observation, s.probability, s.probability, t, s.event});
    }
  }
  e.solved = true;
  if (settings_.verification_particles > 0) verify(fresh, settings_.verification_particles);
}

/// Reverse post-order from the root: parents before children.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
std::vector<int> ContingentSolver<T, E, P>::topologicalOrder() const {
  const int root = graph_.root();
  std::vector<int> order;
  std::vector<char> state(static_cast<std::size_t>(graph_.size()), 0);
  std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
  state[static_cast<std::size_t>(root)] = 1;
  while (!stack.empty()) {
    auto& [u, k] = stack.back();
    const auto& outs = graph_.node(u).outcomes;
    if (k < outs.size()) {
      const int t = outs[k++].target;
      if (!state[static_cast<std::size_t>(t)]) {
        state[static_cast<std::size_t>(t)] = 1;
        stack.push_back({t, 0});
      }
    } else {
      order.push_back(u);
      stack.pop_back();
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

/// Re-estimate every p(b_i | b, u) of π: m fresh draws of b_0 pushed through π (topological
/// order); at each node the draws that reached it run its action and take `branch`; p_i = share
/// selecting outcome i (into a goal node only draws within ε_goal). Unlike the N-shares (kept in
/// `share`), free of the selection of passing extensions and of reuse (Inside) by other arrival
/// distributions. Open nodes created by this UPDATE (id ≥ fresh) are re-seeded with their draws.
/// The deadline is checked per simulated draw: past it (or on Ctrl-C) the verification stops,
/// false, and π keeps only what an earlier verification measured (keepVerified).
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
bool ContingentSolver<T, E, P>::verify(int fresh, int m) {
  const int root = graph_.root();
  if (root < 0 || m <= 0) return true;
  const PlannerTerminationCondition* deadline = space_.termination();
  if (deadline && deadline->outOfTime()) return keepVerified(), false;
  const auto started = std::chrono::steady_clock::now();
  auto b0 = space_.sampleInitialBelief(m);
  if (!b0) return true;
  const std::vector<int> order = topologicalOrder();
  std::vector<Particles> arrivals(static_cast<std::size_t>(graph_.size()));
  arrivals[static_cast<std::size_t>(root)] = std::move(b0->particles);
  space_.suspendTermination();  // the policies run to their end; only the deadline cuts
  bool cut = false;
  auto& sim = space_.context().settings();
  const int min_steps = sim.min_steps;
  sim.min_steps = 0;  // executions, not extensions: no edge is too short
  for (int u : order) {
    auto& in_ps = arrivals[static_cast<std::size_t>(u)];
    const Node& n = std::as_const(graph_).node(u);
    if (n.kind == PolicyNodeKind::Open && u >= fresh && !in_ps.empty()) reseed(u, std::move(in_ps));
    if (n.kind != PolicyNodeKind::Connected || in_ps.empty()) continue;
    Belief in, out;
    in.particles = std::move(in_ps);
    if (!space_.simulateAll(in, n.action, out, deadline)) {
      cut = true;
      break;
    }
    std::vector<int> count(n.outcomes.size(), 0);
    for (auto& p : out.particles) {
      if (!p.valid) continue;
      const int k = graph_.branch(u, space_.sensor().observe(p.contacts));
      if (k < 0) continue;
      const int t = n.outcomes[static_cast<std::size_t>(k)].target;
      if (std::as_const(graph_).node(t).kind == PolicyNodeKind::Goal) {
        if (space_.toolError(p.q) > space_.problem().goal_tolerance) continue;
      } else {
        arrivals[static_cast<std::size_t>(t)].push_back(std::move(p));
      }
      ++count[static_cast<std::size_t>(k)];
    }
    const double drawn = static_cast<double>(in.particles.size());
    for (std::size_t k = 0; k < count.size(); ++k)
      graph_.node(u).outcomes[k].probability = static_cast<double>(count[k]) / drawn;
  }
  sim.min_steps = min_steps;
  space_.resumeTermination();
  if (cut) return keepVerified(), false;
  verify_seconds_per_draw_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / m;
  verified_.assign(static_cast<std::size_t>(graph_.size()), {});
  for (int u = 0; u < graph_.size(); ++u)
    for (const auto& o : std::as_const(graph_).node(u).outcomes)
      verified_[static_cast<std::size_t>(u)].push_back(o.probability);
  return true;
}

/// After a cut verification: every outcome back to what the last complete one measured, and 0
/// for outcomes added since (their N-shares are no verified estimate), so P(π) is never
/// more than fresh draws showed.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::keepVerified() {
  for (int u = 0; u < graph_.size(); ++u) {
    auto& outs = graph_.node(u).outcomes;
    const auto* before =
        static_cast<std::size_t>(u) < verified_.size() ? &verified_[std::size_t(u)] : nullptr;
    for (std::size_t k = 0; k < outs.size(); ++k)
      outs[k].probability = before && k < before->size() ? (*before)[k] : 0.0;
  }
}

/// An open node's belief (and its tree's root, not yet expanded) from real draws, N of them.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::reseed(int id, Particles ps) {
  const int n = space_.settings().particles;
  const auto& sensor = space_.sensor();
  for (auto& e : forest_) {
    if (e->node != id || e->tree.size() != 1) continue;
    // Draws of another observation routed here (branch: the closest) still count in verify;
    // the root plans for its own contact state, else nearly every extension splits again.
    const auto own = [&](const auto& p) {
      return sensor.same(sensor.observe(p.contacts), e->tree[0].observation);
    };
    if (settings_.reseed_own_observation && std::any_of(ps.begin(), ps.end(), own))
      std::erase_if(ps, [&](const auto& p) { return !own(p); });
    Vertex<T> root;
    const int m = static_cast<int>(ps.size());
    for (int i = 0; i < n; ++i)
      root.belief.particles.push_back(
          m >= n ? ps[static_cast<std::size_t>(i)]
                 : ps[static_cast<std::size_t>(belief::uniformIndex(space_.rng(), m))]);
    root.belief.computeStatistics(space_.context().robot());
    graph_.node(id).belief = root.belief;
    root.observation = e->tree[0].observation;
    root.branching = e->tree[0].branching;
    root.d_sigma = root.belief.uncertainty(space_.settings().uncertainty_space);
    e->tree = Tree<T>{};
    e->expand = makeExpand();
    e->tree.add(std::move(root));
    e->expand->added(e->tree, 0);
    return;
  }
}

}  // namespace ece::planning

// ece/planning/detail/contingent_verify.hpp — verification of a contingent policy (paper §5,
// UPDATE of Alg. 2): the out-of-class verify() and reseed() of ContingentSolver.
//
// Usage: included at the end of detail/contingent_solve.hpp; not used directly.
#pragma once

#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

#include "ece/planning/detail/contingent_solve.hpp"

namespace ece::planning {

/// Re-estimate every p(b_i | b, u) of π: m fresh draws of b_0 pushed through π (topological
/// order); at each node the draws that reached it run its action and take `branch`; p_i = share
/// selecting outcome i (into a goal node only draws within ε_goal). Unlike the N-shares (kept in
/// `share`), free of the selection of passing extensions and of reuse (Inside) by other arrival
/// distributions. Open nodes created by this UPDATE (id ≥ fresh) are re-seeded with their draws.
template <class T, class E, class P>
template <class Pl>
void ContingentSolver<T, E, P>::verify(Pl& pl, int fresh, int m) {
  const int root = graph_.root();
  if (root < 0 || m <= 0) return;
  const auto started = std::chrono::steady_clock::now();
  const auto& det = pl.ctx_.detector();
  auto b0 = belief::sampleInitialBelief(
      pl.ctx_.robot(), pl.problem_.start, pl.problem_.sigma_init, m, pl.rng_,
      [&](auto& p) { return det.admit(p); }, pl.settings_.start_attempts);
  if (!b0) return;
  std::vector<int> order;  // reverse post-order from the root: parents before children
  std::vector<char> state(static_cast<std::size_t>(graph_.size()), 0);
  std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
  state[static_cast<std::size_t>(root)] = 1;
  while (!stack.empty()) {
    auto& [u, k] = stack.back();
    const auto& outs = std::as_const(graph_).node(u).outcomes;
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
  std::vector<Particles> arrivals(static_cast<std::size_t>(graph_.size()));
  arrivals[static_cast<std::size_t>(root)] = std::move(b0->particles);
  pl.ctx_.setTermination(nullptr);  // bounded work; a half-verified π would be meaningless
  const int min_steps = pl.ctx_.settings().min_steps;
  pl.ctx_.settings().min_steps = 0;  // executions, not extensions: no edge is too short
  for (int u : order) {
    auto& in_ps = arrivals[static_cast<std::size_t>(u)];
    const Node& n = std::as_const(graph_).node(u);
    if (n.kind == PolicyNodeKind::Open && u >= fresh && !in_ps.empty())
      reseed(pl, u, std::move(in_ps));
    if (n.kind != PolicyNodeKind::Connected || in_ps.empty()) continue;
    Belief in, out;
    in.particles = std::move(in_ps);
    policy::simulateBelief(
        pl.ctx_, in, n.action, pl.rng_, [](int, const auto&) { return true; }, out, nullptr);
    std::vector<int> count(n.outcomes.size(), 0);
    for (auto& p : out.particles) {
      if (!p.valid) continue;
      const int k = graph_.branch(u, pl.sensor_.observe(p.contacts));
      if (k < 0) continue;
      const int t = n.outcomes[static_cast<std::size_t>(k)].target;
      if (std::as_const(graph_).node(t).kind == PolicyNodeKind::Goal) {
        if (pl.toolError(p.q) > pl.problem_.goal_tolerance) continue;
      } else {
        arrivals[static_cast<std::size_t>(t)].push_back(std::move(p));
      }
      ++count[static_cast<std::size_t>(k)];
    }
    const double m = static_cast<double>(in.particles.size());
    for (std::size_t k = 0; k < count.size(); ++k)
      graph_.node(u).outcomes[k].probability = static_cast<double>(count[k]) / m;
  }
  pl.ctx_.settings().min_steps = min_steps;
  pl.ctx_.setTermination(pl.ptc_);
  verify_seconds_per_draw_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / m;
}

/// An open node's belief (and its tree's root, not yet expanded) from real draws, N of them.
template <class T, class E, class P>
template <class Pl>
void ContingentSolver<T, E, P>::reseed(Pl& pl, int id, Particles ps) {
  const int n = pl.settings_.particles;
  for (auto& e : forest_) {
    if (e->node != id || e->tree.size() != 1) continue;
    // Draws of another observation routed here (branch: the closest) still count in verify;
    // the root plans for its own contact state, else nearly every extension splits again.
    const auto own = [&](const auto& p) {
      return pl.sensor_.same(pl.sensor_.observe(p.contacts), e->tree[0].observation);
    };
    if (settings.reseed_own_observation && std::any_of(ps.begin(), ps.end(), own))
      std::erase_if(ps, [&](const auto& p) { return !own(p); });
    Vertex<T> root;
    const int m = static_cast<int>(ps.size());
    for (int i = 0; i < n; ++i)
      root.belief.particles.push_back(
          m >= n ? ps[static_cast<std::size_t>(i)]
                 : ps[static_cast<std::size_t>(belief::uniformIndex(pl.rng_, m))]);
    root.belief.computeStatistics(pl.ctx_.robot());
    graph_.node(id).belief = root.belief;
    root.observation = e->tree[0].observation;
    root.branching = e->tree[0].branching;
    root.d_sigma = root.belief.uncertainty(pl.settings_.uncertainty_space);
    e->tree = Tree<T>{};
    e->expand = makeExpand(pl);
    e->tree.add(std::move(root));
    e->expand->added(e->tree, 0);
    return;
  }
}

}  // namespace ece::planning

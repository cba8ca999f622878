// ece/planning/contingent_solver.hxx — ContingentSolver's loop (Algorithm 2 lines 1–11).
#pragma once

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

#include "ece/planning/contingent_solver.hpp"

namespace ece::planning {

template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
PlannerStatus ContingentSolver<T, E, P>::solve(PlannerTerminationCondition& ptc) {
  forest_.clear();
  connected_.clear();
  next_group_ = 0;
  verify_seconds_per_draw_ = 0.0;
  verified_.clear();
  partition_settings_ = partition_.settings;
  graph_.clear(space_.sensor());
  observer_ = settings_.observer ? &settings_.observer : nullptr;
  reported_p_ = 0.0;
  if (const auto bad = space_.begin(ptc)) return space_.finish(*bad);
  auto b0 = space_.sampleInitialBelief(space_.settings().particles);
  if (!b0) return space_.finish(PlannerStatus::INVALID_START);
  Vertex<T> v0;  // B_open ← {b_0}, B_connected ← {b_g} (Alg. 2 lines 1–5)
  v0.belief = std::move(*b0);
  v0.observation = space_.firstObservation(v0.belief);
  graph_.setRoot(openNode(v0, {}));
  if (std::as_const(graph_).node(graph_.root()).kind == PolicyNodeKind::Goal) {
    const PlannerStatus s = space_.finish(PlannerStatus::EXACT_SOLUTION);
    reportProgress(space_.planningTime(), true);
    return s;
  }
  double last_report = 0.0;
  while (!timeUp(ptc)) {  // line 6: while P(π) < 1
    bool any = false;
    const std::size_t n = forest_.size();
    for (std::size_t i = 0; i < n && !timeUp(ptc); ++i) {  // line 7: every b ∈ B_open
      Entry* e = settings_.expand_by_mass ? pickByMass() : forest_[i].get();
      if (e == nullptr || e->solved) continue;
      any = true;
      space_.countIteration();
      expand(*e);  // lines 8–11
      if (observer_) reportProgress(ptc.elapsed(), false);
      if (graph_.coverage() >= 1.0 - 1e-9) return done(PlannerStatus::EXACT_SOLUTION);
    }
    if (!any) break;  // nothing open: the dropped mass cannot come back
    if (space_.settings().verbose &&
        ptc.elapsed() - last_report >= space_.settings().progress_period) {
      last_report = ptc.elapsed();
      std::fprintf(stderr, "[concerrt] %.2fs iterations %lld P(pi) %.3f open %zu trees %zu\n",
                   last_report, static_cast<long long>(space_.iterations()), graph_.probability(),
                   openCount(), forest_.size());
    }
  }
  // Stopped early to leave time for the final verification: the time limit ended the search,
  // and says so once the verification (which the stopped condition would cut short) is done.
  const bool reserved = ptc.reason() == core::StopReason::None && timeUp(ptc);
  const PlannerStatus s = done(graph_.probability() > 0.0 ? PlannerStatus::APPROXIMATE_SOLUTION
                                                          : PlannerStatus::TIMEOUT);
  if (reserved) ptc.stop(core::StopReason::TimeLimit);
  return s;
}

/// Per policy node, the share of fresh draws of b_0 that π brings there: 1 at the root, pushed
/// down the verified outcome probabilities in topological order (a node with several parents
/// sums them).
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
std::vector<double> ContingentSolver<T, E, P>::reachMass() const {
  std::vector<double> reach(static_cast<std::size_t>(graph_.size()), 0.0);
  if (graph_.root() < 0) return reach;
  reach[static_cast<std::size_t>(graph_.root())] = 1.0;
  for (int u : topologicalOrder())
    for (const auto& o : graph_.node(u).outcomes)
      reach[static_cast<std::size_t>(o.target)] +=
          reach[static_cast<std::size_t>(u)] * o.probability;
  return reach;
}

/// An unsolved tree drawn with probability ∝ its open belief's reach mass + a floor (1 % of the
/// mean), so a tree whose belief no verified draw reaches yet is still expanded now and then.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
auto ContingentSolver<T, E, P>::pickByMass() -> Entry* {
  const std::vector<double> reach = reachMass();
  std::vector<double> w;
  std::vector<Entry*> open;
  double total = 0.0;
  for (auto& e : forest_)
    if (!e->solved) {
      open.push_back(e.get());
      w.push_back(reach[static_cast<std::size_t>(e->node)]);
      total += w.back();
    }
  if (open.empty()) return nullptr;
  const double floor = 0.01 * std::max(total, 1e-9) / double(open.size());
  total += floor * double(open.size());
  double x = belief::uniform01(space_.rng()) * total;
  for (std::size_t k = 0; k < open.size(); ++k)
    if ((x -= w[k] + floor) <= 0.0) return open[k];
  return open.back();
}

/// The final P(π) from more draws (its own sampling error ≈ sqrt(P(1 − P)/M) shrinks), as many
/// as the time left affords; with fewer than the in-loop M the last in-loop estimate, which
/// covers all of π (every UPDATE ends with one), stands. An interrupted run keeps that estimate
/// too: whoever pressed Ctrl-C wants the result now.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
PlannerStatus ContingentSolver<T, E, P>::done(PlannerStatus s) {
  int m = settings_.final_verification_particles;
  const auto* ptc = space_.termination();
  if (ptc && ptc->reason() == core::StopReason::Interrupted) m = 0;
  if (ptc && verify_seconds_per_draw_ > 0.0) {
    const double left = ptc->timeLimit() - ptc->elapsed();
    const double affordable = left / (1.25 * verify_seconds_per_draw_);
    if (affordable < m) m = affordable >= settings_.verification_particles ? int(affordable) : 0;
  }
  if (m > 0 && settings_.verification_particles > 0) {
    verify(graph_.size(), m);
    if (s == PlannerStatus::APPROXIMATE_SOLUTION && graph_.probability() <= 0.0)
      s = PlannerStatus::TIMEOUT;
  }
  s = space_.finish(s);
  reportProgress(space_.planningTime(), true);  // the solve's P(π) ends every trace
  return s;
}

/// Tells the observer when the verified P(π) differs from what it was last told (every UPDATE
/// re-estimates it; most iterations change nothing), and `always` at the end of the solve.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::reportProgress(double seconds, bool always) {
  const double p = graph_.probability();
  if (!observer_ || (p == reported_p_ && !always)) return;
  reported_p_ = p;
  (*observer_)({seconds, space_.iterations(), p});
}

template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
double ContingentSolver<T, E, P>::reestimate() {
  verify(graph_.size(), settings_.final_verification_particles);
  return graph_.probability();
}

/// The search stops early enough for the final verification to end within the time limit, and
/// for one more in-loop verification (an UPDATE may start one just before the deadline, and a
/// verification does not stop half-way); the cost is extrapolated from the last in-loop
/// verification (draws × seconds per draw, +25 %).
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
bool ContingentSolver<T, E, P>::timeUp(const PlannerTerminationCondition& ptc) const {
  if (ptc()) return true;
  if (settings_.final_verification_particles <= 0 || settings_.verification_particles <= 0)
    return false;
  const double reserve =
      1.25 * verify_seconds_per_draw_ *
      (settings_.final_verification_particles + settings_.verification_particles);
  return ptc.elapsed() + reserve >= ptc.timeLimit();
}

/// A tree's Expand; vertices that failed too often leave its NN (a tree root that cannot be
/// extended otherwise takes nearly every proposal).
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
std::unique_ptr<E> ContingentSolver<T, E, P>::makeExpand() {
  auto x = std::make_unique<E>(space_.context(), space_.problem(), space_.settings());
  x->excludeFailuresAbove(settings_.max_failures);
  return x;
}

/// IS_VALID + BELIEF_PARTITIONING (paper §5.2): the parts of b, or none.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
bool ContingentSolver<T, E, P>::isValid(Belief& b, std::vector<Cell<T>>& cells) const {
  partition_.split(space_.sensor(), b, space_.settings().epsilon, cells);
  return !cells.empty();
}

/// One EXPAND of tree e (Alg. 2 line 8 with Alg. 1 lines 4–10 per part), then GOAL_CONNECT over
/// B_connected for every new part, and UPDATE when one connects.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::expand(Entry& e) {
  auto prop = e.expand->propose(e.tree, space_.context(), space_.rng());
  if (!prop) return;
  const int near = prop->vertex;
  Belief b_new;
  const bool valid = space_.simulate(e.tree[near].belief, prop->action, b_new, true, false) &&
                     isValid(b_new, cells_);  // Alg. 1 lines 7–8
  const int branching = e.tree[near].branching + static_cast<int>(cells_.size()) - 1;
  if (!valid || branching > partition_.settings.branching_limit) {
    ++e.tree[near].failures;
    e.expand->feedback(std::as_const(e.tree), near, -1, 0);
    return;
  }
  const int first = static_cast<int>(e.tree.size());
  addParts(e, near, prop->action, space_.lastEvent(), branching);
  // ConCEET's β and k_s follow each tree's own progress, as CEET's do (Alg. 3 lines 11–24).
  e.expand->feedback(std::as_const(e.tree), near, first, static_cast<int>(e.tree.size()) - first);
  std::vector<std::optional<Connection>> conn;
  int solved = -1;
  for (int id = first; id < static_cast<int>(e.tree.size()); ++id) {
    conn.push_back(tryConnect(e, id));  // GOAL_CONNECT over B_connected
    if (conn.back() && solved < 0) solved = id;
  }
  if (solved >= 0) update(e, solved, first, conn);
}

/// Add the parts in cells_ as children of `near` (Alg. 1 lines 9–10 per part), refilled to N.
template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
void ContingentSolver<T, E, P>::addParts(Entry& e, int near, const Action& u,
                                         policy::StopEvent event, int branching) {
  const int group = cells_.size() > 1 ? next_group_++ : -1;
  double total = 0.0;
  std::vector<double> ds;
  for (auto& c : cells_) {
    P::refill(c, space_.settings().particles, space_.rng());
    c.belief.computeStatistics(space_.context().robot());
    ds.push_back(c.belief.uncertainty(space_.settings().uncertainty_space));
    total += ds.back();
  }
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    Vertex<T> v;
    v.belief = std::move(cells_[k].belief);
    v.observation = cells_[k].observation;
    v.parent = near;
    v.action = u;
    v.event = event;
    v.probability = cells_[k].probability;
    v.sibling_group = group;
    v.branching = branching;
    v.d_sigma = ds[k];
    v.sibling_d_sigma = total - ds[k];
    const int id = e.tree.add(std::move(v));
    e.expand->added(e.tree, id);
  }
}

template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
std::size_t ContingentSolver<T, E, P>::searchSize() const {
  std::size_t n = 0;
  for (const auto& e : forest_) n += e->tree.size();
  return n;
}

template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
std::size_t ContingentSolver<T, E, P>::openCount() const {
  std::size_t n = 0;
  for (const auto& e : forest_) n += e->solved ? 0 : 1;
  return n;
}

}  // namespace ece::planning

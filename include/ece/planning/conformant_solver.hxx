// ece/planning/conformant_solver.hxx — ConformantSolver's member definitions (Algorithm 1).
#pragma once

#include <cstdio>

#include "ece/planning/conformant_solver.hpp"

namespace ece::planning {

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
PlannerStatus ConformantSolver<T, E, P>::solve(PlannerTerminationCondition& ptc) {
  tree_.clear();
  goal_vertex_ = -1;
  if (const auto bad = space_.begin(ptc)) return space_.finish(*bad);
  // After begin(): the context polls ptc, so CET's and CEET's wavefront obey the time limit.
  expand_.emplace(space_.context(), space_.problem(), space_.settings());
  auto b0 = space_.sampleInitialBelief(space_.settings().particles);
  if (!b0) return space_.finish(PlannerStatus::INVALID_START);
  Vertex<T> root;  // V ← b_0 (Alg. 1 line 1)
  root.belief = std::move(*b0);
  root.observation = space_.firstObservation(root.belief);
  const int r = addVertex(std::move(root));
  if (space_.inGoal(tree_[r].belief)) return solved(r);
  if (ptc()) return space_.finish(PlannerStatus::TIMEOUT);
  double last_report = 0.0;
  while (!ptc()) {  // line 3
    space_.countIteration();
    progress(last_report);
    auto prop = expand_->propose(tree_, space_.context(), space_.rng());  // lines 4–6
    if (!prop) continue;
    Belief b_new;
    if (!space_.simulate(tree_[prop->vertex].belief, prop->action, b_new, true, true) ||
        !isValid(b_new)) {  // lines 7–8
      ++tree_[prop->vertex].failures;
      expand_->feedback(std::as_const(tree_), prop->vertex, -1, 0);
      continue;
    }
    const int first = static_cast<int>(tree_.size());
    if (const int g = addCells(prop->vertex, prop->action, space_.lastEvent()); g >= 0)
      return solved(g);
    expand_->feedback(std::as_const(tree_), prop->vertex, first, static_cast<int>(cells_.size()));
  }
  return space_.finish(PlannerStatus::TIMEOUT);
}

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
bool ConformantSolver<T, E, P>::isValid(Belief& b) {
  partition_.split(space_.sensor(), b, space_.settings().epsilon, cells_);
  return !cells_.empty();
}

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
int ConformantSolver<T, E, P>::addCells(int near, const typename T::Action& u,
                                        policy::StopEvent event) {
  const int group = cells_.size() > 1 ? next_group_++ : -1;
  for (auto& c : cells_) {
    Vertex<T> v;  // lines 9–10
    v.belief = std::move(c.belief);
    v.belief.computeStatistics(space_.context().robot());
    v.observation = c.observation;
    v.parent = near;
    v.action = u;
    v.event = event;
    v.probability = c.probability;
    v.sibling_group = group;
    const int id = addVertex(std::move(v));
    if (space_.inGoal(tree_[id].belief)) return id;
    if (goalConnect(id)) return goal_vertex_;  // lines 11–16
  }
  return -1;
}

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
bool ConformantSolver<T, E, P>::goalConnect(int v) {
  Vertex<T> g;
  if (!space_.goalConnect(tree_[v].belief, g.action, g.belief)) return false;
  g.observation = space_.referenceObservation(g.belief);
  g.parent = v;
  g.event = space_.lastEvent();
  g.is_goal = true;
  goal_vertex_ = addVertex(std::move(g));
  return true;
}

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
int ConformantSolver<T, E, P>::addVertex(Vertex<T> v) {
  v.d_sigma = v.belief.uncertainty(space_.settings().uncertainty_space);
  const int id = tree_.add(std::move(v));
  expand_->added(tree_, id);
  return id;
}

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
PlannerStatus ConformantSolver<T, E, P>::solved(int v) {
  goal_vertex_ = v;
  tree_[v].is_goal = true;
  return space_.finish(PlannerStatus::EXACT_SOLUTION);
}

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
std::vector<int> ConformantSolver<T, E, P>::solutionPath() const {
  return goal_vertex_ >= 0 ? tree_.pathTo(goal_vertex_) : std::vector<int>{};
}

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
void ConformantSolver<T, E, P>::progress(double& last_report) const {
  const auto* ptc = space_.termination();
  if (!space_.settings().verbose ||
      ptc->elapsed() - last_report < space_.settings().progress_period)
    return;
  last_report = ptc->elapsed();
  std::fprintf(stderr, "[cerrt] %.2fs iterations %lld tree %zu\n", last_report,
               static_cast<long long>(space_.iterations()), tree_.size());
}

}  // namespace ece::planning

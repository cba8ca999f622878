// ece/sequencing/search.hpp — the ECE sequence Π: a cheapest path through the ECE graph from the
// start belief to the goal (paper §3.1, sub-problem 1), by Dijkstra's algorithm.
//
// Usage:
//   ece::sequencing::Sequence pi = ece::sequencing::shortestSequence(graph);
//   if (pi.found) for (int e : pi.edges) use(graph.edges[e].policy);   // Υ_start … Υ_goal
//
// Edge costs are non-negative, so the first time the goal is settled its cost is optimal. Ties
// are broken by node index, so the same graph gives the same Π. `disabled` (one flag per edge)
// removes edges found infeasible when Π is executed nominally (sequence_plan.hpp), as a lazy
// roadmap does.
#pragma once

#include <vector>

#include "ece/core/config.hpp"
#include "ece/sequencing/ece_graph.hpp"

namespace ece::sequencing {

struct Sequence {
  bool found = false;
  std::vector<int> nodes;  ///< Υ_start … Υ_goal
  std::vector<int> edges;  ///< edges[i] leads from nodes[i] to nodes[i + 1]
  double cost = 0.0;
  int settled = 0;  ///< nodes taken off the queue
};

/// Cheapest path from `source` to `target` over the edges not flagged in `disabled` (empty:
/// none disabled).
ECE_INLINE Sequence shortestSequence(const EceGraph& g, int source, int target,
                                     const std::vector<char>& disabled = {});

/// From Start to Goal.
inline Sequence shortestSequence(const EceGraph& g, const std::vector<char>& disabled = {}) {
  return shortestSequence(g, EceGraph::kStart, EceGraph::kGoal, disabled);
}

}  // namespace ece::sequencing

#ifndef ECE_COMPILED_LIBRARY
#include "ece/sequencing/detail/search_impl.hpp"
#endif

// ece/sequencing/detail/search_impl.hpp — body of search.hpp (compiled once for ece::core by
// src/core/sequencing.cpp, or inline when header-only).
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "ece/sequencing/search.hpp"

namespace ece::sequencing {

ECE_INLINE Sequence shortestSequence(const EceGraph& g, int source, int target,
                                     const std::vector<char>& disabled) {
  const int n = static_cast<int>(g.nodes.size());
  Sequence s;
  if (source < 0 || source >= n || target < 0 || target >= n) return s;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(n), kInf);
  std::vector<int> via(static_cast<std::size_t>(n), -1);
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  using Item = std::pair<double, int>;  // (cost, node): ties by the smaller node index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(source)] = 0.0;
  open.emplace(0.0, source);
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (done[static_cast<std::size_t>(u)]) continue;
    done[static_cast<std::size_t>(u)] = 1;
    ++s.settled;
    if (u == target) break;
    for (int ei : g.out[static_cast<std::size_t>(u)]) {
      if (!disabled.empty() && disabled[static_cast<std::size_t>(ei)]) continue;
      const Edge& e = g.edges[static_cast<std::size_t>(ei)];
      const double nd = d + e.cost;
      if (nd < dist[static_cast<std::size_t>(e.to)]) {
        dist[static_cast<std::size_t>(e.to)] = nd;
        via[static_cast<std::size_t>(e.to)] = ei;
        open.emplace(nd, e.to);
      }
    }
  }
  if (!done[static_cast<std::size_t>(target)]) return s;
  s.found = true;
  s.cost = dist[static_cast<std::size_t>(target)];
  for (int v = target; v != source;) {
    const int ei = via[static_cast<std::size_t>(v)];
    s.edges.push_back(ei);
    s.nodes.push_back(v);
    v = g.edges[static_cast<std::size_t>(ei)].from;
  }
  s.nodes.push_back(source);
  std::reverse(s.nodes.begin(), s.nodes.end());
  std::reverse(s.edges.begin(), s.edges.end());
  return s;
}

}  // namespace ece::sequencing

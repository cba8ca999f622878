// ece/viz/detail/policy_layout.hpp — a layered (Sugiyama-style) layout of a small DAG.
//
// Usage:
//   ece::viz::detail::LayoutInput in;
//   in.out = {{1, 2}, {3}, {3}, {}};          // edges u -> v, node 0 the root
//   in.width = {40, 40, 40, 40};              // box widths, px
//   const auto lay = ece::viz::detail::layoutLayered(in);
//   lay.x[v], lay.layer[v];                   // centre x (px) and layer of every vertex
//
// Four classic steps, each simple enough to check by hand (viz/draw_policy.hpp draws the result):
//   1. layers by longest path from the root, so every node sits strictly below all its parents
//      (`sink`, the goal, is put alone into the last layer);
//   2. an edge spanning k > 1 layers gets k - 1 dummy vertices, so that every edge joins
//      adjacent layers and crossings can be counted and routed;
//   3. crossing reduction: the rows start in node order, then barycentre sweeps down and up plus
//      adjacent swaps; the best order seen is kept, so the result never crosses more than the
//      start;
//   4. x: every row is a weighted isotonic regression (pool adjacent violators) of the mean x of
//      its neighbours, under the row's order and minimum separations, within the width of the
//      widest packed row. Rows never overlap and the picture is never wider than that row.
// Unreachable nodes get layer -1 and no position. The input must be acyclic (std::invalid_argument
// otherwise); callers that want a JSON path in the message check for cycles first.
#pragma once

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ece::viz::detail {

struct LayoutInput {
  std::vector<std::vector<int>> out;  ///< out[u]: the targets of u, u in [0, n)
  std::vector<double> width;          ///< box width of each node, px
  /// Where edges leave (out_port) and enter (in_port) a node, px right of its centre; empty = 0.
  std::vector<double> in_port, out_port;
  int root = 0;
  int sink = -1;  ///< a node forced alone into the last layer (the goal), or -1
};

struct LayoutSpacing {
  double gap = 12.0;         ///< px between neighbouring boxes in a row
  double dummy_width = 8.0;  ///< px taken by an edge passing through a row
  double margin = 16.0;      ///< px left and right
  int sweeps = 8;            ///< barycentre down+up sweeps
};

struct LayeredLayout {
  int real = 0;                          ///< vertices [0, real) are the nodes, the rest dummies
  std::vector<int> layer;                ///< per vertex; -1 for an unreachable node
  std::vector<std::vector<int>> rows;    ///< per layer, vertices left to right
  std::vector<double> x, width;          ///< per vertex: centre x and width, px
  std::vector<std::vector<int>> chains;  ///< per edge (u, v): u, its dummies, v
  int crossings_initial = 0;             ///< with the rows in node order
  int crossings = 0;                     ///< after reduction (<= crossings_initial)
  double total_width = 0.0;              ///< px, margins included
};

/// Longest-path layers over the nodes reachable from `root`; -1 for the others.
inline std::vector<int> longestPathLayers(const std::vector<std::vector<int>>& out, int root,
                                          int sink) {
  const std::size_t n = out.size();
  std::vector<int> layer(n, -1), indegree(n, 0);
  std::vector<char> seen(n, 0);
  std::vector<int> stack;
  if (root >= 0 && static_cast<std::size_t>(root) < n) stack.push_back(root);
  if (!stack.empty()) seen[static_cast<std::size_t>(root)] = 1;
  while (!stack.empty()) {  // reachable set, and the in-degrees within it
    const int u = stack.back();
    stack.pop_back();
    for (int v : out[static_cast<std::size_t>(u)]) {
      ++indegree[static_cast<std::size_t>(v)];
      if (!seen[static_cast<std::size_t>(v)]) stack.push_back(v);
      seen[static_cast<std::size_t>(v)] = 1;
    }
  }
  std::vector<int> ready;
  if (root >= 0 && static_cast<std::size_t>(root) < n)
    ready.push_back(root), layer[static_cast<std::size_t>(root)] = 0;
  std::size_t done = 0,
              reachable = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  while (!ready.empty()) {  // Kahn's order: a node is placed after all its parents
    const int u = ready.back();
    ready.pop_back();
    ++done;
    for (int v : out[static_cast<std::size_t>(u)]) {
      auto& lv = layer[static_cast<std::size_t>(v)];
      lv = std::max(lv, layer[static_cast<std::size_t>(u)] + 1);
      if (--indegree[static_cast<std::size_t>(v)] == 0) ready.push_back(v);
    }
  }
  if (done != reachable) throw std::invalid_argument("layered layout: the graph has a cycle");
  if (sink >= 0 && static_cast<std::size_t>(sink) < n &&
      layer[static_cast<std::size_t>(sink)] >= 0) {
    int last = -1;
    for (std::size_t v = 0; v < n; ++v)
      if (static_cast<int>(v) != sink) last = std::max(last, layer[v]);
    layer[static_cast<std::size_t>(sink)] = last + 1;
  }
  return layer;
}

/// Neighbours of each vertex in the layer above (up) and below (down), edges split by dummies.
struct LayerLinks {
  std::vector<std::vector<int>> up, down;
};

inline LayerLinks layerLinks(const LayeredLayout& g) {
  LayerLinks l;
  l.up.resize(g.layer.size());
  l.down.resize(g.layer.size());
  for (const auto& c : g.chains)
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      l.down[static_cast<std::size_t>(c[k])].push_back(c[k + 1]);
      l.up[static_cast<std::size_t>(c[k + 1])].push_back(c[k]);
    }
  return l;
}

/// Edge crossings between the rows, given the position of each vertex in its row.
inline int countCrossings(const LayeredLayout& g, const LayerLinks& l) {
  std::vector<int> pos(g.layer.size(), 0);
  for (const auto& r : g.rows)
    for (std::size_t k = 0; k < r.size(); ++k)
      pos[static_cast<std::size_t>(r[k])] = static_cast<int>(k);
  int crossings = 0;
  for (const auto& r : g.rows) {
    std::vector<std::pair<int, int>> seg;  // (top position, bottom position)
    for (int u : r)
      for (int v : l.down[static_cast<std::size_t>(u)])
        seg.emplace_back(pos[static_cast<std::size_t>(u)], pos[static_cast<std::size_t>(v)]);
    for (std::size_t a = 0; a < seg.size(); ++a)
      for (std::size_t b = a + 1; b < seg.size(); ++b)
        if ((seg[a].first - seg[b].first) * (seg[a].second - seg[b].second) < 0) ++crossings;
  }
  return crossings;
}

/// Layers, dummies and rows in node order (dummies after the nodes, in edge order).
inline LayeredLayout layeredRows(const LayoutInput& in, const LayoutSpacing& sp) {
  LayeredLayout g;
  g.real = static_cast<int>(in.out.size());
  g.layer = longestPathLayers(in.out, in.root, in.sink);
  g.width = in.width;
  g.width.resize(in.out.size(), sp.dummy_width);
  for (int u = 0; u < g.real; ++u) {
    if (g.layer[static_cast<std::size_t>(u)] < 0) continue;
    for (int v : in.out[static_cast<std::size_t>(u)]) {
      std::vector<int> chain{u};
      for (int l = g.layer[static_cast<std::size_t>(u)] + 1;
           l < g.layer[static_cast<std::size_t>(v)]; ++l) {
        chain.push_back(static_cast<int>(g.layer.size()));
        g.layer.push_back(l);
        g.width.push_back(sp.dummy_width);
      }
      chain.push_back(v);
      g.chains.push_back(std::move(chain));
    }
  }
  const int layers = g.layer.empty() ? 0 : *std::max_element(g.layer.begin(), g.layer.end()) + 1;
  g.rows.assign(static_cast<std::size_t>(layers), {});
  for (std::size_t v = 0; v < g.layer.size(); ++v)
    if (g.layer[v] >= 0)
      g.rows[static_cast<std::size_t>(g.layer[v])].push_back(static_cast<int>(v));
  return g;
}

/// Reorders row `r` by the mean position of each vertex's neighbours (`nb`) in the adjacent row;
/// a vertex without neighbours keeps its place. Stable, so ties keep the current order.
inline void barycentreRow(std::vector<int>& row, const std::vector<std::vector<int>>& nb,
                          const std::vector<double>& pos) {
  std::vector<std::pair<double, int>> key;
  for (std::size_t k = 0; k < row.size(); ++k) {
    const auto& n = nb[static_cast<std::size_t>(row[k])];
    double b = static_cast<double>(k);
    if (!n.empty()) {
      b = 0.0;
      for (int w : n) b += pos[static_cast<std::size_t>(w)];
      b /= static_cast<double>(n.size());
    }
    key.emplace_back(b, row[k]);
  }
  std::stable_sort(key.begin(), key.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t k = 0; k < row.size(); ++k) row[k] = key[k].second;
}

/// Barycentre sweeps down and up; keeps the order with the fewest crossings (the start counts).
inline void reduceCrossings(LayeredLayout& g, const LayerLinks& l, int sweeps) {
  g.crossings_initial = g.crossings = countCrossings(g, l);
  auto best = g.rows;
  std::vector<double> pos(g.layer.size(), 0.0);
  auto refresh = [&](const std::vector<int>& row) {
    for (std::size_t k = 0; k < row.size(); ++k)
      pos[static_cast<std::size_t>(row[k])] = static_cast<double>(k);
  };
  for (const auto& r : g.rows) refresh(r);
  for (int it = 0; it < sweeps && g.crossings > 0; ++it) {
    for (std::size_t r = 1; r < g.rows.size(); ++r)
      barycentreRow(g.rows[r], l.up, pos), refresh(g.rows[r]);
    for (std::size_t r = g.rows.size(); r-- > 1;)
      barycentreRow(g.rows[r - 1], l.down, pos), refresh(g.rows[r - 1]);
    const int c = countCrossings(g, l);
    if (c < g.crossings) g.crossings = c, best = g.rows;
  }
  g.rows = std::move(best);
}

/// Nondecreasing y minimising sum w (y - t)^2 (pool adjacent violators); w > 0.
inline std::vector<double> isotonic(const std::vector<double>& t, const std::vector<double>& w) {
  struct Block {
    double wt, w;
    std::size_t n;
  };
  std::vector<Block> b;
  for (std::size_t i = 0; i < t.size(); ++i) {
    b.push_back({w[i] * t[i], w[i], 1});
    while (b.size() > 1 && b[b.size() - 2].wt / b[b.size() - 2].w > b.back().wt / b.back().w) {
      b[b.size() - 2] = {b[b.size() - 2].wt + b.back().wt, b[b.size() - 2].w + b.back().w,
                         b[b.size() - 2].n + b.back().n};
      b.pop_back();
    }
  }
  std::vector<double> y;
  for (const auto& k : b) y.insert(y.end(), k.n, k.wt / k.w);
  return y;
}

/// Row `row` placed as close as its order, separations and the width allow to `want` (per
/// vertex, weighted by `weight`): x_k = y_k + offset_k with y nondecreasing, y clamped to one
/// interval (exact, since the bounds are the same for every y).
inline void placeRow(LayeredLayout& g, const std::vector<int>& row, const std::vector<double>& want,
                     const std::vector<double>& weight, const LayoutSpacing& sp) {
  if (row.empty()) return;
  std::vector<double> off(row.size(), 0.0), t(row.size()), w(row.size());
  for (std::size_t k = 0; k < row.size(); ++k) {
    const auto v = static_cast<std::size_t>(row[k]);
    if (k > 0)
      off[k] =
          off[k - 1] + (g.width[static_cast<std::size_t>(row[k - 1])] + g.width[v]) / 2 + sp.gap;
    t[k] = want[v] - off[k];
    w[k] = weight[v];
  }
  const std::vector<double> y = isotonic(t, w);
  const double lo = sp.margin + g.width[static_cast<std::size_t>(row.front())] / 2;
  const double hi =
      g.total_width - sp.margin - g.width[static_cast<std::size_t>(row.back())] / 2 - off.back();
  for (std::size_t k = 0; k < row.size(); ++k)
    g.x[static_cast<std::size_t>(row[k])] = std::clamp(y[k], lo, std::max(lo, hi)) + off[k];
}

/// x of every vertex: packed and centred, then rows pulled toward their neighbours' ports.
inline void assignX(LayeredLayout& g, const LayerLinks& l, const LayoutInput& in,
                    const LayoutSpacing& sp) {
  auto port = [&](const std::vector<double>& p, int v) {
    return v < g.real && static_cast<std::size_t>(v) < p.size() ? p[static_cast<std::size_t>(v)]
                                                                : 0.0;
  };
  auto packed = [&](const std::vector<int>& row) {
    double w = 2 * sp.margin;
    for (int v : row) w += g.width[static_cast<std::size_t>(v)] + sp.gap;
    return row.empty() ? w : w - sp.gap;
  };
  g.total_width = 2 * sp.margin;
  for (const auto& r : g.rows) g.total_width = std::max(g.total_width, packed(r));
  g.x.assign(g.layer.size(), 0.0);
  for (const auto& r : g.rows) {
    double x = (g.total_width - packed(r)) / 2 + sp.margin;
    for (int v : r)
      g.x[static_cast<std::size_t>(v)] = x + g.width[static_cast<std::size_t>(v)] / 2,
      x += g.width[static_cast<std::size_t>(v)] + sp.gap;
  }
  std::vector<double> want(g.layer.size()), weight(g.layer.size());
  // pass 0..: down (toward parents), up (toward children), then both.
  for (int pass = 0; pass < 2 * sp.sweeps + 1; ++pass) {
    const bool use_up = pass % 2 == 0 || pass == 2 * sp.sweeps,
               use_down = pass % 2 == 1 || pass == 2 * sp.sweeps;
    for (std::size_t v = 0; v < g.layer.size(); ++v) {
      double sum = 0.0, count = 0.0;
      const int iv = static_cast<int>(v);
      if (use_up)
        for (int u : l.up[v])
          sum += g.x[static_cast<std::size_t>(u)] + port(in.out_port, u) - port(in.in_port, iv),
              count += 1;
      if (use_down)
        for (int u : l.down[v])
          sum += g.x[static_cast<std::size_t>(u)] + port(in.in_port, u) - port(in.out_port, iv),
              count += 1;
      want[v] = count > 0 ? sum / count : g.x[v];
      weight[v] = count > 0 ? (iv >= g.real ? 4.0 : 1.0) : 1e-3;  // long edges straight first
    }
    if (pass % 2 == 0)
      for (const auto& r : g.rows) placeRow(g, r, want, weight, sp);
    else
      for (std::size_t r = g.rows.size(); r-- > 0;) placeRow(g, g.rows[r], want, weight, sp);
  }
}

/// The whole layout: layers, dummies, crossing reduction and x.
inline LayeredLayout layoutLayered(const LayoutInput& in, const LayoutSpacing& sp = {}) {
  LayeredLayout g = layeredRows(in, sp);
  const LayerLinks l = layerLinks(g);
  reduceCrossings(g, l, sp.sweeps);
  assignX(g, l, in, sp);
  return g;
}

}  // namespace ece::viz::detail

// tests/scene/relevance.hpp — measures how much of a planar gripper problem is task-relevant.
//
// Definition (docs/problem-format.md, "Relevant volume"): C-space of the palm centre q on a
// grid of spacing h, restricted to the joint limits; a cell is free when no gripper box
// touches an obstacle (exact: all boxes are axis-aligned, so each C-obstacle is a rectangle).
// Only the free cells 8-connected to the start count (the space a planner can explore).
// With geodesic distances D_s, D_g (8-connected, no corner cutting), a free cell c is
// RELEVANT when D_s(c) + D_g(c) <= D_s(goal) + tau: visiting it costs a detour of at most
// tau over the shortest start-goal path (the informed set of Informed RRT* with a fixed
// slack). A surface is relevant when some exposed point of it is within 0.05 of the gripper
// placed at a relevant cell; otherwise it is less relevant.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "ece/robot/planar_gripper.hpp"
#include "ece/scene/scene.hpp"

namespace ece::test {

struct Relevance {
  double cspace_free_area = 0;  ///< reachable free configurations (m^2 of palm positions)
  double cspace_relevant_area = 0;
  double free_area = 0;               ///< workspace the gripper can sweep from the start (m^2)
  double relevant_area = 0;           ///< workspace swept from relevant configurations
  double less_relevant_fraction = 0;  ///< 1 - relevant_area / free_area
  double path_length = std::numeric_limits<double>::infinity();  ///< geodesic start-goal
  bool start_free = false, goal_free = false;
  int surfaces = 0, less_relevant_surfaces = 0;
};

struct Rect {
  double x0, y0, x1, y1;
};

inline Relevance measureRelevance(const scene::Scene& scene, const robot::PlanarGripper& g,
                                  const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                  double h, double tau) {
  using geometry::Vec3;
  // Gripper parts as rectangles in the tool frame (identity pose at q = 0).
  std::vector<Rect> parts;
  {
    std::vector<geometry::Pose> X(g.bodies().size());
    g.bodyPoses(robot::PlanarGripper::Configuration::Zero(), X);
    for (std::size_t i = 0; i < X.size(); ++i) {
      const auto b = geometry::aabb(g.bodies()[i].shape, X[i]);
      parts.push_back({b.min.x(), b.min.y(), b.max.x(), b.max.y()});
    }
  }
  std::vector<Rect> cobs;  // closed C-obstacle rectangles (touching counts as contact)
  for (const auto& o : scene.obstacles()) {
    const auto b = geometry::aabb(o.shape, o.pose);
    for (const auto& p : parts)
      cobs.push_back({b.min.x() - p.x1, b.min.y() - p.y1, b.max.x() - p.x0, b.max.y() - p.y0});
  }
  // One grid for configurations (palm centre) and workspace points: the scene bounds and the
  // joint limits, padded by the gripper size.
  const Eigen::Vector2d qlo = g.lowerLimits(), qhi = g.upperLimits();
  const auto& B = scene.bounds();
  const Eigen::Vector2d lo(std::min(qlo.x(), B.min.x()) - 1.0, std::min(qlo.y(), B.min.y()) - 1.0);
  const Eigen::Vector2d hi(std::max(qhi.x(), B.max.x()) + 1.0, std::max(qhi.y(), B.max.y()) + 1.0);
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h)) + 1;
  const std::size_t n_cells = static_cast<std::size_t>(nx) * ny;
  auto idx = [&](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  std::vector<char> free(n_cells, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = lo.x() + i * h, y = lo.y() + j * h;
      free[idx(i, j)] = x >= qlo.x() && x <= qhi.x() && y >= qlo.y() && y <= qhi.y();
    }
  for (const auto& r : cobs) {
    const int i0 = std::max(0, static_cast<int>(std::ceil((r.x0 - lo.x()) / h)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((r.x1 - lo.x()) / h)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((r.y0 - lo.y()) / h)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((r.y1 - lo.y()) / h)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) free[idx(i, j)] = 0;
  }
  auto cell = [&](const Eigen::Vector2d& q) -> long {
    const int i = static_cast<int>(std::lround((q.x() - lo.x()) / h));
    const int j = static_cast<int>(std::lround((q.y() - lo.y()) / h));
    return (i < 0 || j < 0 || i >= nx || j >= ny) ? -1 : static_cast<long>(idx(i, j));
  };
  auto dijkstra = [&](long src) {
    std::vector<double> d(n_cells, std::numeric_limits<double>::infinity());
    if (src < 0 || !free[src]) return d;
    using Item = std::pair<double, long>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
    d[src] = 0;
    pq.push({0, src});
    while (!pq.empty()) {
      auto [dc, c] = pq.top();
      pq.pop();
      if (dc > d[c]) continue;
      const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!di && !dj) continue;
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
          const std::size_t n = idx(a, b);
          if (!free[n]) continue;
          if (di && dj && (!free[idx(a, j)] || !free[idx(i, b)])) continue;  // no corner cuts
          const double nd = dc + ((di && dj) ? h * std::sqrt(2.0) : h);
          if (nd < d[n]) {
            d[n] = nd;
            pq.push({nd, static_cast<long>(n)});
          }
        }
    }
    return d;
  };
  Relevance r;
  const long s = cell(start), t = cell(goal);
  r.start_free = s >= 0 && free[s];
  r.goal_free = t >= 0 && free[t];
  const auto ds = dijkstra(s), dg = dijkstra(t);
  if (t >= 0) r.path_length = ds[t];
  std::vector<char> reach(n_cells, 0), relevant(n_cells, 0);
  for (std::size_t c = 0; c < n_cells; ++c) {
    if (!std::isfinite(ds[c])) continue;
    reach[c] = 1;
    r.cspace_free_area += h * h;
    if (ds[c] + dg[c] <= r.path_length + tau) {
      relevant[c] = 1;
      r.cspace_relevant_area += h * h;
    }
  }
  // Workspace swept by the gripper: w is covered when some configuration q of the set puts a
  // part over w, i.e. the set meets the window w - part; 2-D prefix sums count each window.
  auto sweep = [&](const std::vector<char>& set) {
    std::vector<long> sum(static_cast<std::size_t>(nx + 1) * (ny + 1), 0);
    auto S = [&](int i, int j) -> long& { return sum[static_cast<std::size_t>(j) * (nx + 1) + i]; };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        S(i + 1, j + 1) = set[idx(i, j)] + S(i, j + 1) + S(i + 1, j) - S(i, j);
    std::vector<char> out(n_cells, 0);
    for (const auto& p : parts) {
      // q in [w - p.max, w - p.min] in cell offsets.
      const int a0 = static_cast<int>(std::ceil(-p.x1 / h - 1e-9)),
                a1 = static_cast<int>(std::floor(-p.x0 / h + 1e-9));
      const int b0 = static_cast<int>(std::ceil(-p.y1 / h - 1e-9)),
                b1 = static_cast<int>(std::floor(-p.y0 / h + 1e-9));
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const int i0 = std::clamp(i + a0, 0, nx), i1 = std::clamp(i + a1 + 1, 0, nx);
          const int j0 = std::clamp(j + b0, 0, ny), j1 = std::clamp(j + b1 + 1, 0, ny);
          if (i1 > i0 && j1 > j0 && S(i1, j1) - S(i0, j1) - S(i1, j0) + S(i0, j0) > 0)
            out[idx(i, j)] = 1;
        }
    }
    return out;
  };
  const auto ws_reach = sweep(reach), ws_rel = sweep(relevant);
  for (std::size_t c = 0; c < n_cells; ++c) {
    r.free_area += ws_reach[c] * h * h;
    r.relevant_area += ws_rel[c] * h * h;
  }
  r.less_relevant_fraction = r.free_area > 0 ? 1.0 - r.relevant_area / r.free_area : 0.0;

  // Surfaces: sample the in-plane edge of each face at mid height, 0.02 off the face.
  const int reach_cells = static_cast<int>(std::ceil(0.05 / h));
  for (const auto& f : scene.surfaces()) {
    ++r.surfaces;
    const Vec3 u = f.polygon[1] - f.polygon[0], v = f.polygon[3] - f.polygon[0];
    const bool u_in_plane = std::abs(u.z()) < std::abs(v.z());
    const Vec3 e = u_in_plane ? u : v;
    const Vec3 base = f.polygon[0] + 0.5 * (u_in_plane ? v : u);
    bool rel = false;
    const int samples = std::max(20, static_cast<int>(e.norm() / h));
    for (int k = 0; k < samples && !rel; ++k) {
      const Vec3 p = base + (k + 0.5) / samples * e + 0.02 * f.normal;
      if (scene.clearance(p) < 0) continue;  // covered by another obstacle
      const long c = cell({p.x(), p.y()});
      if (c < 0) continue;
      const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
      for (int dj = -reach_cells; dj <= reach_cells && !rel; ++dj)
        for (int di = -reach_cells; di <= reach_cells && !rel; ++di) {
          const int a = i + di, b = j + dj;
          if (a >= 0 && b >= 0 && a < nx && b < ny) rel = ws_rel[idx(a, b)];
        }
    }
    if (!rel) ++r.less_relevant_surfaces;
  }
  return r;
}

}  // namespace ece::test

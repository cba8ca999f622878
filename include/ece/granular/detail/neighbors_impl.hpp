// ece/granular/detail/neighbors_impl.hpp — Verlet neighbour list of World (included by world.hpp).
//
// A pair (i, j) is listed when |x_i - x_j| < r_i + r_j + skin at the build. No sphere has moved
// more than skin/2 since then (else the list is rebuilt), so a pair missing from the list is at
// least r_i + r_j apart and cannot touch. The list is sorted by (i, j), the order of an all-pairs
// sweep, so the contact forces sum in the same order whichever way the list was built.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ece/core/config.hpp"
#include "ece/granular/world.hpp"

namespace ece::granular {

ECE_INLINE bool World::neighborsStale() const {
  if (x_ref_.size() != grains_.size()) return true;
  const double lim2 = 0.25 * skin_ * skin_;
  for (std::size_t i = 0; i < grains_.size(); ++i)
    if ((grains_[i].x - x_ref_[i]).squaredNorm() > lim2) return true;
  return false;
}

ECE_INLINE void World::buildNeighbors() {
  double rmax = 0;
  for (const Grain& s : grains_) rmax = std::max(rmax, s.radius);
  skin_ = opt_.neighbor_skin * rmax;
  x_ref_.resize(grains_.size());
  for (std::size_t i = 0; i < grains_.size(); ++i) x_ref_[i] = grains_[i].x;
  nbr_.clear();
  ++rebuilds_;
  if (static_cast<int>(grains_.size()) > opt_.grid_threshold)
    gridPairs();
  else
    allPairs();
}

ECE_INLINE void World::allPairs() {
  const int n = static_cast<int>(grains_.size());
  for (int i = 0; i < n; ++i) {
    const Grain& si = grains_[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < n; ++j) {
      const Grain& sj = grains_[static_cast<std::size_t>(j)];
      if (si.clump >= 0 && si.clump == sj.clump) continue;  // members of one rigid body
      const double reach = si.radius + sj.radius + skin_;
      if ((sj.x - si.x).squaredNorm() < reach * reach) nbr_.emplace_back(i, j);
    }
  }
}

ECE_INLINE void World::gridPairs() {
  const int n = static_cast<int>(grains_.size());
  double rmax = 0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Grain& s : grains_) {
    rmax = std::max(rmax, s.radius);
    lo = lo.cwiseMin(s.x);
    hi = hi.cwiseMax(s.x);
  }
  double h = 2.0 * rmax + skin_;  // any listed pair lies in adjacent cells
  auto dims = [&](double cell) {
    Eigen::Vector3i d;
    for (int k = 0; k < 3; ++k) d[k] = static_cast<int>((hi[k] - lo[k]) / cell) + 1;
    return d;
  };
  Eigen::Vector3i dm = dims(h);
  const long cap = 8L * n + 64;  // keep the cell array bounded when spheres fly apart
  while (static_cast<long>(dm[0]) * dm[1] * dm[2] > cap) {
    h *= 1.5;
    dm = dims(h);
  }
  const int cells = dm[0] * dm[1] * dm[2];
  if (static_cast<int>(cell_start_.size()) < cells + 1)
    cell_start_.resize(static_cast<std::size_t>(cap + 1));
  std::fill(cell_start_.begin(), cell_start_.begin() + cells + 1, 0);
  auto coord = [&](const Vec3& x, int k) {
    return std::min(dm[k] - 1, static_cast<int>((x[k] - lo[k]) / h));
  };
  for (int i = 0; i < n; ++i) {
    const Vec3& x = grains_[static_cast<std::size_t>(i)].x;
    const int c = (coord(x, 2) * dm[1] + coord(x, 1)) * dm[0] + coord(x, 0);
    sphere_cell_[static_cast<std::size_t>(i)] = c;
    ++cell_start_[static_cast<std::size_t>(c + 1)];
  }
  for (int c = 0; c < cells; ++c)
    cell_start_[static_cast<std::size_t>(c + 1)] += cell_start_[static_cast<std::size_t>(c)];
  // counting sort; cell_start_ is restored afterwards by walking back
  for (int i = 0; i < n; ++i)
    cell_items_[static_cast<std::size_t>(
        cell_start_[static_cast<std::size_t>(sphere_cell_[static_cast<std::size_t>(i)])]++)] = i;
  for (int c = cells; c > 0; --c)
    cell_start_[static_cast<std::size_t>(c)] = cell_start_[static_cast<std::size_t>(c - 1)];
  cell_start_[0] = 0;
  for (int i = 0; i < n; ++i) {
    const Grain& si = grains_[static_cast<std::size_t>(i)];
    const std::size_t first = nbr_.size();
    const int cx = coord(si.x, 0), cy = coord(si.x, 1), cz = coord(si.x, 2);
    for (int z = std::max(0, cz - 1); z <= std::min(dm[2] - 1, cz + 1); ++z)
      for (int y = std::max(0, cy - 1); y <= std::min(dm[1] - 1, cy + 1); ++y)
        for (int xx = std::max(0, cx - 1); xx <= std::min(dm[0] - 1, cx + 1); ++xx) {
          const int c = (z * dm[1] + y) * dm[0] + xx;
          for (int k = cell_start_[static_cast<std::size_t>(c)];
               k < cell_start_[static_cast<std::size_t>(c + 1)]; ++k) {
            const int j = cell_items_[static_cast<std::size_t>(k)];
            if (j <= i) continue;
            const Grain& sj = grains_[static_cast<std::size_t>(j)];
            if (si.clump >= 0 && si.clump == sj.clump) continue;
            const double reach = si.radius + sj.radius + skin_;
            if ((sj.x - si.x).squaredNorm() < reach * reach) nbr_.emplace_back(i, j);
          }
        }
    std::sort(nbr_.begin() + static_cast<std::ptrdiff_t>(first), nbr_.end());
  }
}

}  // namespace ece::granular

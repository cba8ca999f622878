// ece/workspace/detail/sphere_index.hpp — "which stored sphere contains p" in O(1) per level.
// Internal to the wavefront; not part of the public interface.
//
// Spheres are bucketed by radius into levels k with r < h·2^(k+1) and hashed by centre into
// cells of that size, so a sphere containing p has its centre in one of the 27 cells around p
// at its level. A single grid would need either huge cells (many candidates) or insert big
// spheres into thousands of cells.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "ece/geometry/shapes.hpp"

namespace ece::workspace::detail {

class SphereIndex {
 public:
  explicit SphereIndex(double base_cell) : h_(base_cell > 0 ? base_cell : 1e-3) {}

  void insert(int id, const geometry::Vec3& c, double r) {
    const int k = level(r);
    if (k >= static_cast<int>(levels_.size())) levels_.resize(k + 1);
    const double cell = cellSize(k);
    levels_[k][key(cell, c, 0, 0, 0)].push_back(id);
    centres_.resize(std::max<std::size_t>(centres_.size(), id + 1));
    radii_.resize(centres_.size());
    centres_[id] = c;
    radii_[id] = r;
  }

  /// True when some stored sphere other than `except` holds p strictly inside.
  bool containsStrictly(const geometry::Vec3& p, int except) const {
    for (int k = 0; k < static_cast<int>(levels_.size()); ++k) {
      const auto& grid = levels_[k];
      if (grid.empty()) continue;
      const double cell = cellSize(k);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = grid.find(key(cell, p, dx, dy, dz));
            if (it == grid.end()) continue;
            for (int id : it->second)
              if (id != except && (p - centres_[id]).squaredNorm() < radii_[id] * radii_[id])
                return true;
          }
    }
    return false;
  }

 private:
  int level(double r) const {
    if (!(r >= h_)) return 0;
    return static_cast<int>(std::floor(std::log2(r / h_)));
  }
  double cellSize(int k) const { return h_ * std::ldexp(1.0, k + 1); }
  static std::uint64_t key(double cell, const geometry::Vec3& p, int dx, int dy, int dz) {
    auto c = [&](double x, int d) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / cell)) + d +
                                        (std::int64_t{1} << 20)) &
             0x1fffff;
    };
    return (c(p.x(), dx) << 42) | (c(p.y(), dy) << 21) | c(p.z(), dz);
  }

  double h_;
  std::vector<std::unordered_map<std::uint64_t, std::vector<int>>> levels_;
  std::vector<geometry::Vec3> centres_;
  std::vector<double> radii_;
};

}  // namespace ece::workspace::detail

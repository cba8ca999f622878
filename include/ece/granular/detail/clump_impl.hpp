// ece/granular/detail/clump_impl.hpp — a clump's union mass properties and principal frame.
// Included by clump.hpp when header-only; compiled once in ece::core otherwise.
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/clump.hpp"

namespace ece::granular {

ECE_INLINE void validate(const ClumpShape& s) {
  if (s.centers.empty() || s.centers.size() != s.radii.size())
    throw std::invalid_argument("ClumpShape: " + std::to_string(s.centers.size()) + " centres, " +
                                std::to_string(s.radii.size()) + " radii");
  for (std::size_t i = 0; i < s.radii.size(); ++i)
    if (!(s.radii[i] > 0 && std::isfinite(s.radii[i]) && s.centers[i].allFinite()))
      throw std::invalid_argument("ClumpShape: ball " + std::to_string(i) + " radius " +
                                  std::to_string(s.radii[i]));
}

ECE_INLINE MassProperties unionMassProperties(const ClumpShape& s, int resolution) {
  validate(s);
  if (resolution < 2 || resolution > 20000)
    throw std::invalid_argument("unionMassProperties: resolution " + std::to_string(resolution));
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (std::size_t i = 0; i < s.radii.size(); ++i) {
    lo = lo.cwiseMin(s.centers[i] - Vec3::Constant(s.radii[i]));
    hi = hi.cwiseMax(s.centers[i] + Vec3::Constant(s.radii[i]));
  }
  const double hy = (hi.y() - lo.y()) / resolution, hz = (hi.z() - lo.z()) / resolution;
  double m0 = 0, mx = 0, my = 0, mz = 0, mxx = 0, myy = 0, mzz = 0, mxy = 0, mxz = 0, myz = 0;
  std::vector<std::pair<double, double>> seg;
  for (int kz = 0; kz < resolution; ++kz) {
    const double z = lo.z() + (kz + 0.5) * hz;
    for (int ky = 0; ky < resolution; ++ky) {
      const double y = lo.y() + (ky + 0.5) * hy;
      seg.clear();
      for (std::size_t i = 0; i < s.radii.size(); ++i) {
        const double dy = y - s.centers[i].y(), dz = z - s.centers[i].z();
        const double q = s.radii[i] * s.radii[i] - dy * dy - dz * dz;
        if (q <= 0) continue;
        const double c = std::sqrt(q);
        seg.emplace_back(s.centers[i].x() - c, s.centers[i].x() + c);
      }
      if (seg.empty()) continue;
      std::sort(seg.begin(), seg.end());
      double len = 0, sx = 0, sxx = 0;
      double a = seg[0].first, b = seg[0].second;
      auto flush = [&] {
        len += b - a;
        sx += 0.5 * (b * b - a * a);
        sxx += (b * b * b - a * a * a) / 3.0;
      };
      for (std::size_t k = 1; k < seg.size(); ++k) {
        if (seg[k].first > b) {
          flush();
          a = seg[k].first;
          b = seg[k].second;
        } else {
          b = std::max(b, seg[k].second);
        }
      }
      flush();
      const double w = hy * hz;
      m0 += w * len;
      mx += w * sx;
      my += w * y * len;
      mz += w * z * len;
      mxx += w * sxx;
      // the midpoint rule of y^2 over a cell misses h^2/12 of it
      myy += w * (y * y + hy * hy / 12.0) * len;
      mzz += w * (z * z + hz * hz / 12.0) * len;
      mxy += w * y * sx;
      mxz += w * z * sx;
      myz += w * y * z * len;
    }
  }
  MassProperties p;
  p.volume = m0;
  p.center = Vec3(mx, my, mz) / m0;
  const Vec3& c = p.center;
  Mat3 second;  // integral of r r^T about the centre
  second << mxx - m0 * c.x() * c.x(), mxy - m0 * c.x() * c.y(), mxz - m0 * c.x() * c.z(), 0,
      myy - m0 * c.y() * c.y(), myz - m0 * c.y() * c.z(), 0, 0, mzz - m0 * c.z() * c.z();
  second(1, 0) = second(0, 1);
  second(2, 0) = second(0, 2);
  second(2, 1) = second(1, 2);
  p.inertia = second.trace() * Mat3::Identity() - second;
  return p;
}

ECE_INLINE ClumpModel makeClump(const ClumpShape& s, double mass, std::string name,
                                int resolution) {
  if (!(mass > 0 && std::isfinite(mass)))
    throw std::invalid_argument("makeClump: mass = " + std::to_string(mass));
  const MassProperties p = unionMassProperties(s, resolution);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(p.inertia);
  ClumpModel m;
  m.name = std::move(name);
  m.mass = mass;
  m.volume = p.volume;
  m.center = p.center;
  m.axes = eig.eigenvectors();
  if (m.axes.determinant() < 0) m.axes.col(2) = -m.axes.col(2);  // keep it a rotation
  m.inertia = eig.eigenvalues() * (mass / p.volume);
  m.radii = s.radii;
  for (const Vec3& c : s.centers) m.offsets.push_back(m.axes.transpose() * (c - p.center));
  return m;
}

}  // namespace ece::granular

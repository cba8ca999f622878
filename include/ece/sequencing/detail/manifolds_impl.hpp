// ece/sequencing/detail/manifolds_impl.hpp — bodies of manifolds.hpp (compiled once for
// ece::core by src/core/sequencing.cpp, or inline when header-only).
#pragma once

#include <algorithm>
#include <cmath>

#include "ece/sequencing/manifolds.hpp"

namespace ece::sequencing {

namespace detail {

/// Joins the exposed cells of an nu × nv grid into 4-neighbour regions; label per cell (-1: not
/// exposed), labels counted in row-major order of their first cell.
inline int labelRegions(const std::vector<char>& exposed, int nu, int nv, std::vector<int>& label) {
  label.assign(exposed.size(), -1);
  int count = 0;
  std::vector<int> stack;
  for (int start = 0; start < nu * nv; ++start) {
    if (!exposed[start] || label[start] >= 0) continue;
    label[start] = count;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int i = c / nv, j = c % nv;
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[0] >= nu || n[1] < 0 || n[1] >= nv) continue;
        const int k = n[0] * nv + n[1];
        if (exposed[k] && label[k] < 0) {
          label[k] = count;
          stack.push_back(k);
        }
      }
    }
    ++count;
  }
  return count;
}

}  // namespace detail

ECE_INLINE std::vector<FaceRegion> exposedRegions(const scene::Scene& scene,
                                                  const ManifoldSettings& s) {
  constexpr double kPush = 1e-4;  // as scene/surfaces.hpp: a sample just outside its own face
  std::vector<FaceRegion> out;
  const auto surfaces = scene.surfaces();
  std::vector<geometry::Vec3> points;
  std::vector<char> exposed;
  std::vector<int> label;
  for (int si = 0; si < static_cast<int>(surfaces.size()); ++si) {
    const scene::Surface& f = surfaces[static_cast<std::size_t>(si)];
    if (f.polygon.size() != 4) continue;
    geometry::Vec3 base = f.polygon[0], u = f.polygon[1] - f.polygon[0],
                   v = f.polygon[3] - f.polygon[0];
    int nu = 1, nv = 1;
    if (s.planar) {
      // The robot's plane cuts the face in one segment: sample that line only.
      if (std::abs(u.z()) > std::abs(v.z())) std::swap(u, v);
      if (std::abs(v.z()) < 1e-12) continue;  // a face parallel to the plane
      const double t = (s.planar_height - base.z()) / v.z();
      if (t < 0.0 || t > 1.0) continue;
      base += t * v;
      v.setZero();
      nu = std::clamp(static_cast<int>(std::ceil(u.norm() / s.spacing)), 1, 10 * s.max_samples);
    } else {
      nu = std::clamp(static_cast<int>(std::ceil(u.norm() / s.spacing)), 1, s.max_samples);
      nv = std::clamp(static_cast<int>(std::ceil(v.norm() / s.spacing)), 1, s.max_samples);
    }
    points.resize(static_cast<std::size_t>(nu * nv));
    exposed.assign(points.size(), 0);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const std::size_t k = static_cast<std::size_t>(i * nv + j);
        points[k] = base + (i + 0.5) / nu * u + (s.planar ? 0.0 : (j + 0.5) / nv) * v;
        exposed[k] = !scene.insideOther(points[k] + kPush * f.normal, f.obstacle);
      }
    const int regions = detail::labelRegions(exposed, nu, nv, label);
    for (int r = 0; r < regions; ++r) {
      FaceRegion fr;
      fr.surface = si;
      fr.obstacle = f.obstacle;
      fr.normal = f.normal;
      fr.plane_point = f.point;
      fr.spacing = std::max(u.norm() / nu, v.norm() / nv);
      fr.centroid.setZero();
      for (std::size_t k = 0; k < points.size(); ++k)
        if (label[k] == r) {
          fr.samples.push_back(points[k]);
          fr.centroid += points[k];
        }
      fr.centroid /= static_cast<double>(fr.samples.size());
      out.push_back(std::move(fr));
    }
  }
  return out;
}

ECE_INLINE geometry::Vec3 pointOnBothPlanes(const FaceRegion& a, const FaceRegion& b,
                                            const geometry::Vec3& p) {
  // p + x·n_a + y·n_b on both planes: [1 k; k 1][x; y] = [d_a; d_b], k = n_a·n_b.
  const double k = a.normal.dot(b.normal);
  const double da = a.normal.dot(a.plane_point - p), db = b.normal.dot(b.plane_point - p);
  const double det = 1.0 - k * k;
  const double x = (da - k * db) / det, y = (db - k * da) / det;
  return p + x * a.normal + y * b.normal;
}

ECE_INLINE std::vector<ConcaveEdge> concaveEdges(const std::vector<FaceRegion>& regions,
                                                 const ManifoldSettings& s) {
  std::vector<ConcaveEdge> out;
  const int n = static_cast<int>(regions.size());
  std::vector<const geometry::Vec3*> near_a, near_b;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const FaceRegion &ra = regions[static_cast<std::size_t>(a)],
                       &rb = regions[static_cast<std::size_t>(b)];
      if (std::abs(ra.normal.dot(rb.normal)) > s.parallel_cos) continue;
      // A face sunk into its neighbour (a block 1.6 cm into the floor) has its first exposed
      // sample up to 1.5 grid steps from the neighbour's plane.
      const double tol = 1.5 * std::max(ra.spacing, rb.spacing) + 1e-6;
      // Samples of each region next to the other's plane, on its front side. At a concave edge
      // (a block on the floor) both regions have them; at a convex one (two faces of one box)
      // each region's border samples lie behind the other's plane, half a grid step in.
      near_a.clear();
      near_b.clear();
      for (const auto& p : ra.samples) {
        const double d = rb.normal.dot(p - rb.plane_point);
        if (d > 0.0 && d <= tol) near_a.push_back(&p);
      }
      if (near_a.empty()) continue;
      for (const auto& p : rb.samples) {
        const double d = ra.normal.dot(p - ra.plane_point);
        if (d > 0.0 && d <= tol) near_b.push_back(&p);
      }
      // The matched samples of a: within about a grid step of some sample of b.
      geometry::Vec3 sum = geometry::Vec3::Zero();
      int matched = 0;
      const double reach = 1.5 * (ra.spacing + rb.spacing) + 1e-6;
      for (const auto* pa : near_a)
        for (const auto* pb : near_b)
          if ((*pa - *pb).norm() <= reach) {
            sum += *pa;
            ++matched;
            break;
          }
      if (matched == 0) continue;
      ConcaveEdge e;
      e.a = a;
      e.b = b;
      e.point = pointOnBothPlanes(ra, rb, sum / matched);
      e.direction = ra.normal.cross(rb.normal).normalized();
      out.push_back(e);
    }
  return out;
}

}  // namespace ece::sequencing

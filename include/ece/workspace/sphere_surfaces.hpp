// ece/workspace/sphere_surfaces.hpp — the scene faces near a workspace sphere (the walls of its
// funnels, paper §6.2) and the closest point on a face.
//
// Usage:
//   using namespace ece::workspace;
//   auto near = neighbouringSurfaces(scene, centre, radius, /*epsilon_ec=*/0.05);
//   for (const NeighbourSurface& n : near) use(n.surface, n.normal, n.closest);
//   ece::geometry::Vec3 q = projectOntoSurface(scene.surfaces()[n.surface], sample);  // CEET
//
// Distances are measured to the finite face (its polygon), not to its infinite plane: a long
// wall's plane passes close to spheres that never see the wall.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ece/geometry/shapes.hpp"
#include "ece/scene/scene.hpp"

namespace ece::workspace {

using geometry::Vec3;

/// A scene surface within ε_EC of a sphere's boundary.
struct NeighbourSurface {
  int surface = -1;             ///< index into Scene::surfaces()
  Vec3 normal = Vec3::UnitZ();  ///< the surface's outward unit normal
  Vec3 center = Vec3::Zero();   ///< the surface's centre point (Surface::point)
  Vec3 closest = Vec3::Zero();  ///< closest point of the face to the sphere centre
  double distance = 0.0;        ///< from the sphere centre to `closest`
};

/// Closest point to p on the face polygon of s (on its plane when the polygon is empty).
/// Works for any simple planar polygon, convex or not.
inline Vec3 projectOntoSurface(const scene::Surface& s, const Vec3& p) {
  const Vec3 n = s.normal.normalized();
  const Vec3 origin = s.polygon.empty() ? s.point : s.polygon.front();
  const Vec3 q = p - n.dot(p - origin) * n;  // foot on the plane
  const std::size_t m = s.polygon.size();
  if (m == 0) return q;
  if (m == 1) return s.polygon.front();
  // In-plane frame (u, v) for the even-odd inside test.
  const Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  auto uv = [&](const Vec3& x) { return Eigen::Vector2d(u.dot(x - origin), v.dot(x - origin)); };
  const Eigen::Vector2d qq = uv(q);
  bool inside = false;
  Vec3 best = s.polygon.front();
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
    const Vec3& a = s.polygon[j];
    const Vec3& b = s.polygon[i];
    const Eigen::Vector2d pa = uv(a), pb = uv(b);
    if ((pa.y() > qq.y()) != (pb.y() > qq.y())) {
      const double x = pa.x() + (qq.y() - pa.y()) * (pb.x() - pa.x()) / (pb.y() - pa.y());
      if (qq.x() < x) inside = !inside;
    }
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp(ab.dot(p - a) / len2, 0.0, 1.0) : 0.0;
    const Vec3 c = a + t * ab;
    const double d2 = (p - c).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return m >= 3 && inside ? q : best;
}

/// Distance from p to the face polygon of s.
inline double distanceToSurface(const scene::Surface& s, const Vec3& p) {
  return (p - projectOntoSurface(s, p)).norm();
}

/// Surfaces whose face lies within radius + epsilon_ec of centre (paper §6.2: the ECs of a
/// sphere). With `max_normal_z` < 1, faces whose |normal.z| exceeds it are skipped (planar
/// problems: the gripper cannot touch the tops of the walls).
inline std::vector<NeighbourSurface> neighbouringSurfaces(const scene::Scene& scene,
                                                          const Vec3& centre, double radius,
                                                          double epsilon_ec,
                                                          double max_normal_z = 1.0) {
  std::vector<NeighbourSurface> out;
  const auto surfaces = scene.surfaces();
  const double reach = radius + epsilon_ec;
  for (int i = 0; i < static_cast<int>(surfaces.size()); ++i) {
    const scene::Surface& s = surfaces[i];
    if (std::abs(s.normal.z()) > max_normal_z + 1e-12) continue;
    const Vec3 c = projectOntoSurface(s, centre);
    const double d = (centre - c).norm();
    if (d <= reach) out.push_back({i, s.normal, s.point, c, d});
  }
  return out;
}

}  // namespace ece::workspace

// ece/scene/surfaces.hpp — environmental-constraint surfaces derived from obstacle geometry.
//
// Usage:
//   std::vector<ece::scene::Surface> s = ece::scene::autoSurfaces(obstacles, /*planar=*/true);
//   ece::scene::Surface f = ece::scene::boxFace(obstacles, 3, "+y");   // one named face
//
// "auto" surfaces (paper §3: every planar face is a candidate EC) are the exposed box faces:
//  * a face is dropped when no sample of it (a grid on the face, pushed 1e-4 outward) lies
//    outside every other obstacle (fully covered, e.g. a block resting on a wall); in a
//    planar scene, when less than 2 cm of its in-plane edge is exposed (slivers at the ends
//    of abutting walls);
//  * a face that faces out of the scene is dropped: in a planar scene, when every exposed
//    sample's ray along the normal (in the plane) escapes past the scene bounds without
//    hitting an obstacle; in a 3-D scene, when the face lies on the scene's bounding box and
//    points out of it (backs and bottoms of walls);
//  * in a planar scene the ±z faces are dropped (the robot moves in the x-y plane);
//  * every half-space gives one surface "<name>/plane" (a 20 m square polygon).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/scene/scene.hpp"

namespace ece::scene {

inline constexpr std::array<const char*, 6> kFaceNames = {"+x", "-x", "+y", "-y", "+z", "-z"};

/// Index 0..5 of a face name ("+x" ...), or -1.
inline int faceIndex(const std::string& face) {
  for (int i = 0; i < 6; ++i)
    if (face == kFaceNames[i]) return i;
  return -1;
}

/// The surface of face `face` (0..5 as in kFaceNames) of box obstacle `index`; corners
/// counter-clockwise about the outward normal.
inline Surface boxFace(const std::vector<Obstacle>& obstacles, int index, int face) {
  const Obstacle& o = obstacles.at(index);
  const auto* box = std::get_if<geometry::Box>(&o.shape);
  if (!box) throw std::invalid_argument("boxFace: obstacle '" + o.name + "' is not a box");
  const int a = face / 2, b = (a + 1) % 3, c = (a + 2) % 3;
  const double s = face % 2 == 0 ? 1.0 : -1.0;
  const geometry::Vec3& h = box->half_extents;
  Surface f;
  f.name = o.name + "/" + kFaceNames[face];
  f.obstacle = index;
  f.normal = o.pose.linear().col(a) * s;
  geometry::Vec3 centre = geometry::Vec3::Zero();
  centre[a] = s * h[a];
  f.point = o.pose * centre;
  // (-,-), (+,-), (+,+), (-,+) in (b, c) is counter-clockwise about +a; reversed for -a.
  const double sb[4] = {-1, 1, 1, -1}, sc[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    const int kk = s > 0 ? k : 3 - k;
    geometry::Vec3 p = centre;
    p[b] = sb[kk] * h[b];
    p[c] = sc[kk] * h[c];
    f.polygon.push_back(o.pose * p);
  }
  return f;
}

/// The plane of half-space obstacle `index` as a surface (a 20 m square around the point of
/// the plane nearest the obstacle frame's origin).
inline Surface halfSpacePlane(const std::vector<Obstacle>& obstacles, int index) {
  const Obstacle& o = obstacles.at(index);
  const auto* h = std::get_if<geometry::HalfSpace>(&o.shape);
  if (!h)
    throw std::invalid_argument("halfSpacePlane: obstacle '" + o.name + "' is not a halfspace");
  Surface f;
  f.name = o.name + "/plane";
  f.obstacle = index;
  f.normal = (o.pose.linear() * h->normal).normalized();
  f.point = o.pose * (h->normal * h->offset);
  const geometry::Vec3 t1 = f.normal.unitOrthogonal(), t2 = f.normal.cross(t1);
  const double sb[4] = {-1, 1, 1, -1}, sc[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) f.polygon.push_back(f.point + 10.0 * (sb[k] * t1 + sc[k] * t2));
  return f;
}

namespace detail {

/// Distance from p to the nearest obstacle other than `self`, through the scene's BVH (a scan
/// of every obstacle per sample made "auto" surfaces quadratic: 56 s for 1 000 boxes).
inline double othersDistance(const Scene& index, int self, const geometry::Vec3& p) {
  return index.clearance(p, self);
}

/// Sphere-traces a ray; true when it leaves `bounds` without touching an obstacle.
inline bool rayEscapes(const Scene& index, int self, const geometry::Aabb& bounds, geometry::Vec3 p,
                       const geometry::Vec3& dir) {
  for (int it = 0; it < 10000; ++it) {
    if ((p.array() < bounds.min.array()).any() || (p.array() > bounds.max.array()).any())
      return true;
    const double d = othersDistance(index, self, p);
    if (d < 1e-6) return false;
    p += std::max(d, 1e-4) * dir;
  }
  return false;
}

}  // namespace detail

/// The exposed faces of every box and the plane of every half-space (rules at the top).
inline std::vector<Surface> autoSurfaces(const std::vector<Obstacle>& obstacles, bool planar) {
  constexpr int kSamples = 20;
  constexpr double kPush = 1e-4;
  constexpr double kMinExposed = 0.02;           // m of exposed edge in a planar scene
  const Scene index("surfaces", obstacles, {});  // the broad phase for the distance queries
  const geometry::Aabb& bounds = index.bounds();
  std::vector<Surface> out;
  for (int i = 0; i < static_cast<int>(obstacles.size()); ++i) {
    if (std::holds_alternative<geometry::HalfSpace>(obstacles[i].shape)) {
      out.push_back(halfSpacePlane(obstacles, i));
      continue;
    }
    if (!std::holds_alternative<geometry::Box>(obstacles[i].shape)) continue;
    for (int face = 0; face < 6; ++face) {
      Surface f = boxFace(obstacles, i, face);
      if (planar && std::abs(f.normal.z()) > 0.5) continue;
      const geometry::Vec3 u = f.polygon[1] - f.polygon[0], v = f.polygon[3] - f.polygon[0];
      bool exposed = false, inward = false;
      if (planar) {
        // A planar scene is a slice: sample the in-plane edge at mid height, every <= 5 mm,
        // and ignore slivers shorter than kMinExposed (ends of abutting walls).
        const bool u_in_plane = std::abs(u.z()) < std::abs(v.z());
        const geometry::Vec3 e = u_in_plane ? u : v;
        const geometry::Vec3 base = f.polygon[0] + 0.5 * (u_in_plane ? v : u) + kPush * f.normal;
        const int n = std::max(kSamples, static_cast<int>(std::ceil(e.norm() / 0.005)));
        geometry::Vec3 dir = f.normal;
        dir.z() = 0;
        dir.normalize();
        int free_samples = 0;
        for (int a = 0; a < n; ++a) {
          const geometry::Vec3 p = base + (a + 0.5) / n * e;
          if (detail::othersDistance(index, i, p) < 0) continue;
          ++free_samples;
          inward = inward || !detail::rayEscapes(index, i, bounds, p, dir);
        }
        exposed = free_samples * e.norm() / n >= kMinExposed;
      } else {
        for (int a = 0; a < kSamples && !exposed; ++a)
          for (int b = 0; b < kSamples && !exposed; ++b) {
            const geometry::Vec3 p = f.polygon[0] + (a + 0.5) / kSamples * u +
                                     (b + 0.5) / kSamples * v + kPush * f.normal;
            exposed = detail::othersDistance(index, i, p) >= 0;
          }
      }
      if (!exposed) continue;
      if (planar && !inward) continue;
      if (!planar) {
        int axis = 0;
        const double m = f.normal.cwiseAbs().maxCoeff(&axis);
        const bool on_bounds =
            m > 1 - 1e-9 && (f.normal[axis] > 0 ? f.point[axis] >= bounds.max[axis] - 1e-9
                                                : f.point[axis] <= bounds.min[axis] + 1e-9);
        if (on_bounds) continue;
      }
      out.push_back(std::move(f));
    }
  }
  return out;
}

}  // namespace ece::scene

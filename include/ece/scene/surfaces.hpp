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
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/scene/scene.hpp"

namespace ece::scene {

namespace detail {
/// obstacles[index], or std::out_of_range (std::span has no at()).
inline const Obstacle& obstacleAt(std::span<const Obstacle> obstacles, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= obstacles.size())
    throw std::out_of_range("obstacle index " + std::to_string(index) + " of " +
                            std::to_string(obstacles.size()));
  return obstacles[index];
}
}  // namespace detail

inline constexpr std::array<const char*, 6> kFaceNames = {"+x", "-x", "+y", "-y", "+z", "-z"};

/// Index 0..5 of a face name ("+x" ...), or -1.
inline int faceIndex(const std::string& face) {
  for (int i = 0; i < 6; ++i)
    if (face == kFaceNames[i]) return i;
  return -1;
}

/// The surface of face `face` (0..5 as in kFaceNames) of box obstacle `index`; corners
/// counter-clockwise about the outward normal.
inline Surface boxFace(std::span<const Obstacle> obstacles, int index, int face) {
  const Obstacle& o = detail::obstacleAt(obstacles, index);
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
inline Surface halfSpacePlane(std::span<const Obstacle> obstacles, int index) {
  const Obstacle& o = detail::obstacleAt(obstacles, index);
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

/// Sphere-traces a ray; true when it leaves `bounds` without touching an obstacle. The
/// definition of "escapes"; rayEscapes below gives the same answer faster.
inline bool rayEscapesByTracing(const Scene& index, int self, const geometry::Aabb& bounds,
                                geometry::Vec3 p, const geometry::Vec3& dir) {
  for (int it = 0; it < 10000; ++it) {
    if ((p.array() < bounds.min.array()).any() || (p.array() > bounds.max.array()).any())
      return true;
    const double d = index.clearance(p, self);
    if (d < 1e-6) return false;
    p += std::max(d, 1e-4) * dir;
  }
  return false;
}

/// rayEscapesByTracing, answered by one ray cast when that proves the trace's outcome. The
/// trace's points stay within ~1e-10 of the ray (rounding over <= 1e4 steps).
///  * "false": from before a stretch [a, a + 2e-4] of the ray inside a box, a step is at most
///    d <= (distance to that box) or 1e-4, so the trace lands in the stretch, where d < 0,
///    unless it stops sooner: "false" either way. It cannot leave `bounds` first when the ray
///    up to a + 2e-4 is 1e-6 inside them (a box's coordinates are linear along the ray).
///  * "true": when every obstacle is r >= 1e-5 from the ray up to its exit from `bounds` at T,
///    each d >= r > 1e-6 and each step >= r, so the trace leaves within T / r + 1 steps, fewer
///    than its 10 000 when r >= T / 9000.
inline bool rayEscapes(const Scene& index, int self, const geometry::Aabb& bounds,
                       const geometry::Vec3& p, const geometry::Vec3& dir) {
  constexpr double kChord = 2e-4, kInset = 1e-6;
  const geometry::Vec3 lo = bounds.min.array() + kInset, hi = bounds.max.array() - kInset;
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  if (!(p.array() > lo.array()).all() || !(p.array() < hi.array()).all() ||
      !clipRay(p.data(), dir.data(), lo.data(), hi.data(), t0, t1))
    return rayEscapesByTracing(index, self, bounds, p, dir);
  if (index.rayCrossesBox(p, dir, kChord, t1, self)) return false;
  double s0 = 0.0, exit = std::numeric_limits<double>::infinity();
  clipRay(p.data(), dir.data(), bounds.min.data(), bounds.max.data(), s0, exit);
  const double r = std::max(exit / 9000.0, 1e-5);
  if (index.segmentClear(p, dir, exit + kInset, r, self)) return true;
  return rayEscapesByTracing(index, self, bounds, p, dir);
}

/// Planar rule for one in-plane face f of obstacle i: enough of its edge exposed and some
/// exposed sample's ray hitting an obstacle. Stops sampling once the answer is settled: the
/// exposed length only grows with the count, so "enough and inward" and "never enough" are final.
inline bool planarFaceKept(const Scene& index, int i, const Surface& f,
                           const geometry::Aabb& bounds) {
  constexpr int kSamples = 20;
  constexpr double kPush = 1e-4;
  constexpr double kMinExposed = 0.02;  // m of exposed edge
  const geometry::Vec3 u = f.polygon[1] - f.polygon[0], v = f.polygon[3] - f.polygon[0];
  // A planar scene is a slice: sample the in-plane edge at mid height, every <= 5 mm, and
  // ignore slivers shorter than kMinExposed (ends of abutting walls).
  const bool u_in_plane = std::abs(u.z()) < std::abs(v.z());
  const geometry::Vec3 e = u_in_plane ? u : v;
  const geometry::Vec3 base = f.polygon[0] + 0.5 * (u_in_plane ? v : u) + kPush * f.normal;
  const int n = std::max(kSamples, static_cast<int>(std::ceil(e.norm() / 0.005)));
  auto enough = [&](int samples) { return samples * e.norm() / n >= kMinExposed; };
  geometry::Vec3 dir = f.normal;
  dir.z() = 0;
  dir.normalize();
  int free_samples = 0;
  bool inward = false;
  for (int a = 0; a < n; ++a) {
    if (!enough(free_samples + n - a)) return false;
    const geometry::Vec3 p = base + (a + 0.5) / n * e;
    if (index.insideOther(p, i)) continue;
    ++free_samples;
    inward = inward || !rayEscapes(index, i, bounds, p, dir);
    if (inward && enough(free_samples)) return true;
  }
  return inward && enough(free_samples);
}

/// 3-D rule for one face: some sample of a 20 x 20 grid outside every other obstacle.
inline bool solidFaceExposed(const Scene& index, int i, const Surface& f) {
  constexpr int kSamples = 20;
  constexpr double kPush = 1e-4;
  const geometry::Vec3 u = f.polygon[1] - f.polygon[0], v = f.polygon[3] - f.polygon[0];
  for (int a = 0; a < kSamples; ++a)
    for (int b = 0; b < kSamples; ++b) {
      const geometry::Vec3 p =
          f.polygon[0] + (a + 0.5) / kSamples * u + (b + 0.5) / kSamples * v + kPush * f.normal;
      if (!index.insideOther(p, i)) return true;
    }
  return false;
}

}  // namespace detail

/// The exposed faces of every box and the plane of every half-space of `index` (rules at the
/// top), through its broad phase.
inline std::vector<Surface> autoSurfaces(const Scene& index, bool planar) {
  const std::span<const Obstacle> obstacles = index.obstacles();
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
      if (planar && !detail::planarFaceKept(index, i, f, bounds)) continue;
      if (!planar) {
        if (!detail::solidFaceExposed(index, i, f)) continue;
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

/// The same for a list of obstacles (builds the broad phase for the queries, then drops it).
inline std::vector<Surface> autoSurfaces(const std::vector<Obstacle>& obstacles, bool planar) {
  return autoSurfaces(Scene("surfaces", obstacles, {}), planar);
}

/// `scene` with its "auto" surfaces, found through its own broad phase (built once).
inline Scene withAutoSurfaces(Scene scene, bool planar) {
  std::vector<Surface> surfaces = autoSurfaces(scene, planar);
  return Scene(std::move(scene), std::move(surfaces));
}

}  // namespace ece::scene

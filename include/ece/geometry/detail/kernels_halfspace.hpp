// ece/geometry/detail/kernels_halfspace.hpp — sphere, box, capsule and cylinder against a
// half-space.
//
// The half-space is always shape B. The signed distance of a convex A is the plane distance
// of A's lowest point along the plane normal, so every depth is exact and the normal is the
// half-space's outward normal.
#pragma once

#include "ece/geometry/collision.hpp"
#include "ece/geometry/detail/kernels_round.hpp"
#include "ece/geometry/detail/primitives.hpp"

namespace ece::geometry::detail {

/// World normal n and offset o of the plane {x : n.x = o} bounding the half-space.
inline void worldPlane(const HalfSpace& h, const Pose& X, Vec3& n, double& o) {
  n = X.linear() * h.normal;
  o = h.offset + n.dot(X.translation());
}

/// Fills the result from A's lowest point p and its signed height d above the plane.
inline void planeResult(const Vec3& n, const Vec3& p, double d, DistanceResult& out) {
  out.distance = d;
  out.normal = n;
  out.point_on_a = p;
  out.point_on_b = p - d * n;
}

// ---- sphere - half-space ----
inline double lowest(const Sphere& a, const Pose& Xa, const Vec3& n) {
  return n.dot(Xa.translation()) - a.radius;
}
inline void signedDistance(const Sphere& a, const Pose& Xa, const HalfSpace& b, const Pose& Xb,
                           DistanceResult& out) {
  Vec3 n;
  double o;
  worldPlane(b, Xb, n, o);
  planeResult(n, Xa.translation() - a.radius * n, lowest(a, Xa, n) - o, out);
}

// ---- box - half-space ----
inline double lowest(const Box& a, const Pose& Xa, const Vec3& n) {
  return n.dot(Xa.translation()) - a.half_extents.dot((Xa.linear().transpose() * n).cwiseAbs());
}
inline void signedDistance(const Box& a, const Pose& Xa, const HalfSpace& b, const Pose& Xb,
                           DistanceResult& out) {
  Vec3 n;
  double o;
  worldPlane(b, Xb, n, o);
  const double d = lowest(a, Xa, n) - o;
  const Vec3 p = boxSupportFeature(Xa.translation(), Xa.linear(), a.half_extents, -n);
  // The feature centre is the contact point; its height equals d up to the tie tolerance.
  out.distance = d;
  out.normal = n;
  out.point_on_a = p;
  out.point_on_b = p - (n.dot(p) - o) * n;
}

// ---- capsule - half-space ----
inline double lowest(const Capsule& a, const Pose& Xa, const Vec3& n) {
  return n.dot(Xa.translation()) - a.half_length * std::abs(n.dot(Xa.linear().col(2))) - a.radius;
}
inline void signedDistance(const Capsule& a, const Pose& Xa, const HalfSpace& b, const Pose& Xb,
                           DistanceResult& out) {
  Vec3 n;
  double o;
  worldPlane(b, Xb, n, o);
  const Vec3 z = Xa.linear().col(2);
  const double zn = n.dot(z);
  const Vec3 core = std::abs(zn) < 1e-9
                        ? Vec3(Xa.translation())
                        : Vec3(Xa.translation() - (zn > 0.0 ? a.half_length : -a.half_length) * z);
  planeResult(n, core - a.radius * n, lowest(a, Xa, n) - o, out);
}

// ---- cylinder - half-space ----
inline double lowest(const Cylinder& a, const Pose& Xa, const Vec3& n) {
  const double zn = n.dot(Xa.linear().col(2));
  return n.dot(Xa.translation()) - a.half_length * std::abs(zn) -
         a.radius * std::sqrt(std::max(0.0, 1.0 - zn * zn));
}
inline void signedDistance(const Cylinder& a, const Pose& Xa, const HalfSpace& b, const Pose& Xb,
                           DistanceResult& out) {
  Vec3 n;
  double o;
  worldPlane(b, Xb, n, o);
  const Vec3 z = Xa.linear().col(2);
  const double zn = n.dot(z);
  // The lowest point: on the lower cap's rim below the centre. Within 1e-9 of a tie the
  // feature's centre stands in (the side's middle line, the cap's centre), as for capsules,
  // so a resting cylinder reports the middle of what touches.
  Vec3 p = Xa.translation();
  if (std::abs(zn) >= 1e-9) p -= (zn > 0.0 ? a.half_length : -a.half_length) * z;
  const Vec3 radial = n - zn * z;
  const double rl = radial.norm();
  if (rl >= 1e-9) p -= (a.radius / rl) * radial;
  const double d = lowest(a, Xa, n) - o;
  out.distance = d;
  out.normal = n;
  out.point_on_a = p;
  out.point_on_b = p - (n.dot(p) - o) * n;
}

template <class A>
inline bool overlap(const A& a, const Pose& Xa, const HalfSpace& b, const Pose& Xb, double m) {
  Vec3 n;
  double o;
  worldPlane(b, Xb, n, o);
  return lowest(a, Xa, n) - o <= m;
}

}  // namespace ece::geometry::detail

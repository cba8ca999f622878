// ece/geometry/detail/kernels_round.hpp — kernels for pairs whose shape A is a sphere or
// capsule and whose shape B is a sphere or capsule, plus sphere-box.
//
// Every kernel exists in two flavours: overlap() (boolean with margin, no contact data) and
// signedDistance() (exact signed distance, unit normal out of B toward A, and the two
// witness points: closest points when separated, deepest points when penetrating).
// A sphere and a capsule are a point and a segment swept by a ball, so all of these reduce
// to a point/segment closest-point problem plus the radii; the depth is then exact.
#pragma once

#include "ece/geometry/collision.hpp"
#include "ece/geometry/detail/primitives.hpp"

namespace ece::geometry::detail {

/// Start point and full direction of a capsule's core segment in the world.
inline void capsuleSegment(const Capsule& c, const Pose& X, Vec3& p0, Vec3& d) {
  const Vec3 z = X.linear().col(2);
  p0 = X.translation() - c.half_length * z;
  d = (2.0 * c.half_length) * z;
}

/// Two balls (centres pa, pb, radii ra, rb): the core of every round pair.
inline void ballBall(const Vec3& pa, double ra, const Vec3& pb, double rb, DistanceResult& out) {
  const Vec3 v = pa - pb;
  const double d = v.norm();
  // Coincident centres: every direction is a minimum-translation direction; pick +z.
  out.normal = d > 0.0 ? Vec3(v / d) : Vec3(Vec3::UnitZ());
  out.distance = d - ra - rb;
  out.point_on_a = pa - ra * out.normal;
  out.point_on_b = pb + rb * out.normal;
}

inline bool ballBallOverlap(const Vec3& pa, double ra, const Vec3& pb, double rb, double margin) {
  const double r = ra + rb + margin;
  return r >= 0.0 && (pa - pb).squaredNorm() <= r * r;
}

// ---- sphere - sphere ----
inline bool overlap(const Sphere& a, const Pose& Xa, const Sphere& b, const Pose& Xb, double m) {
  return ballBallOverlap(Xa.translation(), a.radius, Xb.translation(), b.radius, m);
}
inline void signedDistance(const Sphere& a, const Pose& Xa, const Sphere& b, const Pose& Xb,
                           DistanceResult& out) {
  ballBall(Xa.translation(), a.radius, Xb.translation(), b.radius, out);
}

// ---- sphere - capsule ----
inline bool overlap(const Sphere& a, const Pose& Xa, const Capsule& b, const Pose& Xb, double m) {
  Vec3 p0, d;
  capsuleSegment(b, Xb, p0, d);
  const Vec3& c = Xa.translation();
  return ballBallOverlap(c, a.radius, p0 + closestOnSegment(p0, d, c) * d, b.radius, m);
}
inline void signedDistance(const Sphere& a, const Pose& Xa, const Capsule& b, const Pose& Xb,
                           DistanceResult& out) {
  Vec3 p0, d;
  capsuleSegment(b, Xb, p0, d);
  const Vec3& c = Xa.translation();
  ballBall(c, a.radius, p0 + closestOnSegment(p0, d, c) * d, b.radius, out);
  if (out.distance + a.radius + b.radius == 0.0) {
    // Centre on the core segment: move perpendicular to it (the shortest way out of a capsule).
    out.normal = d.squaredNorm() > 0.0 ? anyPerpendicular(d) : Vec3(Vec3::UnitZ());
    out.point_on_a = c - a.radius * out.normal;
    out.point_on_b = c + b.radius * out.normal;
  }
}

// ---- capsule - capsule ----
inline void capsuleCore(const Capsule& a, const Pose& Xa, const Capsule& b, const Pose& Xb,
                        Vec3& ca, Vec3& cb, Vec3& da, Vec3& db) {
  Vec3 pa, pb;
  capsuleSegment(a, Xa, pa, da);
  capsuleSegment(b, Xb, pb, db);
  double s, t;
  closestSegmentSegment(pa, da, pb, db, s, t);
  ca = pa + s * da;
  cb = pb + t * db;
}
inline bool overlap(const Capsule& a, const Pose& Xa, const Capsule& b, const Pose& Xb, double m) {
  Vec3 ca, cb, da, db;
  capsuleCore(a, Xa, b, Xb, ca, cb, da, db);
  return ballBallOverlap(ca, a.radius, cb, b.radius, m);
}
inline void signedDistance(const Capsule& a, const Pose& Xa, const Capsule& b, const Pose& Xb,
                           DistanceResult& out) {
  Vec3 ca, cb, da, db;
  capsuleCore(a, Xa, b, Xb, ca, cb, da, db);
  ballBall(ca, a.radius, cb, b.radius, out);
  if (out.distance + a.radius + b.radius == 0.0) {
    // Crossing cores: the Minkowski difference of two segments is flat, so its normal is the
    // exact separating direction; orient it from B's centre toward A's.
    Vec3 n = da.cross(db);
    const double nn = n.norm();
    if (nn > 1e-12 * std::sqrt(da.squaredNorm() * db.squaredNorm()))
      n /= nn;
    else
      n = da.squaredNorm() > 0.0   ? anyPerpendicular(da)
          : db.squaredNorm() > 0.0 ? anyPerpendicular(db)
                                   : Vec3(Vec3::UnitZ());
    if (n.dot(Xa.translation() - Xb.translation()) < 0.0) n = -n;
    out.normal = n;
    out.point_on_a = ca - a.radius * n;
    out.point_on_b = cb + b.radius * n;
  }
}

// ---- sphere - box ----
inline bool overlap(const Sphere& a, const Pose& Xa, const Box& b, const Pose& Xb, double m) {
  const Vec3 q = Xb.linear().transpose() * (Xa.translation() - Xb.translation());
  const Vec3 e = (q.cwiseAbs() - b.half_extents).cwiseMax(0.0);
  const double r = a.radius + m;
  return r >= 0.0 && e.squaredNorm() <= r * r;
}
inline void signedDistance(const Sphere& a, const Pose& Xa, const Box& b, const Pose& Xb,
                           DistanceResult& out) {
  const Mat3 R = Xb.linear();
  const Vec3 q = R.transpose() * (Xa.translation() - Xb.translation());
  Vec3 on_box, n;
  const double sd = pointBoxSigned(q, b.half_extents, on_box, n);
  out.distance = sd - a.radius;
  out.normal = R * n;
  out.point_on_b = Xb.translation() + R * on_box;
  out.point_on_a = Xa.translation() - a.radius * out.normal;
}

}  // namespace ece::geometry::detail

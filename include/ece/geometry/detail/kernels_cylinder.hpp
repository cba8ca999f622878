// ece/geometry/detail/kernels_cylinder.hpp — the cylinder against every shape.
//
// Closed form (exact up to rounding): sphere-cylinder (point-cylinder distance in the
// cylinder's frame, depth = nearest of side and caps for a centre inside); cylinder-half-space
// is in kernels_halfspace.hpp (the lowest point of a cylinder is on a cap rim).
// Iterative (cylinder-box, cylinder-cylinder, capsule-cylinder): the cores (a capsule without
// its radius) go through GJK (gjk.hpp) and, when the cores overlap, EPA (epa.hpp); the
// capsule's radius is then added, which is exact. Precision, with s = the sum of the two
// cores' extents (half diagonal + half length + radius, about the shapes' size):
//  * booleans decide by a certificate (the exact capsule and axis tests below, then a
//    separating direction, a pair of points within the margin, or a simplex holding the
//    origin; when GJK stalls undecided, EPA's lower bound must prove the separation): never a
//    false separation, and a pair is called touching when it is not only within GJK's
//    1e-12 s or where no bound could separate it (no such pair in the tests' gaps >= 1e-9);
//  * separated distances are a real pair's distance (an upper bound), converged to 1e-12 s,
//    with the normal of the best lower bound;
//  * depths are an upper bound within kEpaTol s = 1e-11 s of the exact depth, and moving A by
//    the depth along the normal separates it exactly (EPA's certificate);
//  * a stalled GJK (rounding next to touching) is first polished by alternating projections
//    (gjk.hpp); if that does not certify it either, within 1e-6 s of touching EPA's bound
//    takes over; the tests hold every nearly touching distance to 1e-8 (docs/collision.md
//    has what was observed).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ece/geometry/collision.hpp"
#include "ece/geometry/detail/epa.hpp"
#include "ece/geometry/detail/gjk.hpp"
#include "ece/geometry/detail/kernels_box.hpp"
#include "ece/geometry/detail/kernels_round.hpp"
#include "ece/geometry/detail/primitives.hpp"

namespace ece::geometry::detail {

// ---- sphere - cylinder ----
/// Signed distance from q (cylinder frame) to a cylinder of radius r and half length h, with
/// the closest boundary point and the outward unit normal there (nearest face when inside).
inline double pointCylinderSigned(const Vec3& q, double r, double h, Vec3& on, Vec3& n) {
  const double rho = std::sqrt(q.x() * q.x() + q.y() * q.y());
  // Radial unit vector; a point on the axis takes +x (every radial way out is as short).
  const double ux = rho > 0.0 ? q.x() / rho : 1.0, uy = rho > 0.0 ? q.y() / rho : 0.0;
  const double dr = rho - r, dz = std::abs(q.z()) - h;
  const double sz = q.z() >= 0.0 ? 1.0 : -1.0;
  if (dr <= 0.0 && dz <= 0.0) {
    if (dr >= dz) {  // the side is nearest
      on = Vec3(r * ux, r * uy, q.z());
      n = Vec3(ux, uy, 0.0);
      return dr;
    }
    on = Vec3(q.x(), q.y(), sz * h);
    n = Vec3(0.0, 0.0, sz);
    return dz;
  }
  const double cr = std::min(rho, r);
  on = Vec3(cr * ux, cr * uy, std::clamp(q.z(), -h, h));
  const Vec3 diff = q - on;
  const double d = diff.norm();
  n = d > 0.0 ? Vec3(diff / d) : Vec3(dr > 0.0 ? Vec3(ux, uy, 0.0) : Vec3(0.0, 0.0, sz));
  return d;
}

inline bool overlap(const Sphere& a, const Pose& Xa, const Cylinder& b, const Pose& Xb, double m) {
  const Vec3 q = Xb.linear().transpose() * (Xa.translation() - Xb.translation());
  const double er = std::max(std::sqrt(q.x() * q.x() + q.y() * q.y()) - b.radius, 0.0);
  const double ez = std::max(std::abs(q.z()) - b.half_length, 0.0);
  const double r = a.radius + m;
  return r >= 0.0 && er * er + ez * ez <= r * r;
}
inline void signedDistance(const Sphere& a, const Pose& Xa, const Cylinder& b, const Pose& Xb,
                           DistanceResult& out) {
  const Mat3& R = Xb.linear();
  const Vec3 q = R.transpose() * (Xa.translation() - Xb.translation());
  Vec3 on, n;
  out.distance = pointCylinderSigned(q, b.radius, b.half_length, on, n) - a.radius;
  out.normal = R * n;
  out.point_on_b = Xb.translation() + R * on;
  out.point_on_a = Xa.translation() - a.radius * out.normal;
}

// ---- cylinder - box, cylinder - cylinder, capsule - cylinder: GJK / EPA on the cores ----
inline double coreTolerance(const ConvexCore& ca, const ConvexCore& cb, double rel) {
  return rel * (ca.extent() + cb.extent());
}

/// When GJK stalls undecided (rounding next to touching: upper - lower > tol), EPA from its
/// simplex gives another lower bound: sd >= -h_D(u) for every u, and the polytope's nearest
/// face converges where GJK's triangle zigzags. Returns -inf when it cannot run.
inline double epaBound(const ConvexCore& ca, const ConvexCore& cb, const GjkResult& g,
                       EpaPolytope& P, EpaResult& e) {
  if (!epa(ca, cb, g.s, coreTolerance(ca, cb, kEpaTol), P, e))
    return -std::numeric_limits<double>::infinity();
  return -e.depth;
}

/// Boolean with margin m: exact up to kGjkTol s (see the file note).
template <class A, class B>
inline bool coreOverlap(const A& a, const Pose& Xa, const B& b, const Pose& Xb, double m) {
  const double R = m + sweepRadius(a) + sweepRadius(b);
  if (R < 0.0) return false;
  const ConvexCore ca = coreOf(a, Xa), cb = coreOf(b, Xb);
  // Bounding balls: most separated pairs end here, before any support point.
  const double reach = ca.extent() + cb.extent() + R;
  if ((ca.c - cb.c).squaredNorm() > reach * reach) return false;
  const double tol = coreTolerance(ca, cb, kGjkTol);
  GjkResult g = gjk(ca, cb, R, R, tol);
  if (g.status != GjkStatus::kConverged || g.upper - g.lower <= tol)
    return g.status != GjkStatus::kSeparated;
  polishByProjection(ca, cb, g, tol);  // may certify either way: a pair within R, or a bound
  if (g.upper <= R) return true;
  if (g.lower > R) return false;
  EpaPolytope P;
  EpaResult e;
  return !(epaBound(ca, cb, g, P, e) > R);  // separated only when certified
}

/// Signed distance: GJK distance of the cores when apart, else EPA depth; then the radii.
template <class A, class B>
inline void coreDistance(const A& a, const Pose& Xa, const B& b, const Pose& Xb,
                         DistanceResult& out) {
  const ConvexCore ca = coreOf(a, Xa), cb = coreOf(b, Xb);
  const double ra = sweepRadius(a), rb = sweepRadius(b);
  const double tol = coreTolerance(ca, cb, kGjkTol);
  GjkResult g = gjk(ca, cb, std::numeric_limits<double>::infinity(), tol, tol);
  EpaPolytope P;
  EpaResult e;
  bool use_epa = g.status == GjkStatus::kOverlap;
  if (use_epa) {
    if (!epa(ca, cb, g.s, coreTolerance(ca, cb, kEpaTol), P, e)) {
      // D is flat (a degenerate shape): the cores touch at most; report contact along z.
      e.u = -Vec3::UnitZ();
      e.depth = 0.0;
      e.pa = g.pa;
      e.pb = g.pb;
    }
  } else if (g.upper - g.lower > tol) {
    polishByProjection(ca, cb, g, tol);
  }
  if (!use_epa && g.upper - g.lower > tol) {
    // GJK stalled undecided (rounding, next to touching or on a zigzag between a face and a
    // rim). EPA's bound -h_D(u) <= sd certifies a better normal when it beats GJK's. Within
    // 1e-6 s of touching (or through it) it is also the distance: there GJK's stalled upper
    // bound was seen 5e-8 off at d = 1e-7, EPA's within 4e-9. Farther out GJK's upper bound
    // (a real pair) is the accurate one.
    const double bound = epaBound(ca, cb, g, P, e);
    if (bound > g.lower) {
      g.normal = -e.u;
      use_epa = bound <= 1e-6 * (ca.extent() + cb.extent());
    }
  }
  if (!use_epa) {
    out.normal = g.normal;
    out.distance = g.upper - ra - rb;
    out.point_on_a = g.pa - ra * out.normal;
    out.point_on_b = g.pb + rb * out.normal;
    return;
  }
  out.normal = -e.u;
  out.distance = -(e.depth + ra + rb);
  out.point_on_a = e.pa - ra * out.normal;
  out.point_on_b = e.pb + rb * out.normal;
}

// Exact shortcuts for the booleans: a cylinder holds the capsule of radius min(r, h) on its
// axis (inner) and lies in the capsule of radius r over its whole axis (outer), and the
// capsule kernels are exact. Inner overlapping certifies overlap, outer apart certifies
// separation; GJK only decides the pairs between the two (the bench's mix: about a third).
inline Capsule innerCapsule(const Cylinder& c) {
  const double rho = std::min(c.radius, c.half_length);
  return Capsule{rho, c.half_length - rho};
}
inline Capsule outerCapsule(const Cylinder& c) {
  return Capsule{c.radius, c.half_length};
}

/// Radius of the ball about the centre that holds the cylinder (sqrt, not std::hypot: hypot's
/// overflow care costs more than the whole bounding test).
inline double ballRadius(const Cylinder& c) {
  return std::sqrt(c.radius * c.radius + c.half_length * c.half_length);
}

/// Half extent of a cylinder (axis z, unit) along unit n: its support about the centre.
inline double cylinderReach(const Cylinder& c, const Vec3& z, const Vec3& n) {
  const double zn = z.dot(n);
  return c.half_length * std::abs(zn) + c.radius * std::sqrt(std::max(0.0, 1.0 - zn * zn));
}

// ---- cylinder - box ----
// Every test below is a certificate, so their order changes only the cost: cheapest first
// (bounding balls, then SAT on the box's faces and the cylinder's axis, a few ns), then the
// inner capsule (about 20 ns, most hits), then the outer capsule (an exact segment-box
// distance, about 70 ns). On the bench's mix this order takes 114 ns a query against 181 ns
// with the outer capsule first, with the same answers.
inline bool overlap(const Cylinder& a, const Pose& Xa, const Box& b, const Pose& Xb, double m) {
  const Vec3 d = Xa.translation() - Xb.translation();
  const double reach = ballRadius(a) + b.half_extents.norm() + m;
  if (d.squaredNorm() > reach * reach) return false;
  const Mat3& Rb = Xb.linear();
  const Vec3 t = Rb.transpose() * d;
  const Vec3 z = Rb.transpose() * Xa.linear().col(2);  // box frame
  const Vec3& h = b.half_extents;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > h[i] + cylinderReach(a, z, Vec3::Unit(i)) + m) return false;
  if (std::abs(t.dot(z)) > a.half_length + h.dot(z.cwiseAbs()) + m) return false;
  if (overlap(innerCapsule(a), Xa, b, Xb, m)) return true;
  if (!overlap(outerCapsule(a), Xa, b, Xb, m)) return false;
  return coreOverlap(a, Xa, b, Xb, m);
}
inline void signedDistance(const Cylinder& a, const Pose& Xa, const Box& b, const Pose& Xb,
                           DistanceResult& out) {
  coreDistance(a, Xa, b, Xb, out);
}

// ---- cylinder - cylinder ----
inline bool overlap(const Cylinder& a, const Pose& Xa, const Cylinder& b, const Pose& Xb,
                    double m) {
  // Bounding balls first: a few ns, and they end most separated pairs before the axes' closest
  // points are computed.
  const double reach = ballRadius(a) + ballRadius(b) + m;
  if ((Xa.translation() - Xb.translation()).squaredNorm() > reach * reach) return false;
  Vec3 ca, cb, da, db;  // closest points of the two axes
  capsuleCore(outerCapsule(a), Xa, outerCapsule(b), Xb, ca, cb, da, db);
  if (!ballBallOverlap(ca, a.radius, cb, b.radius, m)) return false;  // outer capsules apart
  // Caps: the capsules round them off, the axes separate them exactly (SAT on A's, B's axis).
  const Vec3 t = Xa.translation() - Xb.translation();
  const Vec3 za = Xa.linear().col(2), zb = Xb.linear().col(2);
  for (const Vec3* n : {&za, &zb})
    if (std::abs(t.dot(*n)) > cylinderReach(a, za, *n) + cylinderReach(b, zb, *n) + m) return false;
  if (overlap(innerCapsule(a), Xa, innerCapsule(b), Xb, m)) return true;
  // Either axis's closest point inside the other cylinder: overlapping.
  auto inside = [m](const Cylinder& c, const Pose& X, const Vec3& p) {
    const Vec3 q = X.linear().transpose() * (p - X.translation());
    const double er = std::max(std::sqrt(q.x() * q.x() + q.y() * q.y()) - c.radius, 0.0);
    const double ez = std::max(std::abs(q.z()) - c.half_length, 0.0);
    return er * er + ez * ez <= m * m;
  };
  if (inside(b, Xb, ca) || inside(a, Xa, cb)) return true;
  return coreOverlap(a, Xa, b, Xb, m);
}
inline void signedDistance(const Cylinder& a, const Pose& Xa, const Cylinder& b, const Pose& Xb,
                           DistanceResult& out) {
  coreDistance(a, Xa, b, Xb, out);
}

// ---- capsule - cylinder ----
inline bool overlap(const Capsule& a, const Pose& Xa, const Cylinder& b, const Pose& Xb, double m) {
  if (!overlap(a, Xa, outerCapsule(b), Xb, m)) return false;
  if (overlap(a, Xa, innerCapsule(b), Xb, m)) return true;
  return coreOverlap(a, Xa, b, Xb, m);
}
inline void signedDistance(const Capsule& a, const Pose& Xa, const Cylinder& b, const Pose& Xb,
                           DistanceResult& out) {
  coreDistance(a, Xa, b, Xb, out);
}

/// Contact agrees with overlap() by construction: the same test decides, then the distance.
template <class A, class B>
inline bool coreContact(const A& a, const Pose& Xa, const B& b, const Pose& Xb, double m,
                        DistanceResult& out) {
  if (!overlap(a, Xa, b, Xb, m)) return false;
  coreDistance(a, Xa, b, Xb, out);
  return true;
}
inline bool contact(const Cylinder& a, const Pose& Xa, const Box& b, const Pose& Xb, double m,
                    DistanceResult& out) {
  return coreContact(a, Xa, b, Xb, m, out);
}
inline bool contact(const Cylinder& a, const Pose& Xa, const Cylinder& b, const Pose& Xb, double m,
                    DistanceResult& out) {
  return coreContact(a, Xa, b, Xb, m, out);
}
inline bool contact(const Capsule& a, const Pose& Xa, const Cylinder& b, const Pose& Xb, double m,
                    DistanceResult& out) {
  return coreContact(a, Xa, b, Xb, m, out);
}

}  // namespace ece::geometry::detail

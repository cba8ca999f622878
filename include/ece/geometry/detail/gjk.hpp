// ece/geometry/detail/gjk.hpp — GJK on the Minkowski difference D = A - B of two convex cores.
//
// Why GJK for the cylinder pairs: a cylinder's side and cap rims are curved, so no finite set
// of separating axes decides overlap (SAT can prove separation, never contact). GJK carries
// both certificates at every step:
//  * upper = |v|, v = a - b for two points a in A, b in B (a real distance: upper >= d);
//  * lower = v . w / |v| with w = s_D(-v), the separation along v (a real bound: lower <= d).
// A boolean stops as soon as one bound decides (lower > R: apart; upper <= R or a simplex
// holding the origin: overlapping), so it never reports a false separation; when neither has
// decided after convergence (upper - lower <= tol) the pair is within tol of touching and
// counts as touching. The closest-point sub-problem on the simplex follows the Voronoi-region
// tests of Ericson, "Real-Time Collision Detection" (2005), §5.1.5-5.1.6.
#pragma once

#include <cmath>
#include <limits>

#include "ece/geometry/detail/support.hpp"

namespace ece::geometry::detail {

/// Relative tolerance of GJK: distances are exact to kGjkTol x (extent of A + extent of B).
inline constexpr double kGjkTol = 1e-12;
inline constexpr int kGjkMaxIterations = 128;

struct SupportPoint {
  Vec3 w, a, b;  ///< w = a - b, a in A, b in B
};

/// A simplex of D with the barycentric weights of its point closest to the origin.
struct Simplex {
  SupportPoint p[4];
  double lambda[4] = {1.0, 0.0, 0.0, 0.0};
  int n = 0;
};

inline SupportPoint supportOfDifference(const ConvexCore& A, const ConvexCore& B, const Vec3& d) {
  SupportPoint q;
  q.a = A.support(d);
  q.b = B.support(-d);
  q.w = q.a - q.b;
  return q;
}

/// Closest point of segment [p, q] to the origin, as a 1- or 2-point simplex.
inline void closestOnSegment(const SupportPoint& p, const SupportPoint& q, Simplex& out, Vec3& v) {
  const Vec3 ab = q.w - p.w;
  const double t = -p.w.dot(ab), dd = ab.squaredNorm();
  if (t <= 0.0 || dd <= 0.0) {
    out.n = 1;
    out.p[0] = p;
    out.lambda[0] = 1.0;
    v = p.w;
  } else if (t >= dd) {
    out.n = 1;
    out.p[0] = q;
    out.lambda[0] = 1.0;
    v = q.w;
  } else {
    const double u = t / dd;
    out.n = 2;
    out.p[0] = p;
    out.p[1] = q;
    out.lambda[0] = 1.0 - u;
    out.lambda[1] = u;
    // ab x (p x ab) / |ab|^2 rather than p + u ab: the same point, without the cancellation
    // that leaves a tiny |v| (nearly touching shapes) with a noisy direction.
    v = ab.cross(p.w.cross(ab)) / dd;
  }
}

/// Closest point of triangle (a, b, c) to the origin (Voronoi regions, Ericson §5.1.5).
inline void closestOnTriangle(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c,
                              Simplex& out, Vec3& v) {
  const Vec3 ab = b.w - a.w, ac = c.w - a.w;
  const double d1 = -ab.dot(a.w), d2 = -ac.dot(a.w);
  if (d1 <= 0.0 && d2 <= 0.0) return closestOnSegment(a, a, out, v);
  const double d3 = -ab.dot(b.w), d4 = -ac.dot(b.w);
  if (d3 >= 0.0 && d4 <= d3) return closestOnSegment(b, b, out, v);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return closestOnSegment(a, b, out, v);
  const double d5 = -ab.dot(c.w), d6 = -ac.dot(c.w);
  if (d6 >= 0.0 && d5 <= d6) return closestOnSegment(c, c, out, v);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return closestOnSegment(a, c, out, v);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return closestOnSegment(b, c, out, v);
  const double sum = va + vb + vc;  // = |ab x ac|^2: tiny for a sliver
  if (!(sum > 1e-24 * ab.squaredNorm() * ac.squaredNorm())) {
    // Collinear: the closest point is on one of the edges.
    Simplex s;
    Vec3 w;
    closestOnSegment(a, b, out, v);
    for (const auto& [p, q] : {std::pair{&a, &c}, std::pair{&b, &c}}) {
      closestOnSegment(*p, *q, s, w);
      if (w.squaredNorm() < v.squaredNorm()) {
        out = s;
        v = w;
      }
    }
    return;
  }
  double s = vb / sum, t = vc / sum;
  // The projection of the origin on the plane, from the plane's normal: a - (barycentric
  // sum) loses the direction of a tiny v to cancellation, the normal does not.
  const Vec3 m = ab.cross(ac);
  v = (m.dot(a.w) / m.squaredNorm()) * m;
  // One step of refinement makes the weights reproduce v: on a sliver (GJK stalling next to
  // a curved contact) they missed it by up to 1e-6, and the witness pair with them.
  const Vec3 res = v - (a.w + s * ab + t * ac);
  const double g11 = ab.squaredNorm(), g12 = ab.dot(ac), g22 = ac.squaredNorm();
  const double r1 = ab.dot(res), r2 = ac.dot(res), det = g11 * g22 - g12 * g12;
  if (det > 0.0) {
    s += (g22 * r1 - g12 * r2) / det;
    t += (g11 * r2 - g12 * r1) / det;
  }
  out.n = 3;
  out.p[0] = a;
  out.p[1] = b;
  out.p[2] = c;
  out.lambda[0] = 1.0 - s - t;
  out.lambda[1] = s;
  out.lambda[2] = t;
}

/// Closest point of the simplex's hull to the origin; reduces the simplex to the supporting
/// vertices. Returns true when a non-degenerate tetrahedron holds the origin (v = 0).
inline bool reduceSimplex(Simplex& s, Vec3& v) {
  if (s.n == 1) {
    s.lambda[0] = 1.0;
    v = s.p[0].w;
    return false;
  }
  if (s.n == 2) {
    const SupportPoint p = s.p[0], q = s.p[1];
    closestOnSegment(p, q, s, v);
    return false;
  }
  if (s.n == 3) {
    const SupportPoint a = s.p[0], b = s.p[1], c = s.p[2];
    closestOnTriangle(a, b, c, s, v);
    return false;
  }
  const Vec3 &a = s.p[0].w, &b = s.p[1].w, &c = s.p[2].w, &d = s.p[3].w;
  const double vol = (b - a).cross(c - a).dot(d - a);
  const bool flat = !(std::abs(vol) > 1e-12 * (b - a).norm() * (c - a).norm() * (d - a).norm());
  static constexpr int kFace[4][4] = {{0, 1, 2, 3}, {0, 3, 1, 2}, {0, 2, 3, 1}, {1, 3, 2, 0}};
  bool any = false;
  double best = std::numeric_limits<double>::infinity();
  Simplex out;
  for (const auto& f : kFace) {
    const Vec3 &p = s.p[f[0]].w, &q = s.p[f[1]].w, &r = s.p[f[2]].w, &o = s.p[f[3]].w;
    const Vec3 nrm = (q - p).cross(r - p);
    // The origin is beyond this face when it and the opposite vertex are on opposite sides.
    if (!flat && nrm.dot(p) * nrm.dot(o - p) <= 0.0) continue;
    Simplex t;
    Vec3 w;
    closestOnTriangle(s.p[f[0]], s.p[f[1]], s.p[f[2]], t, w);
    any = true;
    if (w.squaredNorm() < best) {
      best = w.squaredNorm();
      out = t;
      v = w;
    }
  }
  if (!any) {
    v = Vec3::Zero();
    return true;
  }
  s = out;
  return false;
}

enum class GjkStatus { kSeparated, kOverlap, kConverged };

struct GjkResult {
  GjkStatus status = GjkStatus::kConverged;
  Simplex s;
  Vec3 v = Vec3::Zero();  ///< a - b of the closest pair found (0 when the origin is held)
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
  double upper = 0.0, lower = -std::numeric_limits<double>::infinity();
  /// The direction of the best lower bound: out of B toward A, separating by `lower`. Near a
  /// curved contact GJK zigzags, and a pair within 1e-12 of the distance can still point 1e-5
  /// off the normal; this direction certifies the distance to upper - lower instead.
  Vec3 normal = Vec3::UnitZ();
};

inline void gjkWitness(GjkResult& r) {
  r.pa.setZero();
  r.pb.setZero();
  for (int i = 0; i < r.s.n; ++i) {
    r.pa += r.s.lambda[i] * r.s.p[i].a;
    r.pb += r.s.lambda[i] * r.s.p[i].b;
  }
}

/// GJK from the centre difference. Stops with kSeparated once lower > sep, with kOverlap once
/// upper <= touch or the origin is enclosed, else with kConverged when upper - lower <= tol
/// (or after kGjkMaxIterations, or when rounding stops |v| from decreasing).
inline GjkResult gjk(const ConvexCore& A, const ConvexCore& B, double sep, double touch,
                     double tol) {
  GjkResult r;
  r.v = A.c - B.c;
  r.pa = A.c;
  r.pb = B.c;
  for (int it = 0; it < kGjkMaxIterations; ++it) {
    const double vv = r.v.squaredNorm();
    r.upper = std::sqrt(vv);
    if (r.upper <= touch) {
      r.status = GjkStatus::kOverlap;
      return r;
    }
    const SupportPoint q = supportOfDifference(A, B, -r.v);
    const double along = r.v.dot(q.w) / r.upper;  // the separation along v
    if (along > r.lower) {
      r.lower = along;
      r.normal = r.v / r.upper;
    }
    if (r.lower > sep) {
      r.status = GjkStatus::kSeparated;
      return r;
    }
    if (r.upper - r.lower <= tol) break;
    Simplex next = r.s;
    next.p[next.n++] = q;
    Vec3 v;
    if (reduceSimplex(next, v)) {
      r.s = next;
      r.v.setZero();
      r.upper = 0.0;
      r.status = GjkStatus::kOverlap;
      return r;
    }
    // Rounding: no more progress, keep the best pair. (The centre difference that starts the
    // search is no vertex, so the first point is taken even when it is farther.)
    if (r.s.n > 0 && v.squaredNorm() >= vv) break;
    r.s = next;
    r.v = v;
    gjkWitness(r);
  }
  r.status = GjkStatus::kConverged;
  return r;
}

/// Polishes a stalled GJK distance (upper - lower > tol) by alternating projections between
/// the cores (Cheney & Goldstein, "Proximity maps for convex sets", 1959): from GJK's witness
/// on B, project onto A, then back onto B; every pair is real, so |a - b| only improves the
/// upper bound, and the direction a - b yields a lower bound through one support query.
/// Why: next to touching GJK can stall far from the distance (4e-8 off at d = 1e-6, box
/// corner against a cylinder rim) when D's support points near the normal are the far
/// corners of a box face: no new point can lower |v| beyond rounding. The projections meet
/// such a corner-rim pair in a few steps (three, there). Stops when |a - b| no longer drops
/// by tol / 64 or after kProjectionSteps.
inline constexpr int kProjectionSteps = 64;
inline void polishByProjection(const ConvexCore& A, const ConvexCore& B, GjkResult& r, double tol) {
  Vec3 pa = r.pa, pb = r.pb;
  for (int k = 0; k < kProjectionSteps; ++k) {
    const Vec3 qa = A.closestPoint(pb);
    const Vec3 qb = B.closestPoint(qa);
    const double d = (qa - qb).norm();
    if (!(d < r.upper)) break;
    const bool small_step = d > r.upper - tol / 64.0;
    r.upper = d;
    r.pa = pa = qa;
    r.pb = pb = qb;
    if (small_step) break;
  }
  const Vec3 v = r.pa - r.pb;
  const double n = v.norm();
  if (!(n > 0.0)) return;
  const double along = v.dot(supportOfDifference(A, B, -v).w) / n;
  if (along > r.lower) {
    r.lower = along;
    r.normal = v / n;
  }
}

}  // namespace ece::geometry::detail

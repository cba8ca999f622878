// ece/geometry/detail/primitives.hpp — closest-point primitives shared by the kernels.
//
// Point/segment/box building blocks, all exact up to rounding and allocation-free. Boxes are
// handled in their own frame (centre at the origin, axes = coordinate axes) so the callers
// transform once per query.
#pragma once

#include <algorithm>
#include <cmath>

#include "ece/geometry/shapes.hpp"

namespace ece::geometry::detail {

inline double clamp01(double x) {
  return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

/// A unit vector orthogonal to v (v need not be unit; any v != 0).
inline Vec3 anyPerpendicular(const Vec3& v) {
  const Vec3 a = v.cwiseAbs();
  const Vec3 w = (a.x() <= a.y() && a.x() <= a.z()) ? Vec3::UnitX()
                 : (a.y() <= a.z())                 ? Vec3::UnitY()
                                                    : Vec3::UnitZ();
  return v.cross(w).normalized();
}

/// Parameter s in [0,1] of the point of segment p + s d closest to q.
inline double closestOnSegment(const Vec3& p, const Vec3& d, const Vec3& q) {
  const double dd = d.squaredNorm();
  return dd > 0.0 ? clamp01((q - p).dot(d) / dd) : 0.0;
}

/// Closest points p1 + s d1 and p2 + t d2 between two segments (s, t in [0,1]); parallel
/// segments get one valid pair of the family of closest pairs.
inline void closestSegmentSegment(const Vec3& p1, const Vec3& d1, const Vec3& p2, const Vec3& d2,
                                  double& s, double& t) {
  const Vec3 r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a <= 0.0 && e <= 0.0) {
    s = t = 0.0;
    return;
  }
  if (a <= 0.0) {
    s = 0.0;
    t = clamp01(f / e);
    return;
  }
  const double c = d1.dot(r);
  if (e <= 0.0) {
    t = 0.0;
    s = clamp01(-c / a);
    return;
  }
  const double b = d1.dot(d2);
  const double denom = a * e - b * b;
  // Near-parallel: any s works for the infinite lines, so start at 0 and let the clamps fix t.
  s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = clamp01(-c / a);
  } else if (t > 1.0) {
    t = 1.0;
    s = clamp01((b - c) / a);
  }
}

/// Signed distance from q to an origin-centred box with half extents h (box frame). Fills the
/// closest boundary point and the outward unit normal there (the face normal when inside).
inline double pointBoxSigned(const Vec3& q, const Vec3& h, Vec3& on_box, Vec3& normal) {
  const Vec3 c = q.cwiseMax(-h).cwiseMin(h);
  const Vec3 diff = q - c;
  const double d2 = diff.squaredNorm();
  if (d2 > 0.0) {
    const double d = std::sqrt(d2);
    on_box = c;
    normal = diff / d;
    return d;
  }
  // Inside: the exact depth of a point is the distance to the nearest face plane.
  int k = 0;
  double best = h[0] - std::abs(q[0]);
  for (int i = 1; i < 3; ++i) {
    const double g = h[i] - std::abs(q[i]);
    if (g < best) {
      best = g;
      k = i;
    }
  }
  normal = Vec3::Zero();
  normal[k] = q[k] >= 0.0 ? 1.0 : -1.0;
  on_box = q;
  on_box[k] = normal[k] * h[k];
  return -best;
}

/// Exact squared distance between segment p0 + t d (t in [0,1]) and an origin-centred box
/// with half extents h, in the box frame. Returns t of a closest segment point.
///
/// f(t) = dist(p(t), box)^2 is convex and C1, and quadratic between the (at most 6) parameters
/// where p(t) crosses a face plane, so walking those pieces until f' turns positive gives the
/// exact minimiser without iteration.
inline double segmentBoxSquared(const Vec3& p0, const Vec3& d, const Vec3& h, double& t_out) {
  double br[8];
  int n = 0;
  br[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    const double inv = 1.0 / d[i];
    const double ta = (-h[i] - p0[i]) * inv, tb = (h[i] - p0[i]) * inv;
    if (ta > 0.0 && ta < 1.0) br[n++] = ta;
    if (tb > 0.0 && tb < 1.0) br[n++] = tb;
  }
  br[n++] = 1.0;
  for (int i = 2; i < n - 1; ++i)  // insertion sort of the interior breakpoints
    for (int j = i; j > 1 && br[j] < br[j - 1]; --j) std::swap(br[j], br[j - 1]);
  double t = 1.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double a = br[k], b = br[k + 1];
    const double mid = 0.5 * (a + b);
    double s1 = 0.0, s2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double pm = p0[i] + mid * d[i];
      if (pm > h[i]) {
        s1 += d[i] * (p0[i] - h[i]);
        s2 += d[i] * d[i];
      } else if (pm < -h[i]) {
        s1 += d[i] * (p0[i] + h[i]);
        s2 += d[i] * d[i];
      }
    }
    if (s1 + b * s2 <= 0.0) continue;  // still descending at the end of this piece
    t = (s2 > 0.0) ? std::max(a, -s1 / s2) : a;
    break;
  }
  t_out = t;
  const Vec3 p = p0 + t * d;
  return (p - p.cwiseMax(-h).cwiseMin(h)).squaredNorm();
}

/// Centre of the feature of an oriented box (centre c, axes R, half extents h) that is extreme
/// along dir; axes nearly orthogonal to dir contribute 0 so a face or edge gives its centre.
inline Vec3 boxSupportFeature(const Vec3& c, const Mat3& R, const Vec3& h, const Vec3& dir) {
  Vec3 p = c;
  for (int i = 0; i < 3; ++i) {
    const double s = R.col(i).dot(dir);
    if (s > 1e-7)
      p += h[i] * R.col(i);
    else if (s < -1e-7)
      p -= h[i] * R.col(i);
  }
  return p;
}

}  // namespace ece::geometry::detail

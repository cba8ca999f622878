// ece/geometry/detail/kernels_box.hpp — box-box and capsule-box kernels.
//
// Overlap and penetration use the separating-axis theorem (SAT). For two convex polytopes
// the minimum overlap over all face normals of their Minkowski difference *is* the
// penetration depth, and for boxes those normals are the 3 + 3 face axes and the 9 edge
// cross products, so the SAT depth is exact here, not an approximation. A segment (capsule
// core) against a box needs the 3 box axes and the 3 (segment x box-edge) axes.
// Separation distances are exact by feature enumeration: box-box = min over A's 12 edges
// against B (segment-box) and B's 8 corners against A (point-box).
#pragma once

#include "ece/geometry/collision.hpp"
#include "ece/geometry/detail/kernels_round.hpp"
#include "ece/geometry/detail/primitives.hpp"

namespace ece::geometry::detail {

/// Relative slack added to |R| so that nearly parallel edges (cross axis ~ 0) never produce
/// a spurious separation from rounding noise.
inline constexpr double kSatEps = 1e-12;
/// Cross axes shorter than this are degenerate (parallel edges) and skipped for the depth.
inline constexpr double kMinAxis = 1e-8;

/// SAT between two boxes. Everything is expressed in A's frame: R = Ra^T Rb, t = centre of B.
struct BoxBoxSat {
  Mat3 R, AR;
  Vec3 t;
  const Vec3& ha;
  const Vec3& hb;

  BoxBoxSat(const Box& a, const Pose& Xa, const Box& b, const Pose& Xb)
      : ha(a.half_extents), hb(b.half_extents) {
    R.noalias() = Xa.linear().transpose() * Xb.linear();
    AR = R.cwiseAbs().array() + kSatEps;
    t.noalias() = Xa.linear().transpose() * (Xb.translation() - Xa.translation());
  }

  /// Boolean test: true when no axis separates the boxes grown by margin m.
  bool overlap(double m) const {
    for (int i = 0; i < 3; ++i)
      if (std::abs(t[i]) > ha[i] + hb.dot(AR.row(i)) + m) return false;
    for (int j = 0; j < 3; ++j)
      if (std::abs(t.dot(R.col(j))) > ha.dot(AR.col(j)) + hb[j] + m) return false;
    for (int i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        const double s = std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j));
        const double r =
            ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j) + hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
        if (s > r + (m > 0.0 ? m * std::sqrt(R(i1, j) * R(i1, j) + R(i2, j) * R(i2, j)) : 0.0))
          return false;
      }
    }
    return true;
  }

  /// Minimum overlap axis (A frame, unit, oriented from B toward A) and its depth, assuming
  /// overlap(0). kind: 0..2 face of A, 3..5 face of B, 6 + 3i + j edge a_i x b_j.
  double depth(Vec3& n, int& kind) const {
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](double o, const Vec3& L, double tl, int k) {
      if (o < best) {
        best = o;
        n = tl > 0.0 ? Vec3(-L) : L;  // t points A->B, the normal points B->A
        kind = k;
      }
    };
    const Mat3 absR = R.cwiseAbs();
    for (int i = 0; i < 3; ++i)
      consider(ha[i] + hb.dot(absR.row(i)) - std::abs(t[i]), Vec3::Unit(i), t[i], i);
    for (int j = 0; j < 3; ++j) {
      const double tl = t.dot(R.col(j));
      consider(ha.dot(absR.col(j)) + hb[j] - std::abs(tl), R.col(j), tl, 3 + j);
    }
    for (int i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        const double len =
            std::sqrt(R(i1, j) * R(i1, j) + R(i2, j) * R(i2, j));  // |a_i x b_j|, exactly unit L
        if (len < kMinAxis) continue;
        const double tl = t[i2] * R(i1, j) - t[i1] * R(i2, j);
        const double r = ha[i1] * absR(i2, j) + ha[i2] * absR(i1, j) + hb[j1] * absR(i, j2) +
                         hb[j2] * absR(i, j1);
        Vec3 L = Vec3::Zero();
        L[i1] = -R(i2, j) / len;
        L[i2] = R(i1, j) / len;
        consider((r - std::abs(tl)) / len, L, tl, 6 + 3 * i + j);
      }
    }
    return best;
  }
};

/// Penetrating box-box result from the SAT axis: normal, depth and deepest points.
inline void boxBoxPenetration(const Box& a, const Pose& Xa, const Box& b, const Pose& Xb,
                              const BoxBoxSat& sat, DistanceResult& out) {
  Vec3 nA;
  int kind = 0;
  const double depth = sat.depth(nA, kind);
  const Mat3& Ra = Xa.linear();
  const Mat3& Rb = Xb.linear();
  const Vec3 n = Ra * nA;
  out.distance = -depth;
  out.normal = n;
  if (kind < 3) {  // face of A: B's deepest feature is the witness
    out.point_on_b = boxSupportFeature(Xb.translation(), Rb, b.half_extents, n);
    out.point_on_a = out.point_on_b - depth * n;
  } else if (kind < 6) {  // face of B
    out.point_on_a = boxSupportFeature(Xa.translation(), Ra, a.half_extents, -n);
    out.point_on_b = out.point_on_a + depth * n;
  } else {  // edge-edge: closest points of the two supporting edges
    const int i = (kind - 6) / 3, j = (kind - 6) % 3;
    Vec3 ea = boxSupportFeature(Xa.translation(), Ra, a.half_extents, -n);
    Vec3 eb = boxSupportFeature(Xb.translation(), Rb, b.half_extents, n);
    const Vec3 da = Ra.col(i) * a.half_extents[i], db = Rb.col(j) * b.half_extents[j];
    // boxSupportFeature already zeroed the edge's own axis (orthogonal to n): recentre it.
    ea -= Ra.col(i) * (Ra.col(i).dot(ea - Xa.translation()));
    eb -= Rb.col(j) * (Rb.col(j).dot(eb - Xb.translation()));
    double s, u;
    closestSegmentSegment(ea - da, 2.0 * da, eb - db, 2.0 * db, s, u);
    out.point_on_a = ea - da + 2.0 * s * da;
    out.point_on_b = eb - db + 2.0 * u * db;
  }
}

/// Exact distance between separated boxes (feature enumeration, see the file note).
inline void boxBoxSeparation(const Box& a, const Pose& Xa, const Box& b, const Pose& Xb,
                             DistanceResult& out) {
  const Mat3 Rb = Xb.linear();
  const Mat3 R = Rb.transpose() * Xa.linear();  // A's axes in B's frame
  const Vec3 ca = Rb.transpose() * (Xa.translation() - Xb.translation());
  const Vec3& ha = a.half_extents;
  const Vec3& hb = b.half_extents;
  double best = std::numeric_limits<double>::infinity();
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();  // in B's frame
  for (int k = 0; k < 3; ++k) {               // the 4 edges of A along axis k
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const Vec3 d = (2.0 * ha[k]) * R.col(k);
    for (int s = 0; s < 4; ++s) {
      const Vec3 p0 = ca - ha[k] * R.col(k) + ((s & 1) ? ha[k1] : -ha[k1]) * R.col(k1) +
                      ((s & 2) ? ha[k2] : -ha[k2]) * R.col(k2);
      double t;
      const double d2 = segmentBoxSquared(p0, d, hb, t);
      if (d2 < best) {
        best = d2;
        pa = p0 + t * d;
        pb = pa.cwiseMax(-hb).cwiseMin(hb);
      }
    }
  }
  const Vec3 cb = -(R.transpose() * ca);  // B's centre in A's frame
  for (int s = 0; s < 8; ++s) {           // the corners of B against A (A's frame)
    const Vec3 v(s & 1 ? hb[0] : -hb[0], s & 2 ? hb[1] : -hb[1], s & 4 ? hb[2] : -hb[2]);
    const Vec3 q = cb + R.transpose() * v;
    const Vec3 c = q.cwiseMax(-ha).cwiseMin(ha);
    const double d2 = (q - c).squaredNorm();
    if (d2 < best) {
      best = d2;
      pb = v;
      pa = ca + R * c;
    }
  }
  const double d = std::sqrt(best);
  out.distance = d;
  out.point_on_a = Xb.translation() + Rb * pa;
  out.point_on_b = Xb.translation() + Rb * pb;
  out.normal = d > 0.0 ? Vec3((out.point_on_a - out.point_on_b) / d) : Vec3(Vec3::UnitZ());
}

// ---- box - box ----
/// With a margin the SAT grows the boxes by m along every axis, which over-reports near
/// corners and edges (the true grown box is rounded), so that band gets the exact distance.
inline bool overlap(const Box& a, const Pose& Xa, const Box& b, const Pose& Xb, double m) {
  const BoxBoxSat sat(a, Xa, b, Xb);
  if (!sat.overlap(m)) return false;
  if (m <= 0.0 || sat.overlap(0.0)) return true;
  DistanceResult out;
  boxBoxSeparation(a, Xa, b, Xb, out);
  return out.distance <= m;
}
inline void signedDistance(const Box& a, const Pose& Xa, const Box& b, const Pose& Xb,
                           DistanceResult& out) {
  const BoxBoxSat sat(a, Xa, b, Xb);
  if (sat.overlap(0.0))
    boxBoxPenetration(a, Xa, b, Xb, sat, out);
  else
    boxBoxSeparation(a, Xa, b, Xb, out);
}
/// Contact fast path: the SAT rejects most separated pairs before any distance work.
inline bool contact(const Box& a, const Pose& Xa, const Box& b, const Pose& Xb, double m,
                    DistanceResult& out) {
  const BoxBoxSat sat(a, Xa, b, Xb);
  if (!sat.overlap(m)) return false;
  if (m <= 0.0 || sat.overlap(0.0)) {
    boxBoxPenetration(a, Xa, b, Xb, sat, out);
    return out.distance <= m;
  }
  boxBoxSeparation(a, Xa, b, Xb, out);
  return out.distance <= m;
}

// ---- capsule - box ----
/// The capsule core in the box frame: start point and full direction.
inline void capsuleInBox(const Capsule& a, const Pose& Xa, const Pose& Xb, Vec3& p0, Vec3& d) {
  const Mat3 Rt = Xb.linear().transpose();
  const Vec3 z = Rt * Xa.linear().col(2);
  p0 = Rt * (Xa.translation() - Xb.translation()) - a.half_length * z;
  d = (2.0 * a.half_length) * z;
}
inline bool overlap(const Capsule& a, const Pose& Xa, const Box& b, const Pose& Xb, double m) {
  Vec3 p0, d;
  capsuleInBox(a, Xa, Xb, p0, d);
  const double r = a.radius + m;
  double t;
  return r >= 0.0 && segmentBoxSquared(p0, d, b.half_extents, t) <= r * r;
}
inline void signedDistance(const Capsule& a, const Pose& Xa, const Box& b, const Pose& Xb,
                           DistanceResult& out) {
  Vec3 p0, d;
  capsuleInBox(a, Xa, Xb, p0, d);
  const Vec3& h = b.half_extents;
  const Mat3& Rb = Xb.linear();
  double t;
  const double d2 = segmentBoxSquared(p0, d, h, t);
  // Core outside the box: exact closest points, then the radius. A core through the box can
  // leave ~1e-33 of rounding in d2, hence the threshold (1e-12 in distance).
  if (d2 > 1e-24) {
    const Vec3 ps = p0 + t * d;
    const Vec3 pb = ps.cwiseMax(-h).cwiseMin(h);
    const double dist = std::sqrt(d2);
    const Vec3 n = Rb * ((ps - pb) / dist);
    out.distance = dist - a.radius;
    out.normal = n;
    out.point_on_b = Xb.translation() + Rb * pb;
    out.point_on_a = Xb.translation() + Rb * ps - a.radius * n;
    return;
  }
  // Core meets the box: SAT depth of the segment (exact, see the file note) plus the radius.
  const Vec3 m = p0 + 0.5 * d;
  const double len = d.norm();
  const Vec3 u = len > 0.0 ? Vec3(d / len) : Vec3(Vec3::UnitZ());
  const double hl = 0.5 * len;
  double best = std::numeric_limits<double>::infinity();
  Vec3 n = Vec3::UnitZ();
  for (int k = 0; k < 3; ++k) {
    const double o = h[k] + hl * std::abs(u[k]) - std::abs(m[k]);
    if (o < best) {
      best = o;
      n = Vec3::Unit(k) * (m[k] >= 0.0 ? 1.0 : -1.0);
    }
  }
  if (len > 0.0) {
    for (int k = 0; k < 3; ++k) {
      Vec3 L = Vec3::Unit(k).cross(u);
      const double l = L.norm();
      if (l < kMinAxis) continue;
      L /= l;
      const double ml = m.dot(L);
      const double o = h.dot(L.cwiseAbs()) - std::abs(ml);
      if (o < best) {
        best = o;
        n = ml >= 0.0 ? L : Vec3(-L);
      }
    }
  }
  const double depth = best + a.radius;
  const double un = u.dot(n);
  // Deepest core point along -n: an end point, or the centre when the core is parallel.
  const Vec3 pc = std::abs(un) < 1e-9 ? m : (un > 0.0 ? Vec3(m - hl * u) : Vec3(m + hl * u));
  const Vec3 nw = Rb * n;
  out.distance = -depth;
  out.normal = nw;
  out.point_on_a = Xb.translation() + Rb * pc - a.radius * nw;
  out.point_on_b = out.point_on_a + depth * nw;
}

}  // namespace ece::geometry::detail

// ece/geometry/detail/support.hpp — support mappings of placed convex cores for GJK and EPA.
//
// Every bounded shape here is a Minkowski sum, in its own frame, of a box (half extents h), a
// segment along z (half length hl) and a disc in the xy plane (radius rc), possibly swept by
// a ball. The ball is kept out of the core (the kernels add its radius to distances and
// depths, which is exact for a Minkowski sum with a ball and keeps GJK away from a smooth
// sphere it would only approach asymptotically). So a cylinder is segment + disc, a capsule
// core is a segment, a box is a box. Each core also projects a point onto itself (closed
// form), which gjk.hpp uses to polish a stalled distance.
#pragma once

#include <algorithm>
#include <cmath>

#include "ece/geometry/shapes.hpp"

namespace ece::geometry::detail {

struct ConvexCore {
  Vec3 c;  ///< centre in the world
  Mat3 R;  ///< orientation (columns: the shape's axes)
  Vec3 h = Vec3::Zero();
  double hl = 0.0;  ///< segment half length along R.col(2)
  double rc = 0.0;  ///< disc radius in the plane of R.col(0), R.col(1)

  ConvexCore(const Pose& X) : c(X.translation()), R(X.linear()) {}

  /// A point of the core extreme along v (v need not be unit). On ties (a face, a cap) it
  /// returns a vertex or the cap centre: any point of the support set serves GJK and EPA.
  Vec3 support(const Vec3& v) const {
    const Vec3 l = R.transpose() * v;
    Vec3 p(l.x() > 0.0 ? h.x() : -h.x(), l.y() > 0.0 ? h.y() : -h.y(),
           (l.z() > 0.0 ? h.z() : -h.z()) + (l.z() > 0.0 ? hl : -hl));
    if (rc > 0.0) {
      const double q = std::sqrt(l.x() * l.x() + l.y() * l.y());
      if (q > 0.0) {
        p.x() += rc * l.x() / q;
        p.y() += rc * l.y() / q;
      }
    }
    return c + R * p;
  }

  /// The point of the core nearest p (p itself when inside). The cores built below are a box
  /// (rc = 0, the segment lengthens its z extent) or a cylinder (h.x = h.y = 0), and both
  /// have this closed form; a box swept by a disc would not.
  Vec3 closestPoint(const Vec3& p) const {
    Vec3 l = R.transpose() * (p - c);
    const double ez = h.z() + hl;
    if (rc > 0.0) {
      const double rho = std::hypot(l.x(), l.y());
      if (rho > rc) {
        l.x() *= rc / rho;
        l.y() *= rc / rho;
      }
      l.z() = std::clamp(l.z(), -ez, ez);
    } else {
      const Vec3 e(h.x(), h.y(), ez);
      l = l.cwiseMax(-e).cwiseMin(e);
    }
    return c + R * l;
  }

  /// Radius of a ball about c that holds the core (scales the tolerances).
  double extent() const { return h.norm() + hl + rc; }
};

inline ConvexCore coreOf(const Box& b, const Pose& X) {
  ConvexCore k(X);
  k.h = b.half_extents;
  return k;
}
inline ConvexCore coreOf(const Capsule& s, const Pose& X) {
  ConvexCore k(X);
  k.hl = s.half_length;
  return k;
}
inline ConvexCore coreOf(const Cylinder& s, const Pose& X) {
  ConvexCore k(X);
  k.hl = s.half_length;
  k.rc = s.radius;
  return k;
}

/// Radius of the ball that sweeps the core (0 for shapes without one).
inline double sweepRadius(const Box&) {
  return 0.0;
}
inline double sweepRadius(const Capsule& s) {
  return s.radius;
}
inline double sweepRadius(const Cylinder&) {
  return 0.0;
}

}  // namespace ece::geometry::detail

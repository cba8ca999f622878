// ece/geometry/shapes.hpp — the primitive shapes of the collision core.
//
// Usage:
//   ece::geometry::Shape s = ece::geometry::Box{{0.25, 0.25, 0.25}};
//   ece::geometry::Pose X = ece::geometry::Pose::Identity();
//   auto box = ece::geometry::aabb(s, X);
//
// Every shape is described in its own frame; a Pose (rigid isometry) places it in the
// world. Planar problems use the same 3-D shapes (the original models the 2-DOF gripper
// and its scene as 0.5-thick boxes), so there is one collision core for all robots.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <type_traits>
#include <variant>

namespace ece::geometry {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Pose = Eigen::Isometry3d;

/// Ball of the given radius centred at the frame origin.
struct Sphere {
  double radius = 0.0;
};

/// Box centred at the frame origin with the given half extents along the frame axes.
struct Box {
  Vec3 half_extents = Vec3::Zero();
};

/// Segment along the frame's z axis from -half_length to +half_length, swept by a ball.
struct Capsule {
  double radius = 0.0;
  double half_length = 0.0;
};

/// Solid cylinder along the frame's z axis from -half_length to +half_length (the Capsule's
/// convention) with flat caps of the given radius.
struct Cylinder {
  double radius = 0.0;
  double half_length = 0.0;
};

/// Solid half-space { x : normal . x <= offset } in the frame; normal is unit length.
struct HalfSpace {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0.0;
};

// Cylinder is appended last: the older alternatives keep their indices (kindName, tests).
using Shape = std::variant<Sphere, Box, Capsule, HalfSpace, Cylinder>;

/// Axis-aligned bounding box in world coordinates (empty when min > max).
struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  // On raw doubles: the broad phase calls this for every candidate pair, and under the
  // sanitizers at -O1 an Eigen array expression here (or Eigen's operator[], a call per
  // coefficient) was 25-41 % of a planning test's time. !(a <= b) keeps a NaN bound disjoint.
  bool overlaps(const Aabb& o, double margin = 0.0) const {
    const double *lo = min.data(), *hi = max.data(), *olo = o.min.data(), *ohi = o.max.data();
    for (int i = 0; i < 3; ++i) {
      if (!(lo[i] - margin <= ohi[i]) || !(olo[i] - margin <= hi[i])) return false;
    }
    return true;
  }
  void extend(const Aabb& o) {
    min = min.cwiseMin(o.min);
    max = max.cwiseMax(o.max);
  }
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  Vec3 center() const { return 0.5 * (min + max); }
  /// Euclidean distance between the two boxes (0 when they overlap): a lower bound on the
  /// distance between anything inside one and anything inside the other.
  double gap(const Aabb& o) const { return std::sqrt(squaredGap(o)); }
  double squaredGap(const Aabb& o) const {
    const double *lo = min.data(), *hi = max.data(), *olo = o.min.data(), *ohi = o.max.data();
    double s = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = std::max({olo[i] - hi[i], lo[i] - ohi[i], 0.0});
      s += d * d;
    }
    return s;
  }
};

/// World-frame bounding box of a placed shape. A half-space is unbounded except where its
/// normal is axis-aligned, where one side of the box is exact.
//
// On raw doubles (column-major 4x4: R(i, j) = m[4j + i], t = m[12..14]): every collision query
// boxes each robot body, and the Eigen form of the box case, |R| * h, was 40 % of a contingent
// planning test's time under the sanitizers (a temporary per block, each access checked). The
// sums keep Eigen's order, rows 0-1 as (a0 + a1) + a2 and row 2 as a0 + (a1 + a2), so the boxes,
// and every plan built on them, stay bit-identical (tests/geometry compares the two forms).
inline Aabb aabb(const Shape& shape, const Pose& pose) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double* m = pose.matrix().data();
  return std::visit(
      [&](const auto& s) -> Aabb {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Sphere>) {
          const double r = s.radius;
          return {Vec3(m[12] - r, m[13] - r, m[14] - r), Vec3(m[12] + r, m[13] + r, m[14] + r)};
        } else if constexpr (std::is_same_v<S, Box>) {
          const double* h = s.half_extents.data();
          const double r0 = (std::abs(m[0]) * h[0] + std::abs(m[4]) * h[1]) + std::abs(m[8]) * h[2];
          const double r1 = (std::abs(m[1]) * h[0] + std::abs(m[5]) * h[1]) + std::abs(m[9]) * h[2];
          const double r2 =
              std::abs(m[2]) * h[0] + (std::abs(m[6]) * h[1] + std::abs(m[10]) * h[2]);
          return {Vec3(m[12] - r0, m[13] - r1, m[14] - r2),
                  Vec3(m[12] + r0, m[13] + r1, m[14] + r2)};
        } else if constexpr (std::is_same_v<S, Capsule>) {
          const double r0 = std::abs(m[8] * s.half_length), r1 = std::abs(m[9] * s.half_length),
                       r2 = std::abs(m[10] * s.half_length), r = s.radius;
          return {Vec3(m[12] - r0 - r, m[13] - r1 - r, m[14] - r2 - r),
                  Vec3(m[12] + r0 + r, m[13] + r1 + r, m[14] + r2 + r)};
        } else if constexpr (std::is_same_v<S, Cylinder>) {
          // Exact: along world axis i the cap discs reach r sqrt(1 - a_i^2), the axis h |a_i|.
          double e[3];
          for (int i = 0; i < 3; ++i) {
            const double a = m[8 + i];
            e[i] = s.radius * std::sqrt(std::max(0.0, 1.0 - a * a)) + s.half_length * std::abs(a);
          }
          return {Vec3(m[12] - e[0], m[13] - e[1], m[14] - e[2]),
                  Vec3(m[12] + e[0], m[13] + e[1], m[14] + e[2])};
        } else {
          Aabb b{Vec3::Constant(-inf), Vec3::Constant(inf)};
          const Vec3 n = pose.linear() * s.normal;
          const double d = s.offset + n.dot(pose.translation());
          for (int i = 0; i < 3; ++i) {
            if (std::abs(std::abs(n[i]) - 1.0) < 1e-12) {
              if (n[i] > 0)
                b.max[i] = d / n[i];
              else
                b.min[i] = d / n[i];
            }
          }
          return b;
        }
      },
      shape);
}

/// Radius of the smallest ball about the shape's frame origin that holds it (infinite for a
/// half-space): how far a point of the shape can be from where its pose puts the origin.
inline double boundingRadius(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Sphere>) return s.radius;
        if constexpr (std::is_same_v<S, Box>) return s.half_extents.norm();
        if constexpr (std::is_same_v<S, Capsule>) return s.half_length + s.radius;
        if constexpr (std::is_same_v<S, Cylinder>)
          return std::sqrt(s.radius * s.radius + s.half_length * s.half_length);
        return std::numeric_limits<double>::infinity();
      },
      shape);
}

/// Short name of the shape kind, for messages and files ("sphere", "box", ...).
inline std::string_view kindName(const Shape& shape) {
  constexpr std::string_view names[] = {"sphere", "box", "capsule", "halfspace", "cylinder"};
  return names[shape.index()];
}

}  // namespace ece::geometry

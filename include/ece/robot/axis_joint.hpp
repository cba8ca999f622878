// ece/robot/axis_joint.hpp — one joint of a serial chain described URDF-style: a motion about
// (revolute) or along (prismatic) a unit axis, followed by a fixed transform.
//
// Usage:
//   ece::robot::AxisJoint j;                     // revolute about z, nothing after it
//   j.type = ece::robot::JointType::Prismatic;   // or along an axis
//   j.axis = ece::geometry::Vec3::UnitX();
//   j.post = origin_of_the_next_joint;           // URDF <origin> of the joint after this one
//   ece::geometry::Pose local = ece::robot::axisJointTransform(j, q_i);   // Motion(q)·post
//
// A URDF chain reads O_1·M_1(q_1)·O_2·M_2(q_2)·…·O_n·M_n(q_n)·(fixed joints to the tool). It is
// stored bracketed the other way, base·O_1 · [M_1·O_2] · [M_2·O_3] · … · [M_n·fixed], so a link
// frame of the chain is the frame its successor joint moves in (its axis is constant there):
// the Jacobian's column is that frame's axis, exactly as with DH, one 3×3 product per joint
// keeps the cost of the DH closed form, and a URDF written from a DH table (origin
// Tz(d)·Tx(a)·Rx(α)) reproduces the DH frames to the last bit (docs/robots.md).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "ece/geometry/shapes.hpp"

namespace ece::robot {

enum class JointType { Revolute, Prismatic };

struct AxisJoint {
  JointType type = JointType::Revolute;
  geometry::Vec3 axis = geometry::Vec3::UnitZ();     ///< unit, in the frame the joint moves in
  geometry::Pose post = geometry::Pose::Identity();  ///< fixed transform after the motion
};

namespace detail {

/// Index 0..2 of a coordinate axis when `axis` is exactly ±e_k (sign in `sign`), else -1.
inline int coordinateAxis(const geometry::Vec3& axis, double& sign) {
  for (int k = 0; k < 3; ++k) {
    if (axis[(k + 1) % 3] != 0.0 || axis[(k + 2) % 3] != 0.0) continue;
    if (axis[k] == 1.0 || axis[k] == -1.0) {
      sign = axis[k];
      return k;
    }
  }
  return -1;
}

}  // namespace detail

/// Motion(q)·post as a local transform (rotation and translation written separately).
/// A coordinate axis rotates two rows of `post` with cos/sin of q, so Rz(q) is exact (no
/// Rodrigues products of zeros that round), and Rz(q)·Tz(d)Tx(a)Rx(α) equals the DH closed form.
inline void axisJointTransform(const AxisJoint& j, int coordinate, double sign, double q,
                               geometry::Mat3& R, geometry::Vec3& t) {
  const geometry::Mat3& P = j.post.linear();
  const geometry::Vec3 p = j.post.translation();
  if (j.type == JointType::Prismatic) {
    R = P;
    t = p + q * j.axis;
    return;
  }
  if (coordinate < 0) {
    const geometry::Mat3 M = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    R.noalias() = M * P;
    t.noalias() = M * p;
    return;
  }
  // Rotation about e_k: rows a, b (the other two axes, cyclic) turn; row k stays.
  const int a = (coordinate + 1) % 3, b = (coordinate + 2) % 3;
  const double th = sign * q;
  const double c = std::cos(th), s = std::sin(th);
  R.row(coordinate) = P.row(coordinate);
  t[coordinate] = p[coordinate];
  for (int col = 0; col < 3; ++col) {
    R(a, col) = c * P(a, col) - s * P(b, col);
    R(b, col) = s * P(a, col) + c * P(b, col);
  }
  t[a] = c * p[a] - s * p[b];
  t[b] = s * p[a] + c * p[b];
}

}  // namespace ece::robot

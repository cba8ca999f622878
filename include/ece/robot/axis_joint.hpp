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

/// R = rows a, b of P turned by (c, s), row k kept; t likewise from p.
template <int A, int B, int K>
inline void turnRows(double c, double s, const geometry::Pose& post, geometry::Mat3& R,
                     geometry::Vec3& t) {
  const auto& M = post.matrix();  // 4x4, column-major: read each entry once, in place
  for (int col = 0; col < 3; ++col) {
    const double a = M(A, col), b = M(B, col);
    R(A, col) = c * a - s * b;
    R(B, col) = s * a + c * b;
    R(K, col) = M(K, col);
  }
  const double a = M(A, 3), b = M(B, 3);
  t[A] = c * a - s * b;
  t[B] = s * a + c * b;
  t[K] = M(K, 3);
}

}  // namespace detail

/// Motion(q)·post as a local transform (rotation and translation written separately).
/// A coordinate axis rotates two rows of `post` with cos/sin of q, so Rz(q) is exact (no
/// Rodrigues products of zeros that round), and Rz(q)·Tz(d)Tx(a)Rx(α) equals the DH closed form.
inline void axisJointTransform(const AxisJoint& j, int coordinate, double sign, double q,
                               geometry::Mat3& R, geometry::Vec3& t) {
  if (j.type == JointType::Prismatic) {
    R = j.post.linear();
    t = j.post.translation() + q * j.axis;
    return;
  }
  if (coordinate < 0) {
    const geometry::Mat3 M = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    R.noalias() = M * j.post.linear();
    t.noalias() = M * j.post.translation();
    return;
  }
  // Rotation about e_k turns rows a, b (the other two axes, cyclic) and keeps row k; the row
  // indices are template arguments, so each case is straight-line code. (SerialChain writes the
  // z case out in its own loop: it is the common one, and the call cost a quarter of it.)
  const double th = sign * q;
  const double c = std::cos(th), s = std::sin(th);
  switch (coordinate) {
    case 0:
      detail::turnRows<1, 2, 0>(c, s, j.post, R, t);
      break;
    case 1:
      detail::turnRows<2, 0, 1>(c, s, j.post, R, t);
      break;
    default:
      detail::turnRows<0, 1, 2>(c, s, j.post, R, t);
      break;
  }
}

}  // namespace ece::robot

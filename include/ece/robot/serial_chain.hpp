// ece/robot/serial_chain.hpp — a serial manipulator from standard DH parameters (revolute) or
// from URDF-style joints (revolute or prismatic about an axis, robot/axis_joint.hpp).
//
// Usage:
//   ece::robot::SerialChain<7>::Description d;
//   d.name = "arm"; d.dh = {...}; d.lower = ...; d.upper = ...; d.bodies = {...};
//   d.self_collision_pairs = ece::robot::pairsByLinkGap(d.bodies, 2, {{"base", "upper_arm"}});
//   ece::robot::SerialChain<7> arm(std::move(d));
//   std::array<ece::geometry::Pose, 8> X;
//   arm.linkPoses(q, X);                        // X[0] base frame, X[i] frame after joint i
//   auto J = arm.jacobian(q, arm.toolLink(), arm.toolPose(q).translation());
//
// Joint i (1-based) maps frame i-1 to frame i by Rz(θ_i + offset_i) · Tz(d_i) · Tx(a_i) ·
// Rx(α_i) (standard DH, Craig's "distal" convention as in RL and libbarrett). With `joints`
// set instead, joint i maps frame i-1 to frame i by Motion_i(q_i) · post_i, and frame 0 is
// `base` (which then holds the fixed transforms up to the first joint's origin). Link k carries
// every body whose `link` is k; the tool frame is a fixed offset in the last link frame.
// linkPoses / bodyPoses / jacobian do not allocate: the planners call them per particle and
// per simulation step, millions of times.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "ece/geometry/shapes.hpp"
#include "ece/robot/axis_joint.hpp"
#include "ece/robot/robot.hpp"

namespace ece::robot {

/// Standard DH parameters of one revolute joint (metres, radians).
struct DhParameters {
  double d = 0.0;
  double a = 0.0;
  double alpha = 0.0;
  double theta_offset = 0.0;  ///< added to the joint value before Rz
};

/// Self-collision pairs: every two bodies whose links differ by at least `min_link_gap`,
/// except the named pairs in `never` (bodies overlapping by construction, either order).
/// Throws std::invalid_argument when a name in `never` is not a body.
inline SelfCollisionPairs pairsByLinkGap(
    std::span<const Body> bodies, int min_link_gap,
    std::span<const std::pair<std::string, std::string>> never = {}) {
  auto index = [&](const std::string& n) {
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].name == n) return static_cast<int>(i);
    throw std::invalid_argument("pairsByLinkGap: no body named '" + n + "'");
  };
  std::vector<std::pair<int, int>> excluded;
  for (const auto& [a, b] : never) excluded.emplace_back(index(a), index(b));
  SelfCollisionPairs out;
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(bodies.size()); ++j) {
      if (std::abs(bodies[i].link - bodies[j].link) < min_link_gap) continue;
      bool skip = false;
      for (const auto& [a, b] : excluded) skip |= (a == i && b == j) || (a == j && b == i);
      if (!skip) out.emplace_back(i, j);
    }
  }
  return out;
}

template <int Dof>
class SerialChain {
  static_assert(Dof >= 1, "SerialChain needs at least one joint");

 public:
  static constexpr int kDof = Dof;
  static constexpr bool kPlanar = false;
  using Configuration = Eigen::Matrix<double, Dof, 1>;
  using Jacobian = Eigen::Matrix<double, 6, Dof>;

  struct Description {
    std::string name;
    std::array<DhParameters, Dof> dh{};
    /// URDF-style joints; when set, `dh` is not used (a chain is one kind or the other, so the
    /// DH loop stays the one the built-in robots' golden plans were recorded with).
    std::optional<std::array<AxisJoint, Dof>> joints;
    geometry::Pose base = geometry::Pose::Identity();  ///< frame 0 in the world
    geometry::Pose tool = geometry::Pose::Identity();  ///< TCP in the last link frame
    Configuration lower = Configuration::Constant(-std::numbers::pi);
    Configuration upper = Configuration::Constant(std::numbers::pi);
    std::vector<Body> bodies;
    SelfCollisionPairs self_collision_pairs;
  };

  /// Validates the description; throws std::invalid_argument naming the bad field.
  explicit SerialChain(Description d) : d_(std::move(d)) {
    const std::string who = "SerialChain '" + d_.name + "': ";
    for (int i = 0; i < Dof; ++i) {
      const double lo = d_.lower[i], hi = d_.upper[i];
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
        throw std::invalid_argument(who + "limits of joint " + std::to_string(i + 1) + " [" +
                                    std::to_string(lo) + ", " + std::to_string(hi) +
                                    "] are not a finite interval");
      if (d_.joints) {
        validateJoint(who, i);
        continue;
      }
      const auto& p = d_.dh[static_cast<std::size_t>(i)];
      if (!std::isfinite(p.d) || !std::isfinite(p.a) || !std::isfinite(p.alpha) ||
          !std::isfinite(p.theta_offset))
        throw std::invalid_argument(who + "dh[" + std::to_string(i) + "] is not finite");
      cos_alpha_[static_cast<std::size_t>(i)] = std::cos(p.alpha);
      sin_alpha_[static_cast<std::size_t>(i)] = std::sin(p.alpha);
    }
    const int nb = static_cast<int>(d_.bodies.size());
    for (const Body& b : d_.bodies) {
      if (b.link < 0 || b.link > Dof)
        throw std::invalid_argument(who + "body '" + b.name + "' has link " +
                                    std::to_string(b.link) + ", expected 0.." +
                                    std::to_string(Dof));
      if (std::holds_alternative<geometry::HalfSpace>(b.shape))
        throw std::invalid_argument(who + "body '" + b.name + "' is a half-space");
    }
    for (const auto& [i, j] : d_.self_collision_pairs)
      if (i < 0 || j < 0 || i >= nb || j >= nb || i == j)
        throw std::invalid_argument(who + "self-collision pair (" + std::to_string(i) + ", " +
                                    std::to_string(j) + ") is not two distinct bodies of " +
                                    std::to_string(nb));
    computeMotionBounds();
  }

  const std::string& name() const { return d_.name; }
  const Configuration& lowerLimits() const { return d_.lower; }
  const Configuration& upperLimits() const { return d_.upper; }
  int linkCount() const { return Dof + 1; }
  int toolLink() const { return Dof; }
  std::span<const Body> bodies() const { return d_.bodies; }
  const SelfCollisionPairs& selfCollisionPairs() const { return d_.self_collision_pairs; }
  const std::array<DhParameters, Dof>& dh() const { return d_.dh; }
  /// Swept-motion bounds (robot.hpp), row-major bodies() x Dof.
  std::span<const double> motionBounds() const { return motion_bounds_; }
  /// True when joint i (0-based) translates (its limits and steps are metres, not radians).
  bool prismatic(int i) const {
    return d_.joints && (*d_.joints)[static_cast<std::size_t>(i)].type == JointType::Prismatic;
  }
  const geometry::Pose& basePose() const { return d_.base; }
  const geometry::Pose& toolOffset() const { return d_.tool; }
  /// The validated description (to derive a variant, e.g. with other limits).
  const Description& description() const { return d_; }

  /// Index of the body with this name, or -1.
  int findBody(std::string_view name) const {
    for (std::size_t i = 0; i < d_.bodies.size(); ++i)
      if (d_.bodies[i].name == name) return static_cast<int>(i);
    return -1;
  }

  /// World pose of every link frame; out.size() must be linkCount().
  void linkPoses(const Configuration& q, std::span<geometry::Pose> out) const {
    if (static_cast<int>(out.size()) != Dof + 1)
      throw std::invalid_argument("SerialChain::linkPoses: out.size() " +
                                  std::to_string(out.size()) + " != linkCount() " +
                                  std::to_string(Dof + 1));
    forward(q, out.data());
  }

  /// World pose of the tool frame (TCP).
  /// No closed-form inverse: CET pulls its draws toward S with Jacobian steps instead.
  std::optional<Configuration> configurationAtTool(const geometry::Vec3&) const {
    return std::nullopt;
  }

  geometry::Pose toolPose(const Configuration& q) const {
    std::array<geometry::Pose, Dof + 1> X;
    forward(q, X.data());
    return X[Dof] * d_.tool;
  }

  /// World pose of every body; out.size() must be bodies().size().
  void bodyPoses(const Configuration& q, std::span<geometry::Pose> out) const {
    if (out.size() != d_.bodies.size())
      throw std::invalid_argument("SerialChain::bodyPoses: out.size() " +
                                  std::to_string(out.size()) + " != bodies().size() " +
                                  std::to_string(d_.bodies.size()));
    std::array<geometry::Pose, Dof + 1> X;
    forward(q, X.data());
    for (std::size_t i = 0; i < d_.bodies.size(); ++i)
      out[i] = compose(X[static_cast<std::size_t>(d_.bodies[i].link)], d_.bodies[i].offset);
  }

  /// Geometric Jacobian of world point p rigidly attached to `link`: column j (joint j+1)
  /// is [z_j × (p − o_j); z_j] with frame j the one before joint j+1, zero for joints that
  /// do not move the link (j >= link).
  Jacobian jacobian(const Configuration& q, int link, const geometry::Vec3& p) const {
    if (link < 0 || link > Dof)
      throw std::invalid_argument("SerialChain::jacobian: link " + std::to_string(link) +
                                  " not in 0.." + std::to_string(Dof));
    std::array<geometry::Pose, Dof + 1> X;
    forward(q, X.data());
    Jacobian J = Jacobian::Zero();
    if (d_.joints) {
      axisJacobian(X.data(), link, p, J);
      return J;
    }
    for (int j = 0; j < link; ++j) {
      const auto& F = X[static_cast<std::size_t>(j)];
      const geometry::Vec3 z = F.linear().col(2);
      J.template block<3, 1>(0, j) = z.cross(p - F.translation());
      J.template block<3, 1>(3, j) = z;
    }
    return J;
  }

 private:
  // Rotation/translation product spelled out: Isometry3d * Isometry3d goes through the
  // generic 4x4 path in some Eigen builds, and this is the innermost loop of every planner.
  static geometry::Pose compose(const geometry::Pose& A, const geometry::Pose& B) {
    geometry::Pose C;
    C.linear().noalias() = A.linear() * B.linear();
    C.translation().noalias() = A.linear() * B.translation();
    C.translation() += A.translation();
    C.makeAffine();
    return C;
  }

  // Joint i turns everything beyond it about an axis through frame i's origin o_i, so a point p
  // of a body on link L > i moves at (its distance from that axis) per radian at most. That
  // distance is at most the part of o_{i+1} − o_i across the axis (|a| for DH: d runs along it)
  // plus |p − o_{i+1}|, which the link lengths out to the body (a prismatic joint's longest
  // extension included), the body's offset and its bounding radius bound at every
  // configuration. A prismatic joint i moves those points by exactly |Δq_i|.
  void computeMotionBounds() {
    std::array<double, Dof> full{}, across{};  // |o_{k+1} − o_k|, and its part across axis k
    for (int k = 0; k < Dof; ++k) {
      const auto u = static_cast<std::size_t>(k);
      if (d_.joints) {
        const AxisJoint& j = (*d_.joints)[u];
        const geometry::Vec3 t = j.post.translation();
        full[u] = t.norm();
        across[u] = (t - j.axis.dot(t) * j.axis).norm();
        if (prismatic(k)) full[u] += std::max(std::abs(d_.lower[k]), std::abs(d_.upper[k]));
      } else {
        full[u] = std::sqrt(d_.dh[u].a * d_.dh[u].a + d_.dh[u].d * d_.dh[u].d);
        across[u] = std::abs(d_.dh[u].a);
      }
    }
    motion_bounds_.assign(d_.bodies.size() * Dof, 0.0);
    for (std::size_t b = 0; b < d_.bodies.size(); ++b) {
      const Body& body = d_.bodies[b];
      double r = body.offset.translation().norm() + geometry::boundingRadius(body.shape);
      for (int i = body.link - 1; i >= 0; --i) {  // r bounds |p − o_{i+1}| here
        const auto u = static_cast<std::size_t>(i);
        motion_bounds_[b * Dof + u] = prismatic(i) ? 1.0 : across[u] + r;
        r += full[u];
      }
    }
  }

  void validateJoint(const std::string& who, int i) {
    const auto k = static_cast<std::size_t>(i);
    const AxisJoint& j = (*d_.joints)[k];
    const std::string at = who + "joints[" + std::to_string(i) + "] ";
    if (!j.axis.allFinite() || std::abs(j.axis.norm() - 1.0) > 1e-9)
      throw std::invalid_argument(at + "axis is not a finite unit vector");
    if (!j.post.matrix().allFinite()) throw std::invalid_argument(at + "post is not finite");
    coordinate_[k] = detail::coordinateAxis(j.axis, sign_[k]);
  }

  // Column j moves about (along) joint j+1's axis, constant in frame j: [u × (p − o_j); u]
  // for a revolute joint, [u; 0] for a prismatic one.
  void axisJacobian(const geometry::Pose* X, int link, const geometry::Vec3& p, Jacobian& J) const {
    for (int j = 0; j < link; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const auto& F = X[j];
      const AxisJoint& joint = (*d_.joints)[k];
      const geometry::Vec3 u = coordinate_[k] >= 0
                                   ? geometry::Vec3(sign_[k] * F.linear().col(coordinate_[k]))
                                   : geometry::Vec3(F.linear() * joint.axis);
      if (joint.type == JointType::Prismatic) {
        J.template block<3, 1>(0, j) = u;
        continue;
      }
      J.template block<3, 1>(0, j) = u.cross(p - F.translation());
      J.template block<3, 1>(3, j) = u;
    }
  }

  void forwardAxis(const Configuration& q, geometry::Pose* X) const {
    Eigen::Matrix3d R;
    geometry::Vec3 t;
    for (int i = 0; i < Dof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const AxisJoint& j = (*d_.joints)[k];
      if (coordinate_[k] == 2 && j.type == JointType::Revolute) {
        // Rz(±q)·post written out here, the common case (axisJointTransform's rows 0, 1): through
        // that call and its switch the URDF WAM's bodyPoses took a quarter longer than DH's.
        const double th = sign_[k] * q[i];
        const double c = std::cos(th), s = std::sin(th);
        const auto& M = j.post.matrix();
        R << c * M(0, 0) - s * M(1, 0), c * M(0, 1) - s * M(1, 1), c * M(0, 2) - s * M(1, 2),
            s * M(0, 0) + c * M(1, 0), s * M(0, 1) + c * M(1, 1), s * M(0, 2) + c * M(1, 2),
            M(2, 0), M(2, 1), M(2, 2);
        t << c * M(0, 3) - s * M(1, 3), s * M(0, 3) + c * M(1, 3), M(2, 3);
      } else {
        axisJointTransform(j, coordinate_[k], sign_[k], q[i], R, t);
      }
      const geometry::Pose& P = X[i];
      geometry::Pose& N = X[i + 1];
      N.linear().noalias() = P.linear() * R;
      N.translation().noalias() = P.linear() * t;
      N.translation() += P.translation();
      N.makeAffine();
    }
  }

  void forward(const Configuration& q, geometry::Pose* X) const {
    X[0] = d_.base;
    if (d_.joints) {
      forwardAxis(q, X);
      return;
    }
    for (int i = 0; i < Dof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const DhParameters& p = d_.dh[k];
      const double th = q[i] + p.theta_offset;
      const double ct = std::cos(th), st = std::sin(th);
      const double ca = cos_alpha_[k], sa = sin_alpha_[k];
      // Rz(θ)·Tz(d)·Tx(a)·Rx(α) in closed form.
      Eigen::Matrix3d R;
      R << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca;
      const geometry::Vec3 t(p.a * ct, p.a * st, p.d);
      const geometry::Pose& P = X[i];
      geometry::Pose& N = X[i + 1];
      N.linear().noalias() = P.linear() * R;
      N.translation().noalias() = P.linear() * t;
      N.translation() += P.translation();
      N.makeAffine();
    }
  }

  Description d_;
  std::array<double, Dof> cos_alpha_{};
  std::array<double, Dof> sin_alpha_{};
  std::array<int, Dof> coordinate_{};  ///< axis joints: k when the axis is ±e_k, else -1
  std::array<double, Dof> sign_{};
  std::vector<double> motion_bounds_;  ///< bodies x Dof, row-major
};

}  // namespace ece::robot

// ece/robot/robot.hpp — what the planners need from a robot, stated as a concept.
//
// Usage:
//   template <ece::robot::Robot R> void f(const R& robot, const typename R::Configuration& q) {
//     std::vector<ece::geometry::Pose> X(robot.bodies().size());
//     robot.bodyPoses(q, X);               // world pose of every collision body
//     auto J = robot.jacobian(q, robot.toolLink(), robot.toolPose(q).translation());
//   }
//
// A robot model is immutable (Pinocchio's Model): it holds kinematics, limits and the
// collision bodies; a configuration is a fixed-size Eigen vector. Bodies flagged as sensors
// are the only parts allowed to touch the environment (paper §3, C_valid).
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ece/geometry/shapes.hpp"

namespace ece::robot {

/// A collision body rigidly attached to a link of the robot.
struct Body {
  std::string name;
  int link = 0;  ///< index into linkPoses(); the last link carries the tool
  geometry::Shape shape;
  geometry::Pose offset = geometry::Pose::Identity();  ///< body frame in the link frame
  bool is_sensor = false;  ///< may touch the environment (tactile patch, ball tool)
};

/// Pairs of bodies that may not touch each other (self-collision), by body index.
using SelfCollisionPairs = std::vector<std::pair<int, int>>;

template <class R>
concept Robot = requires(const R& r, const typename R::Configuration& q, int link,
                         const geometry::Vec3& p, std::span<geometry::Pose> out) {
  typename R::Configuration;
  typename R::Jacobian;
  { R::kDof } -> std::convertible_to<int>;
  { r.name() } -> std::convertible_to<std::string>;
  { r.lowerLimits() } -> std::convertible_to<typename R::Configuration>;
  { r.upperLimits() } -> std::convertible_to<typename R::Configuration>;
  { r.linkCount() } -> std::convertible_to<int>;
  { r.toolLink() } -> std::convertible_to<int>;
  /// World pose of the tool frame (TCP).
  { r.toolPose(q) } -> std::convertible_to<geometry::Pose>;
  /// World pose of every link frame, out.size() == linkCount().
  r.linkPoses(q, out);
  /// Geometric Jacobian (rows: linear velocity of world point p fixed to `link`, then
  /// angular velocity), 6 x kDof, in the world frame.
  { r.jacobian(q, link, p) } -> std::convertible_to<typename R::Jacobian>;
  { r.bodies() } -> std::convertible_to<std::span<const Body>>;
  /// World pose of every body, out.size() == bodies().size().
  r.bodyPoses(q, out);
  { r.selfCollisionPairs() } -> std::convertible_to<const SelfCollisionPairs&>;
  /// Swept-motion bounds, row-major bodies() x kDof: no point of body b moves farther than
  /// Σ_j |Δq_j| · bound(b, j) along any joint path whose joint j travels |Δq_j|, from any
  /// configuration (metres per radian or per metre). Collision checkers certify free motion
  /// with it (Schwarzer, Saha & Latombe 2005, "Adaptive dynamic collision checking").
  { r.motionBounds() } -> std::convertible_to<std::span<const double>>;
  // Customisation points: what generic code (workspace guidance, CET's sampling) may exploit.
  /// A planar Cartesian robot: its tool moves in the world x–y plane, the joint box is its
  /// reach and configurationAtTool is exact (the planar gripper problems).
  { R::kPlanar } -> std::convertible_to<bool>;
  /// The configuration whose tool is at p, within the limits, when the tool position fixes q
  /// (a Cartesian robot); std::nullopt when only an iterative inverse exists.
  { r.configurationAtTool(p) } -> std::same_as<std::optional<typename R::Configuration>>;
};

/// True when every joint is inside its limits (inclusive).
template <Robot R>
bool withinLimits(const R& r, const typename R::Configuration& q) {
  return (q.array() >= r.lowerLimits().array()).all() &&
         (q.array() <= r.upperLimits().array()).all();
}

}  // namespace ece::robot

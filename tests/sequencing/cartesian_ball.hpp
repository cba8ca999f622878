// A Cartesian ball robot for the sequencing tests: the simplest point-like sensor.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ece/robot/robot.hpp"

namespace ece::test {

/// A ball of radius 0.02 on three prismatic joints (x, y, z): the simplest point-like sensor.
class CartesianBall {
 public:
  static constexpr int kDof = 3;
  static constexpr bool kPlanar = false;
  using Configuration = Eigen::Vector3d;
  using Jacobian = Eigen::Matrix<double, 6, 3>;
  CartesianBall() {
    ece::robot::Body b;
    b.name = "ball";
    b.link = 0;
    b.shape = geometry::Sphere{0.02};
    b.is_sensor = true;
    bodies_.push_back(b);
  }
  const std::string& name() const { return name_; }
  Configuration lowerLimits() const { return Configuration::Constant(-1.0); }
  Configuration upperLimits() const { return Configuration::Constant(1.0); }
  int linkCount() const { return 1; }
  int toolLink() const { return 0; }
  std::span<const ece::robot::Body> bodies() const { return bodies_; }
  const ece::robot::SelfCollisionPairs& selfCollisionPairs() const { return pairs_; }
  /// Each prismatic joint moves the ball by exactly its own travel.
  std::span<const double> motionBounds() const { return bounds_; }
  std::optional<Configuration> configurationAtTool(const ece::geometry::Vec3& p) const { return p; }
  ece::geometry::Pose toolPose(const Configuration& q) const {
    ece::geometry::Pose X = ece::geometry::Pose::Identity();
    X.translation() = q;
    return X;
  }
  void linkPoses(const Configuration& q, std::span<ece::geometry::Pose> out) const {
    out[0] = toolPose(q);
  }
  void bodyPoses(const Configuration& q, std::span<ece::geometry::Pose> out) const {
    out[0] = toolPose(q);
  }
  Jacobian jacobian(const Configuration&, int, const ece::geometry::Vec3&) const {
    Jacobian J = Jacobian::Zero();
    J.topRows<3>().setIdentity();
    return J;
  }

 private:
  std::string name_ = "cartesian_ball";
  std::vector<ece::robot::Body> bodies_;
  ece::robot::SelfCollisionPairs pairs_;
  std::array<double, 3> bounds_{1.0, 1.0, 1.0};
};
static_assert(ece::robot::Robot<CartesianBall>);

}  // namespace ece::test

// ece/robot/planar_gripper.hpp — the 2-DOF planar gripper of the Hsiao-style grasping tasks.
//
// Usage:
//   ece::robot::PlanarGripper g;                       // limits ±2.5, tool at z 0.5
//   ece::robot::PlanarGripper::Configuration q(0.08, -1.65);
//   std::vector<ece::geometry::Pose> X(g.bodies().size());
//   g.bodyPoses(q, X);
//
// Two prismatic joints along world x and y: q is the palm centre, and the tool frame is
// axis-aligned at (q0, q1, z0) + base_offset (RL box-2d-050505.xml; notes:
// original-implementation §5.1). The gripper is one rigid link (index 0) carrying five
// 0.5-thick boxes; the fingers and tips are tactile sensors, the palm is not.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ece/geometry/shapes.hpp"
#include "ece/robot/robot.hpp"

namespace ece::robot {

class PlanarGripper {
 public:
  static constexpr int kDof = 2;
  /// The tool moves in the x–y plane; q is its position (up to the tool offset).
  static constexpr bool kPlanar = true;
  using Configuration = Eigen::Vector2d;
  using Jacobian = Eigen::Matrix<double, 6, 2>;

  /// Height of the tool frame above the base offset (the original's world offset z 0.5).
  static constexpr double kDefaultToolHeight = 0.5;

  /// Throws std::invalid_argument when a limit interval is empty or not finite.
  explicit PlanarGripper(const geometry::Vec3& base_offset = geometry::Vec3::Zero(),
                         const Configuration& lower = Configuration::Constant(-2.5),
                         const Configuration& upper = Configuration::Constant(2.5))
      : offset_(base_offset + geometry::Vec3(0, 0, kDefaultToolHeight)),
        lower_(lower),
        upper_(upper) {
    for (int i = 0; i < kDof; ++i)
      if (!std::isfinite(lower_[i]) || !std::isfinite(upper_[i]) || lower_[i] > upper_[i])
        throw std::invalid_argument("PlanarGripper: limits of joint " + std::to_string(i + 1) +
                                    " [" + std::to_string(lower_[i]) + ", " +
                                    std::to_string(upper_[i]) + "] are not a finite interval");
    if (!offset_.allFinite()) throw std::invalid_argument("PlanarGripper: base_offset not finite");
    // Centre (x, y) and size (w, h) in the tool frame, from RL's 2d-gripper.wrl.
    struct Part {
      const char* name;
      double x, y, w, h;
      bool sensor;
    };
    constexpr std::array<Part, 5> parts = {{{"palm", 0.0, 0.0, 0.5, 0.5, false},
                                            {"left_finger", -0.370, -0.296, 0.246, 0.759, true},
                                            {"left_tip", -0.370, -0.711, 0.1326, 0.0916, true},
                                            {"right_finger", 0.368, -0.290, 0.2463, 0.759, true},
                                            {"right_tip", 0.371, -0.688, 0.1326, 0.0916, true}}};
    for (const Part& p : parts) {
      Body b;
      b.name = p.name;
      b.link = 0;
      b.shape = geometry::Box{geometry::Vec3(0.5 * p.w, 0.5 * p.h, 0.5 * kThickness)};
      b.offset = geometry::Pose::Identity();
      b.offset.translation() = geometry::Vec3(p.x, p.y, 0.0);
      b.is_sensor = p.sensor;
      bodies_.push_back(std::move(b));
    }
    motion_bounds_.assign(bodies_.size() * kDof, 1.0);  // a translation moves every point by |Δq|
  }

  const std::string& name() const { return name_; }
  const Configuration& lowerLimits() const { return lower_; }
  const Configuration& upperLimits() const { return upper_; }
  int linkCount() const { return 1; }
  int toolLink() const { return 0; }
  std::span<const Body> bodies() const { return bodies_; }
  /// Rigid: no part can touch another.
  const SelfCollisionPairs& selfCollisionPairs() const { return pairs_; }
  /// World position of the tool frame at q = 0.
  const geometry::Vec3& toolOffset() const { return offset_; }
  /// q = the tool's (x, y) less the tool offset, clamped to the limits (exact inverse).
  std::optional<Configuration> configurationAtTool(const geometry::Vec3& p) const {
    const geometry::Vec3 q = p - offset_;
    return Configuration(q.x(), q.y()).cwiseMax(lower_).cwiseMin(upper_);
  }

  geometry::Pose toolPose(const Configuration& q) const {
    geometry::Pose X = geometry::Pose::Identity();
    X.translation() = offset_ + geometry::Vec3(q[0], q[1], 0.0);
    return X;
  }

  void linkPoses(const Configuration& q, std::span<geometry::Pose> out) const {
    if (out.size() != 1)
      throw std::invalid_argument("PlanarGripper::linkPoses: out.size() " +
                                  std::to_string(out.size()) + " != linkCount() 1");
    out[0] = toolPose(q);
  }

  /// Body frames are pure translations of the tool frame, so only translations are summed.
  void bodyPoses(const Configuration& q, std::span<geometry::Pose> out) const {
    if (out.size() != bodies_.size())
      throw std::invalid_argument("PlanarGripper::bodyPoses: out.size() " +
                                  std::to_string(out.size()) + " != bodies().size() " +
                                  std::to_string(bodies_.size()));
    const geometry::Vec3 t = offset_ + geometry::Vec3(q[0], q[1], 0.0);
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      out[i].setIdentity();
      out[i].translation() = t + bodies_[i].offset.translation();
    }
  }

  /// Every body moves exactly as the joints do: bound 1 per metre of either joint.
  std::span<const double> motionBounds() const { return motion_bounds_; }

  /// Every point of the gripper translates with (q0, q1); no rotation.
  Jacobian jacobian(const Configuration& /*q*/, int link, const geometry::Vec3& /*p*/) const {
    if (link != 0)
      throw std::invalid_argument("PlanarGripper::jacobian: link " + std::to_string(link) +
                                  " not in 0..0");
    Jacobian J = Jacobian::Zero();
    J(0, 0) = 1.0;
    J(1, 1) = 1.0;
    return J;
  }

 private:
  static constexpr double kThickness = 0.5;

  std::string name_ = "planar_gripper";
  geometry::Vec3 offset_;
  Configuration lower_, upper_;
  std::vector<Body> bodies_;
  SelfCollisionPairs pairs_;
  std::vector<double> motion_bounds_;
};

}  // namespace ece::robot

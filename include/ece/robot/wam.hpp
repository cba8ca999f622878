// ece/robot/wam.hpp — the Barrett WAM 7-DOF arm with the RBO ball end-effector.
//
// Usage:
//   auto wam = ece::robot::makeBarrettWam({0, 0, -0.195});   // the real-wall runs' offset
//   ece::geometry::Vec3 tcp = wam.toolPose(q).translation();   // the ball centre
//
// Kinematics: standard DH of RL's barrett-wam-wrist.xml (notes: original-implementation §5.2,
// benchmark-problems §4.1), θ offsets 0, d7 = 0.06, tool +0.135 along z7 (the ball centre).
// The collision model is a hand-made set of spheres and capsules (no meshes); the only
// sensor is the 0.025 ball at the TCP, as in the original (paper §8, wall task).
#pragma once

#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "ece/geometry/shapes.hpp"
#include "ece/robot/robot.hpp"
#include "ece/robot/serial_chain.hpp"

namespace ece::robot {

using BarrettWam = SerialChain<7>;

/// Which published joint limits to use.
///  * Rbo: RL/RBO barrett-wam-wrist.xml, in degrees ±150, ±114.5, ±166, [−28.5, 180],
///    [−274.5, 72.75], ±90, ±134.5. The paper's wall problems come from these files.
///  * Urdf: the ROS barrett URDF, in rad ±2.6, ±1.985, ±2.8, [−0.9, π], [−4.8, 1.3],
///    ±1.5707, ±2.95 (J7 reduced from 3 for safety in that file).
enum class WamLimits { Rbo, Urdf };

/// Distance along z7 from the ball centre to the foremost point of any non-sensor body;
/// larger than the 0.05–0.06 recess depth of the wall scenes, so the ball can reach the
/// recess floor without the hand touching the front panel.
inline constexpr double kWamBallClearance = 0.07;

/// The WAM with its base frame translated by base_offset in the world.
inline BarrettWam makeBarrettWam(const geometry::Vec3& base_offset = geometry::Vec3::Zero(),
                                 WamLimits limits = WamLimits::Rbo) {
  using geometry::Capsule;
  using geometry::Pose;
  using geometry::Sphere;
  using geometry::Vec3;
  constexpr double deg = std::numbers::pi / 180.0;
  constexpr double h = std::numbers::pi / 2.0;

  BarrettWam::Description d;
  d.name = "barrett_wam";
  d.dh = {{{0.346, 0.0, -h, 0.0},
           {0.0, 0.0, h, 0.0},
           {0.55, 0.045, -h, 0.0},
           {0.0, -0.045, h, 0.0},
           {0.3, 0.0, -h, 0.0},
           {0.0, 0.0, h, 0.0},
           {0.06, 0.0, 0.0, 0.0}}};
  d.base = Pose::Identity();
  d.base.translation() = base_offset;
  constexpr double tcp = 0.135;
  d.tool = Pose::Identity();
  d.tool.translation() = Vec3(0, 0, tcp);
  if (limits == WamLimits::Rbo) {
    d.lower << -150, -114.5, -166, -28.5, -274.5, -90, -134.5;
    d.upper << 150, 114.5, 166, 180, 72.75, 90, 134.5;
    d.lower *= deg;
    d.upper *= deg;
  } else {
    d.lower << -2.6, -1.985, -2.8, -0.9, -4.8, -1.5707, -2.95;
    d.upper << 2.6, 1.985, 2.8, std::numbers::pi, 1.3, 1.5707, 2.95;
  }

  auto at = [](double x, double y, double z) {
    Pose p = Pose::Identity();
    p.translation() = Vec3(x, y, z);
    return p;
  };
  // Frames: 0 base (z up), 1–2 at the shoulder (z2 along the upper arm), 3 at the elbow
  // (offset 0.045 from both arm axes), 4 elbow (z4 along the forearm), 5–6 at the wrist
  // centre (z6 toward the flange), 7 at the flange.
  constexpr double hand_r = 0.043;
  constexpr double hand_top = tcp - kWamBallClearance - hand_r;  // segment end on z7
  d.bodies = {
      {"base", 0, Sphere{0.15}, at(0, 0, 0.346), false},  // shoulder housing, J1/J2 invariant
      {"upper_arm", 2, Capsule{0.06, 0.275}, at(0, 0, 0.275), false},
      {"elbow", 3, Sphere{0.06}, at(0, 0, 0), false},
      {"forearm", 4, Capsule{0.05, 0.15}, at(0, 0, 0.15), false},
      {"wrist", 6, Capsule{0.045, 0.03}, at(0, 0, 0.03), false},  // wrist centre to flange
      {"hand", 7, Capsule{hand_r, 0.5 * hand_top}, at(0, 0, 0.5 * hand_top), false},
      {"ball_sensor", 7, Sphere{0.025}, at(0, 0, tcp), true},
  };
  // Bodies that touch through a joint at every configuration are never checked: the
  // shoulder sphere holds the upper arm's root, the elbow offset (0.09 when folded) is
  // below the arm radii, and the forearm's end sits in the hand/wrist at every J5–J7.
  const std::vector<std::pair<std::string, std::string>> never = {
      {"base", "upper_arm"}, {"upper_arm", "forearm"}, {"forearm", "wrist"}, {"forearm", "hand"}};
  d.self_collision_pairs = pairsByLinkGap(d.bodies, 2, never);
  return BarrettWam(std::move(d));
}

}  // namespace ece::robot

// ece/granular/shovel.hpp — the kinematic shovel end effector of §7 (fingers tilted at theta).
//
// Usage:
//   ece::granular::Shovel sh(world, material, {.theta = 15 * pi / 180});
//   sh.update(tip, yaw, 0.0);                          // tip on the table, fingers along yaw
//   sh.update(tip, yaw, phi, tip_velocity, phi_rate);  // once per step while scripting a path
//
// Geometry (our stand-in for the paper's unspecified shovel; docs/granular.md): a finger plate
// (width x length x thickness) whose front bottom edge ("tip") touches the table and which
// rises backwards at theta to the knuckle line; a horizontal palm plate behind the knuckles;
// a vertical back plate. Closing the fingers rotates the finger plate about the knuckle line
// by phi (tip up). Hand frame: x forward (fingers point +x), y left, z up; origin at the tip.
#pragma once

#include <cmath>
#include <numbers>

#include "ece/granular/world.hpp"

namespace ece::granular {

struct ShovelGeometry {
  double width = 0.09;          ///< lateral size, about an RBO Hand 2 palm; one ball across [m]
  double finger_length = 0.07;  ///< along the slope [m]
  double palm_length = 0.05;
  double back_height = 0.06;
  double thickness = 0.004;
  double theta = 15.0 * std::numbers::pi / 180.0;  ///< finger slope (paper: 15 deg in simulation)
};

class Shovel {
 public:
  Shovel(World& world, int material, ShovelGeometry g = {}) : world_(world), g_(g) {
    const Mat3 I = Mat3::Identity();
    fingers_ =
        world.addBox(Vec3::Zero(), I, Vec3(g.finger_length / 2, g.width / 2, g.thickness / 2),
                     material, true, "shovel_fingers");
    palm_ = world.addBox(Vec3::Zero(), I, Vec3(g.palm_length / 2, g.width / 2, g.thickness / 2),
                         material, true, "shovel_palm");
    back_ = world.addBox(Vec3::Zero(), I, Vec3(g.thickness / 2, g.width / 2, g.back_height / 2),
                         material, true, "shovel_back");
  }
  const ShovelGeometry& geometry() const { return g_; }
  int fingers() const { return fingers_; }
  int palm() const { return palm_; }
  int back() const { return back_; }

  /// Knuckle line (top back edge of the finger plate at phi = 0) in the hand frame.
  Vec3 knuckleLocal() const {
    const double c = std::cos(g_.theta), s = std::sin(g_.theta);
    return Vec3(-g_.finger_length * c + g_.thickness * s, 0,
                g_.finger_length * s + g_.thickness * c);
  }

  /// Places the hand (tip position, yaw of the finger direction, closing angle phi) and gives
  /// the world the matching body velocities.
  void update(const Vec3& tip, double yaw, double phi, const Vec3& tip_velocity = Vec3::Zero(),
              double phi_rate = 0.0) {
    tip_ = tip;
    yaw_ = yaw;
    phi_ = phi;
    const Mat3 Rh = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 K = tip + Rh * knuckleLocal();
    // Finger plate: direction a from knuckle to tip; theta_eff = theta - phi (tip rises with phi).
    const double te = g_.theta - phi;
    const Vec3 a_l(std::cos(te), 0, -std::sin(te)), n_l(std::sin(te), 0, std::cos(te));
    Mat3 Rf_l;
    Rf_l.col(0) = a_l;
    Rf_l.col(1) = Vec3::UnitY();
    Rf_l.col(2) = n_l;
    const Vec3 cf = K + Rh * (a_l * (g_.finger_length / 2) - n_l * (g_.thickness / 2));
    const Vec3 w_f = Rh * Vec3(0, -phi_rate, 0);  // d a / d phi = n  <=>  omega = -phi_dot y
    world_.setKinematicState(fingers_, cf, Rh * Rf_l, tip_velocity + w_f.cross(cf - K), w_f);
    const Vec3 cp = K + Rh * Vec3(-g_.palm_length / 2, 0, -g_.thickness / 2);
    world_.setKinematicState(palm_, cp, Rh, tip_velocity, Vec3::Zero());
    const Vec3 cb =
        K + Rh * Vec3(-g_.palm_length - g_.thickness / 2, 0, g_.back_height / 2 - g_.thickness);
    world_.setKinematicState(back_, cb, Rh, tip_velocity, Vec3::Zero());
  }

  /// Force the spheres exerted on the whole hand in the last step.
  Vec3 contactForce() const {
    return world_.body(fingers_).force + world_.body(palm_).force + world_.body(back_).force;
  }
  int contacts() const {
    return world_.body(fingers_).contacts + world_.body(palm_).contacts +
           world_.body(back_).contacts;
  }

  /// Grain centre projected into the hand frame (x forward from the tip, y left).
  Vec3 toHand(const Vec3& x) const {
    return Eigen::AngleAxisd(-yaw_, Vec3::UnitZ()).toRotationMatrix() * (x - tip_);
  }
  /// Roll success test of §7: the centre of mass lies above the fingers or palm footprint.
  bool aboveHand(const Vec3& x) const {
    const Vec3 p = toHand(x);
    const double back = knuckleLocal().x() - g_.palm_length;
    return p.x() <= 0 && p.x() >= back && std::abs(p.y()) <= g_.width / 2;
  }
  Vec3 tip() const { return tip_; }
  double yaw() const { return yaw_; }

 private:
  World& world_;
  ShovelGeometry g_;
  int fingers_ = -1, palm_ = -1, back_ = -1;
  Vec3 tip_ = Vec3::Zero();
  double yaw_ = 0.0, phi_ = 0.0;
};

}  // namespace ece::granular

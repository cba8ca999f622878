// ece/granular/trial.hpp — one pile-grasping trial of §7: build a pile, shovel into it, grasp.
//
// Usage:
//   ece::granular::TrialConfig c{.balls = 15, .ball_mass = 0.18};
//   ece::granular::TrialResult r = ece::granular::run_trial(c, seed);
//   // r.roll_success, r.grasped, r.stop_reason ...
//
// Strategy (§7, Fig. "grasp strategy"): lower the hand to the table in front of the pile,
// slide at 0.1 m/s along the approach direction (alpha = beta = 0, theta = 15 deg) until 30 cm
// or a filtered opposing contact force of 17 N (or the finger tip reaching a wall), hold,
// evaluate roll success (a centre of mass above the hand, off the table), then "close": rotate
// the finger plate tip-up by theta + 45 deg about the knuckles in 0.5 s, lift 10 cm in 0.5 s,
// hold 0.5 s; a ball still >= 5 cm above the table is grasped.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <ece/granular/pile.hpp>
#include <ece/granular/shovel.hpp>
#include <ece/granular/world.hpp>

namespace ece::granular {

struct TrialConfig {
  int balls = 15;
  double ball_mass = 0.18;
  double radius = 0.027;
  double kappa =
      0.4;  ///< PyBullet gives spheres solid-sphere inertia; 0.55-0.6 for real tennis balls
  Layout layout = Layout::free;
  bool diagonal_approach = false;
  bool object_centred = false;
  CombineRule rule = CombineRule::pybullet;
  double dt = 0.0;             ///< 0: automatic (notes §2.6)
  double dt_scale = 1.0;       ///< multiplies the automatic dt (convergence checks)
  double body_damping = 0.04;  ///< PyBullet's default linear/angular damping (pybullet rule only)
  ShovelGeometry shovel{};
  double speed = 0.1, slide = 0.30, force_limit = 17.0, start_gap = 0.06;
  double wall_stop = 0.003;  ///< finger tip this close to a wall counts as a contact-force stop
  bool keep_positions = false;
};

struct TrialResult {
  std::uint64_t seed = 0;
  bool roll_success = false;
  int on_hand = 0;          ///< balls above the hand after the slide
  int grasped = 0;          ///< balls held after closing and lifting
  std::string stop_reason;  ///< "distance", "force" or "wall"
  double slide_distance = 0.0, peak_force = 0.0;
  double dt = 0.0, sim_time = 0.0, wall_seconds = 0.0;
  double settle_1 = 0.0, settle_2 = 0.0;
  long sphere_steps = 0;
  std::vector<Vec3> before, after;  ///< ball centres before the push and at the end of the slide
  Vec3 hand_tip = Vec3::Zero();
  double hand_yaw = 0.0, hand_width = 0.0;
  double frame_side = 0.0;
};

/// Trial seed from the study seed, the condition and the trial index (splitmix64 mixing).
inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t condition, std::uint64_t trial) {
  auto sm = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  return sm(sm(sm(seed) + condition) + trial);
}

namespace detail {
inline double point_box_distance(const Body& b, const Vec3& p) {
  const Vec3 pl = b.rotation.transpose() * (p - b.center);
  return (pl.cwiseAbs() - b.half_extents).cwiseMax(0.0).norm();
}
}  // namespace detail

inline TrialResult run_trial(const TrialConfig& c, std::uint64_t seed) {
  const auto wall0 = std::chrono::steady_clock::now();
  TrialResult res;
  res.seed = seed;
  WorldOptions wo;
  wo.rule = c.rule;
  wo.dt = c.dt;
  wo.max_impact_speed = 2.5;
  if (c.rule == CombineRule::pybullet) wo.linear_damping = wo.angular_damping = c.body_damping;
  if (wo.dt <= 0 && c.dt_scale != 1.0) {
    // The automatic dt depends only on the ball/surface pairs, so a one-ball probe gives it.
    World probe(wo);
    const int pb = probe.add_material(tennis_ball(c.ball_mass, c.radius, c.kappa));
    const int ps = probe.add_material(rigid_surface("surface"));
    probe.add_half_space(Vec3::Zero(), Vec3::UnitZ(), ps);
    probe.add_sphere(Vec3(0, 0, 1), c.radius, pb);
    probe.add_sphere(Vec3(0, 0, 2), c.radius, pb);
    probe.finalize();
    wo.dt = probe.dt() * c.dt_scale;
  }
  World w(wo);
  Material ball_m = tennis_ball(c.ball_mass, c.radius, c.kappa), surf_m = rigid_surface("surface");
  if (c.rule == CombineRule::physical) {
    // Physical reading of the paper's numbers: rolling/spinning 0.001 m lever -> mu_r = 0.001 / r.
    for (Material* m : {&ball_m, &surf_m})
      m->rolling_friction = m->spinning_friction = 0.001 / c.radius;
  }
  const int ball = w.add_material(ball_m);
  const int surf = w.add_material(surf_m);
  PileSpec spec;
  spec.balls = c.balls;
  spec.radius = c.radius;
  spec.layout = c.layout;
  spec.diagonal_approach = c.diagonal_approach;
  PileScene scene = build_scene(w, spec, surf);
  Shovel hand(w, surf, c.shovel);
  for (int b : {hand.fingers(), hand.palm(), hand.back()}) w.set_enabled(b, false);
  std::mt19937_64 rng(seed);
  for (const Vec3& x : drop_positions(spec, scene.side, rng)) w.add_sphere(x, c.radius, ball);
  w.finalize();
  res.dt = w.dt();
  res.frame_side = scene.side;
  res.settle_1 = settle(w, spec);
  for (int f : scene.frame) w.set_enabled(f, false);
  res.settle_2 = settle(w, spec);
  if (c.keep_positions)
    for (const Sphere& s : w.spheres()) res.before.push_back(s.x);

  // Approach line through the frame centre (pile-centred) or through a perimeter ball at the
  // index-middle finger gap, i.e. W/4 left of the hand's centre line (object-centred).
  const Vec3 d = scene.approach, l = Vec3::UnitZ().cross(d);
  const bool diag = std::abs(d.x()) < 0.99;
  const double extent = diag ? scene.side / std::sqrt(2.0) : scene.side / 2;
  double offset = 0.0;
  if (c.object_centred) {
    double best = std::numeric_limits<double>::infinity();
    for (const Sphere& s : w.spheres()) {
      const Vec3 q = s.x - scene.center;
      if (s.x.z() > 1.5 * c.radius || std::abs(q.dot(l)) > scene.side / 4) continue;
      if (q.dot(d) < best) {
        best = q.dot(d);
        offset = q.dot(l) - c.shovel.width / 4;
      }
    }
  }
  const double yaw = std::atan2(d.y(), d.x());
  Vec3 tip = scene.center + l * offset - d * (extent + c.start_gap);
  for (int b : {hand.fingers(), hand.palm(), hand.back()}) w.set_enabled(b, true);
  // Lower from 3 cm.
  const double h0 = 0.03;
  const long n_lower = std::lround(h0 / c.speed / w.dt());
  for (long k = 0; k < n_lower; ++k) {
    hand.update(tip + Vec3(0, 0, h0 * (1.0 - static_cast<double>(k) / n_lower)), yaw, 0.0,
                Vec3(0, 0, -c.speed));
    w.step();
  }
  // Slide.
  double filt = 0.0, travelled = 0.0;
  const double alpha = w.dt() / (0.01 + w.dt());
  res.stop_reason = "distance";
  while (travelled < c.slide) {
    hand.update(tip + d * travelled, yaw, 0.0, d * c.speed);
    w.step();
    travelled += c.speed * w.dt();
    filt += alpha * (-hand.contact_force().dot(d) - filt);
    res.peak_force = std::max(res.peak_force, filt);
    if (filt >= c.force_limit) {
      res.stop_reason = "force";
      break;
    }
    bool near_wall = false;
    const Vec3 front = tip + d * travelled;
    for (int wi : scene.walls)
      for (double side : {-0.5, 0.5})
        near_wall = near_wall || detail::point_box_distance(
                                     w.body(wi), front + l * (side * c.shovel.width)) < c.wall_stop;
    if (near_wall) {
      res.stop_reason = "wall";
      break;
    }
  }
  res.slide_distance = travelled;
  tip += d * travelled;
  auto hold = [&](double T, double phi) {
    const long n = std::lround(T / w.dt());
    for (long k = 0; k < n; ++k) {
      hand.update(tip, yaw, phi);
      w.step();
    }
  };
  hold(0.3, 0.0);
  for (const Sphere& s : w.spheres())
    if (hand.above_hand(s.x) && s.x.z() > c.radius + 0.002) ++res.on_hand;
  res.roll_success = res.on_hand > 0;
  if (c.keep_positions)
    for (const Sphere& s : w.spheres()) res.after.push_back(s.x);
  res.hand_tip = tip;
  res.hand_yaw = yaw;
  res.hand_width = c.shovel.width;
  // Close: rotate the finger plate tip-up about the knuckles.
  const double phi_end = c.shovel.theta + 45.0 * std::numbers::pi / 180.0, t_close = 0.5;
  const long n_close = std::lround(t_close / w.dt());
  for (long k = 0; k < n_close; ++k) {
    hand.update(tip, yaw, phi_end * static_cast<double>(k) / n_close, Vec3::Zero(),
                phi_end / t_close);
    w.step();
  }
  // Lift 10 cm, then hold.
  const double lift = 0.10, v_lift = 0.2;
  const long n_lift = std::lround(lift / v_lift / w.dt());
  for (long k = 0; k < n_lift; ++k) {
    hand.update(tip + Vec3(0, 0, lift * static_cast<double>(k) / n_lift), yaw, phi_end,
                Vec3(0, 0, v_lift));
    w.step();
  }
  tip += Vec3(0, 0, lift);
  hold(0.5, phi_end);
  for (const Sphere& s : w.spheres())
    if (s.x.z() > c.radius + 0.05) ++res.grasped;
  res.sim_time = w.time();
  res.sphere_steps = w.steps() * static_cast<long>(w.spheres().size());
  res.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace ece::granular

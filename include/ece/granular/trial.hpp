// ece/granular/trial.hpp — one pile-grasping trial of §7: build a pile, shovel into it, grasp.
//
// Usage:
//   ece::granular::TrialConfig c{.balls = 15, .ball_mass = 0.18};
//   ece::granular::TrialResult r = ece::granular::runTrial(c, seed);
//   // r.roll_success, r.grasped, r.stop_reason ...
//
// Strategy (§7, Fig. "grasp strategy"), an ECE sequence (strategy.hpp) the trial executes: by
// default lower the hand to the table in front of the pile, slide at 0.1 m/s along the approach
// direction (alpha = beta = 0, theta = 15 deg) until 30 cm or a filtered opposing contact force of
// 17 N (or the finger tip reaching a wall), hold, evaluate roll success (a centre of mass above
// the hand, off the table), then "close": rotate the finger plate tip-up by theta + 45 deg about
// the knuckles in 0.5 s, lift 10 cm in 0.5 s, hold 0.5 s; a ball still >= 5 cm above the table
// is grasped. `TrialConfig::sequence` replaces that sequence.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/clump_presets.hpp"
#include "ece/granular/pile.hpp"
#include "ece/granular/shovel.hpp"
#include "ece/granular/strategy.hpp"
#include "ece/granular/world.hpp"

namespace ece::granular {

struct TrialConfig {
  int balls = 15;
  double ball_mass = 0.18;
  double radius = 0.027;
  double kappa =
      0.4;  ///< PyBullet gives spheres solid-sphere inertia; 0.55-0.6 for real tennis balls
  Layout layout = Layout::Free;
  bool diagonal_approach = false;
  bool object_centred = false;
  /// Empty: `balls` tennis balls (radius, ball_mass, kappa). Else a preset of clump_presets.hpp
  /// ("cylinder", "apple", "lime") dropped as `balls` rigid clumps in random orientations, with
  /// orderMaterial's parameters; "ball" then means one item wherever a count is reported.
  std::string object;
  CombineRule rule = CombineRule::PyBullet;
  double dt = 0.0;             ///< 0: automatic (autoTimeStep)
  double dt_scale = 1.0;       ///< multiplies the automatic dt (convergence checks)
  double body_damping = 0.04;  ///< PyBullet's default linear/angular damping (pybullet rule only)
  ShovelGeometry shovel{};
  double speed = 0.1, slide = 0.30, force_limit = 17.0, start_gap = 0.06;
  double wall_stop = 0.003;  ///< finger tip this close to a wall counts as a contact-force stop
  /// The ECE sequence to execute; empty: paperStrategy of the five parameters above.
  Strategy sequence;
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

/// The sequence c runs: c.sequence, or the paper's from c's parameters when it is empty.
inline Strategy trialStrategy(const TrialConfig& c) {
  if (!c.sequence.steps.empty()) return c.sequence;
  return paperStrategy(c.speed, c.slide, c.force_limit, c.start_gap, c.wall_stop);
}

/// Trial seed from the study seed, the condition and the trial index (splitmix64 mixing).
inline std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t condition, std::uint64_t trial) {
  auto sm = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  return sm(sm(sm(seed) + condition) + trial);
}

/// What an observer sees after each step of the slide and push phases (the hand moving along
/// the approach direction). While an observer is given, the world records its contact forces
/// by source during these phases (World::recordContactForces), which changes no result.
struct SlideSample {
  const World& world;
  const PileScene& scene;
  const Shovel& hand;
  Vec3 tip;          ///< finger tip where this step left it (on the table)
  double yaw;        ///< of the approach direction: the hand frame's x axis
  double travelled;  ///< along the approach since the slide began [m]
};
using SlideObserver = std::function<void(const SlideSample&)>;

/// One trial: pile, then the sequence (by default lower, slide, push, hold, roll test, close,
/// lift, hold), grasp test. Throws std::invalid_argument when checkStrategy refuses it.
/// `observe`, if set, is called after every slide and push step and must only read.
ECE_INLINE TrialResult runTrial(const TrialConfig& c, std::uint64_t seed,
                                const SlideObserver& observe = {});

}  // namespace ece::granular

#ifndef ECE_COMPILED_LIBRARY
#include "ece/granular/detail/trial_impl.hpp"
#endif

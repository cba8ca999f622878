// ece/granular/order.hpp — the §7 bin-picking use case: fill an order of N items of one kind
// from a bin tilted 5 deg, with repeated pile-centred shovel attempts.
//
// Usage:
//   ece::granular::OrderConfig c;  c.object = ece::granular::cylinderPreset();
//   ece::granular::OrderResult r = ece::granular::runOrder(c, seed);   // r.attempts is R
//
// Bin frame: floor z = 0, the low wall is the box x < 0, the other walls at x = bin_x, y = 0 and
// y = bin_y. The tilt is applied to gravity (g turned by tilt_deg about y, downhill = -x), so the
// hand moving along the floor moves along the tilted bin floor. At the start `items` objects are
// dropped (seeded positions and orientations) near the low wall and settle against it. Each
// attempt: a new world holding the items left in the bin with their state (velocities and
// orientations kept; contact history starts afresh), settling, then the strategy's ECE sequence
// (strategy.hpp; by default §7's, as in trial.hpp) — lower onto the floor start_gap in front of
// the pile, slide toward the low wall (a 10 ms low-passed opposing force of force_limit, the
// finger tip within wall_stop of the wall, or slide metres stop it), hold 0.3 s, close the fingers
// in 0.5 s, lift 10 cm, hold 0.5 s. The aim gets a
// lateral N(0, aim_sigma) error per attempt; all draws of an order come from one generator seeded
// by the order's seed. Held: an item whose lowest point is hold_height above the floor. If the held
// items fit into the order they are placed (removed), otherwise they are dropped back: the next
// attempt's world has no hand, so they fall onto the pile. R = attempts until N items are placed.
#pragma once

#include <numbers>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/clump_presets.hpp"
#include "ece/granular/shovel.hpp"
#include "ece/granular/trial.hpp"

namespace ece::granular {

struct OrderConfig {
  ObjectPreset object = tennisBallPreset();
  int items = 10;  ///< objects in the bin at the start (the pile's state M)
  int order = 4;   ///< N items to place
  int max_attempts = 40;
  double tilt_deg = 5.0;
  double bin_x = 0.40, bin_y = 0.30, wall_height = 0.20;
  double hold_height = 0.04;  ///< lowest point above the floor that counts as held [m]
  /// Lateral aim error of each attempt, N(0, aim_sigma) [m]: without it a miss leaves the bin
  /// unchanged and every later attempt repeats it exactly (a robot's placement is not exact).
  double aim_sigma = 0.01;
  /// The sequence (strategy.sequence, or the paper's from speed, slide, force_limit, start_gap,
  /// wall_stop), shovel, rule, dt. The wall a slide may stop at is the low wall.
  TrialConfig strategy;
};

struct AttemptRecord {
  int held = 0;
  bool placed = false;      ///< held items fitted into the order
  std::string stop_reason;  ///< "distance", "force" or "wall"
  double peak_force = 0.0;
};

/// The bin seen at one moment: each item's member spheres (centre, radius).
struct BinItems {
  std::vector<std::vector<Eigen::Vector4d>> items;  ///< per item: (x, y, z, r) of each sphere
};

/// One attempt kept for pictures (runOrder with `pictures`): the settled bin before the hand
/// comes, the bin after the lift and hold (before placed items are removed), the held items'
/// indices into `after.items`, and the finger tip's path: start above, floor, slide end, lifted.
struct AttemptPicture {
  BinItems before, after;
  std::vector<int> held;
  std::vector<Vec3> tip_path;
  double hand_yaw = 0.0, hand_width = 0.0;
};

struct OrderResult {
  std::uint64_t seed = 0;
  int attempts = 0, placed = 0;
  int remaining = 0;  ///< items left in the bin at the end
  bool complete = false;
  std::vector<AttemptRecord> log;
  double dt = 0.0, sim_time = 0.0, wall_seconds = 0.0;
  long sphere_steps = 0;
  std::vector<AttemptPicture> pictures;  ///< one per attempt when asked for, else empty
};

/// One order: attempts until `order` items are placed or max_attempts. `pictures`: also keep
/// every attempt's AttemptPicture (only copies state: same R, same bytes).
ECE_INLINE OrderResult runOrder(const OrderConfig& c, std::uint64_t seed, bool pictures = false);

}  // namespace ece::granular

#ifndef ECE_COMPILED_LIBRARY
#include "ece/granular/detail/order_impl.hpp"
#endif

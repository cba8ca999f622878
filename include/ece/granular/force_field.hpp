// ece/granular/force_field.hpp — the force patterns inside pushed piles (§7, the bottom row of
// the figure of pile behaviour): contact forces on the balls during the push, in the hand's
// frame, binned on a grid and averaged over the push and over many simulations.
//
// Usage:
//   auto cases = ece::granular::forceFieldCases();                   // the paper's four piles
//   auto out = ece::granular::runForceFields(cases, 100, seed, threads, {}, progress, &stop);
//   const ece::granular::ForceField& f = out.cases[0].field;        // pooled over the sims
//   Eigen::Vector2d F = f.mean(k, ece::granular::ForceSource::Grains);
//   ece::granular::ArrowClass a = ece::granular::classifyArrow(f, k);  // rule: docs/granular.md
//
// Hand frame: origin at the finger tip on the table, x along the approach direction, y to its
// left (Shovel::toHand). Each sampled step, every ball whose centre lies in a cell adds the
// horizontal part of its contact forces, kept apart by source: other balls, the hand, the
// static walls, the table. A cell's mean is that sum over the ball-steps sampled in it; the sims
// are pooled in simulation order (sums and counts), so the result does not depend on threads.
// The drawn field is the ball-ball force: the net force on a ball is m a, which averages to
// almost nothing for every ball that moves steadily or rests, whereas the ball-ball force is
// how the pile passes the push on (against the hand, outward, into the walls).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/trial.hpp"

namespace ece::granular {

using Vec2 = Eigen::Vector2d;

enum class ForceSource { Grains = 0, Hand = 1, Walls = 2, Table = 3 };
inline constexpr int kForceSources = 4;

inline const char* toString(ForceSource s) {
  constexpr const char* names[] = {"balls", "hand", "walls", "table"};
  return names[static_cast<int>(s)];
}

/// The grid in the hand frame [m]; cells of side `cell` from (x_min, y_min).
struct ForceGrid {
  double cell = 0.02;
  double x_min = -0.15, x_max = 0.55;  ///< along the approach (pile in front: x > 0)
  double y_min = -0.30, y_max = 0.30;
  int nx() const { return static_cast<int>(std::ceil((x_max - x_min) / cell - 1e-9)); }
  int ny() const { return static_cast<int>(std::ceil((y_max - y_min) / cell - 1e-9)); }
  int size() const { return nx() * ny(); }
  /// Cell of a hand-frame point, or -1 outside the grid.
  int index(double x, double y) const {
    const double fx = std::floor((x - x_min) / cell), fy = std::floor((y - y_min) / cell);
    if (fx < 0 || fy < 0 || fx >= nx() || fy >= ny()) return -1;
    return static_cast<int>(fy) * nx() + static_cast<int>(fx);
  }
  Vec2 centre(int k) const {
    return {x_min + (k % nx() + 0.5) * cell, y_min + (k / nx() + 0.5) * cell};
  }
};

struct ForceCell {
  std::array<Vec2, kForceSources> sum{Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
  long samples = 0;       ///< ball-steps with the ball's centre in the cell
  long wall_samples = 0;  ///< of them: the ball touched a static wall
  int sims = 0;           ///< simulations that put a ball in the cell
};

struct ForceField {
  ForceGrid grid;
  std::vector<ForceCell> cells;
  int sims = 0;
  long sampled_steps = 0;

  explicit ForceField(ForceGrid g = {}) : grid(g), cells(static_cast<std::size_t>(g.size())) {}
  const ForceCell& cell(int k) const { return cells.at(static_cast<std::size_t>(k)); }
  /// Mean force from one source on a ball in cell k [N] (zero without samples).
  Vec2 mean(int k, ForceSource s) const {
    const ForceCell& c = cell(k);
    return c.samples ? Vec2(c.sum[static_cast<std::size_t>(s)] / static_cast<double>(c.samples))
                     : Vec2::Zero();
  }
  double wallShare(int k) const {
    const ForceCell& c = cell(k);
    return c.samples ? static_cast<double>(c.wall_samples) / static_cast<double>(c.samples) : 0.0;
  }
  /// Adds another field's sums and counts (same grid), as one more batch of simulations.
  ECE_INLINE void add(const ForceField& o);
};

/// The sampling of one trial: every `every`-th slide/push step (1: all of them) adds the balls'
/// forces to `field`. Call finishSimulation() after the trial.
class ForceRecorder {
 public:
  ForceRecorder(ForceField& field, int every = 1) : field_(field), every_(std::max(1, every)) {}
  ECE_INLINE void operator()(const SlideSample& s);
  /// Counts the simulation in every cell it reached.
  ECE_INLINE void finishSimulation();
  SlideObserver observer() {
    return [this](const SlideSample& s) { (*this)(s); };
  }

 private:
  ForceField& field_;
  int every_ = 1;
  long calls_ = 0;
  std::vector<char> touched_;  // cells reached in this simulation
  std::vector<int> source_;    // per body: ForceSource, -1 to skip (frame, disabled)
  std::vector<char> at_wall_;  // per grain, this sample
  std::vector<int> cell_of_;   // per grain, this sample: its cell or -1
};

/// Arrow classes of the figure: stabilisation in front of the hand (red), radial spread (blue),
/// interaction with the walls (green), none of these (black).
enum class ArrowClass { Stabilising = 0, Radial = 1, Wall = 2, Other = 3 };

inline const char* toString(ArrowClass a) {
  constexpr const char* names[] = {"stabilising", "radial", "wall", "other"};
  return names[static_cast<int>(a)];
}

/// The classification rule (docs/granular.md, "Force patterns"), fixed before the runs.
struct ArrowRule {
  double cone_deg = 45.0;  ///< half-angle of every direction test
  // Stabilising region: back <= x <= front and |y| <= half_width, i.e. from the knuckles over
  // the finger plate to two ball diameters ahead of the tip, as wide as the hand.
  double front = 0.108;
  double back = -0.068;
  double half_width = 0.045;
  Vec2 origin = Vec2(0.027, 0);  ///< radial spread is measured from here (a ball at the tip)
  double wall_share = 0.5;       ///< wall: the ball touched a wall in at least this share
};

/// Class of a mean ball-ball force `f` at hand-frame cell centre `p`; `f_walls` is the mean
/// wall force there and `wall_share` the share of samples with a wall contact. In order:
/// wall (wall_share >= rule.wall_share and f within the cone about -f_walls, i.e. the pile
/// presses the ball into the wall), stabilising (p in the front region and f within the cone
/// about -x, against the approach), radial (f within the cone about p - origin), other.
ECE_INLINE ArrowClass classifyArrow(const Vec2& p, const Vec2& f, const Vec2& f_walls,
                                    double wall_share, const ArrowRule& rule = {});
inline ArrowClass classifyArrow(const ForceField& field, int k, const ArrowRule& rule = {}) {
  return classifyArrow(field.grid.centre(k), field.mean(k, ForceSource::Grains),
                       field.mean(k, ForceSource::Walls), field.wallShare(k), rule);
}

/// One pile of the figure: a label and the trial it is pushed in.
struct ForceCase {
  std::string name;   ///< free_small, free_large, wall, corner
  std::string label;  ///< for the picture
  TrialConfig config;
  int seed_index = 0;  ///< simulation seeds: mixSeed(seed, 2000 + seed_index, sim)
};

/// The four piles of the figure (docs/granular.md): 18 light balls free, 30 light balls free,
/// 18 beside a wall, 18 in a 90 degree corner; pile-centred as in H3.
ECE_INLINE std::vector<ForceCase> forceFieldCases(const TrialConfig& base = {});

struct ForceCaseResult {
  ForceCase spec;
  ForceField field;
  std::vector<TrialResult> trials;  ///< one per simulation, in simulation order
};

struct ForceFieldOutput {
  std::vector<ForceCaseResult> cases;
  std::uint64_t seed = 0;
  int sims = 0, threads = 0, every = 1;
  double wall_seconds = 0.0;
  /// Stopped by the interrupt flag: the simulations that finished are kept, a prefix of the
  /// (case, simulation) order, so later cases may have fewer or be missing.
  bool interrupted = false;
};

/// Runs `sims` simulations of every case on `threads` threads and pools each case's fields in
/// simulation order. `progress(done, total)` is called under a mutex. Once `*interrupt` is
/// true no simulation starts; the running ones finish and are kept.
ECE_INLINE ForceFieldOutput runForceFields(const std::vector<ForceCase>& cases, int sims,
                                           std::uint64_t seed, int threads,
                                           const ForceGrid& grid = {}, int every = 1,
                                           const std::function<void(int, int)>& progress = {},
                                           const std::atomic<bool>* interrupt = nullptr);

}  // namespace ece::granular

#ifndef ECE_COMPILED_LIBRARY
#include "ece/granular/detail/force_field_impl.hpp"
#endif

// ece/granular/detail/trial_impl.hpp — runTrial: the pile, the hand's aim, the sequence
// (detail/strategy_run.hpp), the roll and grasp tests. Included by trial.hpp when header-only;
// compiled once in ece::core otherwise.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/geometry/collision.hpp"
#include "ece/geometry/shapes.hpp"
#include "ece/granular/detail/strategy_run.hpp"
#include "ece/granular/trial.hpp"

namespace ece::granular {

namespace detail {

/// World options of a trial. With dt_scale != 1 the automatic dt is found first on a probe
/// world: it depends only on the ball/surface pairs, so one ball and a table give it.
inline WorldOptions trialWorldOptions(const TrialConfig& c) {
  WorldOptions wo;
  wo.rule = c.rule;
  wo.dt = c.dt;
  wo.max_impact_speed = 2.5;
  if (c.rule == CombineRule::PyBullet) wo.linear_damping = wo.angular_damping = c.body_damping;
  if (wo.dt <= 0 && c.dt_scale != 1.0) {
    World probe(wo);
    const int ps = probe.addMaterial(rigidSurface("surface"));
    probe.addHalfSpace(Vec3::Zero(), Vec3::UnitZ(), ps);
    if (c.object.empty()) {
      const int pb = probe.addMaterial(tennisBall(c.ball_mass, c.radius, c.kappa));
      probe.addGrain(Vec3(0, 0, 1), c.radius, pb);
      probe.addGrain(Vec3(0, 0, 2), c.radius, pb);
    } else {  // the clump's member sizes and mass set the pairs
      const ObjectPreset o = objectPreset(c.object);
      const ClumpModel m = makeClump(o.shape, o.mass, o.name);
      const int pb = probe.addMaterial(orderMaterial(o));
      probe.addClump(m, pb, Vec3(0, 0, 1));
      probe.addClump(m, pb, Vec3(0, 0, 2));
    }
    probe.finalize();
    wo.dt = probe.dt() * c.dt_scale;
  }
  return wo;
}

/// The paper's rolling/spinning 0.001 are Bullet lever arms; the physical rule reads them as
/// mu_r = 0.001 / r.
inline Material physicalReading(Material m, const TrialConfig& c) {
  if (c.rule == CombineRule::Physical) m.rolling_friction = m.spinning_friction = 0.001 / c.radius;
  return m;
}

/// The trial's items: balls (no model) or clumps of c.object's preset.
inline ClumpModel itemModel(const TrialConfig& c) {
  if (c.object.empty()) return {};
  const ObjectPreset o = objectPreset(c.object);
  return makeClump(o.shape, o.mass, o.name);
}

/// Radius of the ball around an item's centre that holds it (drop spacing; the bottom layer).
inline double itemBound(const TrialConfig& c, const ClumpModel& m) {
  double r = c.radius;
  if (!c.object.empty()) {
    r = 0;
    for (std::size_t k = 0; k < m.offsets.size(); ++k)
      r = std::max(r, m.offsets[k].norm() + m.radii[k]);
  }
  return r;
}

inline Material itemMaterial(const TrialConfig& c) {
  if (c.object.empty()) return physicalReading(tennisBall(c.ball_mass, c.radius, c.kappa), c);
  Material m = orderMaterial(objectPreset(c.object));
  // the physical rule reads Bullet's 0.001 m lever as mu_r = 0.001 / r, r the item's size
  const ClumpModel model = itemModel(c);
  if (c.rule == CombineRule::Physical)
    m.rolling_friction = m.spinning_friction = 0.001 / itemBound(c, model);
  return m;
}

inline PileSpec trialPileSpec(const TrialConfig& c, const ClumpModel& m) {
  PileSpec spec;
  spec.balls = c.balls;
  spec.radius = itemBound(c, m);
  spec.layout = c.layout;
  spec.diagonal_approach = c.diagonal_approach;
  return spec;
}

/// The state one trial's phases share: world, scene, hand and the hand's path so far.
struct TrialRun {
  const TrialConfig& c;
  TrialResult& res;
  World w;
  ClumpModel model;  ///< the items' clump, or empty for balls
  int ball, surf;
  PileSpec spec;
  PileScene scene;
  Shovel hand;
  Vec3 d = Vec3::UnitX(), l = Vec3::UnitY();  ///< approach direction and its left normal
  Vec3 tip = Vec3::Zero();                    ///< finger tip on the table
  double yaw = 0.0;

  // Member order is construction order: materials, then scene bodies, then the hand's boxes.
  TrialRun(const TrialConfig& config, TrialResult& result)
      : c(config),
        res(result),
        w(trialWorldOptions(config)),
        model(itemModel(config)),
        ball(w.addMaterial(itemMaterial(config))),
        surf(w.addMaterial(physicalReading(rigidSurface("surface"), c))),
        spec(trialPileSpec(c, model)),
        scene(buildScene(w, spec, surf)),
        hand(w, surf, c.shovel) {}

  void enableHand(bool on) {
    for (int b : {hand.fingers(), hand.palm(), hand.back()}) w.setEnabled(b, on);
  }
  bool clumps() const { return !c.object.empty(); }
  int items() const {
    return clumps() ? static_cast<int>(w.clumps().size()) : static_cast<int>(w.grains().size());
  }
  const Vec3& centre(int i) const {
    return clumps() ? w.clumps()[static_cast<std::size_t>(i)].x
                    : w.grains()[static_cast<std::size_t>(i)].x;
  }
  /// Item i's lowest point is more than h above the table (for a ball: its centre above r + h).
  bool above(int i, double h) const {
    const auto& gs = w.grains();
    if (!clumps()) return gs[static_cast<std::size_t>(i)].x.z() > c.radius + h;
    const Clump& k = w.clumps()[static_cast<std::size_t>(i)];
    for (int m = k.first; m < k.first + k.count; ++m)
      if (gs[static_cast<std::size_t>(m)].x.z() - gs[static_cast<std::size_t>(m)].radius <= h)
        return false;
    return true;
  }
};

// §7: "dropping the objects into a cube-like frame", settling, removing the frame, settling;
// the hand is out of the world meanwhile. Every random draw of a trial happens here.
inline void buildTrialPile(TrialRun& t, std::uint64_t seed) {
  t.enableHand(false);
  std::mt19937_64 rng(seed);
  const std::vector<Vec3> xs = dropPositions(t.spec, t.scene.side, rng);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (const Vec3& x : xs) {
    if (!t.clumps()) {
      t.w.addGrain(x, t.c.radius, t.ball);
      continue;
    }
    const Eigen::Vector4d g(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    t.w.addClump(t.model, t.ball, x, Eigen::Quaterniond(g[0], g[1], g[2], g[3]).normalized());
  }
  t.w.finalize();
  t.res.dt = t.w.dt();
  t.res.frame_side = t.scene.side;
  t.res.settle_1 = settle(t.w, t.spec);
  for (int f : t.scene.frame) t.w.setEnabled(f, false);
  t.res.settle_2 = settle(t.w, t.spec);
  if (t.c.keep_positions)
    for (int i = 0; i < t.items(); ++i) t.res.before.push_back(t.centre(i));
}

// Approach line through the frame centre (pile-centred) or through a perimeter ball at the
// index-middle finger gap, i.e. W/4 left of the hand's centre line (object-centred, H2); the
// finger tip lands `gap` (the guarded move's) in front of the frame's former edge.
inline void aimHand(TrialRun& t, double gap) {
  const TrialConfig& c = t.c;
  const PileScene& scene = t.scene;
  t.d = scene.approach;
  t.l = Vec3::UnitZ().cross(t.d);
  const bool diag = std::abs(t.d.x()) < 0.99;
  const double extent = diag ? scene.side / std::sqrt(2.0) : scene.side / 2;
  double offset = 0.0;
  if (c.object_centred) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < t.items(); ++i) {
      const Vec3 q = t.centre(i) - scene.center;
      // bottom layer: a ball's centre below 1.5 r; a clump's lowest point below half its bound
      const bool top =
          t.clumps() ? t.above(i, 0.5 * t.spec.radius) : t.centre(i).z() > 1.5 * c.radius;
      if (top || std::abs(q.dot(t.l)) > scene.side / 4) continue;
      if (q.dot(t.d) < best) {
        best = q.dot(t.d);
        offset = q.dot(t.l) - c.shovel.width / 4;
      }
    }
  }
  t.yaw = std::atan2(t.d.y(), t.d.x());
  t.tip = scene.center + t.l * offset - t.d * (extent + gap);
  t.enableHand(true);
}

/// Finger-tip corners within `wall` of a wall: a rigid wall contact would exceed any force
/// threshold, and kinematic-static contact is not simulated.
inline bool nearWall(const TrialRun& t, const Vec3& front, double wall) {
  const geometry::Sphere point{0.0};
  for (int wi : t.scene.walls) {
    const Body& b = t.w.body(wi);
    geometry::Pose box = geometry::Pose::Identity();
    box.linear() = b.rotation;
    box.translation() = b.center;
    for (double side : {-0.5, 0.5}) {
      const geometry::Pose at(Eigen::Translation3d(front + t.l * (side * t.c.shovel.width)));
      geometry::DistanceResult dr;
      if (geometry::distance(point, at, geometry::Box{b.half_extents}, box, {}, dr) < wall)
        return true;
    }
  }
  return false;
}

// §7 roll success: some ball's centre of mass lies above the hand and off the table.
inline void evaluateRoll(TrialRun& t) {
  for (int i = 0; i < t.items(); ++i)
    if (t.hand.aboveHand(t.centre(i)) && t.above(i, 0.002)) ++t.res.on_hand;
  t.res.roll_success = t.res.on_hand > 0;
  if (t.c.keep_positions)
    for (int i = 0; i < t.items(); ++i) t.res.after.push_back(t.centre(i));
  t.res.hand_tip = t.tip;
  t.res.hand_yaw = t.yaw;
  t.res.hand_width = t.c.shovel.width;
}

// §7 grasp success: every ball still 5 cm above the table is held.
inline void evaluateGrasp(TrialRun& t) {
  for (int i = 0; i < t.items(); ++i)
    if (t.above(i, 0.05)) ++t.res.grasped;
  t.res.sim_time = t.w.time();
  t.res.sphere_steps = t.w.steps() * static_cast<long>(t.w.grains().size());
}

}  // namespace detail

ECE_INLINE TrialResult runTrial(const TrialConfig& c, std::uint64_t seed,
                                const SlideObserver& observe) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Strategy seq = trialStrategy(c);
  detail::checkedStrategy(seq);
  TrialResult res;
  res.seed = seed;
  detail::TrialRun t(c, res);
  detail::buildTrialPile(t, seed);
  detail::aimHand(t, seq.steps.front().gap);
  detail::SequenceHooks hooks;
  hooks.at_wall = [&](const Vec3& front, double wall) { return detail::nearWall(t, front, wall); };
  if (observe) {
    hooks.observe = [&](double travelled) {
      observe({t.w, t.scene, t.hand, t.tip + t.d * travelled, t.yaw, travelled});
    };
    // only for the observer; the stepping is unchanged
    hooks.slides = [&](bool begin) { t.w.recordContactForces(begin); };
  }
  hooks.before_close = [&] { detail::evaluateRoll(t); };
  const detail::SequenceOutcome o = detail::runSequence(seq, t.w, t.hand, t.tip, t.yaw, t.d, hooks);
  res.stop_reason = o.stop_reason;
  res.peak_force = o.peak_force;
  res.slide_distance = o.travelled;
  detail::evaluateGrasp(t);
  res.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace ece::granular

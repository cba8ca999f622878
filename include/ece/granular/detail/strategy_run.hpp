// ece/granular/detail/strategy_run.hpp — executing an ECE sequence (strategy.hpp) with a
// kinematic shovel in a DEM world: one interpreter for the pile trial and the bin's attempts.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "ece/granular/shovel.hpp"
#include "ece/granular/strategy.hpp"
#include "ece/granular/world.hpp"

namespace ece::granular::detail {

/// What differs between a trial and a bin attempt while the same sequence runs.
struct SequenceHooks {
  /// The finger tip `front` is within `wall` of a wall (each world knows its walls).
  std::function<bool(const Vec3& front, double wall)> at_wall;
  std::function<void(double travelled)> observe;  ///< after each slide step
  std::function<void(bool begin)> slides;         ///< the sliding run begins / ends
  std::function<void()> before_close;             ///< roll success is judged here
  std::function<void()> waypoint;                 ///< the tip at the slides' end and after lifts
  /// The bin attempt wrote its close and lift ramps as x·(k/n), the trial as x·k/n; each keeps
  /// its rounding so that both keep the bits they had when the strategy was code.
  bool fraction_ramps = false;
};

struct SequenceOutcome {
  std::string stop_reason = "distance";  ///< "distance", "force" or "wall"
  double travelled = 0.0, peak_force = 0.0;
};

/// s itself when checkStrategy accepts it; throws std::invalid_argument naming step and field.
inline const Strategy& checkedStrategy(const Strategy& s) {
  if (const auto e = checkStrategy(s))
    throw std::invalid_argument("strategy" +
                                (e->step >= 0 ? "/sequence/" + std::to_string(e->step) : "") +
                                (e->field.empty() ? "" : "/" + e->field) + ": " + e->what);
  return s;
}

/// §7 step 2, slide on the table and guarded slide into the pile (steps [i, end) while they
/// slide): one odometer from the first slide on, a 10 ms low-passed opposing contact force; a
/// force or wall event ends the run. Returns the index of the first step after the slides.
inline std::size_t slideRun(const Strategy& s, std::size_t i, World& w, Shovel& hand,
                            const Vec3& tip, double yaw, const Vec3& d, const SequenceHooks& hooks,
                            SequenceOutcome& out) {
  const double dt = w.dt();
  const double alpha = dt / (0.01 + dt);
  double filt = 0.0;
  bool stopped = false;
  for (; i < s.steps.size() &&
         (s.steps[i].policy == StepPolicy::Slide || s.steps[i].policy == StepPolicy::GuardedSlide);
       ++i) {
    const StrategyStep& t = s.steps[i];
    while (!stopped && out.travelled < t.travel) {
      hand.update(tip + d * out.travelled, yaw, 0.0, d * t.speed);
      w.step();
      out.travelled += t.speed * dt;
      if (hooks.observe) hooks.observe(out.travelled);
      filt += alpha * (-hand.contactForce().dot(d) - filt);
      out.peak_force = std::max(out.peak_force, filt);
      if (!std::isnan(t.force) && filt >= t.force) {
        out.stop_reason = "force";
        stopped = true;
      } else if (!std::isnan(t.wall) && hooks.at_wall &&
                 hooks.at_wall(tip + d * out.travelled, t.wall)) {
        out.stop_reason = "wall";
        stopped = true;
      }
    }
  }
  return i;
}

/// The grasp actions hold, close and lift (steps [i, end)); `tip` ends lifted.
inline void graspActions(const Strategy& s, std::size_t i, World& w, Shovel& hand, Vec3& tip,
                         double yaw, const SequenceHooks& hooks) {
  const double dt = w.dt();
  double phi = 0.0;  // finger angle: 0 open until the close
  for (; i < s.steps.size(); ++i) {
    const StrategyStep& t = s.steps[i];
    if (t.policy == StepPolicy::Hold) {
      const long n = std::lround(t.time / dt);
      for (long k = 0; k < n; ++k) {
        hand.update(tip, yaw, phi);
        w.step();
      }
    } else if (t.policy == StepPolicy::Close) {
      // §7 grasp, "closing the fingers": the finger plate turns tip-up about the knuckles.
      if (hooks.before_close) hooks.before_close();
      const double phi_end = hand.geometry().theta + t.turn;
      const long n = std::lround(t.time / dt);
      for (long k = 0; k < n; ++k) {
        const double u = static_cast<double>(k) / n;
        hand.update(tip, yaw,
                    hooks.fraction_ramps ? phi_end * u : phi_end * static_cast<double>(k) / n,
                    Vec3::Zero(), phi_end / t.time);
        w.step();
      }
      phi = phi_end;
    } else if (t.policy == StepPolicy::Lift) {
      const long n = std::lround(t.height / t.speed / dt);
      for (long k = 0; k < n; ++k) {
        const double u = static_cast<double>(k) / n;
        const double z =
            hooks.fraction_ramps ? t.height * u : t.height * static_cast<double>(k) / n;
        hand.update(tip + Vec3(0, 0, z), yaw, phi, Vec3(0, 0, t.speed));
        w.step();
      }
      tip += Vec3(0, 0, t.height);
      if (hooks.waypoint) hooks.waypoint();
    }
  }
}

/// Runs s (checked: checkStrategy) with the hand's finger tip at `tip` (on the table, the
/// guarded move's gap in front of the pile), heading `yaw` along `d`. `tip` ends where the hand
/// ends.
inline SequenceOutcome runSequence(const Strategy& s, World& w, Shovel& hand, Vec3& tip, double yaw,
                                   const Vec3& d, const SequenceHooks& hooks) {
  SequenceOutcome out;
  // §7 step 1, a guarded move from free space onto the table face: the kinematic hand reaches
  // the table after `height`, where its contact is.
  const StrategyStep& t = s.steps.front();
  const long n = std::lround(t.height / t.speed / w.dt());
  for (long k = 0; k < n; ++k) {
    hand.update(tip + Vec3(0, 0, t.height * (1.0 - static_cast<double>(k) / n)), yaw, 0.0,
                Vec3(0, 0, -t.speed));
    w.step();
  }
  if (hooks.slides) hooks.slides(true);
  const std::size_t next = slideRun(s, 1, w, hand, tip, yaw, d, hooks, out);
  if (hooks.slides) hooks.slides(false);
  tip += d * out.travelled;
  if (hooks.waypoint) hooks.waypoint();
  graspActions(s, next, w, hand, tip, yaw, hooks);
  return out;
}

}  // namespace ece::granular::detail

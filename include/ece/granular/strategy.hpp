// ece/granular/strategy.hpp — the grasping strategy of §7 as an ECE sequence: data, not code.
//
// Usage:
//   ece::granular::Strategy s = ece::granular::paperStrategy(trial_config);  // the paper's
//   s.steps[2].force = 8.0;                       // a guarded slide that stops at 8 N
//   trial_config.sequence = s;                    // runTrial / runOrder execute it
//   if (auto e = ece::granular::checkStrategy(s)) ... e->step, e->field, e->what
//
// §3.1 writes a motion as a sequence of environmental-constraint exploitations (ECEs): nodes Υ
// are free space, contact manifolds (faces; concave edges, where guarded slides end) and the
// goal; an edge carries the local policy that realises it and its stop condition, the contact
// event it expects. §7's strategy is such a sequence: a guarded move from free space onto the
// `table` face, a slide along the table, a guarded slide into the `pile` (or `wall`) ended by
// the contact-force event (17 N, low-passed over 10 ms), a distance or the finger tip at a wall,
// then the grasp actions hold, close (the fingers), lift, hold. The policy names are those of
// sequencing/ (`guarded_move`, `slide`, `guarded_slide`; policy/, docs/sequencing.md), shared
// by name only: granular/ sits beside the planning chain and may not include it.
//
// A sequence's grammar (checkStrategy refuses anything else, naming the step and field):
//   guarded_move (slide | guarded_slide)+ (hold | close | lift)*
// with exactly one close and a lift after it (the grasp). The slides share one odometer, the
// distance travelled on the table since the first slide began, and each ends when it reaches its
// `travel` (so a later slide's travel may not be smaller); the force is low-passed across them.
// A force or wall event ends the whole approach: the remaining slides are skipped (the hand is
// against the pile), as the code this replaces did. Roll success is evaluated right before the
// close (the state the fingers close on), grasp success after the last step.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace ece::granular {

enum class StepPolicy { GuardedMove, Slide, GuardedSlide, Hold, Close, Lift };

/// The manifolds (nodes Υ) the §7 sequence visits; `Pile` and `Wall` name the concave edge
/// where the table meets the pile or a wall (the same contact-force event ends both).
enum class Manifold { None, Free, Table, Pile, Wall };

inline const char* toString(StepPolicy p) {
  switch (p) {
    case StepPolicy::GuardedMove:
      return "guarded_move";
    case StepPolicy::Slide:
      return "slide";
    case StepPolicy::GuardedSlide:
      return "guarded_slide";
    case StepPolicy::Hold:
      return "hold";
    case StepPolicy::Close:
      return "close";
    case StepPolicy::Lift:
      return "lift";
  }
  return "?";
}

inline const char* toString(Manifold m) {
  switch (m) {
    case Manifold::None:
      return "none";
    case Manifold::Free:
      return "free";
    case Manifold::Table:
      return "table";
    case Manifold::Pile:
      return "pile";
    case Manifold::Wall:
      return "wall";
  }
  return "?";
}

/// One ECE step. Which fields mean something depends on the policy (SI units throughout):
///  guarded_move free → table: speed, height (start above the table), gap (where the finger
///    tip lands in front of the pile); stops on table contact, reached after `height`.
///  slide table → table: speed; stops at travel (the shared odometer), or earlier on the
///    optional guards force / wall.
///  guarded_slide table → pile|wall: speed; stops on its expected event force (required), at
///    travel (required) or with the finger tip within wall of a wall (optional).
///  hold: time, fingers as they are.  close: turn (the finger plate turns tip-up by θ + turn,
///    θ the shovel's tilt) in time.  lift: height at speed.
/// A guard that is not set is NaN (absent); a set value is finite and in range.
struct StrategyStep {
  StepPolicy policy = StepPolicy::Hold;
  Manifold from = Manifold::None, to = Manifold::None;
  double speed = NAN, height = NAN, gap = NAN;   ///< [m/s], [m], [m]
  double travel = NAN, force = NAN, wall = NAN;  ///< stop: [m], [N], [m]
  double time = NAN, turn = NAN;                 ///< [s], [rad]
};

struct Strategy {
  std::vector<StrategyStep> steps;  ///< empty: the paper's, from TrialConfig's parameters
};

/// Why a sequence cannot run: its step index (-1: the sequence as a whole), the field and what.
struct StrategyError {
  int step = -1;
  std::string field, what;
};

/// §7's strategy with the given parameters (TrialConfig's speed, slide, force_limit, start_gap,
/// wall_stop): lower 3 cm onto the table start_gap in front of the pile, slide the start gap,
/// push into the pile up to `slide` in all, hold 0.3 s, close by θ + 45° in 0.5 s, lift 10 cm at
/// 0.2 m/s, hold 0.5 s.
inline Strategy paperStrategy(double speed, double slide, double force_limit, double start_gap,
                              double wall_stop) {
  using P = StepPolicy;
  using M = Manifold;
  Strategy s;
  StrategyStep lower{P::GuardedMove, M::Free, M::Table};
  lower.speed = speed;
  lower.height = 0.03;
  lower.gap = start_gap;
  StrategyStep on_table{P::Slide, M::Table, M::Table};
  on_table.speed = speed;
  on_table.travel = std::min(start_gap, slide);
  on_table.force = force_limit;
  on_table.wall = wall_stop;
  StrategyStep push{P::GuardedSlide, M::Table, M::Pile};
  push.speed = speed;
  push.travel = slide;
  push.force = force_limit;
  push.wall = wall_stop;
  StrategyStep hold{P::Hold};
  hold.time = 0.3;
  StrategyStep close{P::Close};
  close.turn = 45.0 * std::numbers::pi / 180.0;
  close.time = 0.5;
  StrategyStep lift{P::Lift};
  lift.height = 0.10;
  lift.speed = 0.2;
  StrategyStep last{P::Hold};
  last.time = 0.5;
  s.steps = {lower, on_table, push, hold, close, lift, last};
  return s;
}

/// Checks the grammar, the manifolds of each policy, the required stop conditions and the ranges
/// of the parameters; nullopt when the sequence can run.
inline std::optional<StrategyError> checkStrategy(const Strategy& s) {
  using P = StepPolicy;
  using M = Manifold;
  if (s.steps.empty()) return StrategyError{-1, "", "an empty sequence"};
  auto bad = [](int i, const char* f, const std::string& w) {
    return std::optional<StrategyError>(StrategyError{i, f, w});
  };
  // Present and in [lo, hi]: the CLI's reader has refused wrong types and out-of-range values
  // already; this guards sequences built in code.
  auto need = [](double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; };
  auto optional = [&](double x, double lo, double hi) { return std::isnan(x) || need(x, lo, hi); };
  int closes = 0, slides = 0;
  bool lifted_after_close = false;
  double travel = 0;
  for (int i = 0; i < static_cast<int>(s.steps.size()); ++i) {
    const StrategyStep& t = s.steps[static_cast<std::size_t>(i)];
    const bool moving = t.policy == P::Slide || t.policy == P::GuardedSlide;
    if ((i == 0) != (t.policy == P::GuardedMove))
      return bad(i, "policy",
                 i == 0 ? "the sequence starts in free space: its first step is a guarded_move "
                          "onto the table"
                        : "only the first step is a guarded_move (the hand enters the table once)");
    if (moving && slides != i - 1)
      return bad(i, "policy", "slides follow the guarded_move directly, before the grasp actions");
    if (t.policy == P::GuardedMove && (t.from != M::Free || t.to != M::Table))
      return bad(i, "to", "a guarded_move goes from free to table");
    if (t.policy == P::Slide && (t.from != M::Table || t.to != M::Table))
      return bad(i, "to", "a slide goes from table to table");
    if (t.policy == P::GuardedSlide && (t.from != M::Table || (t.to != M::Pile && t.to != M::Wall)))
      return bad(i, "to", "a guarded_slide goes from table to pile or wall");
    if (!moving && t.policy != P::GuardedMove && (t.from != M::None || t.to != M::None))
      return bad(i, "from", std::string("a ") + toString(t.policy) + " names no manifold");
    if ((t.policy != P::Hold && t.policy != P::Close) && !need(t.speed, 0.001, 2.0))
      return bad(i, "speed", "expected a speed in [0.001, 2] m/s");
    switch (t.policy) {
      case P::GuardedMove:
        if (!need(t.height, 0.001, 0.5))
          return bad(i, "height", "expected a height in [0.001, 0.5] m");
        if (!need(t.gap, 0.0, 1.0)) return bad(i, "gap", "expected a gap in [0, 1] m");
        break;
      case P::Slide:
      case P::GuardedSlide:
        ++slides;
        if (!need(t.travel, 0.0, 2.0))
          return bad(i, "stop/travel", "expected a travel in [0, 2] m");
        if (t.travel < travel)
          return bad(i, "stop/travel",
                     "ends before the previous slide did (travel is counted from the first slide)");
        travel = t.travel;
        if (t.policy == P::GuardedSlide && std::isnan(t.force))
          return bad(i, "stop/force", "a guarded_slide ends on a contact force: give its limit");
        if (!optional(t.force, 0.01, 1000.0))
          return bad(i, "stop/force", "expected a force in [0.01, 1000] N");
        if (!optional(t.wall, 0.0, 0.1))
          return bad(i, "stop/wall", "expected a wall distance in [0, 0.1] m");
        break;
      case P::Hold:
        if (!need(t.time, 0.0, 10.0)) return bad(i, "stop/time", "expected a time in [0, 10] s");
        break;
      case P::Close:
        if (++closes > 1) return bad(i, "policy", "the fingers close once");
        if (!need(t.time, 0.01, 10.0))
          return bad(i, "stop/time", "expected a time in [0.01, 10] s");
        if (!need(t.turn, 0.0, std::numbers::pi / 2))
          return bad(i, "turn_deg", "expected a turn in [0, 90] degrees");
        break;
      case P::Lift:
        if (!need(t.height, 0.001, 1.0))
          return bad(i, "stop/height", "expected a height in [0.001, 1] m");
        lifted_after_close = lifted_after_close || closes > 0;
        break;
    }
  }
  if (slides == 0) return bad(-1, "", "a sequence without a slide or guarded_slide on the table");
  if (closes == 0 || !lifted_after_close)
    return bad(-1, "", "a sequence without a grasp (a close and a lift after it)");
  return std::nullopt;
}

}  // namespace ece::granular

// ece/policy/straight_line.hpp — Connect and GuardedMove: straight joint-space lines (paper §4.1).
//
// Usage:
//   auto cmd = ece::policy::Connect{}.prepare(ctx, action);      // once per action
//   auto out = ece::policy::Connect{}.simulate(ctx, particle, cmd, rng);   // per particle
//   if (out.event == ece::policy::StopEvent::Contact) use(out.particle.contacts);
//
// Connect (RRT-Connect's extend, Kuffner & LaValle) moves the commanded displacement
// target − from in steps of δ and stops at the target or at the first contact. GuardedMove
// (Will & Grossman) keeps going along the same direction until the first contact, at most
// max_steps; reaching the cap without contact is a failure. A step that first touches is backed
// off by bisection to the margin boundary, so the final configuration touches (distance within
// the margin) without penetrating. A motion starting in contact may stay in its initial contact
// pairs for escape_steps steps.
#pragma once

#include <algorithm>
#include <cmath>

#include "ece/belief/particle.hpp"
#include "ece/policy/action.hpp"
#include "ece/policy/context.hpp"

namespace ece::policy {

template <robot::Robot R>
struct Simulated {
  belief::Particle<R> particle;
  StopEvent event = StopEvent::Target;
  int steps = 0;
};

template <robot::Robot R>
struct LineCommand {
  typename R::Configuration step = R::Configuration::Zero();  ///< commanded joint step
  int steps = 0;                                              ///< steps (connect) or cap (guarded)
  bool guarded = false;
};

/// True when the configuration touches through a pair outside `allowed`.
template <class Ctx>
bool touchesOutside(const Ctx& ctx, const typename Ctx::Configuration& q,
                    const belief::ContactList& allowed) {
  for (const auto& c : ctx.touchingPairs(q))
    if (!belief::hasPair(allowed, c.body, c.obstacle)) return true;
  return false;
}

namespace detail {

/// Marks a simulated motion failed with `e` (the particle leaves the belief's valid set).
template <robot::Robot R>
Simulated<R> failWith(Simulated<R>& out, StopEvent e) {
  out.particle.valid = false;
  out.event = e;
  return out;
}

/// Ends a motion at `e` once the final configuration is classified valid (Eq. 1 needs it).
template <class Ctx>
Simulated<typename Ctx::Robot> stopAt(const Ctx& ctx, Simulated<typename Ctx::Robot>& out,
                                      StopEvent e) {
  auto& p = out.particle;
  if (ctx.detector().classify(p.q, p.contacts) == sensing::ContactStatus::Invalid)
    return failWith(out, StopEvent::Invalid);
  out.event = e;
  return out;
}

/// All commanded steps done without an event: a guarded motion failed to find its contact, a
/// motion shorter than min_steps is too short to count, anything else reached its target.
template <class Ctx>
Simulated<typename Ctx::Robot> finishCommanded(const Ctx& ctx, Simulated<typename Ctx::Robot>& out,
                                               bool guarded) {
  if (guarded) return failWith(out, StopEvent::Cap);
  if (out.steps < ctx.settings().min_steps) return failWith(out, StopEvent::Invalid);
  return stopAt(ctx, out, StopEvent::Target);
}

/// Smallest s in (0, 1] such that `hit(q + s·dq)`, given hit(q + dq) and !hit(q), to within
/// tol_len of joint-space length; returns q + s·dq.
template <class Cfg, class Hit>
Cfg bisectFirstHit(const Cfg& q, const Cfg& dq, double tol_len, Hit&& hit) {
  double lo = 0.0, hi = 1.0;
  const double len = dq.norm();
  while ((hi - lo) * len > tol_len) {
    const double mid = 0.5 * (lo + hi);
    if (hit(Cfg(q + mid * dq)))
      hi = mid;
    else
      lo = mid;
  }
  return q + hi * dq;
}

/// The shared stepping loop of Connect and GuardedMove.
template <class Ctx>
Simulated<typename Ctx::Robot> simulateLine(const Ctx& ctx, const typename Ctx::Particle& start,
                                            const LineCommand<typename Ctx::Robot>& cmd, Rng& rng) {
  using Cfg = typename Ctx::Configuration;
  const auto& det = ctx.detector();
  const auto& set = ctx.settings();
  Simulated<typename Ctx::Robot> out{start, StopEvent::Target, 0};
  auto& p = out.particle;
  const belief::ContactList& initial = start.contacts;  // start outlives the simulation
  bool in_initial = !initial.empty();
  auto state = ctx.noise().beginAction(rng);
  det.beginMotion();
  auto fail = [&](StopEvent e) { return failWith(out, e); };
  for (int k = 1; k <= cmd.steps; ++k) {
    if (k % set.poll_every == 0 && ctx.shouldStop()) return fail(StopEvent::Aborted);
    const Cfg dq = ctx.noise().perturb(cmd.step, state, rng);
    const Cfg next = p.q + dq;
    const sensing::Probe pr = set.certified_steps ? det.probeStep(next, dq) : det.probe(next);
    if (pr == sensing::Probe::Infeasible) return fail(StopEvent::Invalid);
    out.steps = k;
    if (pr == sensing::Probe::Touch) {
      const bool escaping = in_initial && k <= set.escape_steps;
      if (escaping && !touchesOutside(ctx, next, initial)) {
        p.q = next;  // still only in the contact it started from: allowed to leave it
        continue;
      }
      // Too short an edge fails anyway: skip the back-off (most failed RRT extensions end here).
      if (k < set.min_steps) return fail(StopEvent::Invalid);
      const double tol = set.bisection_tolerance * set.step;
      const Cfg hit =
          escaping ? bisectFirstHit(p.q, dq, tol,
                                    [&](const Cfg& q) { return touchesOutside(ctx, q, initial); })
                   : bisectFirstHit(p.q, dq, tol, [&](const Cfg& q) { return det.touches(q); });
      p.q = hit;
      return stopAt(ctx, out, StopEvent::Contact);
    }
    p.q = next;
    in_initial = false;
  }
  return finishCommanded(ctx, out, cmd.guarded);
}

}  // namespace detail

/// simulate() of the line policies: both run detail::simulateLine on their command.
struct LineMotion {
  template <class Ctx>
  Simulated<typename Ctx::Robot> simulate(const Ctx& ctx, const typename Ctx::Particle& p,
                                          const LineCommand<typename Ctx::Robot>& c,
                                          Rng& rng) const {
    return detail::simulateLine(ctx, p, c, rng);
  }
};

/// Straight joint line to the target; stops at the target or at the first contact.
struct Connect : LineMotion {
  template <class Ctx>
  LineCommand<typename Ctx::Robot> prepare(const Ctx& ctx,
                                           const Action<typename Ctx::Robot>& u) const {
    LineCommand<typename Ctx::Robot> c;
    const auto d = (u.target - u.from).eval();
    c.steps = static_cast<int>(std::ceil(d.norm() / ctx.settings().step));
    if (c.steps > 0) c.step = d / c.steps;
    return c;
  }
};

/// Straight joint line along target − from until the first contact (at most max_steps).
struct GuardedMove : LineMotion {
  template <class Ctx>
  LineCommand<typename Ctx::Robot> prepare(const Ctx& ctx,
                                           const Action<typename Ctx::Robot>& u) const {
    LineCommand<typename Ctx::Robot> c;
    c.guarded = true;
    const auto d = (u.target - u.from).eval();
    const double n = d.norm();
    if (n > 0.0) {
      c.step = d * (ctx.settings().step / n);
      c.steps = ctx.settings().max_steps;
    }
    return c;
  }
};

}  // namespace ece::policy

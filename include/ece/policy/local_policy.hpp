// ece/policy/local_policy.hpp — the LocalPolicy concept and belief propagation (Alg. 1 SIMULATE).
//
// Usage:
//   std::vector<ece::policy::StopEvent> events;
//   auto b_new = ece::policy::simulateBelief(ctx, b_near, u, rng,
//       [&](int j, const auto& sim) { return keepGoing; }, &events);
//
// A local policy turns an Action into a command once (prepare) and simulates it per particle
// with noise (simulate). Particle j of the child comes from particle j of the parent (original
// §2.6). `keep_going(j, sim)` may stop early, e.g. once the belief cannot be valid any more.
#pragma once

#include <concepts>
#include <vector>

#include "ece/belief/belief.hpp"
#include "ece/policy/slide.hpp"
#include "ece/policy/straight_line.hpp"

namespace ece::policy {

template <class P, class Ctx>
concept LocalPolicy = requires(const P& pol, const Ctx& ctx, const Action<typename Ctx::Robot>& u,
                               const typename Ctx::Particle& x, Rng& rng) {
  pol.prepare(ctx, u);
  {
    pol.simulate(ctx, x, pol.prepare(ctx, u), rng)
    } -> std::same_as<Simulated<typename Ctx::Robot>>;
};

namespace detail {

template <class Policy, class Ctx, class KeepGoing>
bool propagate(const Policy& pol, const Ctx& ctx, const belief::Belief<typename Ctx::Robot>& b,
               const Action<typename Ctx::Robot>& u, Rng& rng, KeepGoing&& keep_going,
               belief::Belief<typename Ctx::Robot>& out, std::vector<StopEvent>* events) {
  static_assert(LocalPolicy<Policy, Ctx>);
  const auto cmd = pol.prepare(ctx, u);
  out.particles.clear();
  out.particles.reserve(b.particles.size());
  if (events) events->clear();
  int j = 0;
  for (const auto& p : b.particles) {
    if (!p.valid) continue;
    auto sim = pol.simulate(ctx, p, cmd, rng);
    out.particles.push_back(sim.particle);
    if (events) events->push_back(sim.event);
    if (sim.event == StopEvent::Aborted || !keep_going(j++, sim)) return false;
  }
  return true;
}

}  // namespace detail

/// Simulate action u from every valid particle of b (paper Alg. 1 line 7). Returns false when
/// stopped early by `keep_going` or by the termination condition; statistics are filled.
template <class Ctx, class KeepGoing>
bool simulateBelief(const Ctx& ctx, const belief::Belief<typename Ctx::Robot>& b,
                    const Action<typename Ctx::Robot>& u, Rng& rng, KeepGoing&& keep_going,
                    belief::Belief<typename Ctx::Robot>& out,
                    std::vector<StopEvent>* events = nullptr) {
  bool done = false;
  switch (u.type) {
    case ActionType::Connect:
      done = detail::propagate(Connect{}, ctx, b, u, rng, keep_going, out, events);
      break;
    case ActionType::GuardedMove:
      done = detail::propagate(GuardedMove{}, ctx, b, u, rng, keep_going, out, events);
      break;
    case ActionType::Slide:
      done = detail::propagate(Slide{}, ctx, b, u, rng, keep_going, out, events);
      break;
    case ActionType::GuardedSlide:
      done = detail::propagate(GuardedSlide{}, ctx, b, u, rng, keep_going, out, events);
      break;
  }
  out.computeStatistics(ctx.robot());
  return done;
}

/// Simulate u on one particle (execution, tests).
template <class Ctx>
Simulated<typename Ctx::Robot> simulateParticle(const Ctx& ctx, const typename Ctx::Particle& p,
                                                const Action<typename Ctx::Robot>& u, Rng& rng) {
  switch (u.type) {
    case ActionType::Connect:
      return Connect{}.simulate(ctx, p, Connect{}.prepare(ctx, u), rng);
    case ActionType::GuardedMove:
      return GuardedMove{}.simulate(ctx, p, GuardedMove{}.prepare(ctx, u), rng);
    case ActionType::Slide:
      return Slide{}.simulate(ctx, p, Slide{}.prepare(ctx, u), rng);
    default:
      return GuardedSlide{}.simulate(ctx, p, GuardedSlide{}.prepare(ctx, u), rng);
  }
}

}  // namespace ece::policy

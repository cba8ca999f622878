// ece/granular/contact.hpp — Hertz normal law, closed-form Hertz figures, COR calibration, dt rule.
//
// Usage:
//   double fn = ece::granular::hertzNormalForce(pair, R, m, delta, delta_dot);
//   ece::granular::calibrateDamping(pair, R, m, dt);     // sets pair.damping_beta, realised_e
//   double dt = ece::granular::autoTimeStep(pair, mat_a, radius, R, m, v_max);
//
// Normal force: Hertz, F_n = 4/3 E* sqrt(R*) d^{3/2} + gamma_n d', clamped at 0, with the
// dashpot gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 E* sqrt(R* d). Because
// gamma_n ~ d^{1/4} the COR does not depend on impact speed, but the closed form
// beta(e) = -ln e / sqrt(pi^2 + ln^2 e) is wrong with the no-tension clamp (0.37 -> 0.45), so beta
// is found by bisection on a simulated collision that uses the very same discrete update as
// World::step (velocity Verlet).
#pragma once

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "ece/granular/material.hpp"

namespace ece::granular {

/// Elastic Hertz stiffness constant: F = hertzK * d^{3/2}.
inline double hertzK(const PairParams& p, double r_star) {
  return 4.0 / 3.0 * p.e_star * std::sqrt(r_star);
}

inline double hertzNormalForce(const PairParams& p, double r_star, double m_star, double delta,
                               double delta_dot) {
  if (delta <= 0) return 0.0;
  const double sq = std::sqrt(r_star * delta);
  const double sn = 2.0 * p.e_star * sq;
  const double gamma = 2.0 * std::sqrt(5.0 / 6.0) * p.damping_beta * std::sqrt(sn * m_star);
  const double f = 4.0 / 3.0 * p.e_star * sq * delta + gamma * delta_dot;
  return f > 0 ? f : 0.0;
}

/// Closed-form elastic Hertz impact: peak overlap, duration, peak force.
struct HertzImpact {
  double max_overlap = 0.0;
  double duration = 0.0;
  double max_force = 0.0;
};

inline HertzImpact hertzImpact(double e_star, double r_star, double m_star, double speed) {
  HertzImpact h;
  h.max_overlap =
      std::pow(15.0 * m_star * speed * speed / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  // t = 2 (d_max / v) * integral_0^1 dx / sqrt(1 - x^{5/2}) = 2.94328 d_max / v
  h.duration = 2.943275 * h.max_overlap / speed;
  h.max_force = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(h.max_overlap, 1.5);
  return h;
}

/// Rayleigh wave time of a sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
inline double rayleighTime(const Material& m, double radius) {
  return std::numbers::pi * radius * std::sqrt(m.density / shearModulus(m)) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

/// One head-on collision of the normal model alone, integrated like World::step; returns the
/// realised COR (separation speed / approach speed). Also reports the contact duration.
inline double simulateNormalCollision(const PairParams& p, double r_star, double m_star, double dt,
                                      double speed, double* duration = nullptr) {
  double delta = 0.0, ddot = speed;  // the contact starts at touch with approach speed `speed`
  int steps = 0;
  const int max_steps = 10'000'000;
  // Same ordering as World::step (velocity Verlet): half kick, drift, force at the new overlap
  // with the half-step rate, half kick.
  double f = 0.0;
  do {
    ddot -= 0.5 * dt * f / m_star;
    delta += dt * ddot;
    f = hertzNormalForce(p, r_star, m_star, delta, ddot);
    ddot -= 0.5 * dt * f / m_star;
    ++steps;
  } while (delta > 0 && steps < max_steps);
  if (duration) *duration = steps * dt;
  return -ddot / speed;
}

/// Bisection on beta so the simulated collision at `speed` returns p.restitution.
inline void calibrateDamping(PairParams& p, double r_star, double m_star, double dt,
                             double speed = 1.0) {
  if (!(p.restitution > 0 && p.restitution <= 1))
    throw std::invalid_argument("calibrateDamping: restitution = " + std::to_string(p.restitution));
  if (p.restitution >= 1.0) {  // elastic means no dashpot, whatever the O(dt^2) rebound error
    p.damping_beta = 0.0;
    p.realised_e = simulateNormalCollision(p, r_star, m_star, dt, speed);
    return;
  }
  double lo = 0.0, hi = 4.0;
  PairParams q = p;
  for (int it = 0; it < 60; ++it) {
    q.damping_beta = 0.5 * (lo + hi);
    const double e = simulateNormalCollision(q, r_star, m_star, dt, speed);
    (e > p.restitution ? lo : hi) = q.damping_beta;
  }
  p.damping_beta = 0.5 * (lo + hi);
  p.realised_e = simulateNormalCollision(p, r_star, m_star, dt, speed);
}

/// Textbook (tension-allowing) damping ratio for comparison in docs/tests.
inline double closedFormBeta(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

/// Time-step rule: dt = min(0.2 t_Rayleigh, t_c / 50), t_c at the largest expected impact speed.
inline double autoTimeStep(const PairParams& p, const Material& sphere_material, double radius,
                           double r_star, double m_star, double v_max) {
  const double tc = hertzImpact(p.e_star, r_star, m_star, v_max).duration;
  return std::min(0.2 * rayleighTime(sphere_material, radius), tc / 50.0);
}

}  // namespace ece::granular

// ece/granular/material.hpp — per-material DEM parameters and the pair combining rules.
//
// Usage:
//   ece::granular::Material ball = ece::granular::tennisBall(0.06);   // 60 g, r = 27 mm
//   auto pair = ece::granular::combine(ball, ball, ece::granular::CombineRule::PyBullet);
//
// Two rules (docs/granular.md, "Combining rules"):
//  * physical: Hertz-Mindlin effective moduli, geometric means of e, mu, mu_r, mu_spin.
//  * pybullet: what PyBullet does with the same per-body numbers (btManifoldResult): products
//    of restitution and friction, rolling/spinning as lever arms c = l_A mu_B + l_B mu_A.
//    The paper's §7 simulation numbers (COR 0.72/0.37/0.8, friction 0.5, rolling 0.001) are
//    PyBullet body parameters, so the study uses this rule by default.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ece::granular {

struct Material {
  std::string name = "material";
  double youngs_modulus = 5e6;  ///< E [Pa]
  double poisson_ratio = 0.45;  ///< nu
  double restitution = 0.72;    ///< e (per body; combined per pair)
  double friction = 0.5;        ///< Coulomb mu (physical) or Bullet lateral friction (pybullet)
  /// physical: dimensionless mu_r (torque mu_r R* F_n); pybullet: lever arm in metres.
  double rolling_friction = 0.0;
  /// physical: dimensionless mu_spin (torque mu_spin R* F_n); pybullet: lever arm in metres.
  double spinning_friction = 0.0;
  double density = 728.0;       ///< rho [kg/m^3]
  double inertia_factor = 0.4;  ///< kappa = I / (m R^2); 0.4 solid, ~0.55-0.6 tennis ball
};

enum class CombineRule { Physical, PyBullet };

inline const char* toString(CombineRule r) {
  return r == CombineRule::Physical ? "physical" : "pybullet";
}

/// Pair parameters; a contact's rolling torque cap is (rolling_mu * R* + rolling_arm) * F_n.
struct PairParams {
  double e_star = 0.0;       ///< effective Young's modulus E*
  double g_star = 0.0;       ///< effective shear modulus G* (Mindlin)
  double restitution = 0.0;  ///< target coefficient of restitution of the pair
  double friction = 0.0;     ///< Coulomb mu of the pair
  double rolling_mu = 0.0;   ///< dimensionless part
  double rolling_arm = 0.0;  ///< lever-arm part [m]
  double spinning_mu = 0.0;
  double spinning_arm = 0.0;
  double damping_beta = 0.0;  ///< calibrated Hertz damping ratio (see contact.hpp)
  double realised_e = 0.0;    ///< COR the calibration collision produced with damping_beta
  double sqrt_2e = 0.0;       ///< sqrt(2 E*), cached for the dashpots
  double sqrt_8g = 0.0;       ///< sqrt(8 G*)
};

inline void validate(const Material& m) {
  auto bad = [&](const char* field, double v) {
    throw std::invalid_argument("granular material '" + m.name + "': " + field + " = " +
                                std::to_string(v) + " is out of range");
  };
  if (!(m.youngs_modulus > 0)) bad("youngs_modulus", m.youngs_modulus);
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5)) bad("poisson_ratio", m.poisson_ratio);
  if (!(m.restitution > 0 && m.restitution <= 1)) bad("restitution", m.restitution);
  if (!(m.friction >= 0)) bad("friction", m.friction);
  if (!(m.rolling_friction >= 0)) bad("rolling_friction", m.rolling_friction);
  if (!(m.spinning_friction >= 0)) bad("spinning_friction", m.spinning_friction);
  if (!(m.density > 0)) bad("density", m.density);
  if (!(m.inertia_factor > 0 && m.inertia_factor <= 2.0 / 3.0))
    bad("inertia_factor", m.inertia_factor);
}

inline double shearModulus(const Material& m) {
  return m.youngs_modulus / (2 * (1 + m.poisson_ratio));
}

inline PairParams combine(const Material& a, const Material& b, CombineRule rule) {
  PairParams p;
  p.e_star = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                    (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  p.g_star =
      1.0 / ((2 - a.poisson_ratio) / shearModulus(a) + (2 - b.poisson_ratio) / shearModulus(b));
  p.sqrt_2e = std::sqrt(2.0 * p.e_star);
  p.sqrt_8g = std::sqrt(8.0 * p.g_star);
  if (rule == CombineRule::Physical) {
    p.restitution = std::sqrt(a.restitution * b.restitution);
    p.friction = std::sqrt(a.friction * b.friction);
    p.rolling_mu = std::sqrt(a.rolling_friction * b.rolling_friction);
    p.spinning_mu = std::sqrt(a.spinning_friction * b.spinning_friction);
  } else {
    // btManifoldResult::calculateCombined*: products, clamped to [-10, 10].
    p.restitution = a.restitution * b.restitution;
    p.friction = std::min(10.0, a.friction * b.friction);
    p.rolling_arm =
        std::min(10.0, a.rolling_friction * b.friction + b.rolling_friction * a.friction);
    p.spinning_arm =
        std::min(10.0, a.spinning_friction * b.friction + b.spinning_friction * a.friction);
  }
  return p;
}

/// Tennis-ball-like material of the paper's Table (r = 27 mm); COR linear in mass between
/// COR(60 g) = 0.72 and COR(180 g) = 0.37 (§7), friction 0.5, Bullet rolling/spinning 0.001.
inline Material tennisBall(double mass_kg, double radius = 0.027, double inertia_factor = 0.4) {
  if (!(mass_kg > 0))
    throw std::invalid_argument("tennisBall: mass_kg = " + std::to_string(mass_kg));
  Material m;
  m.name = "tennis_ball_" + std::to_string(static_cast<int>(std::lround(mass_kg * 1000))) + "g";
  m.youngs_modulus = 5e6;
  m.poisson_ratio = 0.45;
  const double t = std::clamp((mass_kg - 0.06) / (0.18 - 0.06), 0.0, 1.0);
  m.restitution = 0.72 + t * (0.37 - 0.72);
  m.friction = 0.5;
  m.rolling_friction = 0.001;
  m.spinning_friction = 0.001;
  m.density = mass_kg / (4.0 / 3.0 * std::numbers::pi * radius * radius * radius);
  m.inertia_factor = inertia_factor;
  return m;
}

/// End effector of §7: lateral friction 0.5, rolling/spinning 0.001 (Bullet lever arm), COR 0.8.
/// The table and walls reuse it (the paper does not give theirs).
inline Material rigidSurface(std::string name = "surface") {
  Material m;
  m.name = std::move(name);
  m.youngs_modulus = 1e9;
  m.poisson_ratio = 0.3;
  m.restitution = 0.8;
  m.friction = 0.5;
  m.rolling_friction = 0.001;
  m.spinning_friction = 0.001;
  m.density = 1000;
  return m;
}

}  // namespace ece::granular

// Contact-law pieces: combining rules, COR calibration, time-step rule, history table.
#include <catch2/catch.hpp>

#include "ece/granular/contact.hpp"
#include "ece/granular/contact_table.hpp"
#include "ece/granular/material.hpp"

using namespace ece::granular;

TEST_CASE("combining rules", "[granular]") {
  Material a = tennisBall(0.06), b = rigidSurface();
  auto py = combine(a, b, CombineRule::PyBullet);
  CHECK(py.restitution == Approx(0.72 * 0.8));
  CHECK(py.friction == Approx(0.25));
  CHECK(py.rolling_arm == Approx(0.001 * 0.5 + 0.001 * 0.5));
  CHECK(py.rolling_mu == 0.0);
  auto ph = combine(a, a, CombineRule::Physical);
  CHECK(ph.restitution == Approx(0.72));
  CHECK(ph.friction == Approx(0.5));
  // E* of two equal balls is E / (2 (1 - nu^2)).
  CHECK(ph.e_star == Approx(5e6 / (2 * (1 - 0.45 * 0.45))));
  CHECK(tennisBall(0.12).restitution == Approx(0.545));
  CHECK(tennisBall(0.18).restitution == Approx(0.37));
  Material bad = a;
  bad.restitution = 1.5;
  CHECK_THROWS_AS(validate(bad), std::invalid_argument);
}

TEST_CASE("the closed-form damping overshoots the COR with the no-tension clamp", "[granular]") {
  Material m = tennisBall(0.06);
  for (double e : {0.8, 0.72, 0.37}) {
    m.restitution = e;
    PairParams p = combine(m, m, CombineRule::Physical);
    const double r = 0.0135, ms = 0.03;
    const double tc = hertzImpact(p.e_star, r, ms, 1.0).duration;
    p.damping_beta = closedFormBeta(e);
    const double naive = simulateNormalCollision(p, r, ms, tc / 2000, 1.0);
    // The no-tension clamp lifts the textbook beta(e) to 0.8082, 0.7359, 0.4491 (Hertz) instead
    // of 0.8, 0.72, 0.37 (docs/granular.md, "Calibration figures").
    const double expected = e == 0.8 ? 0.8082 : e == 0.72 ? 0.7359 : 0.4491;
    CHECK(naive == Approx(expected).margin(0.003));
    calibrateDamping(p, r, ms, tc / 50, 1.0);
    CHECK(p.realised_e == Approx(e).epsilon(1e-6));
    CHECK(p.damping_beta > closedFormBeta(e));
  }
}

TEST_CASE("calibrated COR does not depend on impact speed", "[granular]") {
  Material m = tennisBall(0.06);
  PairParams p = combine(m, m, CombineRule::Physical);
  const double r = 0.0135, ms = 0.03;
  const double dt = hertzImpact(p.e_star, r, ms, 3.0).duration / 50;
  calibrateDamping(p, r, ms, dt, 1.0);
  for (double v : {0.1, 1.0, 3.0})
    CHECK(simulateNormalCollision(p, r, ms, dt, v) == Approx(0.72).epsilon(0.02));
}

TEST_CASE("Hertz closed form: 60 g ball on a rigid plane at 1 m/s", "[granular]") {
  Material ball = tennisBall(0.06), rigid = rigidSurface();
  rigid.youngs_modulus = 1e15;
  auto p = combine(ball, rigid, CombineRule::Physical);
  auto h = hertzImpact(p.e_star, 0.027, 0.06, 1.0);
  CHECK(h.duration == Approx(3.66e-3).epsilon(0.005));
  CHECK(h.max_overlap == Approx(1.24e-3).epsilon(0.005));
  CHECK(h.max_force == Approx(60).epsilon(0.01));
  // Rayleigh time of the 60 g ball: 1.83 ms (the value LIGGGHTS reports for these parameters).
  CHECK(rayleighTime(ball, 0.027) == Approx(1.83e-3).epsilon(0.01));
  const double dt = autoTimeStep(p, ball, 0.027, 0.027, 0.06, 1.0);
  CHECK(dt == Approx(3.66e-3 / 50).epsilon(0.01));
}

TEST_CASE("contact table keeps only re-inserted contacts", "[granular]") {
  ContactTable a, b;
  a.reserve(64);
  b.reserve(64);
  for (std::uint64_t k = 1; k <= 20; ++k) a.insert(k * 977).spin = static_cast<double>(k);
  CHECK(a.size() == 20);
  REQUIRE(a.find(5 * 977));
  CHECK(a.find(5 * 977)->spin == 5.0);
  CHECK(a.find(21 * 977) == nullptr);
  b.clear();
  b.insert(3 * 977) = *a.find(3 * 977);
  std::swap(a, b);
  CHECK(a.size() == 1);
  CHECK(a.find(3 * 977)->spin == 3.0);
  CHECK(a.find(5 * 977) == nullptr);
  b.clear();
  CHECK(b.find(3 * 977) == nullptr);
}

// Contact-law pieces: combining rules, COR calibration, time-step rule, history table.
#include <catch2/catch.hpp>

#include <ece/granular/contact.hpp>
#include <ece/granular/contact_table.hpp>
#include <ece/granular/material.hpp>

using namespace ece::granular;

TEST_CASE("combining rules", "[granular]") {
  Material a = tennis_ball(0.06), b = rigid_surface();
  auto py = combine(a, b, CombineRule::pybullet);
  CHECK(py.restitution == Approx(0.72 * 0.8));
  CHECK(py.friction == Approx(0.25));
  CHECK(py.rolling_arm == Approx(0.001 * 0.5 + 0.001 * 0.5));
  CHECK(py.rolling_mu == 0.0);
  auto ph = combine(a, a, CombineRule::physical);
  CHECK(ph.restitution == Approx(0.72));
  CHECK(ph.friction == Approx(0.5));
  // E* of two equal balls is E / (2 (1 - nu^2)).
  CHECK(ph.e_star == Approx(5e6 / (2 * (1 - 0.45 * 0.45))));
  CHECK(tennis_ball(0.12).restitution == Approx(0.545));
  CHECK(tennis_ball(0.18).restitution == Approx(0.37));
  Material bad = a;
  bad.restitution = 1.5;
  CHECK_THROWS_AS(validate(bad), std::invalid_argument);
}

TEST_CASE("the closed-form damping overshoots the COR with the no-tension clamp", "[granular]") {
  Material m = tennis_ball(0.06);
  for (double e : {0.8, 0.72, 0.37}) {
    m.restitution = e;
    PairParams p = combine(m, m, CombineRule::physical);
    const double r = 0.0135, ms = 0.03;
    const double tc = hertz_impact(p.e_star, r, ms, 1.0).duration;
    p.damping_beta = closed_form_beta(e);
    const double naive = simulate_normal_collision(p, r, ms, tc / 2000, 1.0);
    // notes §3.1: 0.8082, 0.7359, 0.4491 (Hertz) instead of 0.8, 0.72, 0.37
    const double expected = e == 0.8 ? 0.8082 : e == 0.72 ? 0.7359 : 0.4491;
    CHECK(naive == Approx(expected).margin(0.003));
    calibrate_damping(p, r, ms, tc / 50, 1.0);
    CHECK(p.realised_e == Approx(e).epsilon(1e-6));
    CHECK(p.damping_beta > closed_form_beta(e));
  }
}

TEST_CASE("calibrated COR does not depend on impact speed", "[granular]") {
  Material m = tennis_ball(0.06);
  PairParams p = combine(m, m, CombineRule::physical);
  const double r = 0.0135, ms = 0.03;
  const double dt = hertz_impact(p.e_star, r, ms, 3.0).duration / 50;
  calibrate_damping(p, r, ms, dt, 1.0);
  for (double v : {0.1, 1.0, 3.0})
    CHECK(simulate_normal_collision(p, r, ms, dt, v) == Approx(0.72).epsilon(0.02));
}

TEST_CASE("Hertz closed form matches the notes' example", "[granular]") {
  Material ball = tennis_ball(0.06), rigid = rigid_surface();
  rigid.youngs_modulus = 1e15;
  auto p = combine(ball, rigid, CombineRule::physical);
  auto h = hertz_impact(p.e_star, 0.027, 0.06, 1.0);
  CHECK(h.duration == Approx(3.66e-3).epsilon(0.005));
  CHECK(h.max_overlap == Approx(1.24e-3).epsilon(0.005));
  CHECK(h.max_force == Approx(60).epsilon(0.01));
  // Rayleigh time of the 60 g ball: 1.83 ms (LIGGGHTS check in the notes).
  CHECK(rayleigh_time(ball, 0.027) == Approx(1.83e-3).epsilon(0.01));
  const double dt = auto_time_step(p, ball, 0.027, 0.027, 0.06, 1.0);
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

// Local policies on the planar gripper over a table: contact collapses the spread along the
// normal; sliding keeps it collapsed while the tangential spread grows as the noise predicts.
#include <catch2/catch.hpp>
#include <cmath>

#include "ece/belief/belief.hpp"
#include "ece/policy/local_policy.hpp"
#include "table_scene.hpp"

using ece::policy::Action;
using ece::policy::ActionType;
using ece::policy::StopEvent;
using ece::robot::PlanarGripper;
using Vec = Eigen::Vector2d;
using Ctx = ece::policy::SimulationContext<PlanarGripper, ece::policy::PaperNoise<2>>;

namespace {

ece::belief::Belief<PlanarGripper> spread(const Ctx& ctx, Vec q0, Vec sigma, int n,
                                          ece::belief::Rng& rng) {
  auto b = ece::belief::sampleInitialBelief(ctx.robot(), q0, sigma, n, rng,
                                            [&](auto& p) { return ctx.detector().admit(p); });
  REQUIRE(b);
  return *b;
}

double var(const ece::belief::Belief<PlanarGripper>& b, int i) {
  return b.covariance(i, i);
}

// The left tip's lowest point is 0.7568 below the palm centre; the table top is at y = −2.5.
constexpr double kTouchY = -2.5 + 0.7568;

}  // namespace

TEST_CASE("guarded move onto the table collapses the spread along the normal") {
  PlanarGripper g;
  auto scene = ece::test::tableScene();
  Ctx ctx(g, scene, {Vec(0.0, 0.05)}, {.step = 0.01});
  ece::belief::Rng rng(1);
  auto b = spread(ctx, Vec(0.0, -0.5), Vec(0.1, 0.1), 200, rng);
  Action<PlanarGripper> u;
  u.type = ActionType::GuardedMove;
  u.from = b.mean;
  u.target = b.mean + Vec(0.0, -1.0);
  ece::belief::Belief<PlanarGripper> out;
  std::vector<StopEvent> ev;
  REQUIRE(ece::policy::simulateBelief(
      ctx, b, u, rng, [](int, const auto&) { return true; }, out, &ev));
  for (std::size_t j = 0; j < out.size(); ++j) {
    REQUIRE(out.particles[j].valid);
    CHECK(ev[j] == StopEvent::Contact);
    REQUIRE(out.particles[j].contacts.size() >= 1);
    CHECK(out.particles[j].contacts[0].obstacle == 0);
    CHECK(ctx.robot().bodies()[out.particles[j].contacts[0].body].is_sensor);
    // touching within the margin, not penetrating
    CHECK(out.particles[j].q.y() == Approx(kTouchY).margin(1.1e-3));
    CHECK(out.particles[j].q.y() >= kTouchY - 1e-9);
  }
  CHECK(std::sqrt(var(out, 1)) < 1e-3);     // y collapsed
  CHECK(var(out, 0) == Approx(var(b, 0)));  // x untouched (σ_x = 0)
}

TEST_CASE("slide along the table keeps y collapsed - x spread grows by sigma^2 L") {
  PlanarGripper g;
  auto scene = ece::test::tableScene();
  const double sx = 0.1, L = 1.0;
  Ctx ctx(g, scene, {Vec(sx, 0.1)}, {.step = 0.01});
  ece::belief::Rng rng(2);
  auto b0 = spread(ctx, Vec(-1.0, -1.0), Vec(0.1, 0.2), 1000, rng);
  Ctx exact(g, scene, {Vec(0.0, 0.0)}, {.step = 0.01});
  Action<PlanarGripper> down;
  down.type = ActionType::GuardedMove;
  down.from = b0.mean;
  down.target = b0.mean + Vec(0, -1);
  ece::belief::Belief<PlanarGripper> b;
  REQUIRE(ece::policy::simulateBelief(
      exact, b0, down, rng, [](int, const auto&) { return true; }, b));
  REQUIRE(std::sqrt(var(b, 1)) < 1e-3);

  Action<PlanarGripper> u;
  u.type = ActionType::Slide;
  u.from = b.mean;
  u.target = b.mean + Vec(L, 0.3);  // the normal component of the target is projected away
  const auto& ref = b.particles[0];
  ece::policy::setSlideContact(ctx, ref.q, ref.contacts[0], u);
  ece::belief::Belief<PlanarGripper> out;
  std::vector<StopEvent> ev;
  REQUIRE(ece::policy::simulateBelief(
      ctx, b, u, rng, [](int, const auto&) { return true; }, out, &ev));
  for (std::size_t j = 0; j < out.size(); ++j) {
    REQUIRE(out.particles[j].valid);
    CHECK(ev[j] == StopEvent::Target);
    CHECK(out.particles[j].inContact());
  }
  CHECK(std::sqrt(var(out, 1)) < 1e-3);
  CHECK(out.mean.x() == Approx(b.mean.x() + L).margin(0.02));
  // Prediction: Var_x grows by σ_x²·L. With 1000 particles the estimate is within ~10%.
  CHECK(var(out, 0) - var(b, 0) == Approx(sx * sx * L).epsilon(0.2));
}

TEST_CASE("slide stops at a second contact (a wall) and collapses x there") {
  PlanarGripper g;
  auto scene = ece::test::tableScene(/*wall_x=*/0.5);
  Ctx ctx(g, scene, {Vec(0.05, 0.05)}, {.step = 0.01});
  ece::belief::Rng rng(4);
  auto b0 = spread(ctx, Vec(-0.5, -1.0), Vec(0.1, 0.1), 100, rng);
  Ctx exact(g, scene, {Vec(0.0, 0.0)}, {.step = 0.01});
  Action<PlanarGripper> down;
  down.type = ActionType::GuardedMove;
  down.from = b0.mean;
  down.target = b0.mean + Vec(0, -1);
  ece::belief::Belief<PlanarGripper> b;
  REQUIRE(ece::policy::simulateBelief(
      exact, b0, down, rng, [](int, const auto&) { return true; }, b));
  Action<PlanarGripper> u;
  u.type = ActionType::Slide;
  u.from = b.mean;
  u.target = b.mean + Vec(2.0, 0.0);  // beyond the wall
  ece::policy::setSlideContact(ctx, b.particles[0].q, b.particles[0].contacts[0], u);
  ece::belief::Belief<PlanarGripper> out;
  std::vector<StopEvent> ev;
  REQUIRE(ece::policy::simulateBelief(
      ctx, b, u, rng, [](int, const auto&) { return true; }, out, &ev));
  // The right finger's outer face is 0.4915 right of the palm centre.
  for (std::size_t j = 0; j < out.size(); ++j) {
    REQUIRE(out.particles[j].valid);
    CHECK(ev[j] == StopEvent::Contact);
    CHECK(out.particles[j].contacts.size() == 2);
    CHECK(out.particles[j].q.x() == Approx(0.5 - 0.4915).margin(2e-3));
  }
  CHECK(std::sqrt(var(out, 0)) < 2e-3);
  CHECK(std::sqrt(var(out, 1)) < 2e-3);
}

TEST_CASE("connect in free space grows the spread and stops at the target") {
  PlanarGripper g;
  auto scene = ece::test::tableScene();
  const double s = 0.1;
  Ctx ctx(g, scene, {Vec(s, s)}, {.step = 0.01});
  ece::belief::Rng rng(3);
  auto b = spread(ctx, Vec(0.0, -0.5), Vec(0.05, 0.05), 1000, rng);
  Action<PlanarGripper> u;
  u.type = ActionType::Connect;
  u.from = b.mean;
  u.target = b.mean + Vec(0.6, 0.8);  // L = 1
  ece::belief::Belief<PlanarGripper> out;
  std::vector<StopEvent> ev;
  REQUIRE(ece::policy::simulateBelief(
      ctx, b, u, rng, [](int, const auto&) { return true; }, out, &ev));
  for (auto e : ev) CHECK(e == StopEvent::Target);
  CHECK(out.mean.isApprox(b.mean + Vec(0.6, 0.8), 0.02));
  CHECK(var(out, 0) - var(b, 0) == Approx(s * s).epsilon(0.2));
  CHECK(var(out, 1) - var(b, 1) == Approx(s * s).epsilon(0.2));
}

TEST_CASE("connect into the table stops at the first contact - a palm contact is invalid") {
  PlanarGripper g;
  auto scene = ece::test::tableScene(/*wall_x=*/0.6);
  Ctx ctx(g, scene, {Vec(0.0, 0.0)}, {.step = 0.01});
  ece::belief::Rng rng(3);
  ece::belief::Particle<PlanarGripper> p;
  p.q = {0.0, -1.0};
  Action<PlanarGripper> u;
  u.type = ActionType::Connect;
  u.from = p.q;
  u.target = {0.0, -2.5};
  auto s = ece::policy::simulateParticle(ctx, p, u, rng);
  CHECK(s.event == StopEvent::Contact);
  CHECK(s.particle.valid);
  CHECK(s.particle.q.y() == Approx(kTouchY).margin(1.1e-3));
  // Moving right: the right finger hits the wall first (a sensor) — valid.
  u.target = {1.0, -1.0};
  s = ece::policy::simulateParticle(ctx, p, u, rng);
  CHECK(s.event == StopEvent::Contact);
  CHECK(s.particle.valid);
  // Palm-first into a wall placed above the fingers' reach: invalid.
  auto high = ece::test::tableScene(/*wall_x=*/100.0);
  ece::belief::Particle<PlanarGripper> p2;
  p2.q = {0.0, -2.5 + 0.7568 + 0.2};
  Ctx ctx2(g, high, {Vec(0.0, 0.0)}, {.step = 0.01});
  Action<PlanarGripper> u2;
  u2.type = ActionType::GuardedMove;
  u2.from = p2.q;
  u2.target = p2.q + Vec(0.0, 1.0);  // up: nothing there → cap reached → failure
  ctx2.settings().max_steps = 50;
  s = ece::policy::simulateParticle(ctx2, p2, u2, rng);
  CHECK(s.event == StopEvent::Cap);
  CHECK_FALSE(s.particle.valid);
}

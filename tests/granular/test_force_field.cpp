// The force field of pushed piles: hand-frame binning, the arrow rule, determinism, and that
// observing a trial changes none of its results.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "ece/granular/force_field.hpp"
#include "ece/viz/draw_force_field.hpp"

using namespace ece::granular;

TEST_CASE("force field: a known contact force lands in its hand-frame cell", "[granular]") {
  World w(WorldOptions{});
  const int ball = w.addMaterial(tennisBall(0.06));
  const int surf = w.addMaterial(rigidSurface());
  PileScene scene;
  scene.table = w.addHalfSpace(Vec3::Zero(), Vec3::UnitZ(), surf, "table");
  // a wall box whose face x = 0.85 touches grain C from the -x side
  scene.walls = {w.addBox(Vec3(0.80, 2.3, 0.1), Mat3::Identity(), Vec3(0.05, 0.05, 0.1), surf)};
  const double r = 0.027, yaw = std::numbers::pi / 2;  // approach along world +y
  const Vec3 tip(1.0, 2.0, 0.0);
  Shovel hand(w, surf);
  hand.update(tip, yaw, 0.0);
  // A 10 cm ahead of the tip, 1 cm right of the centre line (cells do not split it); B to A's world
  // -x (= hand +y), overlapping 1 mm
  const int a = w.addGrain(Vec3(0.99, 2.1, r + 0.01), r, ball);
  const int b = w.addGrain(Vec3(0.99 - 2 * r + 0.001, 2.1, r + 0.01), r, ball);
  const int c = w.addGrain(Vec3(0.85 + r - 0.001, 2.3, r + 0.01), r, ball);
  w.recordContactForces(true);
  w.step();
  ForceField field(ForceGrid{});
  ForceRecorder rec(field);
  rec({w, scene, hand, tip, yaw, 0.0});
  rec.finishSimulation();
  // hand frame of A: (0.10, 0.01); B pushes A toward world +x = hand -y
  const int ka = field.grid.index(0.10, 0.01);
  REQUIRE(ka == field.grid.index(0.101, 0.011));
  CHECK(field.cell(ka).samples == 1);
  CHECK(field.cell(ka).sims == 1);
  const Vec2 fa = field.mean(ka, ForceSource::Grains);
  const Vec3 fw = w.grainPairForces()[static_cast<std::size_t>(a)];
  CHECK(fw.x() > 0.1);
  CHECK(fa.y() == Approx(-fw.x()).epsilon(1e-12));
  CHECK(fa.x() == Approx(fw.y()).margin(1e-12));
  // B at hand (0.10, 0.063): the opposite force, in its own cell
  const int kb = field.grid.index(0.10, 0.01 + 2 * r - 0.001);
  CHECK(kb != ka);
  CHECK(field.mean(kb, ForceSource::Grains).y() == Approx(fw.x()).epsilon(1e-12));
  CHECK(w.grainPairForces()[static_cast<std::size_t>(b)].x() == Approx(-fw.x()));
  // C touches the wall: hand frame (0.3, 1 - x_C); the wall pushes it to world +x = hand -y
  const Vec3 xc = w.grains()[static_cast<std::size_t>(c)].x;
  const int kc = field.grid.index(xc.y() - tip.y(), tip.x() - xc.x());
  REQUIRE(kc >= 0);
  CHECK(field.wallShare(kc) == 1.0);
  CHECK(field.mean(kc, ForceSource::Walls).y() < -0.1);
  CHECK(std::abs(field.mean(kc, ForceSource::Walls).x()) < 1e-9);
  CHECK(field.mean(kc, ForceSource::Grains).norm() == 0.0);
  CHECK(field.sampled_steps == 1);
}

TEST_CASE("force field: the arrow rule on hand-made vectors", "[granular]") {
  const Vec2 none = Vec2::Zero();
  // in front of the hand, against the approach: stabilising
  CHECK(classifyArrow(Vec2(0.05, 0.0), Vec2(-1.0, 0.3), none, 0.0) == ArrowClass::Stabilising);
  CHECK(classifyArrow(Vec2(-0.03, 0.04), Vec2(-1.0, -0.9), none, 0.0) == ArrowClass::Stabilising);
  // the same force beside the hand is not stabilising; it points back toward the tip: other
  CHECK(classifyArrow(Vec2(0.05, 0.15), Vec2(-1.0, 0.0), none, 0.0) == ArrowClass::Other);
  // lateral, away from the ball at the tip: radial; toward the centre line: other
  CHECK(classifyArrow(Vec2(0.05, 0.15), Vec2(0.1, 1.0), none, 0.0) == ArrowClass::Radial);
  CHECK(classifyArrow(Vec2(0.05, -0.15), Vec2(0.1, -1.0), none, 0.0) == ArrowClass::Radial);
  CHECK(classifyArrow(Vec2(0.05, 0.15), Vec2(0.0, -1.0), none, 0.0) == ArrowClass::Other);
  // pressed into a wall ahead (wall force -x) in most samples: wall; rarely at the wall: radial
  CHECK(classifyArrow(Vec2(0.2, 0.0), Vec2(1.0, 0.2), Vec2(-2.0, 0.0), 0.8) == ArrowClass::Wall);
  CHECK(classifyArrow(Vec2(0.2, 0.0), Vec2(1.0, 0.2), Vec2(-2.0, 0.0), 0.3) == ArrowClass::Radial);
  // at a wall but pulled off it: not wall
  CHECK(classifyArrow(Vec2(0.2, 0.0), Vec2(-1.0, 0.0), Vec2(-2.0, 0.0), 0.9) == ArrowClass::Other);
  CHECK(classifyArrow(Vec2(0.05, 0.0), Vec2::Zero(), none, 0.0) == ArrowClass::Other);
}

namespace {

std::vector<ForceCase> smallCases() {
  ForceCase fc{"wall", "five balls beside a wall", {}, 2};
  fc.config.balls = 5;
  fc.config.ball_mass = 0.06;
  fc.config.layout = Layout::Wall;
  return {fc};
}

bool sameField(const ForceField& x, const ForceField& y) {
  if (x.sims != y.sims || x.sampled_steps != y.sampled_steps) return false;
  for (std::size_t k = 0; k < x.cells.size(); ++k) {
    const ForceCell &a = x.cells[k], &b = y.cells[k];
    if (a.samples != b.samples || a.wall_samples != b.wall_samples || a.sims != b.sims)
      return false;
    for (std::size_t s = 0; s < a.sum.size(); ++s)
      if (a.sum[s] != b.sum[s]) return false;  // bit for bit
  }
  return true;
}

}  // namespace

TEST_CASE("force field: same seed, same field, whatever the threads", "[granular]") {
  const auto cases = smallCases();
  const ForceFieldOutput one = runForceFields(cases, 3, 7, 1, {}, 4);
  const ForceFieldOutput two = runForceFields(cases, 3, 7, 2, {}, 4);
  REQUIRE(one.cases.size() == 1);
  REQUIRE(two.cases.size() == 1);
  CHECK(one.cases[0].field.sims == 3);
  CHECK(one.cases[0].field.sampled_steps > 100);
  CHECK(sameField(one.cases[0].field, two.cases[0].field));
  for (int s = 0; s < 3; ++s)
    CHECK(one.cases[0].trials[static_cast<std::size_t>(s)].seed == mixSeed(7, 2002, s));
  // the drawing is a function of the field: same bytes
  CHECK(ece::viz::forceFieldDocument(one) == ece::viz::forceFieldDocument(two));
  const ForceFieldOutput other = runForceFields(cases, 1, 8, 1, {}, 4);
  CHECK(other.cases[0].trials[0].seed != one.cases[0].trials[0].seed);
}

TEST_CASE("force field: observing a trial changes none of its results", "[granular]") {
  TrialConfig c = smallCases()[0].config;
  c.keep_positions = true;
  ForceField field;
  ForceRecorder rec(field);
  const TrialResult plain = runTrial(c, 21);
  const TrialResult seen = runTrial(c, 21, rec.observer());
  rec.finishSimulation();
  CHECK(field.sampled_steps > 0);
  CHECK(seen.stop_reason == plain.stop_reason);
  CHECK(seen.slide_distance == plain.slide_distance);
  CHECK(seen.peak_force == plain.peak_force);
  CHECK(seen.sim_time == plain.sim_time);
  CHECK(seen.on_hand == plain.on_hand);
  CHECK(seen.grasped == plain.grasped);
  REQUIRE(seen.after.size() == plain.after.size());
  for (std::size_t i = 0; i < seen.after.size(); ++i) CHECK(seen.after[i] == plain.after[i]);
  // the sampled steps are exactly the slide and push steps
  CHECK(field.sampled_steps == std::lround(plain.slide_distance / (c.speed * plain.dt)));
}

// The §7 trial machinery: shovel geometry, determinism, thread independence, the wall mechanism.
#include <catch2/catch.hpp>

#include "ece/granular/study.hpp"
#include "ece/granular/study_report.hpp"
#include "ece/viz/draw_pile.hpp"

using namespace ece::granular;

TEST_CASE("shovel: tip on the table, fingers rise at theta to the knuckles", "[granular]") {
  World w(WorldOptions{});
  const int m = w.addMaterial(rigidSurface());
  Shovel sh(w, m);
  sh.update(Vec3(0.5, 0.2, 0), 0.0, 0.0);
  const auto& g = sh.geometry();
  const Body& f = w.body(sh.fingers());
  // lowest corner of the finger plate is at table height, at the tip
  double zmin = 1e9;
  for (int k = 0; k < 8; ++k) {
    Vec3 c((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    zmin = std::min(zmin, (f.center + f.rotation * c.cwiseProduct(f.half_extents)).z());
  }
  CHECK(zmin == Approx(0.0).margin(1e-12));
  CHECK(sh.knuckleLocal().z() ==
        Approx(g.finger_length * std::sin(g.theta) + g.thickness * std::cos(g.theta)));
  CHECK(std::acos(f.rotation.col(2).z()) == Approx(g.theta));
  CHECK(sh.aboveHand(Vec3(0.5 - 0.05, 0.2, 0.05)));
  CHECK_FALSE(sh.aboveHand(Vec3(0.5 + 0.01, 0.2, 0.05)));
  // closing rotates the tip up: at phi = theta + 45 deg the plate points up at 45 deg
  sh.update(Vec3(0.5, 0.2, 0), 0.0, g.theta + std::numbers::pi / 4);
  CHECK(w.body(sh.fingers()).rotation.col(0).z() == Approx(std::sin(std::numbers::pi / 4)));
}

TEST_CASE("a trial is a deterministic function of its seed", "[granular]") {
  TrialConfig c;
  c.balls = 5;
  c.ball_mass = 0.18;
  auto a = runTrial(c, 11), b = runTrial(c, 11), d = runTrial(c, 12);
  CHECK(a.slide_distance == b.slide_distance);
  CHECK(a.peak_force == b.peak_force);
  CHECK(a.sim_time == b.sim_time);
  CHECK(a.seed == 11);
  CHECK(a.peak_force != d.peak_force);
  CHECK(a.dt == Approx(9.48e-5).epsilon(0.01));  // t_c(2.5 m/s) / 50 for 180 g on the table
}

TEST_CASE("study results do not depend on the number of threads", "[granular]") {
  Study s = makeStudy("h1", {}, {1, 3});
  auto one = runStudy(s, 2, 5, 1), two = runStudy(s, 2, 5, 2);
  for (std::size_t c = 0; c < 2; ++c)
    for (std::size_t t = 0; t < 2; ++t) {
      CHECK(one.results[c][t].seed == mixSeed(5, c, t));
      CHECK(one.results[c][t].seed == two.results[c][t].seed);
      CHECK(one.results[c][t].peak_force == two.results[c][t].peak_force);
      CHECK(one.results[c][t].grasped == two.results[c][t].grasped);
    }
  CHECK(one.results[0][0].before.size() == 1);  // positions kept for trial 0
  // The result document and the pictures come from the library.
  const auto doc = studyReport(s, one);
  CHECK(doc["hypothesis"] == "h1");
  CHECK(doc["conditions"].size() == 2);
  CHECK(doc["conditions"][1]["per_trial"][1]["seed"] == mixSeed(5, 1, 1));
  CHECK(doc.contains("spearman_rate_vs_N"));
  CHECK(doc.contains("logistic"));
  CHECK_FALSE(doc.contains("fisher"));
  CHECK(ece::viz::studyTopViews(s, one).find("<circle") != std::string::npos);
  CHECK(ece::viz::studyRatePlot(s, one).find("N=3") != std::string::npos);
  CHECK_THROWS_AS(makeStudy("h9"), std::invalid_argument);
  CHECK_THROWS_AS(runStudy(s, 0, 1, 1), std::invalid_argument);
}

TEST_CASE("a wall makes the shovel roll a lone ball onto the fingers", "[granular]") {
  // The granular/geometric EC of §7 in its simplest form: without a wall a single ball is just
  // pushed ahead; against a wall it has to climb onto the 15 deg fingers.
  TrialConfig c;
  c.balls = 1;
  c.ball_mass = 0.06;
  int free_rs = 0, wall_rs = 0;
  for (std::uint64_t s = 0; s < 3; ++s) {
    c.layout = Layout::Free;
    free_rs += runTrial(c, s).roll_success;
    c.layout = Layout::Wall;
    wall_rs += runTrial(c, s).roll_success;
  }
  CHECK(free_rs == 0);
  CHECK(wall_rs == 3);
}

TEST_CASE("H2 with cylinders: clumps in the pile, counted per item", "[granular][clump]") {
  Study s = makeStudy("h2_cylinders");
  REQUIRE(s.conditions.size() == 2);
  CHECK(s.conditions[0].config.object == "cylinder");
  CHECK(s.conditions[1].config.object_centred);
  TrialConfig c = s.conditions[0].config;
  c.balls = 4;  // a small pile: the counting, not the rate
  c.keep_positions = true;
  const TrialResult a = runTrial(c, 3), b = runTrial(c, 3);
  CHECK(a.before.size() == 4);  // one centre per cylinder, not per member sphere
  CHECK(a.after.size() == 4);
  CHECK(a.grasped <= 4);
  CHECK(a.on_hand <= 4);
  CHECK(a.peak_force == b.peak_force);           // deterministic with clumps too
  CHECK(a.dt == Approx(5.78e-5).epsilon(0.01));  // the cylinder's members set the time step
  // the settled pile rests on the table: every centre at most one bounding radius up
  for (const Vec3& x : a.before) CHECK(x.z() < 0.0321 + 0.03);
  StudyOutput out;
  out.results = {{a}, {b}};
  out.trials = 1;
  const auto doc = studyReport(s, out);
  CHECK(doc["conditions"][0]["object"] == "cylinder");
  CHECK(doc["conditions"][0]["item_mass_kg"] == Approx(0.045));
  CHECK(doc["fisher"][0]["object"] == "cylinder");
}

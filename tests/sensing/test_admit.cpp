// Initial-belief admission: a sensor body sunk into an obstacle is rejected (it could never leave
// that contact conformantly: gripper_maze seed 2 never grew past the root), touching is kept.
#include <catch2/catch.hpp>

#include "../policy/table_scene.hpp"
#include "ece/belief/belief.hpp"
#include "ece/sensing/contact_detector.hpp"

using ece::robot::PlanarGripper;

namespace {
// The tips' lowest point is 0.7568 below the palm centre; the table top is at y = −2.5.
constexpr double kTouchY = -2.5 + 0.7568;
}  // namespace

TEST_CASE("admit: free and touching particles are admitted, penetrating ones are not") {
  PlanarGripper robot;
  const auto scene = ece::test::tableScene();
  ece::sensing::ContactDetector<PlanarGripper> det(robot, scene, 1e-3);
  ece::belief::Particle<PlanarGripper> p;

  p.q = Eigen::Vector2d(0.0, kTouchY + 0.5);
  CHECK(det.admit(p));
  CHECK(p.contacts.empty());

  p.q = Eigen::Vector2d(0.0, kTouchY + 0.0005);  // within the 1e-3 margin, not overlapping
  CHECK(det.admit(p));
  CHECK_FALSE(p.contacts.empty());
  CHECK_FALSE(det.penetrates(p.q));

  p.q = Eigen::Vector2d(0.0, kTouchY - 0.02);  // tips 2 cm into the table: classify says Contact
  ece::belief::ContactList l;
  CHECK(det.classify(p.q, l) == ece::sensing::ContactStatus::Contact);
  CHECK(det.penetrates(p.q));
  CHECK_FALSE(det.admit(p));
  CHECK_FALSE(p.valid);
}

TEST_CASE("initial belief near an obstacle holds no penetrating particle") {
  PlanarGripper robot;
  const auto scene = ece::test::tableScene();
  ece::sensing::ContactDetector<PlanarGripper> det(robot, scene, 1e-3);
  ece::belief::Rng rng(2);
  // Half of N(q0, 0.05) would sink the tips into the table.
  auto b = ece::belief::sampleInitialBelief(robot, Eigen::Vector2d(0.0, kTouchY),
                                            Eigen::Vector2d(0.05, 0.05), 20, rng,
                                            [&](auto& q) { return det.admit(q); });
  REQUIRE(b);
  for (const auto& q : b->particles) {
    CHECK(q.q.y() >= kTouchY - 1e-3);
    CHECK_FALSE(det.penetrates(q.q));
  }
}

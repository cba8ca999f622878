// The Panda of data/robots/panda.urdf: its primitive collision model and the peg tool, and the
// bundled problem data/problems/panda_peg.json: start free, goal reached only with the peg tip
// in contact (docs/robots.md, "A second arm").
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <variant>

#include "ece/io/problem_io.hpp"
#include "ece/io/urdf_robot.hpp"
#include "ece/sensing/contact_detector.hpp"

using namespace ece;

namespace {

const std::string kData = ECE_DATA_DIR;

io::UrdfChain loadPanda() {
  io::UrdfRobotSpec s;
  s.file = kData + "/robots/panda.urdf";
  s.tool = "panda_link8";
  s.sensors = {"peg_tip"};
  return io::loadUrdfChain(s);
}

}  // namespace

TEST_CASE("the Panda URDF loads its cylinders and spheres, only the peg tip senses") {
  const io::UrdfChain panda = loadPanda();
  REQUIRE(panda.bodies().size() == 12);
  int cylinders = 0, spheres = 0;
  std::set<std::string> names;
  for (const auto& b : panda.bodies()) {
    names.insert(b.name);
    cylinders += std::holds_alternative<geometry::Cylinder>(b.shape) ? 1 : 0;
    spheres += std::holds_alternative<geometry::Sphere>(b.shape) ? 1 : 0;
    CHECK(b.is_sensor == (b.name == "peg_tip"));
  }
  CHECK(cylinders == 9);
  CHECK(spheres == 3);
  for (const char* n : {"base", "shoulder", "upper_arm", "elbow", "forearm", "wrist", "flange",
                        "peg_shaft", "peg_tip"})
    CHECK(names.count(n) == 1);
  // The tip sphere (r 0.015) is centred on the TCP of panda_peg.json, 0.14 below the flange.
  const auto& tip = panda.bodies().back();
  REQUIRE(tip.name == "peg_tip");
  CHECK(std::get<geometry::Sphere>(tip.shape).radius == 0.015);
  std::vector<geometry::Pose> poses(panda.bodies().size());
  const io::UrdfChain::Configuration q0 = io::UrdfChain::Configuration::Zero();
  panda.bodyPoses(q0, poses);
  CHECK((poses.back().translation() - geometry::Vec3(0.088, 0, 0.926 - 0.14)).norm() < 1e-12);
}

TEST_CASE("panda_peg: the start is free, the goal touches with the peg tip only") {
  const scene::Problem p = io::loadProblem(kData + "/problems/panda_peg.json");
  REQUIRE(p.robot.type == "urdf");
  REQUIRE(p.robot.chain);
  const io::UrdfChain& panda = *p.robot.chain;
  sensing::ContactDetector<io::UrdfChain> det(panda, p.scene, 1e-3);
  const io::UrdfChain::Configuration start = p.start.mean;
  const io::UrdfChain::Configuration goal = p.goal.configuration;
  // Within the limits, no self-collision and no body within the margin of the table.
  CHECK(det.feasible(start));
  CHECK_FALSE(det.touches(start));
  // The goal: feasible, in contact, and every contact is the tip's (2 mm past the slot floor and
  // its far wall, at the tool point the problem names).
  CHECK(det.feasible(goal));
  belief::ContactList contacts;
  REQUIRE(det.classify(goal, contacts) != sensing::ContactStatus::Free);
  REQUIRE(!contacts.empty());
  for (const auto& c : contacts) CHECK(det.isSensor(c.body));
  CHECK((panda.toolPose(goal).translation() - geometry::Vec3(0.537, 0, 0.123)).norm() < 1e-4);
}

// The bundled scenes and problems: they load, their auto surfaces are as documented, the
// planar tasks are feasible, the relevant-volume numbers of docs/problem-format.md hold, and
// the wall's window is open.
#include <catch2/catch.hpp>
#include <iostream>

#include "ece/io/problem_io.hpp"
#include "relevance.hpp"

using namespace ece;

namespace {
std::string data(const std::string& rel) {
  return std::string(ECE_DATA_DIR) + "/" + rel;
}
}  // namespace

TEST_CASE("every bundled problem loads", "[data]") {
  for (const char* name : {"gripper_pomdp", "gripper_maze", "gripper_large_maze", "wam_wall"}) {
    INFO(name);
    const scene::Problem p = io::loadProblem(data(std::string("problems/") + name + ".json"));
    REQUIRE(p.name == name);
    REQUIRE(p.scene.name() == name);
    const int dof = io::robotDof(p.robot.type);
    REQUIRE(p.start.mean.size() == dof);
    REQUIRE(p.goal.configuration.size() == dof);
    REQUIRE(p.sigma_motion.size() == dof);
    REQUIRE(p.params.particles == 20);
  }
  const scene::Problem wam = io::loadProblem(data("problems/wam_wall.json"));
  REQUIRE(wam.robot.type == "wam");
  REQUIRE(wam.sensor == scene::SensorKind::Force);
  REQUIRE(wam.goal.configuration[1] == Approx(49.0 * std::numbers::pi / 180));
  REQUIRE(wam.start.mean[3] == Approx(130.0 * std::numbers::pi / 180));
  REQUIRE(wam.start.sigma_init.isZero());
  REQUIRE(wam.sigma_motion[6] == 0.0);
  REQUIRE(wam.params.gamma == 0.6);
  const scene::Problem large = io::loadProblem(data("problems/gripper_large_maze.json"));
  REQUIRE(large.robot.lower_limits.size() == 2);
  REQUIRE(large.robot.upper_limits[1] == 6.5);
}

TEST_CASE("auto surface counts of the bundled scenes", "[data][surfaces]") {
  const std::pair<const char*, int> expected[] = {
      {"gripper_pomdp", 7}, {"gripper_maze", 19}, {"gripper_large_maze", 51}, {"wam_wall", 28}};
  for (const auto& [name, count] : expected) {
    const scene::Scene s = io::loadScene(data(std::string("scenes/") + name + ".json"));
    std::cout << name << ": " << s.obstacles().size() << " obstacles, " << s.surfaces().size()
              << " surfaces\n";
    CHECK(static_cast<int>(s.surfaces().size()) == count);
    for (const auto& f : s.surfaces()) {
      REQUIRE(f.polygon.size() == 4);
      REQUIRE(f.normal.norm() == Approx(1.0));
    }
  }
  // The block rests on the south wall: its bottom face is covered, the three others remain.
  const scene::Scene pomdp = io::loadScene(data("scenes/gripper_pomdp.json"));
  int block_faces = 0;
  for (const auto& f : pomdp.surfaces()) block_faces += f.name.rfind("block/", 0) == 0;
  REQUIRE(block_faces == 3);
}

TEST_CASE("relevant volume and surfaces of the gripper problems", "[data][relevance]") {
  struct Row {
    const char* name;
    double lo, hi;  // expected less-relevant percentage range
    int surfaces;
  };
  for (const Row row : {Row{"gripper_pomdp", 0.0, 1.0, 7}, Row{"gripper_maze", 5.0, 12.0, 19},
                        Row{"gripper_large_maze", 78.0, 84.0, 51}}) {
    const scene::Problem p = io::loadProblem(data(std::string("problems/") + row.name + ".json"));
    robot::PlanarGripper g =
        p.robot.lower_limits.size()
            ? robot::PlanarGripper(p.robot.base_offset, p.robot.lower_limits, p.robot.upper_limits)
            : robot::PlanarGripper(p.robot.base_offset);
    const auto r =
        test::measureRelevance(p.scene, g, p.start.mean, p.goal.configuration, 0.01, 2.0);
    std::cout << row.name << ": start free " << r.start_free << ", goal free " << r.goal_free
              << ", path " << r.path_length << " m, swept workspace " << r.free_area
              << " m2, less relevant " << 100 * r.less_relevant_fraction << " %, C-space "
              << r.cspace_free_area << " m2 ("
              << 100 * (1 - r.cspace_relevant_area / r.cspace_free_area)
              << " % less relevant), surfaces " << r.less_relevant_surfaces << "/" << r.surfaces
              << " less relevant\n";
    REQUIRE(r.start_free);
    REQUIRE(r.goal_free);
    REQUIRE(std::isfinite(r.path_length));
    CHECK(100 * r.less_relevant_fraction >= row.lo);
    CHECK(100 * r.less_relevant_fraction <= row.hi);
    CHECK(r.surfaces == row.surfaces);
  }
}

TEST_CASE("the simulated wall has an open 0.2 x 0.2 window over a 0.05 deep recess",
          "[data][wam]") {
  const scene::Scene s = io::loadScene(data("scenes/wam_wall.json"));
  using geometry::Vec3;
  // Centre of the window: 0.1 to the window's sides, 0.025 to the recess floor (x 0.875).
  REQUIRE(s.clearance(Vec3(0.85, 0, 0.4)) == Approx(0.025));
  REQUIRE(s.clearance(Vec3(0.80, 0, 0.4)) == Approx(0.075));
  REQUIRE(s.clearance(Vec3(0.876, 0, 0.4)) < 0);       // the floor is the back block
  REQUIRE(s.clearance(Vec3(0.85, 0.099, 0.301)) > 0);  // window corners open
  REQUIRE(s.clearance(Vec3(0.85, -0.099, 0.499)) > 0);
  REQUIRE(s.clearance(Vec3(0.85, 0.101, 0.4)) < 0);  // panel pieces around it
  REQUIRE(s.clearance(Vec3(0.85, 0.0, 0.51)) < 0);
  REQUIRE(s.clearance(Vec3(0.85, 0.0, 0.29)) < 0);
  // The ball tool (r 0.025) fits: the TCP of the goal (0.877, 0, 0.451) is 2 mm past the floor.
  REQUIRE(s.clearance(Vec3(0.877, 0, 0.451)) == Approx(-0.002));
  int floor = -1;
  for (int i = 0; i < static_cast<int>(s.surfaces().size()); ++i)
    if (s.surfaces()[i].name == "back_block/-x") floor = i;
  REQUIRE(floor >= 0);
}

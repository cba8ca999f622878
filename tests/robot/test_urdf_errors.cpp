// Bad URDF input: every refusal names the file and the element (or the problem's JSON
// pointer for the robot object's own lists), and none crashes.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <variant>

#include "ece/io/load_error.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/urdf_robot.hpp"

using namespace ece;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

fs::path dir() {
  const fs::path d = fs::temp_directory_path() / "ece_test_urdf_errors";
  fs::create_directories(d);
  return d;
}

/// A chain of `n` revolute joints link0 → link<n>, with `extra` inside <robot>.
std::string chain(int n, const std::string& extra = "", const std::string& type = "revolute") {
  std::string s = "<robot name=\"arm\">\n<link name=\"link0\"/>\n";
  for (int i = 1; i <= n; ++i) {
    s += "<link name=\"link" + std::to_string(i) + "\"/>\n";
    s += "<joint name=\"j" + std::to_string(i) + "\" type=\"" + (i == 3 ? type : "revolute") +
         "\"><parent link=\"link" + std::to_string(i - 1) + "\"/><child link=\"link" +
         std::to_string(i) +
         "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  return s + extra + "</robot>\n";
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

io::UrdfRobotSpec spec(const std::string& file, const std::string& tool = "link7") {
  io::UrdfRobotSpec s;
  s.file = file;
  s.tool = tool;
  return s;
}

std::string errorOf(const io::UrdfRobotSpec& s) {
  try {
    (void)io::loadUrdfChain(s);
  } catch (const io::LoadError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a 7-joint URDF chain loads and its fixed side links fold into their link") {
  const std::string f =
      write("ok.urdf", chain(7,
                             "<link name=\"cam\"><collision><geometry><box size=\"0.1 0.2 0.3\"/>"
                             "</geometry></collision></link><joint name=\"cam_j\" type=\"fixed\">"
                             "<parent link=\"link4\"/><child link=\"cam\"/></joint>"));
  const io::UrdfChain c = io::loadUrdfChain(spec(f));
  REQUIRE(c.bodies().size() == 1);
  CHECK(c.bodies()[0].name == "cam");
  CHECK(c.bodies()[0].link == 4);
  CHECK(c.upperLimits()[0] == 1.0);
}

TEST_CASE("URDF errors name the file and the element") {
  const std::string f7 = write("ok7.urdf", chain(7));
  CHECK_THAT(errorOf(spec((dir() / "missing.urdf").string())),
             Contains("missing.urdf: cannot open file"));
  CHECK_THAT(errorOf(spec(write("bad.urdf", "<robot name=\"x\"><link name="))),
             Contains("bad.urdf: not a valid URDF"));
  CHECK_THAT(errorOf(spec(f7, "hand")), Contains("/robot/tool: no link \"hand\""));
  auto s = spec(f7);
  s.root = "base";
  CHECK_THAT(errorOf(s), Contains("/robot/root: no link \"base\""));
  s.root = "link3";
  s.tool = "link1";
  CHECK_THAT(errorOf(s), Contains("no path from the root link \"link3\""));
  CHECK_THAT(errorOf(spec(write("six.urdf", chain(6)), "link6")),
             Contains("six.urdf: chain \"link0\" -> \"link6\": has 6 moving joints; only "
                      "7-joint chains are compiled"));
  CHECK_THAT(errorOf(spec(write("float.urdf", chain(7, "", "floating")))),
             Contains("float.urdf: joint \"j3\": joint type \"floating\" is not supported"));
  CHECK_THAT(errorOf(spec(write("planar.urdf", chain(7, "", "planar")))),
             Contains("joint type \"planar\" is not supported"));
  const std::string mesh =
      "<link name=\"m\"><collision><geometry><mesh filename=\"hand.stl\"/></geometry>"
      "</collision></link><joint name=\"mj\" type=\"fixed\"><parent link=\"link7\"/>"
      "<child link=\"m\"/></joint>";
  CHECK_THAT(errorOf(spec(write("mesh.urdf", chain(7, mesh)))),
             Contains("mesh.urdf: link \"m\" <collision> 0: is a mesh (hand.stl)") &&
                 Contains("collision_overrides"));
  const std::string cyl =
      "<link name=\"c\"><collision><geometry><cylinder radius=\"0.1\" length=\"0.2\"/></geometry>"
      "</collision></link><joint name=\"cj\" type=\"fixed\"><parent link=\"link2\"/>"
      "<child link=\"c\"/></joint>";
  const io::UrdfChain with_cyl = io::loadUrdfChain(spec(write("cyl.urdf", chain(7, cyl))));
  REQUIRE(with_cyl.bodies().size() == 1);  // URDF's full length, the shape's half
  const auto* y = std::get_if<ece::geometry::Cylinder>(&with_cyl.bodies()[0].shape);
  REQUIRE(y != nullptr);
  CHECK(y->radius == 0.1);
  CHECK(y->half_length == 0.1);
  const std::string finger =
      "<link name=\"f\"/><joint name=\"fj\" type=\"revolute\"><parent link=\"link7\"/>"
      "<child link=\"f\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" "
      "velocity=\"1\"/></joint>";
  CHECK_THAT(errorOf(spec(write("branch.urdf", chain(7, finger)))),
             Contains("branch.urdf: joint \"fj\": moves and branches off the chain at link "
                      "\"link7\""));
  std::string nan = chain(7);
  nan.replace(nan.find("0 0 0.1"), 7, "0 nan 0.1");
  // urdfdom itself refuses "nan" and "inf"; its reason is carried in the message.
  CHECK_THAT(errorOf(spec(write("nan.urdf", nan))),
             Contains("nan.urdf: not a valid URDF: ") && Contains("[nan]"));
  std::string inf = chain(7);
  inf.replace(inf.find("upper=\"1\""), 9, "upper=\"inf\"");
  CHECK_THAT(errorOf(spec(write("inf.urdf", inf))), Contains("inf.urdf: ") && Contains("inf"));
  s = spec(f7);
  s.sensors = {"ball"};
  s.problem_file = "p.json";
  CHECK_THAT(errorOf(s), Contains("p.json: /robot/sensors/0: no collision body or chain link"));
}

TEST_CASE("a problem's urdf robot: the file resolves against the problem, errors point into it") {
  write("arm.urdf", chain(7,
                          "<link name=\"ball\"><collision><geometry><sphere radius=\"0.02\"/>"
                          "</geometry></collision></link><joint name=\"bj\" type=\"fixed\">"
                          "<parent link=\"link7\"/><child link=\"ball\"/></joint>"));
  const std::string body =
      R"("scene": {"obstacles": [{"name": "b", "type": "box", "center": [2, 0, 0], "size": [0.1, 0.1, 0.1]}]},
      "start": {"mean": [0, 0, 0, 0, 0, 0, 0], "sigma_init": 0},
      "goal": {"configuration": [0.1, 0, 0, 0, 0, 0, 0]}, "sigma_motion": 0.01)";
  const std::string file = (dir() / "p.json").string();
  const auto p = io::parseProblemText(
      R"({"robot": {"type": "urdf", "file": "arm.urdf", "tool": "link7", "sensors": ["ball"]},)" +
          body + "}",
      file);
  REQUIRE(p.robot.chain);
  CHECK(p.robot.chain->bodies()[0].is_sensor);
  try {
    (void)io::parseProblemText(
        R"({"robot": {"type": "urdf", "file": "arm.urdf", "tool": "link7", "sensors": ["x"]},)" +
            body + "}",
        file);
    FAIL("no error");
  } catch (const io::LoadError& e) {
    CHECK_THAT(e.what(), Contains("p.json: /robot/sensors/0"));
  }
  try {
    (void)io::parseProblemText(
        R"({"robot": {"type": "urdf", "file": "arm.urdf", "tool": "link7",
            "collision_overrides": [{"link": "nope", "shapes": []}]},)" +
            body + "}",
        file);
    FAIL("no error");
  } catch (const io::LoadError& e) {
    CHECK_THAT(e.what(), Contains("p.json: /robot/collision_overrides/0/link: no link \"nope\""));
  }
}

TEST_CASE("a problem parsed from memory takes its URDF from the files given, not the disk") {
  const std::string problem =
      R"({"robot": {"type": "urdf", "file": "arm.urdf", "tool": "link7"},
      "scene": {"obstacles": [{"name": "b", "type": "box", "center": [2, 0, 0], "size": [0.1, 0.1, 0.1]}]},
      "start": {"mean": [0, 0, 0, 0, 0, 0, 0], "sigma_init": 0},
      "goal": {"configuration": [0.1, 0, 0, 0, 0, 0, 0]}, "sigma_motion": 0.01})";
  const io::SceneFiles files{{"mem/arm.urdf", chain(7)}};
  const auto p = io::parseProblemText(problem, "mem/p.json", files);
  REQUIRE(p.robot.chain);
  CHECK(p.robot.chain->upperLimits()[6] == 1.0);
  CHECK_THROWS_WITH(io::parseProblemText(problem, "other/p.json", files),
                    Contains("other/p.json: /robot/file: URDF file not found"));
}

TEST_CASE("continuous joints get one turn each way, prismatic joints translate along their axis") {
  const io::UrdfChain c = io::loadUrdfChain(spec(write("cont.urdf", chain(7, "", "continuous"))));
  CHECK(c.lowerLimits()[2] == -2 * std::numbers::pi);
  CHECK(c.upperLimits()[2] == 2 * std::numbers::pi);
  CHECK_FALSE(c.prismatic(2));
  const io::UrdfChain p = io::loadUrdfChain(spec(write("prism.urdf", chain(7, "", "prismatic"))));
  CHECK(p.prismatic(2));
  io::UrdfChain::Configuration q = io::UrdfChain::Configuration::Zero();
  const double z0 = p.toolPose(q).translation().z();
  q[2] = 0.25;  // axis z of a chain that is straight up at q = 0
  CHECK(p.toolPose(q).translation().z() - z0 == Approx(0.25));
}

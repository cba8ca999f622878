// The loaders: a valid file loads with its defaults and units; each kind of bad input is a
// LoadError naming the file, the JSON pointer and the value.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "ece/io/problem_io.hpp"

using namespace ece;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag)
      : path(fs::temp_directory_path() / ("ece_io_test_" + tag)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

json validScene() {
  return json::parse(R"({"name": "s", "planar": true, "obstacles": [
    {"name": "floor", "type": "box", "center": [0, -1, 0.5], "size": [4, 0.1, 1]},
    {"name": "ball", "type": "sphere", "center": [1, 1, 0.5], "radius": 0.2},
    {"name": "rod", "type": "capsule", "center": [-1, 1, 0.5], "radius": 0.1, "length": 0.5, "rpy": [1.5708, 0, 0]},
    {"name": "ground", "type": "halfspace", "normal": [0, 0, 1], "offset": -0.5}]})");
}

json validProblem() {
  return json::parse(R"({"name": "p", "robot": {"type": "planar_gripper"}, "scene": "scene.json",
    "start": {"mean": [0, 0], "sigma_init": 0.1}, "goal": {"configuration": [1, 1], "tolerance": 0.2},
    "sigma_motion": [0.1, 0.2], "planner": {"particles": 10, "step": 0.02}})");
}

/// Loads `problem` (with `scene` as scene.json beside it) and returns the error message.
std::string loadError(const std::string& tag, const json& problem,
                      const json& scene = validScene()) {
  TempDir dir(tag);
  dir.write("scene.json", scene.dump());
  const std::string file = dir.write("problem.json", problem.dump());
  try {
    io::loadProblem(file);
  } catch (const io::LoadError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a valid problem loads with its defaults", "[io]") {
  TempDir dir("valid");
  dir.write("scene.json", validScene().dump());
  const scene::Problem p =
      io::loadProblem(dir.write("problem.json", "// comment\n" + validProblem().dump()));
  REQUIRE(p.name == "p");
  REQUIRE(p.start.sigma_init == Eigen::Vector2d(0.1, 0.1));
  REQUIRE(p.sigma_motion == Eigen::Vector2d(0.1, 0.2));
  REQUIRE(p.goal.tolerance == 0.2);
  REQUIRE(p.params.particles == 10);
  REQUIRE(p.params.step == 0.02);
  REQUIRE(p.params.gamma == scene::PlannerParams{}.gamma);
  REQUIRE(p.sensor == scene::SensorKind::Tactile);
  REQUIRE(p.noise == scene::NoiseKind::Paper);
  REQUIRE_FALSE(p.start.uniform);  // the paper's truncated normal unless a file says otherwise
  REQUIRE(p.scene.obstacles().size() == 4);
  REQUIRE(std::holds_alternative<geometry::Capsule>(p.scene.obstacles()[2].shape));
  REQUIRE(std::get<geometry::Capsule>(p.scene.obstacles()[2].shape).half_length == 0.25);
  REQUIRE(std::get<geometry::Box>(p.scene.obstacles()[0].shape)
              .half_extents.isApprox(geometry::Vec3(2, 0.05, 0.5)));
  // The capsule's axis is rolled onto -y.
  REQUIRE((p.scene.obstacles()[2].pose.linear().col(2) - geometry::Vec3(0, -1, 0)).norm() < 1e-4);
  // planar auto surfaces: the box's ±y faces facing inward ("floor/+y"), the half-space plane.
  std::vector<std::string> names;
  for (const auto& s : p.scene.surfaces()) names.push_back(s.name);
  REQUIRE(std::find(names.begin(), names.end(), "floor/+y") != names.end());
  REQUIRE(std::find(names.begin(), names.end(), "ground/plane") != names.end());
}

TEST_CASE("start.distribution selects the shape of b_0", "[io]") {
  TempDir dir("distribution");
  dir.write("scene.json", validScene().dump());
  for (const char* d : {"uniform", "normal"}) {
    json j = validProblem();
    j["start"]["distribution"] = d;
    const scene::Problem p = io::loadProblem(dir.write("problem.json", j.dump()));
    CHECK(p.start.uniform == (std::string(d) == "uniform"));
  }
}

TEST_CASE("explicit surfaces, degrees and limits", "[io]") {
  json sc = validScene();
  sc["surfaces"] =
      json::parse(R"([{"obstacle": "floor", "face": "+y"}, {"name": "g", "obstacle": "ground"}])");
  json pr = validProblem();
  pr["robot"] = json::parse(
      R"({"type": "wam", "limits": {"unit": "deg", "lower": [-90,-90,-90,-90,-90,-90,-90], "upper": [90,90,90,90,90,90,90]}})");
  pr["start"] =
      json::parse(R"({"unit": "deg", "mean": [0, 90, 0, 0, 0, 0, 180], "sigma_init": 1})");
  pr["goal"] = json::parse(R"({"configuration": [0, 0, 0, 0, 0, 0, 1]})");
  pr["sigma_motion"] = 0.02;
  TempDir dir("explicit");
  dir.write("scene.json", sc.dump());
  const scene::Problem p = io::loadProblem(dir.write("problem.json", pr.dump()));
  REQUIRE(p.scene.surfaces().size() == 2);
  REQUIRE(p.scene.surfaces()[0].name == "floor/+y");
  REQUIRE(p.scene.surfaces()[0].normal.isApprox(geometry::Vec3::UnitY()));
  REQUIRE(p.scene.surfaces()[1].name == "g");
  REQUIRE(p.start.mean[1] == Approx(std::numbers::pi / 2));
  REQUIRE(p.start.mean[6] == Approx(std::numbers::pi));
  REQUIRE(p.start.sigma_init[0] == Approx(std::numbers::pi / 180));
  REQUIRE(p.goal.configuration[6] == 1.0);  // radians by default
  REQUIRE(p.goal.tolerance == 0.1);         // default ε_goal
  REQUIRE(p.robot.upper_limits[0] == Approx(std::numbers::pi / 2));
  REQUIRE(p.sigma_motion.size() == 7);
}

TEST_CASE("missing and malformed files", "[io][errors]") {
  TempDir dir("files");
  const std::string missing = (dir.path / "nope.json").string();
  REQUIRE_THROWS_WITH(io::loadProblem(missing),
                      Catch::Contains("nope.json") && Catch::Contains("cannot open"));
  const std::string bad =
      dir.write("bad.json", "{\n  \"name\": \"x\",\n  \"robot\": {type: 1}\n}\n");
  REQUIRE_THROWS_WITH(
      io::loadProblem(bad),
      Catch::Contains("bad.json") && Catch::Contains("malformed JSON at line 3, column"));
  const std::string trunc = dir.write("trunc.json", "{\"name\": ");
  REQUIRE_THROWS_WITH(io::loadScene(trunc),
                      Catch::Contains("trunc.json") && Catch::Contains("line 1"));
  REQUIRE_THROWS_AS(io::loadScene(trunc), io::LoadError);
  json pr = validProblem();
  pr["scene"] = "missing_scene.json";
  REQUIRE_THROWS_WITH(io::loadProblem(dir.write("p.json", pr.dump())),
                      Catch::Contains("/scene") && Catch::Contains("missing_scene.json"));
}

TEST_CASE("each bad problem field is a LoadError naming pointer and value", "[io][errors]") {
  struct Case {
    const char* what;
    std::function<void(json&)> edit;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {"missing robot",
       [](json& j) { j.erase("robot"); },
       {"problem.json", "missing required field \"robot\""}},
      {"missing goal configuration",
       [](json& j) { j["goal"].erase("configuration"); },
       {"/goal", "\"configuration\""}},
      {"wrong type",
       [](json& j) { j["planner"]["particles"] = "20"; },
       {"/planner/particles", "\"20\"", "integer"}},
      {"fractional particles",
       [](json& j) { j["planner"]["particles"] = 2.5; },
       {"/planner/particles", "2.5"}},
      {"wrong length",
       [](json& j) {
         j["start"]["mean"] = {0, 0, 0};
       },
       {"problem.json: /start/mean: expected 2 numbers, got 3"}},
      {"nan string", [](json& j) { j["start"]["mean"][0] = "nan"; }, {"/start/mean/0", "\"nan\""}},
      {"mean not array",
       [](json& j) { j["start"]["mean"] = 1.0; },
       {"/start/mean", "array of 2 numbers"}},
      {"negative sigma_init",
       [](json& j) {
         j["start"]["sigma_init"] = {-0.1, 0.2};
       },
       {"/start/sigma_init/0", "-0.1"}},
      {"negative sigma_motion",
       [](json& j) { j["sigma_motion"] = -1; },
       {"/sigma_motion", ">= 0", "-1"}},
      {"negative tolerance",
       [](json& j) { j["goal"]["tolerance"] = -0.1; },
       {"/goal/tolerance", "-0.1"}},
      {"zero particles",
       [](json& j) { j["planner"]["particles"] = 0; },
       {"/planner/particles", "0"}},
      {"negative particles",
       [](json& j) { j["planner"]["particles"] = -3; },
       {"/planner/particles", "-3"}},
      {"zero step", [](json& j) { j["planner"]["step"] = 0; }, {"/planner/step", "> 0"}},
      {"negative step", [](json& j) { j["planner"]["step"] = -0.01; }, {"/planner/step", "-0.01"}},
      {"zero time_limit", [](json& j) { j["planner"]["time_limit"] = 0; }, {"/planner/time_limit"}},
      {"negative time_limit",
       [](json& j) { j["planner"]["time_limit"] = -5; },
       {"/planner/time_limit", "-5"}},
      {"gamma above 1",
       [](json& j) { j["planner"]["gamma"] = 1.5; },
       {"/planner/gamma", "1.5", "[0, 1]"}},
      {"gamma below 0", [](json& j) { j["planner"]["gamma"] = -0.1; }, {"/planner/gamma", "-0.1"}},
      {"negative seed", [](json& j) { j["planner"]["seed"] = -1; }, {"/planner/seed", "-1"}},
      {"unknown robot",
       [](json& j) { j["robot"]["type"] = "ur5"; },
       {"/robot/type", "\"ur5\"", "unknown robot type"}},
      {"unknown sensor", [](json& j) { j["sensor"] = "sonar"; }, {"/sensor", "\"sonar\""}},
      {"unknown noise", [](json& j) { j["noise"] = "pink"; }, {"/noise", "\"pink\""}},
      {"unknown start distribution",
       [](json& j) { j["start"]["distribution"] = "poisson"; },
       {"/start/distribution", "\"poisson\"", "normal"}},
      {"start distribution not a string",
       [](json& j) { j["start"]["distribution"] = 3; },
       {"/start/distribution", "expected a string"}},
      {"typo field",
       [](json& j) { j["planner"]["particels"] = 20; },
       {"/planner/particels", "unknown field"}},
      {"deg on a prismatic robot",
       [](json& j) { j["start"]["unit"] = "deg"; },
       {"/start/unit", "\"deg\""}},
      {"unknown unit", [](json& j) { j["goal"]["unit"] = "grad"; }, {"/goal/unit", "\"grad\""}},
      {"bad base_offset",
       [](json& j) {
         j["robot"]["base_offset"] = {0, 0};
       },
       {"/robot/base_offset", "expected 3 numbers, got 2"}},
      {"empty limits",
       [](json& j) {
         j["robot"]["limits"] = {{"lower", {1, 1}}, {"upper", {0, 2}}};
       },
       {"/robot/limits/upper/0"}},
      {"scene not a string", [](json& j) { j["scene"] = 3; }, {"/scene", "3"}},
  };
  int k = 0;
  for (const auto& c : cases) {
    json p = validProblem();
    c.edit(p);
    const std::string msg = loadError("problem" + std::to_string(k++), p);
    INFO(c.what << ": " << msg);
    for (const auto& e : c.expect) CHECK_THAT(msg, Catch::Contains(e));
  }
}

TEST_CASE("non-finite numbers are rejected", "[io][errors]") {
  TempDir dir("inf");
  dir.write("scene.json", validScene().dump());
  std::string text = validProblem().dump();
  const std::string from = "\"tolerance\":0.2";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "\"tolerance\":1e400");
  const std::string file = dir.write("problem.json", text);
  std::string msg;
  try {
    io::loadProblem(file);
  } catch (const io::LoadError& e) {
    msg = e.what();
  }
  INFO(msg);
  REQUIRE(!msg.empty());
  // nlohmann 3.11 rejects the literal while parsing (out_of_range 406, no position).
  REQUIRE_THAT(msg, Catch::Contains("problem.json") && Catch::Contains("1e400"));
}

TEST_CASE("each bad scene field is a LoadError naming the scene file", "[io][errors]") {
  struct Case {
    const char* what;
    std::function<void(json&)> edit;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {"unknown obstacle type",
       [](json& s) { s["obstacles"][0]["type"] = "cone"; },
       {"scene.json", "/obstacles/0/type", "\"cone\""}},
      {"duplicate names",
       [](json& s) { s["obstacles"][1]["name"] = "floor"; },
       {"scene.json", "/obstacles/1/name", "duplicate", "\"floor\""}},
      {"negative box size",
       [](json& s) { s["obstacles"][0]["size"][1] = -0.1; },
       {"/obstacles/0/size/1", "-0.1"}},
      {"zero box size", [](json& s) { s["obstacles"][0]["size"][2] = 0; }, {"/obstacles/0/size/2"}},
      {"negative radius",
       [](json& s) { s["obstacles"][1]["radius"] = -0.2; },
       {"/obstacles/1/radius", "-0.2"}},
      {"negative capsule length",
       [](json& s) { s["obstacles"][2]["length"] = -1; },
       {"/obstacles/2/length", "-1"}},
      {"missing center",
       [](json& s) { s["obstacles"][0].erase("center"); },
       {"/obstacles/0", "\"center\""}},
      {"short center",
       [](json& s) {
         s["obstacles"][0]["center"] = {1, 2};
       },
       {"/obstacles/0/center", "expected 3 numbers, got 2"}},
      {"zero normal",
       [](json& s) {
         s["obstacles"][3]["normal"] = {0, 0, 0};
       },
       {"/obstacles/3/normal"}},
      {"obstacles not array",
       [](json& s) {
         s["obstacles"] = {{"a", 1}};
       },
       {"/obstacles"}},
      {"unknown surface obstacle",
       [](json& s) {
         s["surfaces"] = {{{"obstacle", "ghost"}, {"face", "+x"}}};
       },
       {"/surfaces/0/obstacle", "\"ghost\""}},
      {"unknown face",
       [](json& s) {
         s["surfaces"] = {{{"obstacle", "floor"}, {"face", "+w"}}};
       },
       {"/surfaces/0/face", "\"+w\""}},
      {"face of a sphere",
       [](json& s) {
         s["surfaces"] = {{{"obstacle", "ball"}, {"face", "+x"}}};
       },
       {"/surfaces/0/obstacle", "sphere"}},
      {"surfaces wrong", [](json& s) { s["surfaces"] = "all"; }, {"/surfaces", "\"all\""}},
      {"typo field",
       [](json& s) { s["obstacles"][1]["radus"] = 1; },
       {"/obstacles/1/radus", "unknown field"}},
  };
  int k = 0;
  for (const auto& c : cases) {
    json s = validScene();
    c.edit(s);
    const std::string msg = loadError("scene" + std::to_string(k++), validProblem(), s);
    INFO(c.what << ": " << msg);
    for (const auto& e : c.expect) CHECK_THAT(msg, Catch::Contains(e));
  }
}

TEST_CASE("LoadError exposes file and pointer", "[io]") {
  const io::LoadError e("a.json", "/x/0", "bad");
  REQUIRE(std::string(e.what()) == "a.json: /x/0: bad");
  REQUIRE(e.file() == "a.json");
  REQUIRE(e.pointer() == "/x/0");
  REQUIRE(std::string(io::LoadError("a.json", "", "gone").what()) == "a.json: gone");
}

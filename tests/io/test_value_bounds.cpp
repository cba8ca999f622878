// Values that pass their type but cannot be meant (io/detail/value_bounds.hpp,
// io/detail/problem_bounds.hpp) are LoadErrors naming the field and the bound; the in-memory
// scene of parseProblemText(text, file, SceneFiles) and parseSceneText behave as the disk does.
#include <catch2/catch.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ece/io/problem_io.hpp"
#include "ece/io/scene_io.hpp"

using namespace ece;
using nlohmann::json;

namespace {

json sceneJson() {
  return json::parse(R"({"planar": true, "obstacles": [
    {"name": "floor", "type": "box", "center": [0, -1, 0.5], "size": [4, 0.1, 1]},
    {"name": "ball", "type": "sphere", "center": [1, 1, 0.5], "radius": 0.2},
    {"name": "rod", "type": "capsule", "center": [-1, 1, 0.5], "radius": 0.1, "length": 0.5},
    {"name": "ground", "type": "halfspace", "normal": [0, 0, 2], "offset": -1}]})");
}

json problemJson() {
  return json::parse(R"({"robot": {"type": "planar_gripper"}, "scene": "scene.json",
    "start": {"mean": [0, 0], "sigma_init": 0.1}, "goal": {"configuration": [1, 1], "tolerance": 0.2},
    "sigma_motion": [0.1, 0.2], "planner": {"particles": 10, "step": 0.02}})");
}

/// The problem parsed in memory as mem/problem.json, its scene mem/scene.json.
scene::Problem parse(const json& p, const json& s = sceneJson()) {
  return io::parseProblemText(p.dump(), "mem/problem.json", {{"mem/scene.json", s.dump()}});
}

std::string error(const json& p, const json& s = sceneJson()) {
  try {
    parse(p, s);
  } catch (const io::LoadError& e) {
    return e.what();
  }
  return "no error";
}

struct Case {
  const char* what;
  std::function<void(json& problem, json& scene)> edit;
  std::vector<std::string> expect;
};

}  // namespace

TEST_CASE("a problem's scene can come from memory, with the disk's checks", "[io]") {
  const scene::Problem p = parse(problemJson());
  CHECK(p.scene.obstacles().size() == 4);
  CHECK(p.scene.name() == "scene");  // the stem of the resolved path, as from a file
  json other = problemJson();
  other["scene"] = "../elsewhere/scene.json";
  CHECK_THAT(error(other), Catch::Contains("mem/problem.json: /scene") &&
                               Catch::Contains("scene file not found (resolved to "
                                               "elsewhere/scene.json)"));
  json bad = sceneJson();
  bad["obstacles"][0]["type"] = "cone";
  CHECK_THAT(error(problemJson(), bad),
             Catch::Contains("mem/scene.json: /obstacles/0/type") && Catch::Contains("\"cone\""));
  io::ReadLimits tiny;
  tiny.max_bytes = 100;
  CHECK_THROWS_WITH(
      io::parseProblemText(problemJson().dump(), "mem/p.json", {}, tiny),
      Catch::Contains("mem/p.json: file of") && Catch::Contains("exceeds the limit of 100 bytes"));
  CHECK_THROWS_WITH(io::parseSceneText(std::string(200, ' '), "mem/s.json", tiny),
                    Catch::Contains("mem/s.json: file of 200 bytes exceeds the limit"));
  CHECK(io::parseSceneText(sceneJson().dump(), "mem/s.json").obstacles().size() == 4);
}

TEST_CASE("absurd values name the field and the bound", "[io][errors]") {
  const std::vector<Case> cases = {
      {"box of 1e300 m",
       [](json&, json& s) { s["obstacles"][0]["size"][0] = 1e300; },
       {"mem/scene.json: /obstacles/0/size/0", "expected at most 1000 m", "1e+300"}},
      {"box of 1e-300 m",
       [](json&, json& s) { s["obstacles"][0]["size"][1] = 1e-300; },
       {"/obstacles/0/size/1", "expected a size >= 1e-06 m"}},
      {"centre at 1e300",
       [](json&, json& s) { s["obstacles"][1]["center"][2] = -1e300; },
       {"/obstacles/1/center/2", "expected at most 1000 m"}},
      {"huge radius",
       [](json&, json& s) { s["obstacles"][1]["radius"] = 5e3; },
       {"/obstacles/1/radius", "1000 m"}},
      {"huge capsule", [](json&, json& s) { s["obstacles"][2]["length"] = 1e9; }, {"/length"}},
      {"plane 1e300 away (offset over |normal|)",
       [](json&, json& s) { s["obstacles"][3]["offset"] = 2001; },
       {"/obstacles/3/offset", "1000 m", "2001"}},
      {"base offset",
       [](json& p, json&) {
         p["robot"]["base_offset"] = {0, 1e300, 0};
       },
       {"mem/problem.json: /robot/base_offset/1", "1000 m"}},
      {"prismatic limit",
       [](json& p, json&) {
         p["robot"]["limits"] = {{"lower", {-1e6, -2}}, {"upper", {2, 2}}};
       },
       {"/robot/limits/lower/0", "1000 m"}},
      {"start far outside the limits",
       [](json& p, json&) {
         p["start"]["mean"] = {0, 1e300};
       },
       {"/start/mean/1", "within the limits widened by their range, [-7.5, 7.5] m"}},
      {"goal far outside the limits",
       [](json& p, json&) {
         p["goal"]["configuration"] = {-8, 0};
       },
       {"/goal/configuration/0", "[-7.5, 7.5]"}},
      {"σ_init of many ranges",
       [](json& p, json&) { p["start"]["sigma_init"] = 1e3; },
       {"/start/sigma_init", "expected σ_init <= the joint range 5 m", "1000"}},
      {"σ_init of one joint",
       [](json& p, json&) {
         p["start"]["sigma_init"] = {0.1, 6};
       },
       {"/start/sigma_init/1", "joint range 5 m"}},
      {"σ_motion",
       [](json& p, json&) {
         p["sigma_motion"] = {0.1, 2};
       },
       {"/sigma_motion/1", "expected σ_motion <= 1"}},
      {"tolerance larger than the space",
       [](json& p, json&) { p["goal"]["tolerance"] = 100; },
       {"/goal/tolerance", "expected a tolerance <", "makes every tool position a goal"}},
      {"step of 1e-300",
       [](json& p, json&) { p["planner"]["step"] = 1e-300; },
       {"/planner/step", "expected a step >= 5e-05 m", "1e-300"}},
      {"step of 1e300",
       [](json& p, json&) { p["planner"]["step"] = 1e300; },
       {"/planner/step", "expected a step <= the smallest joint range 5 m"}},
      {"guarded move longer than the joint box",
       [](json& p, json&) { p["planner"]["guarded_max_length"] = 1e300; },
       {"/planner/guarded_max_length", "diagonal of the joint box, 7.07107 m"}},
      {"absurd particle count",
       [](json& p, json&) { p["planner"]["particles"] = 1000000; },
       {"/planner/particles", "expected at most 10000", "1000000"}},
      {"absurd branching limit",
       [](json& p, json&) { p["planner"]["branching_limit"] = 100000; },
       {"/planner/branching_limit", "at most 10000"}},
      {"time limit of 1e300 s",
       [](json& p, json&) { p["planner"]["time_limit"] = 1e300; },
       {"/planner/time_limit", "expected at most 1e+07 s"}},
      {"revolute limit beyond a turn",
       [](json& p, json&) {
         p["robot"] = json::parse(R"({"type": "wam", "limits": {"lower": [-7, -1, -1, -1, -1,
           -1, -1], "upper": [1, 1, 1, 1, 1, 1, 1]}})");
         p["start"]["mean"] = json::array({0, 0, 0, 0, 0, 0, 0});
         p["goal"]["configuration"] = json::array({0, 0, 0, 0, 0, 0, 0});
         p["sigma_motion"] = 0.02;
       },
       {"/robot/limits/lower/0", "within ±2π rad"}},
  };
  for (const auto& c : cases) {
    json p = problemJson(), s = sceneJson();
    c.edit(p, s);
    const std::string msg = error(p, s);
    INFO(c.what << ": " << msg);
    for (const auto& e : c.expect) CHECK_THAT(msg, Catch::Contains(e));
  }
}

TEST_CASE("values at the bounds still load", "[io]") {
  json p = problemJson(), s = sceneJson();
  s["planar"] = false;  // a 20×20 grid per face, not a sample every 5 mm along 1 km
  s["obstacles"][0]["size"] = {1000, 1e-6, 1};
  s["obstacles"][0]["center"] = {0, -1000, 0.5};
  p["start"]["sigma_init"] = 5;  // the joint range of the default ±2.5 m
  p["sigma_motion"] = 1;
  p["goal"]["configuration"] = {7.5, -7.5};
  p["planner"]["step"] = 5e-5;
  p["planner"]["particles"] = 10000;
  p["planner"]["time_limit"] = 1e7;
  p["planner"]["guarded_max_length"] = 7;
  const scene::Problem q = parse(p, s);
  CHECK(q.params.particles == 10000);
  CHECK(q.start.sigma_init[1] == 5);
  p["planner"]["step"] = 5;  // the smallest joint range
  CHECK(parse(p, s).params.step == 5);
}

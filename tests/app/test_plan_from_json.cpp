// Plan and policy JSON of the wrong shape is a std::invalid_argument naming its path, never a
// nlohmann::json exception or a double cast to int (found by tests/fuzz: fuzz_plan's first
// crash was a plan that is a bare number, `9`, reaching plan.value("steps", ...)).
#include <catch2/catch.hpp>
#include <functional>
#include <string>
#include <vector>

#include "ece/app/plan_from_json.hpp"
#include "ece/app/problem_setup.hpp"
#include "ece/io/problem_io.hpp"

namespace ea = ece::app;
using Json = ece::planning::Json;
using T = ea::ProblemTraits<ece::robot::PlanarGripper>;

namespace {

const ece::scene::Problem& problem() {
  static const auto p =
      ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
  return p;
}

/// What linearPlanFromJson (steps) or policyGraphFromJson (policy) throws, or "no error".
std::string error(const Json& j, bool policy) {
  const ece::robot::PlanarGripper robot;
  const auto sensor = ea::makeSensor(problem().sensor);
  try {
    if (policy)
      (void)ea::policyGraphFromJson<T>(sensor, j);
    else
      (void)ea::linearPlanFromJson(robot, problem().scene, sensor, j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

Json slidePlan() {
  return Json::parse(R"({"steps": [{"action": "slide", "from": [0, -0.4], "target": [1, -0.4],
    "slide": {"body": 3, "obstacle": 0, "surface": 0, "plane_normal": [0, 1, 0],
              "plane_point": [0, 0, 0], "contact_local": [0, 0, 0]},
    "expected_observation": {"sensor": "tactile", "bodies": [3]}}]})");
}

Json policyGraph() {
  return Json::parse(R"({"root": 1, "nodes": [{"kind": "goal"}, {"kind": "connected",
    "action": {"action": "connect", "from": [0, -0.4], "target": [0.08, -1.65]},
    "outcomes": [{"target": 0, "probability": 1, "observation": {"sensor": "tactile", "bodies": []}}]}]})");
}

struct Case {
  const char* what;
  bool policy;
  std::function<void(Json&)> edit;
  std::string expect;
};

}  // namespace

TEST_CASE("plans and policies of the wrong shape name the field", "[app][errors]") {
  REQUIRE(error(slidePlan(), false) == "no error");
  REQUIRE(error(policyGraph(), true) == "no error");
  const std::vector<Case> cases = {
      {"a plan that is a number", false, [](Json& j) { j = 9; }, "plan: expected a JSON object"},
      {"slide not an object", false, [](Json& j) { j["steps"][0]["slide"] = 3; },
       "plan/steps/0/slide: expected an object"},
      {"slide body a string", false, [](Json& j) { j["steps"][0]["slide"]["body"] = "3"; },
       "plan/steps/0/slide/body: expected an integer, got \"3\""},
      {"slide body 1e300", false, [](Json& j) { j["steps"][0]["slide"]["body"] = 1e300; },
       "plan/steps/0/slide/body: expected an integer"},
      {"slide surface beyond int", false,
       [](Json& j) { j["steps"][0]["slide"]["surface"] = std::int64_t{1} << 40; },
       "plan/steps/0/slide/surface: expected an integer, got 1099511627776"},
      {"node not an object", true, [](Json& j) { j["nodes"][1] = 1; },
       "plan/policy/nodes/1: expected an object"},
      {"kind not a string", true, [](Json& j) { j["nodes"][0]["kind"] = 0; },
       "plan/policy/nodes/0/kind: expected goal, open or connected"},
      {"outcomes an object", true, [](Json& j) { j["nodes"][1]["outcomes"] = Json::object(); },
       "plan/policy/nodes/1/outcomes: expected an array"},
      {"outcome not an object", true, [](Json& j) { j["nodes"][1]["outcomes"][0] = "x"; },
       "plan/policy/nodes/1/outcomes/0: expected an object"},
      {"target a string", true, [](Json& j) { j["nodes"][1]["outcomes"][0]["target"] = "0"; },
       "plan/policy/nodes/1/outcomes/0/target: expected an integer"},
      {"probability a string", true,
       [](Json& j) { j["nodes"][1]["outcomes"][0]["probability"] = "1"; },
       "plan/policy/nodes/1/outcomes/0/probability: expected a number"},
      {"root a string", true, [](Json& j) { j["root"] = "1"; },
       "plan/policy/root: expected an integer"},
  };
  for (const auto& c : cases) {
    Json j = c.policy ? policyGraph() : slidePlan();
    c.edit(j);
    const std::string msg = error(j, c.policy);
    INFO(c.what << ": " << msg);
    CHECK_THAT(msg, Catch::Contains(c.expect));
  }
}

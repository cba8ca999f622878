// Π on the bundled problems (docs/sequencing.md): what it is on wam_wall, that it is the same
// every time, and that the mazes have none.
#include <catch2/catch.hpp>

#include <string>

#include "ece/app/sequence_problem.hpp"
#include "ece/io/problem_io.hpp"

namespace {
ece::scene::Problem bundled(const std::string& name) {
  return ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
}
}  // namespace

TEST_CASE("wam_wall: guarded move onto the recess floor, slide to the goal", "[sequencing][data]") {
  const auto p = bundled("wam_wall");
  const auto r = ece::app::sequenceProblem(p, {});
  REQUIRE(r.pi.found);
  REQUIRE(r.labels.size() == 3);
  CHECK(r.labels[1] == "face back_block/-x #12 by ball_sensor");
  CHECK(r.policies == std::vector<std::string>{"guarded_move", "slide"});
  const auto& steps = r.plan_json["steps"];
  REQUIRE(steps.size() == 3);
  CHECK(steps[0]["action"] == "connect");
  CHECK(steps[1]["action"] == "guarded_move");
  CHECK(steps[1]["ends_with"] == "contact");
  CHECK(steps[2]["action"] == "slide");
  CHECK(r.plan_json["status"] == "EXACT_SOLUTION");
  // The recess floor's contact normal is observed after the guarded move (force sensor).
  CHECK(steps[1]["expected_observation"]["contacts"].size() == 1);
}

TEST_CASE("the same problem gives the same plan bytes", "[sequencing][data]") {
  for (const char* name : {"gripper_pomdp", "gripper_maze", "wam_wall"}) {
    INFO(name);
    const auto p = bundled(name);
    const auto a = ece::app::sequenceProblem(p, {}), b = ece::app::sequenceProblem(p, {});
    CHECK(a.plan_json.dump() == b.plan_json.dump());
    CHECK(a.graph_json.dump() == b.graph_json.dump());  // the free-space edges included
  }
}

TEST_CASE("wam_wall: free-space edges join faces, Π still lands on the recess floor directly",
          "[sequencing][data]") {
  const auto r = ece::app::sequenceProblem(bundled("wam_wall"), {});
  int transfers = 0;
  for (const auto& e : r.graph.edges) transfers += e.leavesManifold() ? 1 : 0;
  CHECK(transfers > 0);
  // Every edge of Π is a guarded move from the start or a slide: no transfer is cheaper.
  for (int e : r.pi.edges) CHECK_FALSE(r.graph.edges[static_cast<std::size_t>(e)].leavesManifold());
}

TEST_CASE("gripper_maze: no sequence even with free-space edges between manifolds",
          "[sequencing][data]") {
  // One node per (region, sensor), placed nearest the goal: no node of the top corridor sees
  // one of the middle corridor along a straight joint line (docs/sequencing.md).
  const auto r = ece::app::sequenceProblem(bundled("gripper_maze"), {});
  CHECK_FALSE(r.pi.found);
  CHECK(r.plan_json["status"] == "TIMEOUT");
  CHECK(r.plan_json["steps"].empty());
}

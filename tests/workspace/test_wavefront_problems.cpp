// The wavefront on the shipped benchmark problems: solved, S connected, radii = clearance.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "problem_wavefront.hpp"

using ece::geometry::Vec3;

TEST_CASE("wavefront solves the benchmark problems", "[workspace][data]") {
  for (const char* name : {"gripper_maze", "gripper_large_maze", "gripper_pomdp", "wam_wall"}) {
    const std::string path = std::string(ECE_DATA_DIR) + "/problems/" + name + ".json";
    if (!std::filesystem::exists(path)) {
      WARN("missing " << path);
      continue;
    }
    INFO(name);
    const auto pw = ece::test::wavefrontFor(path);
    const auto& w = pw.result;
    REQUIRE(w.status == ece::workspace::WavefrontStatus::Solved);
    const auto& S = w.sequence;
    REQUIRE(S.size() >= 2);
    CHECK(S.front().center == pw.start);
    CHECK((S[S.size() - 2].center - w.goal).norm() <=
          S[S.size() - 2].radius + pw.params.goal_tolerance);
    for (std::size_t i = 0; i + 1 < S.size(); ++i)
      CHECK((S[i + 1].center - S[i].center).norm() <=
            S[i].radius + S[i + 1].radius + pw.params.goal_tolerance);
    for (const auto& s : w.tree) {
      CHECK(s.radius > 0);
      CHECK(s.radius <= pw.problem.scene.clearance(s.center) + 1e-12);
      if (w.planar) CHECK(s.center.z() == pw.start.z());
    }
    // The maze passages are walled: at least one EC along the way, each within reach.
    std::size_t ecs = 0;
    for (const auto& s : S)
      for (const auto& n : s.surfaces) {
        ++ecs;
        CHECK(n.distance <= s.radius + pw.params.epsilon_ec + 1e-12);
        if (w.planar) CHECK(std::abs(n.normal.z()) < 0.5);
      }
    CHECK(ecs > 0);
  }
}

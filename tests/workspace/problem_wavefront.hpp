// The wavefront set-up shared by test_workspace_problems and ece_wavefront_svg: tool points of a
// problem's start and goal, the workspace box, and parameters per robot type.
#pragma once

#include <string>

#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/workspace/sphere_wavefront.hpp"

namespace ece::test {

struct ProblemWavefront {
  scene::Problem problem;
  geometry::Vec3 start, goal;
  workspace::WavefrontParams params;
  workspace::WavefrontResult result;
};

inline ProblemWavefront wavefrontFor(const std::string& path) {
  ProblemWavefront pw{io::loadProblem(path), {}, {}, {}, {}};
  const auto& pr = pw.problem;
  auto& wp = pw.params;
  wp.seed = pr.params.seed;
  wp.goal_tolerance = pr.goal.tolerance;
  wp.priority = workspace::WavefrontPriority::GreedyDistance;
  wp.samples = 100;
  io::visitRobot(pr.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    pw.start = robot.toolPose(io::toConfiguration<R>(pr.start.mean, "/start/mean")).translation();
    pw.goal = robot.toolPose(io::toConfiguration<R>(pr.goal.configuration, "/goal/configuration"))
                  .translation();
    geometry::Aabb box = pr.scene.bounds();
    if constexpr (R::kDof == 2) {
      // The tool's reach is the joint box (q is the palm centre); discs in the plane z = 0.5.
      wp.planar = true;
      wp.min_radius = 0.05;
      box.min.head<2>() = robot.lowerLimits();
      box.max.head<2>() = robot.upperLimits();
    } else {
      // Open scene: the wall plus the arm's side of it.
      wp.min_radius = 0.01;
      box.extend(pw.start);
      box.extend(pw.goal);
      box.min.array() -= 0.3;
      box.max.array() += 0.3;
    }
    wp.box = box;
  });
  pw.result = workspace::computeWavefront(pr.scene, pw.start, pw.goal, wp);
  return pw;
}

}  // namespace ece::test

// The wavefront set-up shared by test_workspace_problems and ece_wavefront_svg: tool points of a
// problem's start and goal, the workspace box, and parameters per robot type.
#pragma once

#include <string>

#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/workspace/robot_wavefront.hpp"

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
  io::visitRobot(pr.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    pw.start = robot.toolPose(io::toConfiguration<R>(pr.start.mean, "/start/mean")).translation();
    pw.goal = robot.toolPose(io::toConfiguration<R>(pr.goal.configuration, "/goal/configuration"))
                  .translation();
    pw.params = workspace::wavefrontParamsFor(robot, pr.scene, pw.start, pw.goal, pr.goal.tolerance,
                                              pr.params.seed);
  });
  pw.result = workspace::computeWavefront(pr.scene, pw.start, pw.goal, pw.params);
  return pw;
}

}  // namespace ece::test

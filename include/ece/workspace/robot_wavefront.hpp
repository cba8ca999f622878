// ece/workspace/robot_wavefront.hpp — the wavefront set-up for a robot and scene: the tool points
// of start and goal, the workspace box and the per-robot parameters (shared by CET/CEET, the
// wavefront tests and ece_wavefront_svg).
//
// Usage:
//   auto wp = ece::workspace::wavefrontParamsFor(robot, scene, start_tool, goal_tool,
//                                                /*goal_tolerance=*/0.1, /*seed=*/1);
//   auto w = ece::workspace::computeWavefront(scene, start_tool, goal_tool, wp);
//
// A planar robot's (R::kPlanar, the 2-DOF gripper) tool reach is its joint box (q is the palm
// centre), so the spheres are discs in the tool plane clipped to the joint limits. Other robots
// work in an open scene: the box is the scene bounds grown to hold start and goal, plus 0.3 on
// every side.
#pragma once

#include <cstdint>

#include "ece/robot/robot.hpp"
#include "ece/scene/scene.hpp"
#include "ece/workspace/sphere_wavefront.hpp"

namespace ece::workspace {

template <robot::Robot R>
WavefrontParams wavefrontParamsFor(const R& robot, const scene::Scene& scene, const Vec3& start,
                                   const Vec3& goal, double goal_tolerance, std::uint64_t seed) {
  WavefrontParams wp;
  wp.seed = seed;
  wp.goal_tolerance = goal_tolerance;
  wp.priority = WavefrontPriority::GreedyDistance;
  wp.samples = 100;
  geometry::Aabb box = scene.bounds();
  if constexpr (R::kPlanar) {
    wp.planar = true;
    wp.min_radius = 0.05;
    box.min.template head<2>() = robot.lowerLimits();
    box.max.template head<2>() = robot.upperLimits();
  } else {
    wp.min_radius = 0.01;
    box.extend(start);
    box.extend(goal);
    box.min.array() -= 0.3;
    box.max.array() += 0.3;
  }
  wp.box = box;
  return wp;
}

}  // namespace ece::workspace

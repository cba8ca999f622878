// ece/viz/draw_problem.hpp — a problem's picture: the scene, the robot at start and goal.
//
// Usage:
//   std::string svg = ece::viz::drawProblem(robot, problem);   // planar: top view; arms: two views
//
// Planar robots (a tool that moves in a plane) get the top view; arms get orthographic side
// and front views, so the WAM's approach to the wall reads in one picture.
#pragma once

#include <string>
#include <vector>

#include "ece/scene/problem.hpp"
#include "ece/viz/draw_scene.hpp"

namespace ece::viz {

/// Views for a robot: top for 2-DOF planar robots, side + front otherwise.
template <robot::Robot R>
std::vector<View> viewsFor(const R&) {
  if constexpr (R::kDof == 2)
    return {View::top()};
  else
    return {View::side(), View::front()};
}

/// World region worth showing: the scene's bounds, plus the robot at the given configurations.
template <robot::Robot R>
geometry::Aabb regionOf(const R& robot, const scene::Scene& scene,
                        std::span<const typename R::Configuration> qs) {
  geometry::Aabb box = scene.bounds();
  std::vector<geometry::Pose> X(robot.bodies().size());
  for (const auto& q : qs) {
    robot.bodyPoses(q, X);
    for (std::size_t i = 0; i < X.size(); ++i)
      box.extend(geometry::aabb(robot.bodies()[i].shape, X[i]));
  }
  return box;
}

template <robot::Robot R>
std::string drawProblem(const R& robot, const scene::Problem& p, double width_px = 640) {
  using Q = typename R::Configuration;
  const Q q0 = p.start.mean;
  const Q qg = p.goal.configuration;
  const std::vector<Q> qs{q0, qg};
  const geometry::Aabb region = regionOf<R>(robot, p.scene, qs);
  std::vector<Canvas> panels;
  for (View v : viewsFor(robot)) {
    Canvas c = Canvas::fit(std::move(v), region, width_px);
    drawScene(c, p.scene);
    RobotStyle goal_style;
    goal_style.body.opacity = goal_style.sensor.opacity = 0.45;
    goal_style.body.extra = goal_style.sensor.extra = "stroke-dasharray=\"4,2\"";
    drawRobot(c, robot, qg, goal_style);
    drawRobot(c, robot, q0);
    marker(c, robot.toolPose(q0).translation(), "start", "#1a7f37");
    marker(c, robot.toolPose(qg).translation(), "goal", "#c62828");
    panels.push_back(std::move(c));
  }
  return document(panels, p.name + ": robot at start (solid) and goal (dashed); sensors in orange");
}

}  // namespace ece::viz

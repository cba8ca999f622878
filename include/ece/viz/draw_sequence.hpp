// ece/viz/draw_sequence.hpp — the ECE graph and Π over the scene (`ece sequence --svg`).
//
// Usage:
//   auto r = ece::app::sequenceProblem(problem, {});
//   std::string svg = ece::viz::drawSequence(problem, r);
//
// Nodes sit at their contact points on their surfaces (faces blue, concave edges purple, start
// green, goal red) with their contact normals as short ticks; graph edges are thin grey lines; Π
// is drawn thick in orange with its nodes numbered 0, 1, … in order. The planar gripper gets the
// top view, arms the side and front views (draw_problem.hpp); the robot is drawn at the start.
#pragma once

#include <string>
#include <vector>

#include "ece/app/sequence_problem.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/viz/draw_problem.hpp"

namespace ece::viz {

inline std::string drawSequence(const scene::Problem& p, const app::SequenceReport& r,
                                double width_px = 640) {
  return io::visitRobot(p.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    using Q = typename R::Configuration;
    const std::vector<Q> qs{p.start.mean, p.goal.configuration};
    const geometry::Aabb region = regionOf<R>(robot, p.scene, qs);
    const auto& g = r.graph;
    std::vector<Canvas> panels;
    for (View v : viewsFor(robot)) {
      Canvas c = Canvas::fit(std::move(v), region, width_px);
      drawScene(c, p.scene);
      RobotStyle faint;
      faint.body.opacity = faint.sensor.opacity = 0.3;
      drawRobot(c, robot, qs[0], faint);
      const double tick = 12.0 / c.pixelsPerUnit();  // 12 px normals
      for (const auto& e : g.edges)
        c.line(g.nodes[static_cast<std::size_t>(e.from)].point,
               g.nodes[static_cast<std::size_t>(e.to)].point, style("none", "#9e9e9e", 0.5, 0.6));
      for (const auto& n : g.nodes) {
        const char* colour = n.kind == sequencing::NodeKind::Face    ? "#1565c0"
                             : n.kind == sequencing::NodeKind::Edge  ? "#6a1b9a"
                             : n.kind == sequencing::NodeKind::Start ? "#1a7f37"
                                                                     : "#c62828";
        c.circle(n.point, 0.0, style(colour, "none"), 2.5);
        if (n.normal.squaredNorm() > 0)
          c.line(n.point, n.point + tick * n.normal, style("none", colour, 1.0));
      }
      if (r.pi.found) {
        std::vector<Vec3> pts;
        for (int v : r.pi.nodes) pts.push_back(g.nodes[static_cast<std::size_t>(v)].point);
        c.polyline(pts, style("none", "#ef6c00", 2.5, 0.9));
        for (std::size_t i = 0; i < pts.size(); ++i) {
          c.circle(pts[i], 0.0, style("#ef6c00", "none"), 4.0);
          c.text(pts[i] + 0.6 * tick * Vec3::Ones(), std::to_string(i), 12.0, "#bf360c");
        }
      }
      panels.push_back(std::move(c));
    }
    std::string caption = p.name + ": ECE graph (" + std::to_string(g.nodes.size()) + " nodes, " +
                          std::to_string(g.edges.size()) + " edges)";
    caption += r.pi.found ? ", sequence cost " + Canvas::num(r.pi.cost) : ", no sequence";
    return document(panels, caption);
  });
}

}  // namespace ece::viz

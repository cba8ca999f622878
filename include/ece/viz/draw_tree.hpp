// ece/viz/draw_tree.hpp — a belief tree and its solution over the scene (tool positions).
//
// Usage:
//   auto verts = ece::viz::treeDrawingFromJson(robot, tree_json);   // ece plan --tree's JSON
//   std::string tree_svg = ece::viz::drawTree(robot, problem, verts);
//   std::string plan_svg = ece::viz::drawTree(robot, problem, verts, {.plan_only = true});
//
// Every vertex is drawn at its belief's mean tool position; an edge joins it to its parent's,
// coloured by the action that produced it. Particle clouds (each particle's tool position) are
// drawn for every vertex on the solution and for an evenly spaced sample of the others, so a
// large tree stays readable. The planar gripper gets the top view; arms the side and front views.
#pragma once

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/policy/action.hpp"
#include "ece/scene/problem.hpp"
#include "ece/viz/draw_problem.hpp"

namespace ece::viz {

struct TreeDrawingVertex {
  int parent = -1;
  policy::ActionType action = policy::ActionType::Connect;  ///< of the edge (parent, this)
  Vec3 tool_mean = Vec3::Zero();
  std::vector<Vec3> particle_tools;  ///< valid particles only
  bool on_solution = false;
  bool goal = false;
};

/// Colours of the four local policies (paper §4.1), used for edges and solution clouds.
inline const char* actionColor(policy::ActionType t) {
  constexpr const char* colors[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd"};
  return colors[static_cast<int>(t)];
}

/// Vertices from a tree JSON (planning::treeJson); the solution is the goal vertex's ancestry.
template <robot::Robot R>
std::vector<TreeDrawingVertex> treeDrawingFromJson(const R& robot,
                                                   const nlohmann::ordered_json& tree) {
  using Cfg = typename R::Configuration;
  if (!tree.is_object() || !tree.contains("vertices") || !tree["vertices"].is_array())
    throw std::invalid_argument("tree/vertices: expected an array");
  const auto& vs = tree["vertices"];
  std::vector<TreeDrawingVertex> out(vs.size());
  int goal = -1;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const auto& v = vs[i];
    const std::string where = "tree/vertices/" + std::to_string(i);
    auto& d = out[i];
    d.parent = v.value("parent", -1);
    if (d.parent >= static_cast<int>(i))
      throw std::invalid_argument(where + "/parent: " + std::to_string(d.parent) +
                                  " does not precede the vertex");
    d.goal = v.value("goal", false);
    if (d.goal) goal = static_cast<int>(i);
    if (v.contains("edge") && v["edge"].contains("action") && v["edge"]["action"].is_string() &&
        !policy::parseActionType(v["edge"]["action"].template get<std::string>(), d.action))
      throw std::invalid_argument(where + "/edge/action: unknown action " +
                                  v["edge"]["action"].dump());
    const auto& tm = v.value("tool_mean", nlohmann::ordered_json());
    if (!tm.is_array() || tm.size() != 3)
      throw std::invalid_argument(where + "/tool_mean: expected 3 numbers");
    d.tool_mean = Vec3(tm[0].template get<double>(), tm[1].template get<double>(),
                       tm[2].template get<double>());
    for (const auto& p : v.value("particle_list", nlohmann::ordered_json::array())) {
      if (!p.value("valid", true) || !p.contains("q")) continue;
      const auto& q = p["q"];
      if (!q.is_array() || static_cast<int>(q.size()) != R::kDof)
        throw std::invalid_argument(where + "/particle_list/q: expected " +
                                    std::to_string(R::kDof) + " numbers");
      Cfg c;
      for (int k = 0; k < R::kDof; ++k)
        c[k] = q[static_cast<std::size_t>(k)].template get<double>();
      d.particle_tools.push_back(robot.toolPose(c).translation());
    }
  }
  for (int u = goal; u >= 0; u = out[static_cast<std::size_t>(u)].parent)
    out[static_cast<std::size_t>(u)].on_solution = true;
  return out;
}

struct TreeDrawingStyle {
  bool plan_only = false;   ///< only the solution, its clouds and the scene
  int sampled_clouds = 60;  ///< clouds drawn off the solution (evenly spaced vertices)
  double width_px = 640;    ///< of one view
  std::string title;        ///< caption; default names the problem
};

namespace detail {

inline void legend(Canvas& c, bool plan_only) {
  double y = 30;
  const double x = c.width() - 128;
  c.raw("<rect x=\"" + Canvas::num(x - 6) + "\" y=\"" + Canvas::num(y - 10) +
        "\" width=\"128\" height=\"" + Canvas::num(plan_only ? 70 : 84) +
        "\" fill=\"white\" opacity=\"0.85\" stroke=\"#bbb\"/>");
  for (int t = 0; t < 4; ++t) {
    const auto a = static_cast<policy::ActionType>(t);
    c.raw("<line x1=\"" + Canvas::num(x) + "\" y1=\"" + Canvas::num(y) + "\" x2=\"" +
          Canvas::num(x + 18) + "\" y2=\"" + Canvas::num(y) + "\" stroke=\"" + actionColor(a) +
          "\" stroke-width=\"3\"/>");
    c.textPixels({x + 24, y + 4}, std::string(policy::actionName(a)), 10);
    y += 14;
  }
  c.raw("<circle cx=\"" + Canvas::num(x + 9) + "\" cy=\"" + Canvas::num(y) +
        "\" r=\"2\" fill=\"#333\"/>");
  c.textPixels({x + 24, y + 4}, "particle (tool)", 10);
  if (!plan_only) {
    y += 14;
    c.raw("<line x1=\"" + Canvas::num(x) + "\" y1=\"" + Canvas::num(y) + "\" x2=\"" +
          Canvas::num(x + 18) + "\" y2=\"" + Canvas::num(y) +
          "\" stroke=\"#111\" stroke-width=\"4\"/>");
    c.textPixels({x + 24, y + 4}, "solution", 10);
  }
}

}  // namespace detail

/// The scene, the robot at start and goal (faint), the tree (or only the plan) and clouds.
template <robot::Robot R>
std::string drawTree(const R& robot, const scene::Problem& p,
                     const std::vector<TreeDrawingVertex>& verts, const TreeDrawingStyle& st = {}) {
  using Q = typename R::Configuration;
  const Q q0 = p.start.mean, qg = p.goal.configuration;
  const std::vector<Q> qs{q0, qg};
  geometry::Aabb region = regionOf<R>(robot, p.scene, qs);
  for (const auto& v : verts) {
    if (st.plan_only && !v.on_solution) continue;
    region.extend(v.tool_mean);
    for (const auto& t : v.particle_tools) region.extend(t);
  }
  std::vector<int> solution;
  for (std::size_t i = 0; i < verts.size(); ++i)
    if (verts[i].on_solution) solution.push_back(static_cast<int>(i));
  const int others = static_cast<int>(verts.size() - solution.size());
  const int every = st.sampled_clouds > 0 ? std::max(1, others / st.sampled_clouds) : 0;
  // Thousands of edges (the WAM) would hide the scene: fade them as the tree grows.
  const double edge_opacity = std::clamp(
      12.0 / std::sqrt(static_cast<double>(std::max<std::size_t>(1, verts.size()))), 0.08, 0.55);
  std::vector<Canvas> panels;
  for (View view : viewsFor(robot)) {
    Canvas c = Canvas::fit(std::move(view), region, st.width_px);
    drawScene(c, p.scene);
    RobotStyle faint;
    faint.body.opacity = faint.sensor.opacity = 0.22;
    RobotStyle faint_goal = faint;
    faint_goal.body.extra = faint_goal.sensor.extra = "stroke-dasharray=\"4,2\"";
    const double r_goal = p.goal.tolerance;
    c.circle(robot.toolPose(qg).translation(), r_goal, style("none", "#c62828", 1.0, 0.8));
    if (!st.plan_only) {
      int k = 0;
      for (const auto& v : verts) {  // sampled clouds under the edges
        if (v.on_solution) continue;
        if (every > 0 && k++ % every == 0)
          for (const auto& t : v.particle_tools) c.circle(t, 0, style("#9a9a9a"), 1.1);
      }
      for (const auto& v : verts) {
        if (v.parent < 0) continue;
        const auto& a = verts[static_cast<std::size_t>(v.parent)];
        c.line(a.tool_mean, v.tool_mean, style("none", actionColor(v.action), 0.7, edge_opacity));
      }
    }
    drawRobot(c, robot, q0, faint);  // over the tree, under the solution
    drawRobot(c, robot, qg, faint_goal);
    for (int i : solution) {
      const auto& v = verts[static_cast<std::size_t>(i)];
      if (v.parent < 0) continue;
      const auto& a = verts[static_cast<std::size_t>(v.parent)];
      c.line(a.tool_mean, v.tool_mean, style("none", "#111", 4.5));
      c.line(a.tool_mean, v.tool_mean, style("none", actionColor(v.action), 2.5));
    }
    for (int i : solution) {  // over the bold path, so clouds collapsed on a surface show
      const auto& v = verts[static_cast<std::size_t>(i)];
      const char* col = v.parent < 0 ? "#1a7f37" : actionColor(v.action);
      for (const auto& t : v.particle_tools) c.circle(t, 0, style(col, "#111", 0.4, 0.9), 2.0);
    }
    int step = 0;
    for (int i : solution) {
      const auto& v = verts[static_cast<std::size_t>(i)];
      c.circle(v.tool_mean, 0, style("white", "#111", 1.0), 3.0);
      if (v.parent >= 0) {
        const Vec2 px = c.toPixels(v.tool_mean);
        c.textPixels({px.x() + 5, px.y() + 12}, std::to_string(++step), 10, "#111");
      }
    }
    marker(c, robot.toolPose(q0).translation(), "start", "#1a7f37");
    marker(c, robot.toolPose(qg).translation(), "goal", "#c62828");
    detail::legend(c, st.plan_only);
    panels.push_back(std::move(c));
  }
  std::string caption = st.title;
  if (caption.empty())
    caption =
        p.name +
        (st.plan_only ? ": plan ("
                      : ": tree of " + std::to_string(verts.size()) + " beliefs, solution (") +
        std::to_string(std::max<int>(0, static_cast<int>(solution.size()) - 1)) +
        " actions) with each belief's particles; red circle: ε_goal";
  return document(panels, caption);
}

}  // namespace ece::viz

// ece/viz/draw_scene.hpp — scenes and robots drawn into a Canvas.
//
// Usage:
//   auto c = ece::viz::Canvas::fit(ece::viz::View::top(), scene.bounds(), 600);
//   ece::viz::drawScene(c, scene);
//   ece::viz::drawRobot(c, robot, q, ece::viz::RobotStyle{});   // sensors highlighted
//
// Every shape is drawn as the convex outline of its projection, so one routine serves the
// planar top view and the WAM's side and front views.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ece/robot/robot.hpp"
#include "ece/scene/scene.hpp"
#include "ece/viz/svg.hpp"

namespace ece::viz {

/// Convex hull (counter-clockwise, Andrew's monotone chain) of 2-D points.
inline std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// Outline of a placed shape in view coordinates (empty for an unbounded half-space).
inline std::vector<Vec2> outline(const View& view, const geometry::Shape& shape,
                                 const geometry::Pose& X) {
  std::vector<Vec2> pts;
  auto ring = [&](const Vec3& c, double r) {
    const Vec2 uv = view.project(c);
    for (int i = 0; i < 24; ++i) {
      const double a = 2 * std::numbers::pi * i / 24;
      pts.emplace_back(uv.x() + r * std::cos(a), uv.y() + r * std::sin(a));
    }
  };
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, geometry::Box>) {
          for (int i = 0; i < 8; ++i) {
            const Vec3 c((i & 1) ? s.half_extents.x() : -s.half_extents.x(),
                         (i & 2) ? s.half_extents.y() : -s.half_extents.y(),
                         (i & 4) ? s.half_extents.z() : -s.half_extents.z());
            pts.push_back(view.project(X * c));
          }
        } else if constexpr (std::is_same_v<S, geometry::Sphere>) {
          ring(X.translation(), s.radius);
        } else if constexpr (std::is_same_v<S, geometry::Capsule>) {
          ring(X * Vec3(0, 0, s.half_length), s.radius);
          ring(X * Vec3(0, 0, -s.half_length), s.radius);
        } else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
          for (double z : {-s.half_length, s.half_length}) {  // the two cap rims, in 3-D
            for (int i = 0; i < 24; ++i) {
              const double a = 2 * std::numbers::pi * i / 24;
              pts.push_back(
                  view.project(X * Vec3(s.radius * std::cos(a), s.radius * std::sin(a), z)));
            }
          }
        }
      },
      shape);
  return convexHull(std::move(pts));
}

inline void drawShape(Canvas& c, const geometry::Shape& shape, const geometry::Pose& X,
                      const Style& style) {
  const auto hull = outline(c.view(), shape, X);
  if (hull.size() >= 3) c.polygonUV(hull, style);
}

struct SceneStyle {
  Style obstacle = style("#b9b4a8", "#5c5850", 0.8);
  bool label_obstacles = false;
};

/// Obstacles drawn back to front along the view direction, so nearer boxes cover farther ones.
inline void drawScene(Canvas& c, const scene::Scene& scene, const SceneStyle& st = {}) {
  const auto obs = scene.obstacles();
  std::vector<int> order(obs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const Vec3 toward_viewer = c.view().P.row(0).transpose().cross(c.view().P.row(1).transpose());
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return toward_viewer.dot(obs[a].pose.translation()) <
           toward_viewer.dot(obs[b].pose.translation());
  });
  for (int i : order) {
    drawShape(c, obs[i].shape, obs[i].pose, st.obstacle);
    if (st.label_obstacles) c.text(obs[i].pose.translation(), obs[i].name, 9, "#333");
  }
}

struct RobotStyle {
  Style body = style("#8fa8c8", "#2e4a6e", 0.8, 0.85);
  Style sensor = style("#f0a040", "#8a4a00", 0.8, 0.9);
};

/// The robot's collision bodies at q; sensor bodies in the sensor style.
template <robot::Robot R>
void drawRobot(Canvas& c, const R& robot, const typename R::Configuration& q,
               const RobotStyle& st = {}) {
  const auto bodies = robot.bodies();
  std::vector<geometry::Pose> X(bodies.size());
  robot.bodyPoses(q, X);
  const Vec3 toward_viewer = c.view().P.row(0).transpose().cross(c.view().P.row(1).transpose());
  std::vector<std::size_t> order(bodies.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return toward_viewer.dot(X[a].translation()) < toward_viewer.dot(X[b].translation());
  });
  for (std::size_t i : order)
    drawShape(c, bodies[i].shape, X[i], bodies[i].is_sensor ? st.sensor : st.body);
}

/// A small labelled cross at a world point (start and goal markers).
inline void marker(Canvas& c, const Vec3& p, const std::string& label, const std::string& color) {
  const Vec2 q = c.toPixels(p);
  const std::string x0 = Canvas::num(q.x() - 5), x1 = Canvas::num(q.x() + 5);
  const std::string y0 = Canvas::num(q.y() - 5), y1 = Canvas::num(q.y() + 5);
  c.raw("<path d=\"M" + x0 + "," + y0 + " L" + x1 + "," + y1 + " M" + x0 + "," + y1 + " L" + x1 +
        "," + y0 + "\" stroke=\"" + color + "\" stroke-width=\"2\"/>");
  c.textPixels({q.x() + 7, q.y() - 6}, label, 12, color);
}

}  // namespace ece::viz

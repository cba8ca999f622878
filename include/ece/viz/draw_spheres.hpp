// ece/viz/draw_spheres.hpp — the sphere wavefront drawn into a Canvas, as in the paper's
// figure "Task-relevant workspace region illustration" (§6.1).
//
// Usage:
//   auto c = ece::viz::Canvas::fit(ece::viz::View::top(), scene.bounds(), 700);
//   ece::viz::drawScene(c, scene);
//   ece::viz::drawWavefront(c, wavefront);   // explored spheres, S numbered, EC normals
//   std::ofstream("wavefront.svg") << ece::viz::document({c});
//
// A sphere's orthographic projection is a circle of the same radius, so one routine serves the
// planar top view and the WAM's side and front views.
#pragma once

#include <cmath>
#include <set>
#include <string>

#include "ece/viz/draw_scene.hpp"
#include "ece/viz/svg.hpp"
#include "ece/workspace/sphere_wavefront.hpp"

namespace ece::viz {

struct WavefrontStyle {
  Style explored{
      .fill = "#7fb2e5", .stroke = "#5b8fc4", .stroke_width = 0.4, .opacity = 0.18, .extra = ""};
  Style sequence{
      .fill = "#f5a623", .stroke = "#b25f00", .stroke_width = 1.6, .opacity = 0.35, .extra = ""};
  Style link{.stroke = "#b25f00",
             .stroke_width = 1.0,
             .opacity = 1.0,
             .extra = ""};  ///< centre-to-centre chain of S
  Style surface{.stroke = "#d0021b",
                .stroke_width = 2.5,
                .opacity = 1.0,
                .extra = ""};  ///< neighbouring faces
  std::string arrow_color = "#d0021b";
  double arrow_length = 0.25;        ///< world units
  bool arrows_from_closest = false;  ///< start arrows at the face point nearest the sphere
  bool draw_explored = true;
  bool number_sequence = true;
  double label_px = 10.0;
  bool markers = true;  ///< start and goal crosses
};

/// An arrow from a to b (world), head drawn in pixels so it keeps its size when zoomed out.
inline void arrow(Canvas& c, const Vec3& a, const Vec3& b, const std::string& color,
                  double width_px = 1.5, double head_px = 6.0) {
  const Vec2 p = c.toPixels(a), q = c.toPixels(b);
  const Vec2 d = q - p;
  if (d.norm() < 1e-9) return;  // along the view direction: nothing to see
  const Vec2 u = d.normalized(), n(-u.y(), u.x());
  const Vec2 h1 = q - head_px * u + 0.5 * head_px * n, h2 = q - head_px * u - 0.5 * head_px * n;
  auto s = [](double v) { return Canvas::num(v); };
  c.raw("<line x1=\"" + s(p.x()) + "\" y1=\"" + s(p.y()) + "\" x2=\"" + s(q.x()) + "\" y2=\"" +
        s(q.y()) + "\" stroke=\"" + color + "\" stroke-width=\"" + s(width_px) + "\"/>");
  c.raw("<polygon points=\"" + s(q.x()) + "," + s(q.y()) + " " + s(h1.x()) + "," + s(h1.y()) + " " +
        s(h2.x()) + "," + s(h2.y()) + "\" fill=\"" + color + "\"/>");
}

/// World box holding the scene and every sphere of the wavefront (for Canvas::fit).
inline geometry::Aabb wavefrontExtent(const workspace::WavefrontResult& w,
                                      const scene::Scene& scene, bool include_explored = false) {
  geometry::Aabb b = scene.bounds();
  auto add = [&](const Vec3& c, double r) {
    b.extend(Vec3(c.array() - r));
    b.extend(Vec3(c.array() + r));
  };
  for (const auto& s : w.sequence) add(s.center, s.radius);
  if (include_explored)
    for (const auto& s : w.tree) add(s.center, s.radius);
  b.extend(w.start);
  b.extend(w.goal);
  return b;
}

/// Explored spheres faintly, the sequence S boldly with its indices, and the outward normals of
/// the neighbouring surfaces (each face once). `scene` adds the faces' outlines when given.
inline void drawWavefront(Canvas& c, const workspace::WavefrontResult& w,
                          const scene::Scene* scene = nullptr, const WavefrontStyle& st = {}) {
  if (st.draw_explored)
    for (const auto& s : w.tree) c.circle(s.center, s.radius, st.explored);
  for (const auto& s : w.sequence) c.circle(s.center, s.radius, st.sequence);
  for (std::size_t i = 0; i + 1 < w.sequence.size(); ++i)
    c.line(w.sequence[i].center, w.sequence[i + 1].center, st.link);

  std::set<int> drawn;
  for (const auto& s : w.sequence)
    for (const auto& n : s.surfaces) {
      const Vec3 from = st.arrows_from_closest ? n.closest : n.center;
      if (st.arrows_from_closest || drawn.insert(n.surface).second) {
        // A face turned toward the viewer would cover the drawing: outline edge-on faces only.
        const Vec3 toward_viewer =
            c.view().P.row(0).transpose().cross(c.view().P.row(1).transpose());
        if (scene && n.surface >= 0 && n.surface < static_cast<int>(scene->surfaces().size()) &&
            std::abs(n.normal.dot(toward_viewer)) < 0.7071) {
          const auto& poly = scene->surfaces()[n.surface].polygon;
          if (poly.size() >= 2) {
            std::vector<Vec3> closed(poly.begin(), poly.end());
            closed.push_back(poly.front());
            c.polyline(closed, st.surface);
          }
        }
        arrow(c, from, from + st.arrow_length * n.normal, st.arrow_color);
      }
    }
  if (st.number_sequence)
    for (std::size_t i = 0; i < w.sequence.size(); ++i) {
      const Vec2 p = c.toPixels(w.sequence[i].center);
      c.textPixels({p.x() - 0.3 * st.label_px, p.y() + 0.35 * st.label_px}, std::to_string(i),
                   st.label_px, "#5a2d00");
    }
  if (st.markers) {
    marker(c, w.start, "start", "#1a7f37");
    marker(c, w.goal, "goal", "#8250df");
  }
}

}  // namespace ece::viz

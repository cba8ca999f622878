// ece/viz/svg.hpp — a small SVG canvas in world coordinates, with orthographic views.
//
// Usage:
//   ece::viz::Canvas c(ece::viz::View::top(), bounds, 600);   // world box -> 600 px wide
//   c.polygon(points, {.fill = "#ccc"});
//   c.circle({0, 0, 0}, 0.1, {.fill = "red"});
//   std::ofstream("scene.svg") << ece::viz::document({c});   // panels laid out left to right
//
// The canvas maps world points through a View (a 2x3 orthographic projection) and flips the
// vertical axis so that +y (or +z) is up, as in the paper's figures.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "ece/geometry/shapes.hpp"
#include "ece/viz/xml.hpp"

namespace ece::viz {

using geometry::Vec3;
using Vec2 = Eigen::Vector2d;

/// An orthographic view: screen (u, v) = P * world, v up.
struct View {
  Eigen::Matrix<double, 2, 3> P;
  std::string title;

  static View top() {  ///< looking down -z: (x, y)
    View v;
    v.P << 1, 0, 0, 0, 1, 0;
    v.title = "top (x, y)";
    return v;
  }
  static View side() {  ///< looking along +y: (x, z)
    View v;
    v.P << 1, 0, 0, 0, 0, 1;
    v.title = "side (x, z)";
    return v;
  }
  static View front() {  ///< from behind the robot looking along +x: (-y, z)
    View v;
    v.P << 0, -1, 0, 0, 0, 1;
    v.title = "front (-y, z), looking along +x";
    return v;
  }
  Vec2 project(const Vec3& p) const { return P * p; }
};

struct Style {
  std::string fill = "none";
  std::string stroke = "none";
  double stroke_width = 1.0;  ///< in pixels
  double opacity = 1.0;
  std::string extra;  ///< raw attributes appended to the element
};

/// A style from its colours (keeps call sites free of partial designated initialisers).
inline Style style(std::string fill, std::string stroke = "none", double stroke_width = 1.0,
                   double opacity = 1.0) {
  Style s;
  s.fill = std::move(fill);
  s.stroke = std::move(stroke);
  s.stroke_width = stroke_width;
  s.opacity = opacity;
  return s;
}

/// One panel: world-space drawing commands rendered into a pixel rectangle.
class Canvas {
 public:
  /// `lo`/`hi` are the world corners of the visible region *in view coordinates*.
  Canvas(View view, Vec2 lo, Vec2 hi, double width_px, double margin_px = 10.0)
      : view_(std::move(view)), lo_(lo), hi_(hi), margin_(margin_px) {
    const Vec2 span = (hi_ - lo_).cwiseMax(Vec2::Constant(1e-9));
    scale_ = (width_px - 2 * margin_) / span.x();
    width_ = width_px;
    height_ = span.y() * scale_ + 2 * margin_ + title_height_;
  }
  /// Visible region from a world box (projected).
  static Canvas fit(View view, const geometry::Aabb& world, double width_px, double pad = 0.05) {
    Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
    for (int i = 0; i < 8; ++i) {
      const Vec3 c((i & 1) ? world.max.x() : world.min.x(), (i & 2) ? world.max.y() : world.min.y(),
                   (i & 4) ? world.max.z() : world.min.z());
      const Vec2 p = view.project(c);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec2 d = (hi - lo) * pad;
    return Canvas(std::move(view), lo - d, hi + d, width_px);
  }

  const View& view() const { return view_; }
  double width() const { return width_; }
  double height() const { return height_; }
  double pixelsPerUnit() const { return scale_; }

  Vec2 toPixels(const Vec3& world) const { return toPixels2(view_.project(world)); }
  Vec2 toPixels2(const Vec2& uv) const {
    return {margin_ + (uv.x() - lo_.x()) * scale_,
            title_height_ + margin_ + (hi_.y() - uv.y()) * scale_};
  }

  void polygon(std::span<const Vec3> pts, const Style& s) {
    std::ostringstream o;
    o << "<polygon points=\"";
    for (const auto& p : pts) {
      const Vec2 q = toPixels(p);
      o << num(q.x()) << ',' << num(q.y()) << ' ';
    }
    o << "\"" << attrs(s) << "/>";
    body_.push_back(o.str());
  }
  /// Polygon given directly in view coordinates (u, v).
  void polygonUV(std::span<const Vec2> pts, const Style& s) {
    std::ostringstream o;
    o << "<polygon points=\"";
    for (const auto& p : pts) {
      const Vec2 q = toPixels2(p);
      o << num(q.x()) << ',' << num(q.y()) << ' ';
    }
    o << "\"" << attrs(s) << "/>";
    body_.push_back(o.str());
  }
  void polyline(std::span<const Vec3> pts, const Style& s) {
    std::ostringstream o;
    o << "<polyline points=\"";
    for (const auto& p : pts) {
      const Vec2 q = toPixels(p);
      o << num(q.x()) << ',' << num(q.y()) << ' ';
    }
    o << "\"" << attrs(s) << "/>";
    body_.push_back(o.str());
  }
  void line(const Vec3& a, const Vec3& b, const Style& s) {
    const Vec2 p = toPixels(a), q = toPixels(b);
    std::ostringstream o;
    o << "<line x1=\"" << num(p.x()) << "\" y1=\"" << num(p.y()) << "\" x2=\"" << num(q.x())
      << "\" y2=\"" << num(q.y()) << "\"" << attrs(s) << "/>";
    body_.push_back(o.str());
  }
  /// A circle of world radius r (radius_px > 0 overrides with a fixed pixel radius).
  void circle(const Vec3& c, double r, const Style& s, double radius_px = 0.0) {
    const Vec2 p = toPixels(c);
    std::ostringstream o;
    o << "<circle cx=\"" << num(p.x()) << "\" cy=\"" << num(p.y()) << "\" r=\""
      << num(radius_px > 0 ? radius_px : r * scale_) << "\"" << attrs(s) << "/>";
    body_.push_back(o.str());
  }
  void text(const Vec3& at, const std::string& t, double size_px = 11.0,
            const std::string& color = "#222") {
    const Vec2 p = toPixels(at);
    textPixels(p, t, size_px, color);
  }
  void textPixels(const Vec2& p, const std::string& t, double size_px = 11.0,
                  const std::string& color = "#222") {
    std::ostringstream o;
    o << "<text x=\"" << num(p.x()) << "\" y=\"" << num(p.y()) << "\" font-size=\"" << num(size_px)
      << "\" font-family=\"sans-serif\" fill=\"" << color << "\">" << xmlEscape(t) << "</text>";
    body_.push_back(o.str());
  }
  /// Text at a pixel position with an SVG text-anchor ("start", "middle" or "end").
  void textAnchored(const Vec2& p, const std::string& t, const std::string& anchor,
                    double size_px = 11.0, const std::string& color = "#222") {
    std::ostringstream o;
    o << "<text x=\"" << num(p.x()) << "\" y=\"" << num(p.y()) << "\" font-size=\"" << num(size_px)
      << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\" fill=\"" << color << "\">"
      << xmlEscape(t) << "</text>";
    body_.push_back(o.str());
  }
  /// Raw SVG element, in pixel coordinates.
  void raw(std::string element) { body_.push_back(std::move(element)); }

  /// The panel as an SVG <g> translated to (x, y) pixels.
  std::string render(double x, double y) const {
    std::ostringstream o;
    o << "<g transform=\"translate(" << num(x) << ',' << num(y) << ")\">";
    o << "<rect x=\"0\" y=\"0\" width=\"" << num(width_) << "\" height=\"" << num(height_)
      << "\" fill=\"white\" stroke=\"#999\"/>";
    o << "<text x=\"" << num(margin_) << "\" y=\"14\" font-size=\"12\" font-family=\"sans-serif\">"
      << xmlEscape(view_.title) << "</text>\n";
    for (const auto& e : body_) o << e << '\n';
    o << "</g>\n";
    return o.str();
  }

  static std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
  }

 private:
  std::string attrs(const Style& s) const {
    std::ostringstream o;
    o << " fill=\"" << s.fill << "\" stroke=\"" << s.stroke << "\" stroke-width=\""
      << num(s.stroke_width) << "\"";
    if (s.opacity < 1.0) o << " opacity=\"" << num(s.opacity) << "\"";
    if (!s.extra.empty()) o << ' ' << s.extra;
    return o.str();
  }

  View view_;
  Vec2 lo_, hi_;
  double margin_ = 10, scale_ = 1, width_ = 0, height_ = 0;
  static constexpr double title_height_ = 18.0;
  std::vector<std::string> body_;
};

/// A complete SVG document with the panels side by side, and an optional caption below.
inline std::string document(std::span<const Canvas> panels, const std::string& caption = "") {
  double w = 0, h = 0;
  for (const auto& p : panels) {
    w += p.width() + 10;
    h = std::max(h, p.height());
  }
  const double caption_h = caption.empty() ? 0 : 20;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Canvas::num(w + 10) << "\" height=\""
    << Canvas::num(h + 20 + caption_h) << "\">\n";
  double x = 10;
  for (const auto& p : panels) {
    o << p.render(x, 10);
    x += p.width() + 10;
  }
  if (!caption.empty())
    o << "<text x=\"10\" y=\"" << Canvas::num(h + 20 + 14)
      << "\" font-size=\"12\" font-family=\"sans-serif\">" << xmlEscape(caption) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

/// A complete SVG document with the panels in rows of `columns`, left to right, top to bottom.
inline std::string documentGrid(std::span<const Canvas> panels, std::size_t columns) {
  columns = std::max<std::size_t>(columns, 1);
  std::vector<double> col_w(columns, 0.0), row_h((panels.size() + columns - 1) / columns, 0.0);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    col_w[i % columns] = std::max(col_w[i % columns], panels[i].width());
    row_h[i / columns] = std::max(row_h[i / columns], panels[i].height());
  }
  double w = 10, h = 10;
  for (double c : col_w) w += c + 10;
  for (double r : row_h) h += r + 10;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Canvas::num(w) << "\" height=\""
    << Canvas::num(h) << "\">\n";
  double y = 10;
  for (std::size_t r = 0; r < row_h.size(); ++r) {
    double x = 10;
    for (std::size_t c = 0; c < columns && r * columns + c < panels.size(); ++c) {
      o << panels[r * columns + c].render(x, y);
      x += col_w[c] + 10;
    }
    y += row_h[r] + 10;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace ece::viz

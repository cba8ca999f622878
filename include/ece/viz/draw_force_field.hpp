// ece/viz/draw_force_field.hpp — the force patterns inside pushed piles (§7) drawn as vector
// fields in the hand's frame, one panel per pile, arrows coloured by the class of their rule.
//
// Usage:
//   auto out = ece::granular::runForceFields(ece::granular::forceFieldCases(), 100, 1, 2);
//   std::ofstream("fields.svg") << ece::viz::forceFieldDocument(out);
//
// Orientation: the approach direction points up the page, the hand's left (+y) to the left; the
// hand sits at the bottom with its tip at the frame origin. Arrow length grows with the square
// root of the mean ball-ball force (the forces at the hand are tens of times those in the pile;
// linear arrows left the pile as dots): 0.9 cell for the reference force (the 90th percentile
// over every drawn cell of every panel, so the panels compare), clipped at `clip` times that
// length (clipped arrows have a hollow head). Static walls move through the hand frame during the
// push: they are drawn filled where they were at its end and dashed where they were at its start
// (mean over the sims).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "ece/granular/force_field.hpp"
#include "ece/viz/svg.hpp"

namespace ece::viz {

struct ForceFieldDrawing {
  double f_ref = 0.0;          ///< force drawn 0.9 cell long [N]; 0: the 90th percentile
  double min_sim_share = 0.1;  ///< draw a cell reached in at least this share of the sims ...
  int min_sims = 2;            ///< ... and in at least this many
  double clip = 1.5;
  double width_px = 340;
  granular::ArrowRule rule{};
};

inline const char* arrowColour(granular::ArrowClass a) {
  constexpr const char* colours[] = {"#d32f2f", "#1565c0", "#2e7d32", "#212121"};
  return colours[static_cast<int>(a)];
}

/// Whether cell k has enough simulations behind it to be drawn (and classified).
inline bool drawnCell(const granular::ForceField& f, int k, const ForceFieldDrawing& d) {
  const int need = std::max(d.min_sims, static_cast<int>(std::ceil(d.min_sim_share * f.sims)));
  return f.cell(k).sims >= need && f.cell(k).samples > 0;
}

/// The reference force: d.f_ref, or the 90th percentile of the drawn mean forces of all cases.
inline double forceReference(const granular::ForceFieldOutput& out, const ForceFieldDrawing& d) {
  if (d.f_ref > 0) return d.f_ref;
  std::vector<double> m;
  for (const auto& c : out.cases)
    for (int k = 0; k < c.field.grid.size(); ++k)
      if (drawnCell(c.field, k, d))
        m.push_back(c.field.mean(k, granular::ForceSource::Grains).norm());
  if (m.empty()) return 1.0;
  std::sort(m.begin(), m.end());
  const double r = m[static_cast<std::size_t>(0.9 * static_cast<double>(m.size() - 1))];
  return r > 0 ? r : 1.0;
}

namespace detail {

inline Vec3 handPoint(double x, double y) {
  return {x, y, 0.0};
}

/// An arrow from `from` along hand-frame direction u (unit) of world length len.
inline void forceArrow(Canvas& c, const Vec3& from, const Vec2& u, double len, double cell,
                       const std::string& colour, bool clipped) {
  const Vec3 to = from + Vec3(u.x(), u.y(), 0) * len;
  c.line(from, to, style("none", colour, 1.3));
  const double h = std::min(0.4 * cell, 0.45 * len);
  const Vec3 back = to - Vec3(u.x(), u.y(), 0) * h, side = Vec3(-u.y(), u.x(), 0) * (0.45 * h);
  const Vec3 head[3] = {to, back + side, back - side};
  c.polygon(head, clipped ? style("white", colour, 1.0) : style(colour, colour, 0.5));
}

/// Outline of the layout's walls (pile.hpp) in the world's xy plane, one polygon per solid.
inline std::vector<std::vector<Vec2>> wallOutlines(granular::Layout l) {
  const double T = 0.1, B = 1.5;  // wall thickness as in pile.hpp; long enough to leave the panel
  switch (l) {
    case granular::Layout::Wall:
      return {{{-T, -B}, {0, -B}, {0, B}, {-T, B}}};
    case granular::Layout::Corner90:  // x < 0 and y < 0 walls: one L, no double-drawn corner
      return {{{-T, B}, {0, B}, {0, 0}, {B, 0}, {B, -T}, {-T, -T}}};
    case granular::Layout::Corner270:
      return {{{-B, -B}, {0, -B}, {0, 0}, {-B, 0}}};
    case granular::Layout::Free:
      break;
  }
  return {};
}

/// Walls in the hand frame, which they cross during the push: filled where they were at its end,
/// dashed outline where they were at its start (mean hand poses over the sims), clipped to the
/// panel.
inline void drawHandFrameWalls(Canvas& c, const granular::ForceCaseResult& r, int panel,
                               const Vec2& lo_px, const Vec2& hi_px) {
  if (r.trials.empty()) return;
  Vec3 tip = Vec3::Zero();
  double slide = 0.0;
  for (const auto& t : r.trials) {
    tip += t.hand_tip;
    slide += t.slide_distance;
  }
  tip /= static_cast<double>(r.trials.size());
  slide /= static_cast<double>(r.trials.size());
  const double yaw = r.trials.front().hand_yaw, cy = std::cos(yaw), sy = std::sin(yaw);
  const std::string id = "ffclip" + std::to_string(panel);
  c.raw("<defs><clipPath id=\"" + id + "\"><rect x=\"" + Canvas::num(lo_px.x()) + "\" y=\"" +
        Canvas::num(hi_px.y()) + "\" width=\"" + Canvas::num(hi_px.x() - lo_px.x()) +
        "\" height=\"" + Canvas::num(lo_px.y() - hi_px.y()) + "\"/></clipPath></defs>");
  Style end = style("#8d6e63", "none", 1.0, 0.45), start = style("none", "#6d4c41", 1.2);
  end.extra = "clip-path=\"url(#" + id + ")\"";
  start.extra = end.extra + " stroke-dasharray=\"5 3\"";
  for (const auto& w : wallOutlines(r.spec.config.layout)) {
    for (const double back : {0.0, slide}) {  // the start of the push: `slide` further back
      std::vector<Vec3> q;
      for (const Vec2& p : w) {
        const double dx = p.x() - tip.x(), dy = p.y() - tip.y();
        q.push_back(handPoint(cy * dx + sy * dy + back, -sy * dx + cy * dy));
      }
      c.polygon(q, back == 0.0 ? end : start);
    }
  }
}

/// Finger plate and palm footprints and the back plate of the shovel in the hand frame.
inline void drawHandOutline(Canvas& c, const granular::ShovelGeometry& g) {
  const double kx = -g.finger_length * std::cos(g.theta) + g.thickness * std::sin(g.theta);
  const double w = g.width / 2, px = kx - g.palm_length;
  const Vec3 fingers[4] = {handPoint(0, -w), handPoint(0, w), handPoint(kx, w), handPoint(kx, -w)};
  const Vec3 palm[4] = {handPoint(kx, -w), handPoint(kx, w), handPoint(px, w), handPoint(px, -w)};
  c.polygon(fingers, style("#cfd8dc", "#455a64", 1.2));
  c.polygon(palm, style("#b0bec5", "#455a64", 1.2));
  c.line(handPoint(px, -w), handPoint(px, w), style("none", "#263238", 3.0));
}

}  // namespace detail

/// One case's field: hand, walls, and an arrow per drawn cell.
inline Canvas forceFieldPanel(const granular::ForceCaseResult& r, double f_ref,
                              const ForceFieldDrawing& d = {}, int panel = 0) {
  const granular::ForceField& f = r.field;
  const granular::ForceGrid& g = f.grid;
  int rolled = 0;
  for (const auto& t : r.trials) rolled += t.roll_success ? 1 : 0;
  View v;
  v.P << 0, -1, 0, 1, 0, 0;  // approach up the page, the hand's left to the left
  v.title = r.spec.label + ": " + std::to_string(f.sims) + " sims, roll " + std::to_string(rolled) +
            "/" + std::to_string(r.trials.size());
  Canvas c(std::move(v), Vec2(-g.y_max, g.x_min), Vec2(-g.y_min, g.x_max), d.width_px);
  const Vec2 lo_px = c.toPixels(detail::handPoint(g.x_min, g.y_max));
  const Vec2 hi_px = c.toPixels(detail::handPoint(g.x_max, g.y_min));
  detail::drawHandFrameWalls(c, r, panel, lo_px, hi_px);
  detail::drawHandOutline(c, r.spec.config.shovel);
  for (int k = 0; k < g.size(); ++k) {
    if (!drawnCell(f, k, d)) continue;
    const Vec2 F = f.mean(k, granular::ForceSource::Grains);
    const double n = F.norm();
    if (n == 0.0) continue;
    const double scale = std::sqrt(n / f_ref);
    const Vec2 p = g.centre(k);
    const granular::ArrowClass a = granular::classifyArrow(f, k, d.rule);
    detail::forceArrow(c, detail::handPoint(p.x(), p.y()), F / n,
                       0.9 * g.cell * std::min(scale, d.clip), g.cell, arrowColour(a),
                       scale > d.clip);  // clipped: more than clip^2 times the reference
  }
  return c;
}

/// Legend at the panels' scale (same width over the same 0.6 m): the reference arrow, the
/// classes and their rule, the cell size and the cell filter.
inline Canvas forceFieldLegend(double f_ref, double cell, const ForceFieldDrawing& d) {
  View v;
  v.P << 1, 0, 0, 0, 1, 0;
  v.title = "legend";
  Canvas c(std::move(v), Vec2(0, 0), Vec2(0.6, 0.42), d.width_px);
  detail::forceArrow(c, Vec3(0.02, 0.40, 0), Vec2(1, 0), 0.9 * cell, cell, "#212121", false);
  c.text(Vec3(0.06, 0.395, 0), Canvas::num(f_ref) + " N (reference, 90th percentile)", 10);
  detail::forceArrow(c, Vec3(0.02, 0.37, 0), Vec2(1, 0), 0.45 * cell, cell, "#212121", false);
  c.text(Vec3(0.06, 0.365, 0), Canvas::num(f_ref / 4) + " N (length grows as the square root)", 10);
  const char* what[] = {"stabilising: in front of the hand, against the push",
                        "radial: away from the ball at the tip", "wall: at a wall, pressed into it",
                        "other"};
  for (int k = 0; k < 4; ++k) {
    const double y = 0.33 - 0.035 * k;
    c.circle(Vec3(0.03, y, 0), 0.008, style(arrowColour(static_cast<granular::ArrowClass>(k))));
    c.text(Vec3(0.05, y - 0.005, 0), what[k], 10);
  }
  const std::string lines[] = {
      "direction tests +-" + Canvas::num(d.rule.cone_deg) + " deg; rule: docs/granular.md",
      "mean ball-ball contact force per " + Canvas::num(cell * 100) + " cm cell, hand frame",
      "cells reached in >= " + Canvas::num(100 * d.min_sim_share) +
          " % of the sims (>= " + std::to_string(d.min_sims) + ")",
      "hollow head: clipped (F > " + Canvas::num(d.clip * d.clip) + " x the reference)",
      "walls: filled at the end of the push, dashed at its start",
      "approach up the page; hand (grey) at the origin"};
  for (int k = 0; k < 6; ++k) c.text(Vec3(0.02, 0.18 - 0.031 * k, 0), lines[k], 10);
  return c;
}

/// The four panels and the legend in one document (three columns).
inline std::string forceFieldDocument(const granular::ForceFieldOutput& out,
                                      const ForceFieldDrawing& d = {}) {
  const double f_ref = forceReference(out, d);
  std::vector<Canvas> panels;
  for (std::size_t i = 0; i < out.cases.size(); ++i)
    panels.push_back(forceFieldPanel(out.cases[i], f_ref, d, static_cast<int>(i)));
  const double cell = out.cases.empty() ? 0.02 : out.cases.front().field.grid.cell;
  panels.push_back(forceFieldLegend(f_ref, cell, d));
  return documentGrid(panels, 3);
}

}  // namespace ece::viz

// ece/viz/draw_pile.hpp — the pile-grasping study of §7 drawn: top views of a trial before and
// after the push, and success rates with their Wilson intervals.
//
// Usage:
//   auto c = ece::viz::pileCanvas("N=15: before");
//   ece::viz::drawPileTopView(c, trial_result, ece::granular::Layout::Free, false);
//   std::ofstream("pile.svg") << ece::viz::studyTopViews(study, out);   // trial 0, every condition
//   std::ofstream("h1.svg") << ece::viz::studyRatePlot(study, out);
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ece/granular/study.hpp"
#include "ece/granular/study_report.hpp"
#include "ece/stats/wilson.hpp"
#include "ece/viz/svg.hpp"

namespace ece::viz {

/// A top-view panel of the §7 table around the frame: [-0.15, 0.45]^2 m, `size_px` wide.
inline Canvas pileCanvas(const std::string& title, double size_px = 300) {
  View v = View::top();
  v.title = title;
  return Canvas(std::move(v), Vec2(-0.15, -0.15), Vec2(0.45, 0.45), size_px);
}

/// Walls of the layout (granular/pile.hpp), clipped to the canvas region [lo, hi].
inline void drawPileWalls(Canvas& c, granular::Layout layout, const Vec2& lo, const Vec2& hi) {
  auto wall = [&](double xa, double ya, double xb, double yb) {
    xa = std::max(xa, lo.x()), ya = std::max(ya, lo.y());
    xb = std::min(xb, hi.x()), yb = std::min(yb, hi.y());
    const Vec3 q[4] = {{xa, ya, 0}, {xb, ya, 0}, {xb, yb, 0}, {xa, yb, 0}};
    c.polygon(q, style("#8d6e63"));
  };
  if (layout == granular::Layout::Wall) wall(-0.1, -1, 0, 1);
  if (layout == granular::Layout::Corner90) {
    wall(-0.1, -0.1, 0, 1);
    wall(-0.1, -0.1, 1, 0);
  }
  if (layout == granular::Layout::Corner270) wall(-1, -1, 0, 0);
}

/// Top view of one trial kept with positions: balls (darker = higher), the removed frame
/// (dashed), the layout's walls and, `after` the slide, the hand footprint over fingers and palm.
inline void drawPileTopView(Canvas& c, const granular::TrialResult& r, granular::Layout layout,
                            bool after, double ball_radius = 0.027) {
  const double s = r.frame_side;
  const Vec3 frame[4] = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}};
  Style dashed = style("none", "#999");
  dashed.extra = "stroke-dasharray=\"4 3\"";
  c.polygon(frame, dashed);
  drawPileWalls(c, layout, Vec2(-0.15, -0.15), Vec2(0.45, 0.45));
  for (const Vec3& p : after ? r.after : r.before) {
    const double h = std::clamp((p.z() - ball_radius) / 0.06, 0.0, 1.0);
    const std::string g = std::to_string(static_cast<int>(200 - 150 * h));
    c.circle(p, ball_radius, style("rgb(" + g + "," + g + ",255)", "#1a237e", 0.8));
  }
  if (!after) return;
  // Footprint: from the tip back over the 7 cm fingers and the 5 cm palm, width W.
  const double W = r.hand_width, Lb = 0.07 + 0.05;
  const Vec3 f(std::cos(r.hand_yaw), std::sin(r.hand_yaw), 0), l(-f.y(), f.x(), 0), t = r.hand_tip;
  const Vec3 q[4] = {t + l * W / 2, t - l * W / 2, t - l * W / 2 - f * Lb, t + l * W / 2 - f * Lb};
  c.polygon(q, style("rgba(255,152,0,0.35)", "#e65100"));
}

/// Trial 0 of every condition before and after the push, one row per condition.
inline std::string studyTopViews(const granular::Study& s, const granular::StudyOutput& out) {
  std::vector<Canvas> panels;
  for (std::size_t c = 0; c < out.results.size(); ++c) {  // interrupted: those that ran
    const granular::TrialResult& r = out.results[c][0];
    const granular::Layout layout = s.conditions[c].config.layout;
    const double radius = s.conditions[c].config.radius;
    panels.push_back(pileCanvas(s.conditions[c].label + ": before"));
    drawPileTopView(panels.back(), r, layout, false, radius);
    panels.push_back(pileCanvas(s.conditions[c].label + ": after slide (" + r.stop_reason + ")"));
    drawPileTopView(panels.back(), r, layout, true, radius);
  }
  return documentGrid(panels, 2);
}

/// Success rates with Wilson 95 % intervals against x (or one slot per label if `categorical`),
/// with an optional model curve such as a logistic fit. About 640 x 400 px.
inline std::string ratePlot(const std::string& title, const std::string& xlabel,
                            const granular::StudyTally& t,
                            const std::function<double(double)>& curve = {},
                            bool categorical = false) {
  double xmin = *std::min_element(t.xs.begin(), t.xs.end());
  double xmax = *std::max_element(t.xs.begin(), t.xs.end());
  if (categorical) {
    xmin = -0.5;
    xmax = static_cast<double>(t.xs.size()) - 0.5;
  } else {
    const double pad = 0.08 * (xmax - xmin + 1);
    xmin -= pad;
    xmax += pad;
  }
  // Plot area 560 x 300 px: s px per x unit; probabilities are stretched by k to keep it.
  const double s = 560 / (xmax - xmin), k = 300 / s;
  View v;
  v.P << 1, 0, 0, 0, k, 0;
  v.title = title;
  Canvas c(std::move(v), Vec2(xmin - 60 / s, -60 / s), Vec2(xmax + 20 / s, k + 20 / s), 660);
  auto at = [](double x, double p) { return Vec3(x, p, 0); };
  for (int i = 0; i <= 4; ++i) {
    const double p = i / 4.0;
    c.line(at(xmin, p), at(xmax, p), style("none", "#eee"));
    c.line(at(xmin - 4 / s, p), at(xmin, p), style("none", "#000"));
    c.textAnchored(c.toPixels(at(xmin, p)) + Vec2(-8, 4),
                   std::to_string(static_cast<int>(p * 100)) + "%", "end");
  }
  c.line(at(xmin, 0), at(xmax, 0), style("none", "#000"));
  c.line(at(xmin, 0), at(xmin, 1), style("none", "#000"));
  c.textAnchored(c.toPixels(at(0.5 * (xmin + xmax), 0)) + Vec2(0, 46), xlabel, "middle", 13);
  if (curve) {
    std::vector<Vec3> pts;
    for (int i = 0; i <= 200; ++i) {
      const double x = xmin + (xmax - xmin) * i / 200.0;
      pts.push_back(at(x, curve(x)));
    }
    c.polyline(pts, style("none", "#2e7d32", 2));
  }
  const Style interval = style("none", "#f9a825", 2);
  for (std::size_t i = 0; i < t.xs.size(); ++i) {
    const double x = categorical ? static_cast<double>(i) : t.xs[i], cap = 5 / s;
    const auto ci = stats::wilsonInterval(t.successes[i], t.n[i]);
    c.line(at(x, ci.low), at(x, ci.high), interval);
    c.line(at(x - cap, ci.low), at(x + cap, ci.low), interval);
    c.line(at(x - cap, ci.high), at(x + cap, ci.high), interval);
    c.circle(at(x, t.rates[i]), 0, style("#f57f17"), 5);
    c.textAnchored(c.toPixels(at(x, 0)) + Vec2(0, 16), t.labels[i], "middle");
    c.textAnchored(c.toPixels(at(x, t.rates[i])) + Vec2(8, -6),
                   std::to_string(t.successes[i]) + "/" + std::to_string(t.n[i]), "start", 10);
  }
  return document(std::span<const Canvas>(&c, 1));
}

/// The rate plot of a §7 hypothesis: H1 against N with its logistic fit, H2 and H3 per
/// condition.
inline std::string studyRatePlot(const granular::Study& s, const granular::StudyOutput& out) {
  const granular::StudyTally t = granular::tallyStudy(s, out);
  const std::string title =
      s.name == "h1"   ? "H1: roll success vs pile cardinality (180 g, free pile)"
      : s.name == "h2" ? "H2: grasp success (exactly one), 18 balls beside a wall"
                       : "H3: grasp success, 18 light balls, walls/corners";
  return ratePlot(title, s.name == "h1" ? "balls in pile" : "condition", t,
                  granular::studyCurve(s, t), s.name != "h1");
}

}  // namespace ece::viz

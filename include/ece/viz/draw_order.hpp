// ece/viz/draw_order.hpp — the bin-picking orders of §7 (granular/order.hpp) drawn: a top view
// of the tilted bin before and after one attempt, and R per object beside the paper's values.
//
// Usage:
//   OrderResult r = ece::granular::runOrder(config, seed, /*pictures=*/true);
//   std::string svg = ece::viz::orderAttemptView(config, r, 0);        // attempt 1: before | after
//   std::string plot = ece::viz::orderRPlot({{"lime", 4.75, 3.03, 6.47, 7.6, 0}, ...});
//
// Both are plain SVG text with fixed decimals: the same run gives the same bytes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ece/granular/order.hpp"
#include "ece/viz/chart.hpp"
#include "ece/viz/svg.hpp"

namespace ece::viz {

/// One panel of the bin seen from above: walls, the downhill arrow, every member sphere as a
/// circle (higher spheres drawn later and darker), held items outlined (green when placed, red
/// when dropped back), and `after` the attempt the finger tip's path and the hand's footprint.
inline Canvas orderBinPanel(const granular::OrderConfig& c, const granular::AttemptPicture& p,
                            const granular::AttemptRecord& rec, bool after,
                            const std::string& title) {
  const double m = 0.06, X = c.bin_x, Y = c.bin_y, T = 0.02;
  View v = View::top();
  v.title = title;
  Canvas k(std::move(v), Vec2(-m, -m), Vec2(X + m, Y + m), 360);
  const Style wall = style("#8d6e63");
  auto box = [&](double xa, double ya, double xb, double yb) {
    const Vec3 q[4] = {{xa, ya, 0}, {xb, ya, 0}, {xb, yb, 0}, {xa, yb, 0}};
    k.polygon(q, wall);
  };
  box(-T, -T, 0, Y + T);  // the low wall
  box(X, -T, X + T, Y + T);
  box(0, -T, X, 0);
  box(0, Y, X, Y + T);
  // Downhill is -x (the tilt turns gravity about y): an arrow above the bin.
  const Style arrow = style("none", "#333", 1.5);
  const double ya = Y + 0.04;
  k.line({0.25 * X, ya, 0}, {0.05 * X, ya, 0}, arrow);
  k.line({0.05 * X, ya, 0}, {0.05 * X + 0.012, ya + 0.006, 0}, arrow);
  k.line({0.05 * X, ya, 0}, {0.05 * X + 0.012, ya - 0.006, 0}, arrow);
  char tilt[64];
  std::snprintf(tilt, sizeof tilt, "downhill (tilt %.1f deg)", c.tilt_deg);
  k.text({0.27 * X, ya - 0.005, 0}, tilt, 10);

  const granular::BinItems& bin = after ? p.after : p.before;
  struct Disc {
    Eigen::Vector4d s;
    int item;
  };
  std::vector<Disc> discs;
  for (std::size_t i = 0; i < bin.items.size(); ++i)
    for (const Eigen::Vector4d& s : bin.items[i]) discs.push_back({s, static_cast<int>(i)});
  // Painter's order by height (ties by item and input order: stable, so deterministic).
  std::stable_sort(discs.begin(), discs.end(),
                   [](const Disc& a, const Disc& b) { return a.s.z() < b.s.z(); });
  const std::string held_stroke = rec.placed ? "#1b5e20" : "#b71c1c";
  for (const Disc& d : discs) {
    const bool held = after && std::find(p.held.begin(), p.held.end(), d.item) != p.held.end();
    const double h = std::clamp(d.s.z() / 0.15, 0.0, 1.0);
    const std::string g = std::to_string(static_cast<int>(215 - 140 * h));
    k.circle(
        {d.s.x(), d.s.y(), 0}, d.s.w(),
        style("rgb(" + g + "," + g + ",255)", held ? held_stroke : "#1a237e", held ? 2.0 : 0.6));
  }
  if (!after || p.tip_path.empty()) return k;
  k.text({0, -0.045, 0},
         "held: green outline placed, red dropped back; orange: tip path, hand at slide end", 9);
  // Tip path (start above the floor, floor, slide end, lifted): seen from above a line.
  std::vector<Vec3> path;
  for (const Vec3& t : p.tip_path) path.push_back({t.x(), t.y(), 0});
  k.polyline(path, style("none", "#e65100", 2));
  k.circle(path.front(), 0, style("#e65100"), 3);
  // Footprint at the slide end: fingers 7 cm and palm 5 cm back from the tip, hand_width wide.
  const Vec3 f(std::cos(p.hand_yaw), std::sin(p.hand_yaw), 0), l(-f.y(), f.x(), 0);
  const Vec3 t = p.tip_path.size() > 2 ? path[2] : path.back();
  const double W = p.hand_width, L = 0.07 + 0.05;
  const Vec3 q[4] = {t + l * W / 2, t - l * W / 2, t - l * W / 2 - f * L, t + l * W / 2 - f * L};
  Style hand = style("rgba(255,152,0,0.25)", "#e65100");
  hand.extra = "stroke-dasharray=\"4 3\"";
  k.polygon(q, hand);
  return k;
}

/// Attempt `i` (0-based) of an order run with pictures: before | after side by side.
inline std::string orderAttemptView(const granular::OrderConfig& c, const granular::OrderResult& r,
                                    std::size_t i) {
  const granular::AttemptPicture& p = r.pictures.at(i);
  const granular::AttemptRecord& rec = r.log.at(i);
  const std::string n = "attempt " + std::to_string(i + 1) + " of " + std::to_string(r.attempts) +
                        " (" + c.object.name + ")";
  const std::string outcome = std::to_string(rec.held) + " held" +
                              (rec.held == 0 ? ""
                               : rec.placed  ? ", placed"
                                             : ", dropped back") +
                              "; slide stop: " + rec.stop_reason;
  const Canvas panels[2] = {orderBinPanel(c, p, rec, false, n + ": before"),
                            orderBinPanel(c, p, rec, true, "after: " + outcome)};
  return documentGrid(panels, 2);
}

/// One object's R for orderRPlot.
struct OrderRRow {
  std::string object;
  double mean = 0, lo = 0, hi = 0;  ///< R and its 95 % interval
  double paper = 0;                 ///< the paper's R (real robot)
  int incomplete = 0;               ///< orders stopped at max_attempts: R is a lower bound
  int orders = 0;
};

/// R per object (ours with its 95 % interval, the paper's beside it), one slot per row.
inline std::string orderRPlot(const std::vector<OrderRRow>& rows) {
  using namespace chart;
  double top = 1;
  for (const OrderRRow& r : rows) top = std::max({top, r.hi, r.paper, r.mean});
  // At least 380 px wide so that the title and the legend fit beside one object.
  const double w = std::max(380.0, 110.0 * static_cast<double>(rows.size()));
  Panel p(70, 50, w, 260, linearScale(0, top));
  Svg s;
  p.frame(s, "Bin picking: attempts per order of 4 (R)", "R [attempts]");
  const SeriesStyle ours = seriesStyle(0, "ours"), paper = seriesStyle(1, "paper");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const OrderRRow& r = rows[i];
    const double xc = p.x((static_cast<double>(i) + 0.5) / static_cast<double>(rows.size()));
    errorBar(s, xc - 12, p.y(r.lo), p.y(r.hi), ours.color);
    marker(s, xc - 12, p.y(r.mean), ours, "ours");
    marker(s, xc + 12, p.y(r.paper), paper, "paper");
    char v[64];
    std::snprintf(v, sizeof v, "%.2f", r.mean);
    s.label(xc - 18, p.y(r.mean) + 4, v, "end", 10);
    std::snprintf(v, sizeof v, "%.2f", r.paper);
    s.label(xc + 18, p.y(r.paper) + 4, v, "start", 10);
    s.label(xc, p.bottom() + 16, r.object, "middle");
    std::snprintf(v, sizeof v, "%d orders%s", r.orders,
                  r.incomplete ? (", " + std::to_string(r.incomplete) + " capped").c_str() : "");
    s.label(xc, p.bottom() + 30, v, "middle", 9);
  }
  legend(s, p.left(), p.bottom() + 52, {"ours (mean, 95 % interval)", "paper (real robot)"});
  return document(p.left() + w + 30, p.bottom() + 70, s.text);
}

}  // namespace ece::viz

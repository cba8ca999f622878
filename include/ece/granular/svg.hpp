// ece/granular/svg.hpp — plain SVG output: pile top views and success-rate plots (no dependencies).
//
// Usage:
//   ece::granular::svg::Doc doc(800, 400);
//   ece::granular::svg::pile_top_view(doc, 0, 0, 400, result, "before", true);
//   std::ofstream("pile.svg") << doc.str();
//   std::string plot = ece::granular::svg::rate_plot("H1", "N", xs, k, n, curve);
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <ece/granular/trial.hpp>
#include <ece/stats/wilson.hpp>

namespace ece::granular::svg {

class Doc {
 public:
  Doc(double w, double h) : w_(w), h_(h) {}
  std::ostringstream& body() { return b_; }
  void text(double x, double y, const std::string& s, int size = 12, const char* anchor = "start") {
    b_ << "<text x='" << x << "' y='" << y << "' font-size='" << size
       << "' font-family='sans-serif' text-anchor='" << anchor << "'>" << s << "</text>\n";
  }
  void line(double x1, double y1, double x2, double y2, const char* stroke = "#000",
            double width = 1) {
    b_ << "<line x1='" << x1 << "' y1='" << y1 << "' x2='" << x2 << "' y2='" << y2 << "' stroke='"
       << stroke << "' stroke-width='" << width << "'/>\n";
  }
  std::string str() const {
    std::ostringstream o;
    o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w_ << "' height='" << h_
      << "' viewBox='0 0 " << w_ << " " << h_
      << "'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << b_.str() << "</svg>\n";
    return o.str();
  }

 private:
  double w_, h_;
  std::ostringstream b_;
};

/// Top view of one trial in a size x size panel at (ox, oy): balls (darker = higher), frame
/// outline, walls of the layout, and the hand footprint at the end of the slide when `after`.
inline void pile_top_view(Doc& d, double ox, double oy, double size, const TrialResult& r,
                          Layout layout, const std::string& title, bool after) {
  const double span = 0.6, x0 = -0.15, y0 = -0.15;  // metres shown
  auto X = [&](double x) { return ox + (x - x0) / span * size; };
  auto Y = [&](double y) { return oy + size - (y - y0) / span * size; };
  auto& b = d.body();
  b << "<rect x='" << ox << "' y='" << oy << "' width='" << size << "' height='" << size
    << "' fill='none' stroke='#ccc'/>\n";
  const double s = r.frame_side;
  b << "<rect x='" << X(0) << "' y='" << Y(s) << "' width='" << X(s) - X(0) << "' height='"
    << Y(0) - Y(s) << "' fill='none' stroke='#999' stroke-dasharray='4 3'/>\n";
  auto wall = [&](double xa, double ya, double xb, double yb) {
    b << "<rect x='" << X(std::max(xa, x0)) << "' y='" << Y(std::min(yb, y0 + span)) << "' width='"
      << X(std::min(xb, x0 + span)) - X(std::max(xa, x0)) << "' height='"
      << Y(std::max(ya, y0)) - Y(std::min(yb, y0 + span)) << "' fill='#8d6e63'/>\n";
  };
  if (layout == Layout::wall) wall(-0.1, -1, 0, 1);
  if (layout == Layout::corner90) {
    wall(-0.1, -0.1, 0, 1);
    wall(-0.1, -0.1, 1, 0);
  }
  if (layout == Layout::corner270) wall(-1, -1, 0, 0);
  const auto& pts = after ? r.after : r.before;
  for (const Vec3& p : pts) {
    const double h = std::clamp((p.z() - 0.027) / 0.06, 0.0, 1.0);
    const int g = static_cast<int>(200 - 150 * h);
    b << "<circle cx='" << X(p.x()) << "' cy='" << Y(p.y()) << "' r='" << 0.027 / span * size
      << "' fill='rgb(" << g << "," << g << ",255)' stroke='#1a237e' stroke-width='0.8'/>\n";
  }
  if (after) {
    // Hand footprint: from the tip back over fingers and palm, width W.
    const double c = std::cos(r.hand_yaw), sn = std::sin(r.hand_yaw), W = r.hand_width,
                 Lb = 0.07 + 0.05;
    const Vec3 f(c, sn, 0), l(-sn, c, 0), t = r.hand_tip;
    const Vec3 q[4] = {t + l * W / 2, t - l * W / 2, t - l * W / 2 - f * Lb,
                       t + l * W / 2 - f * Lb};
    b << "<polygon points='";
    for (const Vec3& p : q) b << X(p.x()) << "," << Y(p.y()) << " ";
    b << "' fill='rgba(255,152,0,0.35)' stroke='#e65100'/>\n";
  }
  d.text(ox + 6, oy + 16, title, 13);
}

/// Success rates with Wilson 95 % intervals against x; optional model curve (e.g. logistic fit).
inline std::string rate_plot(const std::string& title, const std::string& xlabel,
                             const std::vector<std::string>& labels, const std::vector<double>& xs,
                             const std::vector<int>& k, const std::vector<int>& n,
                             const std::function<double(double)>& curve = {},
                             bool categorical = false) {
  const double W = 640, H = 400, L = 60, R = 20, T = 40, B = 60;
  Doc d(W, H);
  double xmin = xs.front(), xmax = xs.front();
  for (double x : xs) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
  }
  if (categorical) {
    xmin = -0.5;
    xmax = static_cast<double>(xs.size()) - 0.5;
  } else {
    const double pad = 0.08 * (xmax - xmin + 1);
    xmin -= pad;
    xmax += pad;
  }
  auto X = [&](double x) { return L + (x - xmin) / (xmax - xmin) * (W - L - R); };
  auto Y = [&](double p) { return T + (1 - p) * (H - T - B); };
  d.text(W / 2, 24, title, 15, "middle");
  d.line(L, Y(0), W - R, Y(0));
  d.line(L, Y(0), L, Y(1));
  for (int t = 0; t <= 4; ++t) {
    const double p = t / 4.0;
    d.line(L - 4, Y(p), L, Y(p));
    d.line(L, Y(p), W - R, Y(p), "#eee");
    d.text(L - 8, Y(p) + 4, std::to_string(static_cast<int>(p * 100)) + "%", 11, "end");
  }
  d.text(W / 2, H - 14, xlabel, 13, "middle");
  if (curve) {
    std::ostringstream pts;
    for (int i = 0; i <= 200; ++i) {
      const double x = xmin + (xmax - xmin) * i / 200.0;
      pts << X(x) << "," << Y(curve(x)) << " ";
    }
    d.body() << "<polyline points='" << pts.str()
             << "' fill='none' stroke='#2e7d32' stroke-width='2'/>\n";
  }
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double xv = categorical ? static_cast<double>(i) : xs[i];
    const auto ci = ece::stats::wilson_interval(k[i], n[i]);
    const double p = static_cast<double>(k[i]) / n[i];
    d.line(X(xv), Y(ci.low), X(xv), Y(ci.high), "#f9a825", 2);
    d.line(X(xv) - 5, Y(ci.low), X(xv) + 5, Y(ci.low), "#f9a825", 2);
    d.line(X(xv) - 5, Y(ci.high), X(xv) + 5, Y(ci.high), "#f9a825", 2);
    d.body() << "<circle cx='" << X(xv) << "' cy='" << Y(p) << "' r='5' fill='#f57f17'/>\n";
    d.text(X(xv), Y(0) + 16, labels[i], 11, "middle");
    d.text(X(xv) + 8, Y(p) - 6, std::to_string(k[i]) + "/" + std::to_string(n[i]), 10);
  }
  return d.str();
}

}  // namespace ece::granular::svg

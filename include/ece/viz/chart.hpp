// ece/viz/chart.hpp — small statistical charts in pixel space: scales with ticks, framed panels,
// markers with error bars, legends. Pure SVG text with fixed decimals: the same data give the
// same bytes. Compiled in ece::viz (src/viz/chart.cpp).
//
// Usage (link ece::viz):
//   using namespace ece::viz::chart;
//   Svg s;
//   Panel p(60, 40, 240, 180, logScale(0.01, 30));   // plot rectangle and its y scale
//   p.frame(s, "gripper_maze", "planning time [s]");  // box, grid lines, y ticks, title
//   marker(s, p.x(0.5), p.y(1.2), seriesStyle(0, "cerrt"), "point");
//   std::string svg = document(400, 260, s.text);
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ece::viz::chart {

/// A value axis: linear, or logarithmic (base 10) when `log`; `lo < hi` (and `lo > 0` when log).
struct Scale {
  double lo = 0.0, hi = 1.0;
  bool log = false;
  /// Position of v in [0, 1] along the axis, clamped to it (non-finite values map to 0).
  double unit(double v) const;
  /// Tick values inside [lo, hi]: decades (with 2 and 5 when the axis spans at most two) or
  /// steps of 1, 2, 2.5 or 5 × 10^k.
  std::vector<double> ticks() const;
};

/// A linear scale from lo to at least hi, its upper end rounded up to a tick step.
Scale linearScale(double lo, double hi);
/// A log scale covering [lo, hi] rounded out to whole decades (lo is raised to 1e-6 if smaller).
Scale logScale(double lo, double hi);

std::string num(double v);        ///< a pixel coordinate: "%.1f"
std::string tickLabel(double v);  ///< "%g" with at most 4 significant digits

/// The look of one series: colour (Okabe–Ito, no yellow), marker shape, dashed line.
struct SeriesStyle {
  std::string color;
  int shape = 0;  ///< 0 circle, 1 square, 2 triangle, 3 diamond
  bool dashed = false;
};
/// The style of the index-th series; names starting with "con" (contingent planners) are dashed.
SeriesStyle seriesStyle(std::size_t index, const std::string& name);

/// An SVG body under construction.
struct Svg {
  std::string text;
  void line(double x1, double y1, double x2, double y2, const std::string& stroke,
            double width = 1.0, const std::string& extra = "");
  void rect(double x, double y, double w, double h, const std::string& fill,
            const std::string& stroke);
  /// anchor: "start", "middle" or "end"; `extra` holds raw attributes (e.g. a transform).
  void label(double x, double y, const std::string& t, const std::string& anchor = "start",
             double size = 11.0, const std::string& extra = "");
  void open(const std::string& attributes);  ///< <g ...>
  void close();                              ///< </g>
};

/// A plot rectangle at (x0, y0), w × h pixels, with its y scale.
class Panel {
 public:
  Panel(double x0, double y0, double w, double h, Scale y)
      : x0_(x0), y0_(y0), w_(w), h_(h), y_(y) {}
  double x(double unit) const { return x0_ + unit * w_; }  ///< unit in [0, 1] across
  double y(double v) const { return y0_ + h_ * (1.0 - y_.unit(v)); }
  double left() const { return x0_; }
  double top() const { return y0_; }
  double width() const { return w_; }
  double bottom() const { return y0_ + h_; }
  const Scale& scale() const { return y_; }
  /// The frame, horizontal grid lines with the y tick labels, the title above, and the y axis
  /// title rotated left of the tick labels.
  void frame(Svg& s, const std::string& title, const std::string& ytitle) const;
  /// x ticks of a value scale along the bottom, with the axis title below them.
  void xAxis(Svg& s, const Scale& xs, const std::string& xtitle) const;

 private:
  double x0_, y0_, w_, h_;
  Scale y_;
};

/// A marker of the style at (x, y) with class `cls` (tests count them).
void marker(Svg& s, double x, double y, const SeriesStyle& st, const std::string& cls);
/// A vertical error bar from y_low to y_high (pixels) with caps.
void errorBar(Svg& s, double x, double y_low, double y_high, const std::string& color);
/// One row of entries (marker, line sample, name) starting at (x, y); returns its width.
double legend(Svg& s, double x, double y, const std::vector<std::string>& names);

/// The complete document: white background, sans-serif, the body.
std::string document(double width, double height, const std::string& body);

}  // namespace ece::viz::chart

// Small statistical charts in pixel space (ece/viz/chart.hpp).
#include "ece/viz/chart.hpp"
#include "ece/viz/xml.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace ece::viz::chart {

double Scale::unit(double v) const {
  if (!std::isfinite(v)) return 0.0;
  double u = 0.0;
  if (log)
    u = v <= 0 ? 0.0 : (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  else
    u = (v - lo) / (hi - lo);
  return std::clamp(u, 0.0, 1.0);
}

namespace {

/// 1, 2, 2.5 or 5 × 10^k, the smallest not below `raw`.
double niceStep(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw * (1 - 1e-9)) return m * p;
  return 10 * p;
}

}  // namespace

std::vector<double> Scale::ticks() const {
  std::vector<double> t;
  if (log) {
    const int d0 = static_cast<int>(std::lround(std::log10(lo)));
    const int d1 = static_cast<int>(std::lround(std::log10(hi)));
    for (int d = d0; d <= d1; ++d) {
      const double base = std::pow(10.0, d);
      t.push_back(base);
      if (d1 - d0 <= 2 && d < d1)
        for (double m : {2.0, 5.0}) t.push_back(m * base);
    }
    return t;
  }
  const double step = niceStep((hi - lo) / 5);
  for (int k = static_cast<int>(std::ceil(lo / step - 1e-9)); k * step <= hi * (1 + 1e-9); ++k)
    t.push_back(std::abs(k * step) < 1e-12 ? 0.0 : k * step);
  return t;
}

Scale linearScale(double lo, double hi) {
  if (!std::isfinite(lo)) lo = 0;
  if (!std::isfinite(hi) || hi <= lo) hi = lo + 1;
  const double step = niceStep((hi - lo) / 5);
  return {lo, lo + std::ceil((hi - lo) / step - 1e-9) * step, false};
}

Scale logScale(double lo, double hi) {
  if (!std::isfinite(lo) || lo < 1e-6) lo = 1e-6;
  if (!std::isfinite(hi) || hi <= lo) hi = lo * 10;
  const double a = std::floor(std::log10(lo) + 1e-9), b = std::ceil(std::log10(hi) - 1e-9);
  return {std::pow(10.0, a), std::pow(10.0, std::max(b, a + 1)), true};
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::abs(v) < 0.05 ? 0.0 : v);
  return buf;
}

std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

SeriesStyle seriesStyle(std::size_t index, const std::string& name) {
  static const std::array<const char*, 7> colors = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                                    "#CC79A7", "#56B4E9", "#000000"};
  SeriesStyle st;
  st.color = colors[index % colors.size()];
  st.shape = static_cast<int>(index % 4);
  st.dashed = name.rfind("con", 0) == 0;
  return st;
}

void Svg::line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
               const std::string& extra) {
  text += "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" +
          num(y2) + "\" stroke=\"" + stroke + "\"";
  if (width != 1.0) text += " stroke-width=\"" + num(width) + "\"";
  if (!extra.empty()) text.append(" ").append(extra);
  text += "/>\n";
}

void Svg::rect(double x, double y, double w, double h, const std::string& fill,
               const std::string& stroke) {
  text += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" +
          num(h) + "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"/>\n";
}

void Svg::label(double x, double y, const std::string& t, const std::string& anchor, double size,
                const std::string& extra) {
  text += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"";
  if (anchor != "start") text += " text-anchor=\"" + anchor + "\"";
  if (size != 11.0) text += " font-size=\"" + num(size) + "\"";
  if (!extra.empty()) text.append(" ").append(extra);
  text.append(">").append(xmlEscape(t)).append("</text>\n");
}

void Svg::open(const std::string& attributes) {
  text.append("<g ").append(attributes).append(">\n");
}
void Svg::close() {
  text += "</g>\n";
}

void Panel::frame(Svg& s, const std::string& title, const std::string& ytitle) const {
  for (double t : y_.ticks()) {
    const double py = y(t);
    s.line(x0_, py, x0_ + w_, py, "#e4e4e4");
    s.line(x0_ - 4, py, x0_, py, "#333");
    s.label(x0_ - 6, py + 3.5, tickLabel(t), "end", 10);
  }
  s.rect(x0_, y0_, w_, h_, "none", "#333");
  s.label(x0_ + w_ / 2, y0_ - 8, title, "middle", 12, "font-weight=\"bold\"");
  const double cx = x0_ - 44, cy = y0_ + h_ / 2;
  s.label(cx, cy, ytitle, "middle", 10,
          "transform=\"rotate(-90 " + num(cx) + " " + num(cy) + ")\"");
}

void Panel::xAxis(Svg& s, const Scale& xs, const std::string& xtitle) const {
  for (double t : xs.ticks()) {
    const double px = x(xs.unit(t));
    s.line(px, bottom(), px, bottom() + 4, "#333");
    s.label(px, bottom() + 15, tickLabel(t), "middle", 10);
  }
  s.label(x0_ + w_ / 2, bottom() + 30, xtitle, "middle", 10);
}

void marker(Svg& s, double x, double y, const SeriesStyle& st, const std::string& cls) {
  const std::string fill = " fill=\"" + st.color + "\" class=\"" + cls + "\"/>\n";
  switch (st.shape) {
    case 1:
      s.text += "<rect x=\"" + num(x - 3.5) + "\" y=\"" + num(y - 3.5) +
                "\" width=\"7.0\" height=\"7.0\"" + fill;
      break;
    case 2:
      s.text += "<polygon points=\"" + num(x) + "," + num(y - 4.5) + " " + num(x + 4.5) + "," +
                num(y + 3.5) + " " + num(x - 4.5) + "," + num(y + 3.5) + "\"" + fill;
      break;
    case 3:
      s.text += "<polygon points=\"" + num(x) + "," + num(y - 5) + " " + num(x + 4.5) + "," +
                num(y) + " " + num(x) + "," + num(y + 5) + " " + num(x - 4.5) + "," + num(y) +
                "\"" + fill;
      break;
    default:
      s.text += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"4.0\"" + fill;
  }
}

void errorBar(Svg& s, double x, double y_low, double y_high, const std::string& color) {
  if (std::abs(y_low - y_high) < 0.5) return;
  s.line(x, y_low, x, y_high, color, 1.5);
  s.line(x - 4, y_low, x + 4, y_low, color, 1.5);
  s.line(x - 4, y_high, x + 4, y_high, color, 1.5);
}

double legend(Svg& s, double x, double y, const std::vector<std::string>& names) {
  double at = x;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const SeriesStyle st = seriesStyle(i, names[i]);
    s.line(at, y, at + 22, y, st.color, 1.5,
           st.dashed ? "stroke-dasharray=\"5 3\"" : std::string());
    marker(s, at + 11, y, st, "legend");
    s.label(at + 27, y + 4, names[i]);
    at += 27 + 7.0 * static_cast<double>(names[i].size()) + 18;
  }
  return at - x;
}

std::string document(double width, double height, const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
         num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
         "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" " +
         "fill=\"white\"/>\n" + body + "</svg>\n";
}

}  // namespace ece::viz::chart

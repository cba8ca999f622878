// A campaign report's figures as SVG (ece/viz/campaign_plots.hpp).
#include "ece/viz/campaign_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ece/io/atomic_write.hpp"
#include "ece/stats/mean_interval.hpp"
#include "ece/stats/wilson.hpp"
#include "ece/viz/chart.hpp"
#include "ece/viz/xml.hpp"

namespace ece::viz {

namespace {

using app::Json;
using namespace chart;

std::string lastToken(const std::string& pointer) {
  const auto at = pointer.rfind('/');
  return at == std::string::npos ? pointer : pointer.substr(at + 1);
}

/// A grid value as one number: itself, or the largest absolute component of a numeric vector.
double scalarOf(const Json& v) {
  if (v.is_number()) return v.get<double>();
  double best = std::nan("");
  if (v.is_array())
    for (const auto& e : v)
      if (e.is_number() && !(std::abs(e.get<double>()) <= best)) best = std::abs(e.get<double>());
  return best;
}

/// A grid value as a short label: a number, a vector by its largest component, else its JSON.
std::string shortLabel(const Json& v) {
  const double s = scalarOf(v);
  if (std::isfinite(s)) return tickLabel(s);
  std::string t = v.dump();
  if (t.size() <= 14) return t;
  std::size_t n = 13;
  while (n > 0 && (static_cast<unsigned char>(t[n]) & 0xC0) == 0x80) --n;  // a UTF-8 boundary
  return t.substr(0, n) + "…";
}

/// An axis name from its pointer: "sigma_motion" → "σ_motion", "(max over joints)" for vectors.
std::string axisTitle(const app::CampaignAxis& a) {
  std::string t = lastToken(a.pointer);
  if (t.rfind("sigma", 0) == 0) t = "σ" + t.substr(5);
  const bool vec = !a.values.empty() && a.values.front().is_array();
  return vec ? t + " (largest component)" : t;
}

std::string budgetText(const app::MergedResults& m) {
  std::string b = m.spec.name + ": ";
  if (m.spec.time_limit) b += tickLabel(*m.spec.time_limit) + " s";
  if (m.spec.max_iterations)
    b += (m.spec.time_limit ? ", " : "") + std::to_string(*m.spec.max_iterations) + " iterations";
  b += " per run, " + std::to_string(m.spec.replicates) + " seed(s) per cell, " +
       std::to_string(m.lines.size()) + "/" + std::to_string(m.expected) + " runs recorded";
  if (m.spec.trials > 0) b += ", M = " + std::to_string(m.spec.trials);
  return b;
}

/// The label of a cell's grid point along the axes other than `skip` (all axes: skip = -1).
std::string pointLabel(const app::MergedResults& m, const app::ReportCell& c, int skip) {
  std::string label;
  for (int a = 0; a < static_cast<int>(m.spec.grid.size()); ++a) {
    if (a == skip) continue;
    const std::string& ptr = m.spec.grid[static_cast<std::size_t>(a)].pointer;
    if (!c.overrides.contains(ptr)) continue;
    if (!label.empty()) label += ", ";
    label += (skip >= 0 ? lastToken(ptr) + "=" : std::string()) + shortLabel(c.overrides[ptr]);
  }
  return label;
}

std::string seriesAttrs(const std::string& panel, const std::string& planner) {
  return "class=\"series\" data-panel=\"" + panel + "\" data-planner=\"" + xmlEscape(planner) +
         "\"";
}

/// Time axis for one problem: the decades around every mean and interval end, a lower end
/// below a tenth of its mean counting as that tenth (its bar then runs to the axis).
Scale timeScale(const std::vector<const app::ReportCell*>& cells) {
  double lo = INFINITY, hi = 0;
  for (const auto* c : cells)
    for (const auto& r : c->rows) {
      if (r.times.empty()) continue;
      const auto t = stats::meanInterval(r.times);
      for (double v : {t.mean, std::max(t.low, t.mean / 10), t.high})
        if (v > 0 && std::isfinite(v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
    }
  return hi > 0 ? logScale(lo, hi) : logScale(0.01, 1.0);
}

}  // namespace

int noiseAxis(const app::CampaignSpec& spec) {
  int found = -1;
  for (int a = 0; a < static_cast<int>(spec.grid.size()); ++a) {
    const std::string& ptr = spec.grid[static_cast<std::size_t>(a)].pointer;
    if (ptr == "/sigma_motion") return a;
    if (found < 0 && lastToken(ptr).rfind("sigma", 0) == 0) found = a;
  }
  return found;
}

std::string campaignTimePlot(const app::MergedResults& m,
                             const std::vector<app::ReportCell>& cells) {
  std::vector<std::string> problems;
  for (const auto& c : cells)
    if (std::find(problems.begin(), problems.end(), c.problem) == problems.end())
      problems.push_back(c.problem);
  const auto& planners = m.spec.planners;
  const bool grid = !m.spec.grid.empty();
  const double slot = grid ? 24 : 52, gap = grid ? 16 : 0, top = 62, h = 190;
  const std::size_t columns = std::min<std::size_t>(std::max<std::size_t>(problems.size(), 1), 3);
  std::string xtitle;
  for (const auto& a : m.spec.grid) xtitle += (xtitle.empty() ? "" : ", ") + axisTitle(a);
  Svg s;
  double width = 0, x0 = 70, y0 = top;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    std::vector<const app::ReportCell*> mine;
    for (const auto& c : cells)
      if (c.problem == problems[k]) mine.push_back(&c);
    const double group = static_cast<double>(planners.size()) * slot + gap;
    const double w = std::max(170.0, static_cast<double>(mine.size()) * group);
    if (k > 0 && k % columns == 0) {
      x0 = 70;
      y0 += h + 110;
    }
    const Panel p(x0, y0, w, h, timeScale(mine));
    p.frame(s, problems[k], "planning time [s], mean ± 95 % t");
    const double inner = (w - static_cast<double>(mine.size()) * group) / 2;
    for (std::size_t g = 0; g < mine.size(); ++g) {
      const double gx = x0 + inner + static_cast<double>(g) * group + gap / 2;
      if (grid)
        s.label(gx + group / 2 - gap / 2, p.bottom() + 26, pointLabel(m, *mine[g], -1), "middle",
                10);
      if (g > 0) s.line(gx - gap / 2, p.bottom(), gx - gap / 2, p.bottom() + 4, "#333");
    }
    for (std::size_t j = 0; j < planners.size(); ++j) {
      const SeriesStyle st = seriesStyle(j, planners[j]);
      s.open(seriesAttrs("time", planners[j]));
      for (std::size_t g = 0; g < mine.size(); ++g) {
        const auto& r = mine[g]->rows[j];
        const double x = x0 + inner + static_cast<double>(g) * group + gap / 2 +
                         (static_cast<double>(j) + 0.5) * slot;
        if (!grid) s.label(x, p.bottom() + 26, planners[j], "middle", 10);
        if (r.times.empty()) continue;
        const auto t = stats::meanInterval(r.times);
        errorBar(s, x, p.y(t.low), p.y(t.high), st.color);
        marker(s, x, p.y(t.mean), st, "point");
        s.label(x, p.bottom() + 13, std::to_string(r.solved) + "/" + std::to_string(r.times.size()),
                "middle", 8, "fill=\"#555\"");
      }
      s.close();
    }
    if (grid) s.label(x0 + w / 2, p.bottom() + 42, xtitle, "middle", 10);
    x0 += w + 90;
    width = std::max(width, x0 - 70);
  }
  width = std::max(width + 10, 560.0);
  Svg head;
  legend(head, 70, 16, planners);
  head.label(10, y0 + h + 66, budgetText(m), "start", 10, "fill=\"#555\"");
  head.label(10, y0 + h + 80,
             "under each marker: solved/runs; unsolved runs count at their stop time", "start", 10,
             "fill=\"#555\"");
  return document(width, y0 + h + 90, head.text + s.text);
}

namespace {

struct SuccessPoint {
  double x = 0;
  const app::CellRow* row = nullptr;
};

/// One success panel: a line with markers and error bars per planner against the noise axis.
void successPanel(Svg& s, const Panel& p, const Scale& xs, const std::string& which,
                  const std::vector<std::string>& planners,
                  const std::vector<std::vector<SuccessPoint>>& series) {
  for (std::size_t j = 0; j < planners.size(); ++j) {
    const SeriesStyle st = seriesStyle(j, planners[j]);
    const double dx = (static_cast<double>(j) - (static_cast<double>(planners.size()) - 1) / 2) * 2;
    std::string poly;
    Svg body;
    for (const auto& pt : series[j]) {
      const auto& r = *pt.row;
      double v = 0, lo = 0, hi = 0;
      const bool at_checkpoint = which.rfind("p_success@", 0) == 0;
      if (which == "p_success" || at_checkpoint) {
        // "p_success@k": P_success at the k-th anytime checkpoint, else over the whole run.
        const std::size_t k = at_checkpoint ? std::stoul(which.substr(10)) : 0;
        const std::vector<double>* ps = &r.p_success;
        if (at_checkpoint)
          ps = k < r.checkpoint_p_success.size() ? &r.checkpoint_p_success[k] : nullptr;
        if (!ps || ps->empty()) continue;
        const auto t = stats::meanInterval(*ps);
        v = t.mean;
        lo = std::max(0.0, t.low);
        hi = std::min(1.0, t.high);
      } else {
        if (r.executions <= 0) continue;
        const auto w = stats::wilsonInterval(r.successes, r.executions);
        v = static_cast<double>(r.successes) / r.executions;
        lo = w.low;
        hi = w.high;
      }
      const double x = p.x(xs.unit(pt.x)) + dx;
      poly += num(x) + "," + num(p.y(v)) + " ";
      errorBar(body, x, p.y(lo), p.y(hi), st.color);
      marker(body, x, p.y(v), st, "point");
    }
    s.open(seriesAttrs(which, planners[j]));
    if (!poly.empty()) {
      poly.pop_back();
      s.text += "<polyline points=\"" + poly + "\" fill=\"none\" stroke=\"" + st.color +
                "\" stroke-width=\"1.5\"" + (st.dashed ? " stroke-dasharray=\"5 3\"" : "") + "/>\n";
    }
    s.text += body.text;
    s.close();
  }
}

}  // namespace

std::string campaignSuccessPlot(const app::MergedResults& m,
                                const std::vector<app::ReportCell>& cells) {
  const int axis = noiseAxis(m.spec);
  if (axis < 0) return "";
  const std::string& ptr = m.spec.grid[static_cast<std::size_t>(axis)].pointer;
  const auto& planners = m.spec.planners;
  // Panels: (problem, the other axes' point), in first-appearance order.
  std::vector<std::string> keys;
  std::vector<std::vector<std::vector<SuccessPoint>>> series;  // key → planner → points
  double xmax = 0;
  for (const auto& c : cells) {
    const std::string other = pointLabel(m, c, axis);
    const std::string key = c.problem + (other.empty() ? "" : " — " + other);
    auto at = std::find(keys.begin(), keys.end(), key);
    if (at == keys.end()) {
      keys.push_back(key);
      series.emplace_back(planners.size());
      at = keys.end() - 1;
    }
    const double x = c.overrides.contains(ptr) ? scalarOf(c.overrides[ptr]) : std::nan("");
    if (!std::isfinite(x)) continue;
    xmax = std::max(xmax, x);
    auto& per = series[static_cast<std::size_t>(at - keys.begin())];
    for (std::size_t j = 0; j < planners.size(); ++j) per[j].push_back({x, &c.rows[j]});
  }
  for (auto& per : series)
    for (auto& pts : per)
      std::stable_sort(pts.begin(), pts.end(),
                       [](const SuccessPoint& a, const SuccessPoint& b) { return a.x < b.x; });
  // 5 % room right of the largest σ, for the planners' offsets and the markers.
  const Scale xs = linearScale(0.0, xmax > 0 ? xmax * 1.05 : 1.0), ys = linearScale(0.0, 1.0);
  const std::string xtitle = axisTitle(m.spec.grid[static_cast<std::size_t>(axis)]);
  const double w = 250, h = 190, top = 62;
  const auto checkpoints = app::checkpointLabels(m.spec);  // a panel each, right of the two
  Svg s;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const double y0 = top + static_cast<double>(k) * (h + 90);
    const Panel a(70, y0, w, h, ys), b(70 + w + 90, y0, w, h, ys);
    a.frame(s, keys[k], "P_success = P(π)·N_succ/N, ± 95 % t");
    a.xAxis(s, xs, xtitle);
    successPanel(s, a, xs, "p_success", planners, series[k]);
    b.frame(s, keys[k], "executed success, ± 95 % Wilson");
    b.xAxis(s, xs, xtitle);
    successPanel(s, b, xs, "executed", planners, series[k]);
    for (std::size_t c = 0; c < checkpoints.size(); ++c) {
      const Panel pc(70 + static_cast<double>(c + 2) * (w + 90), y0, w, h, ys);
      pc.frame(s, keys[k] + " at " + checkpoints[c], "P_success at the checkpoint, ± 95 % t");
      pc.xAxis(s, xs, xtitle);
      successPanel(s, pc, xs, "p_success@" + std::to_string(c), planners, series[k]);
    }
  }
  const double bottom =
      top + static_cast<double>(std::max<std::size_t>(keys.size(), 1) - 1) * (h + 90) + h;
  Svg head;
  legend(head, 70, 16, planners);
  head.label(10, bottom + 56, budgetText(m), "start", 10, "fill=\"#555\"");
  head.label(10, bottom + 70,
             "P_success over all runs (unsolved: 0); executed: pooled executions of solved runs",
             "start", 10, "fill=\"#555\"");
  const double columns = 2.0 + static_cast<double>(checkpoints.size());
  return document(std::max(70 + columns * w + (columns - 1) * 90 + 20, 560.0), bottom + 80,
                  head.text + s.text);
}

std::vector<std::string> writeCampaignPlots(const app::MergedResults& m,
                                            const std::vector<app::ReportCell>& cells,
                                            const std::string& out) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  auto put = [&](const std::string& name, const std::string& text) {
    const std::string path = (fs::path(out) / name).string();
    io::writeFileAtomic(path, text);
    files.push_back(path);
  };
  if (m.spec.kind == "pile") {  // no planning times: the study's rates and R
    put("pile.svg", campaignPilePlot(m));
    return files;
  }
  put("time.svg", campaignTimePlot(m, cells));
  if (const std::string success = campaignSuccessPlot(m, cells); !success.empty())
    put("success.svg", success);
  return files;
}

}  // namespace ece::viz

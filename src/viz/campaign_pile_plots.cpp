// The figure of a pile campaign (ece/viz/campaign_plots.hpp, campaignPilePlot): the §7 study's
// roll and grasp success per condition, and R per object of the bin-picking orders.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "ece/stats/mean_interval.hpp"
#include "ece/stats/wilson.hpp"
#include "ece/viz/campaign_plots.hpp"
#include "ece/viz/chart.hpp"

namespace ece::viz {

namespace {

using namespace chart;

struct Counts {
  std::string label;
  int n = 0, roll = 0, grasp = 0;
  std::vector<double> attempts;  ///< orders: R per order
};

struct Group {
  std::string name;     ///< the pile file's stem ("h1"), or "orders"
  bool single = false;  ///< grasp success is "exactly one ball" (H2's measure)
  std::vector<Counts> cells;
};

/// Pile files in run order with their conditions, then one group of the order files' objects.
std::vector<Group> groups(const app::MergedResults& m) {
  std::vector<Group> out;
  Group orders{"orders", false, {}};
  std::map<std::string, std::pair<std::size_t, std::size_t>> at;
  for (const auto& l : m.lines) {
    if (l.value("status", "") == "ERROR") continue;
    const std::string file = l.value("problem", "?"), cond = l.value("condition", "");
    const bool order = cond == "order";
    if (order) {
      auto it = std::find_if(orders.cells.begin(), orders.cells.end(),
                             [&](const Counts& c) { return c.label == file; });
      if (it == orders.cells.end())
        it = orders.cells.insert(orders.cells.end(), Counts{file, 0, 0, 0, {}});
      it->attempts.push_back(l.value("attempts", 0));
      continue;
    }
    auto g = std::find_if(out.begin(), out.end(), [&](const Group& x) { return x.name == file; });
    if (g == out.end())
      g = out.insert(out.end(), Group{file, l.value("metric", "") == "grasp_success_single", {}});
    auto c = std::find_if(g->cells.begin(), g->cells.end(),
                          [&](const Counts& x) { return x.label == cond; });
    if (c == g->cells.end()) c = g->cells.insert(g->cells.end(), Counts{cond, 0, 0, 0, {}});
    ++c->n;
    c->roll += l.value("roll_success", false);
    const int held = l.value("grasped", 0);
    c->grasp += g->single ? held == 1 : held >= 1;
  }
  if (!orders.cells.empty()) out.push_back(std::move(orders));
  return out;
}

/// A condition's name under its markers, on two lines when it has a space ("light" /
/// "pile-centred": four H2 names do not fit side by side), and its count below.
void categoryLabel(Svg& s, double x, double bottom, const std::string& label, int n) {
  const auto space = label.find(' ');
  s.label(x, bottom + 14, label.substr(0, space), "middle", 9);
  double y = bottom + 26;
  if (space != std::string::npos) {
    s.label(x, y, label.substr(space + 1), "middle", 9);
    y += 12;
  }
  s.label(x, y, "n=" + std::to_string(n), "middle", 8, "fill=\"#555\"");
}

void ratePanel(Svg& s, const Panel& p, const Group& g) {
  const double n = static_cast<double>(g.cells.size());
  const char* kinds[] = {"roll", "grasp"};
  for (int j = 0; j < 2; ++j) {
    const SeriesStyle st = seriesStyle(static_cast<std::size_t>(j), kinds[j]);
    s.open(std::string("class=\"series\" data-panel=\"") + kinds[j] + "\" data-study=\"" + g.name +
           "\"");
    for (std::size_t i = 0; i < g.cells.size(); ++i) {
      const Counts& c = g.cells[i];
      if (c.n == 0) continue;
      const double x = p.x((static_cast<double>(i) + 0.5) / n) + (j == 0 ? -5 : 5);
      const int k = j == 0 ? c.roll : c.grasp;
      const auto w = stats::wilsonInterval(k, c.n);
      errorBar(s, x, p.y(w.low), p.y(w.high), st.color);
      marker(s, x, p.y(static_cast<double>(k) / c.n), st, "point");
    }
    s.close();
  }
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    const double x = p.x((static_cast<double>(i) + 0.5) / n);
    categoryLabel(s, x, p.bottom(), g.cells[i].label, g.cells[i].n);
  }
}

void ordersPanel(Svg& s, const Panel& p, const Group& g) {
  const double n = static_cast<double>(g.cells.size());
  const SeriesStyle st = seriesStyle(2, "R");
  s.open("class=\"series\" data-panel=\"R\" data-study=\"orders\"");
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    const auto t = stats::meanInterval(g.cells[i].attempts);
    const double x = p.x((static_cast<double>(i) + 0.5) / n);
    errorBar(s, x, p.y(std::max(0.0, t.low)), p.y(t.high), st.color);
    marker(s, x, p.y(t.mean), st, "point");
  }
  s.close();
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    const double x = p.x((static_cast<double>(i) + 0.5) / n);
    categoryLabel(s, x, p.bottom(), g.cells[i].label, static_cast<int>(g.cells[i].attempts.size()));
  }
}

}  // namespace

std::string campaignPilePlot(const app::MergedResults& m) {
  const auto gs = groups(m);
  const double w = 250, h = 190, top = 62;
  Svg s;
  double x0 = 70;
  for (const auto& g : gs) {
    const bool orders = g.name == "orders";
    double rmax = 1.0;
    if (orders)
      for (const auto& c : g.cells) rmax = std::max(rmax, stats::meanInterval(c.attempts).high);
    const Panel p(x0, top, w, h, linearScale(0.0, orders ? rmax : 1.0));
    if (orders) {
      p.frame(s, "bin-picking orders", "R: attempts per order, ± 95 % t");
      ordersPanel(s, p, g);
    } else {
      p.frame(s, g.name,
              g.single ? "success (grasp: exactly 1), ± 95 % Wilson"
                       : "success (grasp: at least 1), ± 95 % Wilson");
      ratePanel(s, p, g);
    }
    x0 += w + 90;
  }
  Svg head;
  legend(head, 70, 16, {"roll", "grasp"});
  head.label(10, top + h + 62,
             m.spec.name + ": " + std::to_string(m.spec.replicates) +
                 " trial(s) per condition and order(s) per object, " +
                 std::to_string(m.lines.size()) + "/" + std::to_string(m.expected) +
                 " runs recorded",
             "start", 10, "fill=\"#555\"");
  return document(std::max(x0 - 70, 560.0), top + h + 76, head.text + s.text);
}

}  // namespace ece::viz

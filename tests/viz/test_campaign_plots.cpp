// A campaign report's plots (viz/campaign_plots.hpp) and the chart scales under them: a series
// per planner with a point per cell, the success plot only along a noise axis, the same bytes
// for the same results, and results with errors, gaps or odd names drawn without a crash.
#include <catch2/catch.hpp>
#include <string>

#include "ece/viz/campaign_plots.hpp"
#include "ece/viz/chart.hpp"
#include "ece/viz/xml.hpp"

namespace ea = ece::app;
namespace ch = ece::viz::chart;

namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

ea::Json line(int index, const std::string& problem, const std::string& planner, double sigma,
              const std::string& status, double time, double p_pi, int trials, int successes) {
  ea::Json l = {{"key", problem + "/" + planner + "/" + std::to_string(index)},
                {"index", index},
                {"problem", problem},
                {"planner", planner},
                {"overrides", {{"/sigma_motion", {sigma, sigma}}}},
                {"status", status},
                {"time", time},
                {"p_pi", p_pi}};
  if (trials > 0) l["execution"] = {{"trials", trials}, {"successes", successes}};
  return l;
}

/// Two planners × σ ∈ {0.1, 0.2} × 2 replicates on one problem; "concerrt" fails at σ 0.2.
ea::MergedResults sigmaCampaign() {
  ea::MergedResults m;
  m.spec.name = "plots_test";
  m.spec.planners = {"cerrt", "concerrt"};
  m.spec.grid = {{"/sigma_motion", {ea::Json{0.1, 0.1}, ea::Json{0.2, 0.2}}}};
  m.spec.replicates = 2;
  m.spec.max_iterations = 100;
  m.spec.trials = 10;
  int i = 0;
  for (const std::string planner : {"cerrt", "concerrt"})
    for (double sigma : {0.1, 0.2})
      for (int r = 0; r < 2; ++r) {
        const bool ok = planner == "cerrt" || sigma < 0.15;
        m.lines.push_back(line(i++, "maze", planner, sigma, ok ? "EXACT_SOLUTION" : "TIMEOUT",
                               0.5 + r, ok ? 0.9 : 0.0, ok ? 10 : 0, ok ? 8 : 0));
      }
  m.expected = i;
  return m;
}

}  // namespace

TEST_CASE("chart: log and linear scales round out to ticks and clamp") {
  const auto lg = ch::logScale(0.013, 4.2);
  CHECK(lg.lo == Approx(0.01));
  CHECK(lg.hi == Approx(10.0));
  CHECK(lg.ticks().size() == 4);                    // decades only over three decades
  CHECK(ch::logScale(0.2, 3).ticks().size() == 7);  // 0.1 0.2 0.5 1 2 5 10
  const auto li = ch::linearScale(0.0, 0.105);
  CHECK(li.hi == Approx(0.125));
  CHECK(li.ticks().size() == 6);
  CHECK(li.unit(-1.0) == 0.0);
  CHECK(li.unit(1.0) == 1.0);
  CHECK(li.unit(std::nan("")) == 0.0);
  CHECK(lg.unit(0.0) == 0.0);                 // a time of 0 on a log axis sits at its lower end
  CHECK(ch::linearScale(1.0, 1.0).hi > 1.0);  // degenerate ranges still have a width
  CHECK(ece::viz::xmlEscape("a<b&\"c\">") == "a&lt;b&amp;&quot;c&quot;&gt;");
}

TEST_CASE("campaign plots: a series per planner, a point per cell, the same bytes twice") {
  const auto m = sigmaCampaign();
  const auto cells = ea::reportCells(m);
  REQUIRE(cells.size() == 2);
  CHECK(cells[0].rows[0].p_success == std::vector<double>{0.9, 0.9});
  CHECK(cells[1].rows[1].p_success == std::vector<double>{0.0, 0.0});
  const std::string time = ece::viz::campaignTimePlot(m, cells);
  CHECK(time.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(count(time, "class=\"series\"") == 2);
  CHECK(count(time, "data-planner=\"concerrt\"") == 1);
  CHECK(count(time, "class=\"point\"") == 4);  // 2 planners × 2 grid points
  CHECK(count(time, "2/2") == 3);              // solved/runs under the markers
  CHECK(count(time, "0/2") == 1);
  const std::string success = ece::viz::campaignSuccessPlot(m, cells);
  CHECK(count(success, "class=\"series\"") == 4);  // P_success and executed per planner
  CHECK(count(success, "data-panel=\"p_success\"") == 2);
  // P_success: 2 points per planner; executed: 2 for cerrt, 1 for concerrt (no executions at 0.2)
  CHECK(count(success, "class=\"point\"") == 7);
  CHECK(count(success, "stroke-dasharray") >= 2);  // the contingent planner's lines are dashed
  CHECK(ece::viz::campaignTimePlot(m, ea::reportCells(m)) == time);
  CHECK(ece::viz::campaignSuccessPlot(m, ea::reportCells(m)) == success);
  CHECK(time.size() < 30000);
  CHECK(success.size() < 30000);
}

TEST_CASE("campaign plots: the success plot follows a noise axis, and only one") {
  ea::CampaignSpec spec;
  CHECK(ece::viz::noiseAxis(spec) == -1);
  spec.grid = {{"/planner/gamma", {0.3, 0.6}}};
  CHECK(ece::viz::noiseAxis(spec) == -1);
  spec.grid.push_back({"/start/sigma_init", {ea::Json{0.1, 0.1}}});
  CHECK(ece::viz::noiseAxis(spec) == 1);
  spec.grid.push_back({"/sigma_motion", {ea::Json{0.1, 0.1}}});
  CHECK(ece::viz::noiseAxis(spec) == 2);  // σ_motion first, as in the paper's figure
  auto m = sigmaCampaign();
  m.spec.grid = {{"/planner/gamma", {0.3}}};
  for (auto& l : m.lines) l["overrides"] = {{"/planner/gamma", 0.3}};
  CHECK(ece::viz::campaignSuccessPlot(m, ea::reportCells(m)).empty());
  CHECK(count(ece::viz::campaignTimePlot(m, ea::reportCells(m)), "class=\"point\"") == 2);
}

TEST_CASE("campaign plots: errors, gaps and odd names are drawn without a crash") {
  auto m = sigmaCampaign();
  m.spec.planners.push_back("never<run>");
  for (auto& l : m.lines)
    if (l["planner"] == "concerrt") {
      l["status"] = "ERROR";
      l.erase("execution");
    }
  m.lines[0]["problem"] = "a&b";
  m.lines[1].erase("time");
  m.lines[2]["overrides"]["/sigma_motion"] = "not a number";
  const auto cells = ea::reportCells(m);
  const std::string time = ece::viz::campaignTimePlot(m, cells);
  const std::string success = ece::viz::campaignSuccessPlot(m, cells);
  CHECK(count(time, "data-planner=\"never&lt;run&gt;\"") >= 1);
  CHECK(time.find("a&amp;b") != std::string::npos);
  CHECK(time.find("nan") == std::string::npos);
  CHECK(success.find("nan") == std::string::npos);
  CHECK(time.find("inf") == std::string::npos);
  ea::MergedResults empty;
  empty.spec.name = "empty";
  const std::string none = ece::viz::campaignTimePlot(empty, {});
  CHECK(none.find("</svg>") != std::string::npos);
  CHECK(count(none, "class=\"point\"") == 0);
}

TEST_CASE("chart: escaped text is XML: markup and control characters replaced") {
  CHECK(ece::viz::xmlEscape(std::string("a\x01") + "b\tc") == "a?b\tc");
}

// ece/app/campaign_report.hpp — a campaign's results merged from its shards and summarised:
// markdown tables with 95 % intervals and OMPL benchmark logs (Planner Arena's input).
//
// Usage (link ece::app):
//   auto merged = ece::app::mergeResults({"results/a", "results/b"});  // refuses mixed specs
//   ece::app::writeReport(merged, "report/");  // summary.md, report.json, one .log per cell
//
// A cell is (problem, grid point); its rows are the planners. Planning times are means with a
// Student-t interval, solved rates and executed success Wilson intervals (stats/).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ece/app/campaign.hpp"

namespace ece::app {

struct MergedResults {
  CampaignSpec spec;
  std::vector<Json> lines;  ///< one per run, in run-index order
  int expected = 0;         ///< runs the spec expands to
  std::vector<std::string> dirs;
};

/// Reads every results*.jsonl of the directories; throws std::invalid_argument when they hold
/// different specs (fingerprints) or one run twice (naming the key and both files).
MergedResults mergeResults(const std::vector<std::string>& dirs);

/// Aggregates of one planner in one cell.
struct CellRow {
  std::string planner;
  int runs = 0, solved = 0, errors = 0;
  std::vector<double> times, p_pi;
  /// Per run without error: P(π) when solved, else 0; their mean is the paper's P_success =
  /// P(π) · N_succ / N (§8).
  std::vector<double> p_success;
  int executions = 0, successes = 0;  ///< pooled over the solved runs
  /// Per anytime checkpoint (the spec's order): per run without error, P(π) there when solved
  /// there, else 0 (P_success at that checkpoint), and how many were solved there.
  std::vector<std::vector<double>> checkpoint_p_success;
  std::vector<int> checkpoint_solved;
  std::vector<const Json*> lines;
};

struct ReportCell {
  std::string problem;
  std::string label;          ///< the grid point, "sigma_motion=[0.1,0.1]" ("" without a grid)
  Json overrides;             ///< pointer → value
  std::vector<CellRow> rows;  ///< in the spec's planner order
};

std::vector<ReportCell> reportCells(const MergedResults& m);

/// The OMPL benchmark log of one cell (OMPL 1.5.2's Benchmark::saveResultsToStream layout, as
/// ompl_benchmark_statistics reads it): experiment header, the status enum, one block per
/// planner with one row per run.
std::string omplLog(const MergedResults& m, const ReportCell& cell);

/// The checkpoints' column titles: "10 s" or "1000 it." (empty without checkpoints).
std::vector<std::string> checkpointLabels(const CampaignSpec& spec);

/// Kind "pile": roll and grasp success per study condition with Wilson 95 % intervals, and R
/// (attempts per order) per object with a Student-t 95 % interval (campaign_pile_report.cpp).
std::string pileSummaryMarkdown(const MergedResults& m);

/// Markdown tables, one per cell.
std::string summaryMarkdown(const MergedResults& m, const std::vector<ReportCell>& cells);

/// Writes OUT/summary.md, OUT/report.json and OUT/<problem>[-<k>].log for every cell; returns
/// the files written.
std::vector<std::string> writeReport(const MergedResults& m, const std::string& out);

}  // namespace ece::app

// ece/viz/campaign_plots.hpp — a campaign report's figures as SVG, in the layouts of the paper's:
// planning time per planner and problem (Fig. 5, bottom row) and success against motion noise
// (the 7-DOF figure). Compiled in ece::viz (src/viz/campaign_plots.cpp); the bytes depend only on
// the merged results.
//
// Usage (link ece::viz):
//   auto merged = ece::app::mergeResults({"results/"});
//   auto cells = ece::app::reportCells(merged);
//   ece::viz::writeCampaignPlots(merged, cells, "report/");  // time.svg [, success.svg]
//
// Every series is an SVG group <g class="series" data-panel="time|p_success|executed"
// data-planner="..."> whose markers have class "point", so a test (or a script) can count them.
#pragma once

#include <string>
#include <vector>

#include "ece/app/campaign_report.hpp"

namespace ece::viz {

/// The grid axis that holds motion or initial noise: "/sigma_motion" if the grid varies it, else
/// the first pointer whose last token starts with "sigma"; -1 when there is none.
int noiseAxis(const app::CampaignSpec& spec);

/// Planning time, mean with its Student-t 95 % interval (clipped to the axis), one panel per
/// problem on a log axis, a group per grid point, a marker per planner; solved counts under the
/// markers. Unsolved runs count at their stop time, as in the summary.
std::string campaignTimePlot(const app::MergedResults& m,
                             const std::vector<app::ReportCell>& cells);

/// Success against the noise axis (its largest component when a vector), per problem (and point
/// of the other grid axes) two panels: the paper's P_success = P(π) · N_succ / N, mean with a
/// t interval clipped to [0, 1], and the executed success of the solved runs, pooled, with its
/// Wilson interval. "" when the grid varies no noise (noiseAxis < 0).
std::string campaignSuccessPlot(const app::MergedResults& m,
                                const std::vector<app::ReportCell>& cells);

/// Kind "pile": a panel per pile file with roll and grasp success per condition (Wilson 95 %
/// intervals; series data-panel "roll" and "grasp"), and a panel of R per object (mean with a
/// Student-t 95 % interval; data-panel "R") when the campaign has orders
/// (src/viz/campaign_pile_plots.cpp).
std::string campaignPilePlot(const app::MergedResults& m);

/// Writes OUT/time.svg and, when the grid varies a noise parameter, OUT/success.svg (with a
/// panel per anytime checkpoint), atomically; kind "pile": OUT/pile.svg. Returns the paths.
std::vector<std::string> writeCampaignPlots(const app::MergedResults& m,
                                            const std::vector<app::ReportCell>& cells,
                                            const std::string& out);

}  // namespace ece::viz

// Anytime checkpoints of a campaign run (docs/campaigns.md): a run's status and P(π) at given
// times or iteration counts, read off the changes of P(π) its solver reported.
#include <algorithm>
#include <cstdint>
#include <string>

#include "ece/app/campaign.hpp"

namespace ece::app {

Json campaignCheckpoints(const CampaignSpec& spec, const Json& line,
                         std::vector<TracePoint> trace) {
  // Non-decreasing from the end: each estimate at most every later one (see campaign.hpp).
  for (std::size_t i = trace.size(); i-- > 1;)
    trace[i - 1].p_pi = std::min(trace[i - 1].p_pi, trace[i].p_pi);
  const bool by_time = !spec.checkpoints.empty();
  const double end_time = line.value("time", 0.0);
  const auto end_iterations = line.value("iterations", std::int64_t{0});
  const std::size_t n = by_time ? spec.checkpoints.size() : spec.checkpoint_iterations.size();
  Json out = Json::array();
  for (std::size_t k = 0; k < n; ++k) {
    Json c = Json::object();
    const double t = by_time ? spec.checkpoints[k] : 0.0;
    const std::int64_t it = by_time ? 0 : spec.checkpoint_iterations[k];
    if (by_time)
      c["t"] = t;
    else
      c["iterations"] = it;
    // A run that ended by then (solved, or out of budget) is at its final state.
    if (by_time ? end_time <= t : end_iterations <= it) {
      c["status"] = line.value("status", "UNKNOWN");
      c["p_pi"] = line.value("p_pi", 0.0);
      if (by_time) c["iterations"] = end_iterations;
      out.push_back(std::move(c));
      continue;
    }
    const TracePoint* last = nullptr;  // the last change at or before the checkpoint
    for (const auto& p : trace)
      if (by_time ? p.seconds <= t : p.iterations <= it) last = &p;
    const double p = last ? last->p_pi : 0.0;
    // Still searching: what the planner would have said stopped here (OMPL's statuses).
    c["status"] = p > 0.0 ? "APPROXIMATE_SOLUTION" : "TIMEOUT";
    c["p_pi"] = p;
    if (by_time) c["iterations"] = last ? Json(last->iterations) : Json(nullptr);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ece::app

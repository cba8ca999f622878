// ece/planning/progress.hpp — what an anytime solve reports while it runs.
//
// Usage:
//   ece::app::SolveOptions o;  o.planner = "concerrt";
//   o.progress = [&](const ece::planning::ProgressPoint& p) { trace.push_back(p); };
//   // (or ContingentSettings::observer on a planner built by hand)
#pragma once

#include <cstdint>
#include <functional>

namespace ece::planning {

/// A change of the verified P(π) during a solve: when (seconds since solve began), after how
/// many iterations, and the new value. The anytime checkpoints of a campaign are read off these
/// (docs/campaigns.md).
struct ProgressPoint {
  double seconds = 0.0;
  std::int64_t iterations = 0;
  double p_pi = 0.0;
};
using ProgressObserver = std::function<void(const ProgressPoint&)>;

}  // namespace ece::planning

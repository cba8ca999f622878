// ece/core/defaults.hpp — the defaults that several layers' settings share, stated once.
//
// Usage:
//   struct MySettings { double step = ece::core::kDefaultStep; };
//
// The problem file's parameters (scene::PlannerParams), the planner's settings
// (planning::PlannerSettings) and the simulation's (policy::SimulationSettings) all start from
// these, so a default cannot drift between them.
#pragma once

namespace ece::core {

/// δ: joint-space simulation step (rad or m per step).
inline constexpr double kDefaultStep = 0.005;
/// Contact security margin: bodies within this distance touch (m).
inline constexpr double kDefaultMargin = 1e-3;

}  // namespace ece::core

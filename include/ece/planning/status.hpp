// ece/planning/status.hpp — planner outcome in OMPL's PlannerStatus vocabulary.
//
// Usage:
//   ece::planning::PlannerTerminationCondition ptc(10.0);   // core/termination.hpp
//   if (status == ece::planning::PlannerStatus::EXACT_SOLUTION) ...;
//   std::cout << ece::planning::statusName(status);   // "EXACT_SOLUTION"
#pragma once

#include <string_view>

#include "ece/core/termination.hpp"

namespace ece::planning {

/// When to stop (core/termination.hpp); planning code spells it as OMPL does.
using core::PlannerTerminationCondition;
using core::StopReason;
using core::stopReasonName;

/// Same order as ompl::base::PlannerStatus::StatusType, so logs can store the number.
enum class PlannerStatus {
  UNKNOWN,
  INVALID_START,
  INVALID_GOAL,
  UNRECOGNIZED_GOAL_TYPE,
  TIMEOUT,
  APPROXIMATE_SOLUTION,
  EXACT_SOLUTION,
  CRASH,
  ABORT,
  INFEASIBLE
};

inline std::string_view statusName(PlannerStatus s) {
  constexpr std::string_view names[] = {"UNKNOWN",        "INVALID_START",
                                        "INVALID_GOAL",   "UNRECOGNIZED_GOAL_TYPE",
                                        "TIMEOUT",        "APPROXIMATE_SOLUTION",
                                        "EXACT_SOLUTION", "CRASH",
                                        "ABORT",          "INFEASIBLE"};
  return names[static_cast<int>(s)];
}

}  // namespace ece::planning

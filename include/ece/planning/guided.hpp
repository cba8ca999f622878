// ece/planning/guided.hpp — the workspace-guided planners of paper §6.3 as Planner compositions.
//
// Usage:
//   using T = ece::planning::PlannerTraits<PlanarGripper, AnySensor, AnyNoise<2>>;
//   ece::planning::Ceet<T> planner(robot, scene, sensor, noise, problem, settings);
//   auto status = planner.solve(ece::planning::PlannerTerminationCondition(30.0));
//
// CET restricts CERRT's samples to S; CEET expands toward the next sphere (Algorithm 3). The
// contingent ConCET and ConCEET pair the same expansions with ConCERRT's ContactPartition.
#pragma once

#include "ece/planning/expand_ceet.hpp"
#include "ece/planning/expand_cet.hpp"
#include "ece/planning/partition.hpp"
#include "ece/planning/planner.hpp"

namespace ece::planning {

template <class T>
using Cet = Planner<T, CetExpand, NoPartition>;
template <class T>
using Ceet = Planner<T, CeetExpand, NoPartition>;
template <class T>
using ConCet = Planner<T, CetExpand, ContactPartition>;
template <class T>
using ConCeet = Planner<T, CeetExpand, ContactPartition>;

}  // namespace ece::planning

// ece/sequencing/sequence_guided.hpp — the planners guided by the ECE sequence Π (paper §3.1,
// sub-problem 2) as compositions of the one Planner template, and their variant tags.
//
// Usage:
//   using T = ece::planning::PlannerTraits<PlanarGripper, AnySensor, AnyNoise<2>>;
//   ece::sequencing::Cesrt<T> planner(robot, scene, sensor, noise, problem, settings);
//   auto status = planner.solve(ece::planning::PlannerTerminationCondition(30.0));
//
// Names in the paper's dialect: CE (contact-exploiting) + S (guided by the ECE Sequence) + RRT,
// as CERRT, CET and CEET; the contingent one takes the "Con" prefix as ConCERRT, ConCET and
// ConCEET do. They live here, not in planning/variants.hpp, because the Expand reads the ECE
// graph, and sequencing sits above planning (docs/architecture.md).
#pragma once

#include "ece/planning/partition.hpp"
#include "ece/planning/planner.hpp"
#include "ece/sequencing/expand_sequence.hpp"

namespace ece::sequencing {

template <class T>
using Cesrt = planning::Planner<T, SequenceExpand, planning::NoPartition>;
template <class T>
using ConCesrt = planning::Planner<T, SequenceExpand, planning::ContactPartition>;

/// Variant tags (planning/variants.hpp's shape) for type lists and `ece plan --planner`.
struct CesrtVariant {
  template <class T>
  using Planner = Cesrt<T>;
  static constexpr const char* kName = "cesrt";  // §3.1 sub-problem 2, conformant (Alg. 1)
};
struct ConCesrtVariant {
  template <class T>
  using Planner = ConCesrt<T>;
  static constexpr const char* kName = "concesrt";  // §3.1 sub-problem 2, contingent (Alg. 2)
};

}  // namespace ece::sequencing

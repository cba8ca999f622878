// ece/planning/planner.hpp — the one spelling of every contact-exploiting belief-space planner.
//
// Usage:
//   using T = ece::planning::PlannerTraits<R, ece::sensing::TactileSensor,
//                                          ece::policy::AnyNoise<2>>;
//   ece::planning::Cerrt<T> planner(robot, scene, sensor, noise, problem, settings);
//   auto status = planner.solve(ece::planning::PlannerTerminationCondition(10.0));
//   if (status == ece::planning::PlannerStatus::EXACT_SOLUTION) use(planner.solutionPath());
//
// Planner<T, Expand, Partition> composes a variant at compile time: Expand picks (b_near, u,
// q_rand) and Partition decides validity and splitting. The Partition's concept picks the
// algorithm: a ConformantPartition runs Algorithm 1 (ConformantSolver: a tree and a path), a
// ContingentPartition runs Algorithm 2 (ContingentSolver: a forest and a policy graph). Both
// share one BeliefSpace (belief_space.hpp). The workspace-guided CET/CEET expansions are in
// guided.hpp.
#pragma once

#include "ece/planning/conformant_solver.hpp"
#include "ece/planning/contingent_solver.hpp"
#include "ece/planning/expand.hpp"
#include "ece/planning/partition.hpp"

namespace ece::planning {

/// The solver a Partition policy selects.
template <class T, class E, class P>
struct SolverFor;
template <class T, class E, class P>
requires ConformantPartition<P, T>
struct SolverFor<T, E, P> {
  using type = ConformantSolver<T, E, P>;
};
template <class T, class E, class P>
requires ContingentPartition<P, T>
struct SolverFor<T, E, P> {
  using type = ContingentSolver<T, E, P>;
};

template <class T, template <class> class Expand = RandomExpand,
          template <class> class Partition = NoPartition>
class Planner : public SolverFor<T, Expand<T>, Partition<T>>::type {
 public:
  using Solver = typename SolverFor<T, Expand<T>, Partition<T>>::type;
  static_assert(ExpandPolicy<Expand<T>, T>, "Expand must model ExpandPolicy");
  static_assert(PartitionPolicy<Partition<T>, T>, "Partition must model PartitionPolicy");
  using Solver::Solver;
};

/// CERRT (paper §4.2, Alg. 1): random expansion, conformant validity.
template <class T>
using Cerrt = Planner<T, RandomExpand, NoPartition>;

/// ConCERRT (paper §5, Alg. 2): random expansion, contact-partitioned contingencies.
template <class T>
using ConCerrt = Planner<T, RandomExpand, ContactPartition>;
/// ConCERRT whose partitions never drop mass (P(π) = 1 reachable; partition.hpp).
template <class T>
using ConCerrtStrict = Planner<T, RandomExpand, StrictContactPartition>;

}  // namespace ece::planning

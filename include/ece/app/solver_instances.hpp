// ece/app/solver_instances.hpp — the solvers compiled once into ece::app: Algorithms 1 and 2 for
// every bundled robot × (Expand, Partition), and the belief space each robot's solvers share.
//
// Usage (app/instances.hpp includes this; include it alone to name a compiled solver):
//   #include "ece/app/solver_instances.hpp"
//   using T = ece::app::ProblemTraits<ece::robot::BarrettWam>;
//   ece::planning::ConformantSolver<T, ece::planning::CetExpand<T>, ece::planning::NoPartition<T>>
//   s(...);
//
// The solvers' members are defined out of their classes (*.hxx), so these explicit
// instantiation declarations keep every includer from instantiating them again; the
// definitions are in src/app (one generated file per robot × solver, built in parallel). This
// header names no Planner: the algorithms do not depend on the composition (planner.hpp), so
// editing it rebuilds the compositions of app/instances.hpp, not the solvers.
#pragma once

#include "ece/planning/belief_space.hpp"
#include "ece/planning/conformant_solver.hpp"
#include "ece/planning/contingent_solver.hpp"
#include "ece/planning/expand.hpp"
#include "ece/planning/expand_ceet.hpp"
#include "ece/planning/expand_cet.hpp"
#include "ece/planning/partition.hpp"
#include "ece/planning/tree.hpp"
#include "ece/policy/noise.hpp"
#include "ece/robot/planar_gripper.hpp"
#include "ece/robot/wam.hpp"
#include "ece/sensing/any_sensor.hpp"
#include "ece/sequencing/expand_sequence.hpp"

namespace ece::app {

/// The traits of every problem-file planner: the sensor and noise are chosen at run time.
template <class R>
using ProblemTraits = planning::PlannerTraits<R, sensing::AnySensor, policy::AnyNoise<R::kDof>>;

}  // namespace ece::app

// KW is `extern template` (declaration) or `template` (definition, in src/app). NS is the
// namespace of the Expand: planning, or sequencing for the Π-guided one (it reads the ECE graph,
// and sequencing sits above planning).
#define ECE_APP_SOLVER_IN(KW, R, Solver, NS, Expand, Partition)                     \
  KW class ::ece::planning::Solver<::ece::app::ProblemTraits<R>,                    \
                                   ::ece::NS::Expand<::ece::app::ProblemTraits<R>>, \
                                   ::ece::planning::Partition<::ece::app::ProblemTraits<R>>>
#define ECE_APP_SOLVER(KW, R, Solver, Expand, Partition) \
  ECE_APP_SOLVER_IN(KW, R, Solver, planning, Expand, Partition)
#define ECE_APP_ROBOT_SOLVERS(KW, R)                                                   \
  KW class ::ece::planning::BeliefSpace<::ece::app::ProblemTraits<R>>;                 \
  ECE_APP_SOLVER(KW, R, ConformantSolver, RandomExpand, NoPartition);                  \
  ECE_APP_SOLVER(KW, R, ConformantSolver, CetExpand, NoPartition);                     \
  ECE_APP_SOLVER(KW, R, ConformantSolver, CeetExpand, NoPartition);                    \
  ECE_APP_SOLVER(KW, R, ContingentSolver, RandomExpand, ContactPartition);             \
  ECE_APP_SOLVER(KW, R, ContingentSolver, RandomExpand, StrictContactPartition);       \
  ECE_APP_SOLVER(KW, R, ContingentSolver, CetExpand, ContactPartition);                \
  ECE_APP_SOLVER(KW, R, ContingentSolver, CeetExpand, ContactPartition);               \
  ECE_APP_SOLVER_IN(KW, R, ConformantSolver, sequencing, SequenceExpand, NoPartition); \
  ECE_APP_SOLVER_IN(KW, R, ContingentSolver, sequencing, SequenceExpand, ContactPartition)

// Declared here for every includer; src/app defines each after this declaration.
ECE_APP_ROBOT_SOLVERS(extern template, ::ece::robot::PlanarGripper);
ECE_APP_ROBOT_SOLVERS(extern template, ::ece::robot::BarrettWam);

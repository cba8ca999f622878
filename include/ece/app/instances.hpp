// ece/app/instances.hpp — the planners compiled once into ece::app: every bundled robot × variant.
//
// Usage (any translation unit that links ece::app; app/problem_setup.hpp includes this):
//   #include "ece/app/instances.hpp"
//   ece::planning::Cerrt<ece::app::ProblemTraits<ece::robot::PlanarGripper>> planner(...);
//   planner.solve(ptc);   // links to the compiled instance; this unit does not instantiate it
//
// The solvers' members are defined out of their classes (*.hxx), so these explicit
// instantiation declarations keep every includer from instantiating them again; the
// definitions are in src/app (one generated file per robot × variant, built in parallel).
// A planner for another robot or sensor type is instantiated where it is used, header-only.
#pragma once

#include "ece/app/solve.hpp"
#include "ece/planning/guided.hpp"
#include "ece/planning/planner.hpp"
#include "ece/planning/variants.hpp"
#include "ece/robot/planar_gripper.hpp"
#include "ece/robot/wam.hpp"
#include "ece/sensing/any_sensor.hpp"

namespace ece::app {

/// The traits of every problem-file planner: the sensor and noise are chosen at run time.
template <class R>
using ProblemTraits = planning::PlannerTraits<R, sensing::AnySensor, policy::AnyNoise<R::kDof>>;

/// The variants solveProblem dispatches to (and "rrt": CERRT with the baseline settings).
using BundledVariants =
    planning::VariantList<planning::CerrtVariant, planning::ConCerrtVariant,
                          planning::ConCerrtStrictVariant, planning::CetVariant,
                          planning::CeetVariant, planning::ConCetVariant, planning::ConCeetVariant>;

/// Solve `problem` with variant V on `robot` (src/app/solve_variant.hxx).
template <class V, class R>
SolveResult solveVariant(const R& robot, const scene::Problem& problem, const SolveOptions& o);

}  // namespace ece::app

// KW is `extern template` (declaration) or `template` (definition, in src/app).
#define ECE_APP_SOLVER(KW, R, Solver, Expand, Partition)                                  \
  KW class ::ece::planning::Solver<::ece::app::ProblemTraits<R>,                          \
                                   ::ece::planning::Expand<::ece::app::ProblemTraits<R>>, \
                                   ::ece::planning::Partition<::ece::app::ProblemTraits<R>>>
#define ECE_APP_SOLVE_VARIANT(KW, R, V)                                 \
  KW ece::app::SolveResult ece::app::solveVariant<ece::planning::V, R>( \
      const R&, const ece::scene::Problem&, const ece::app::SolveOptions&)
#define ECE_APP_ROBOT_INSTANCES(KW, R)                                           \
  KW class ::ece::planning::BeliefSpace<::ece::app::ProblemTraits<R>>;           \
  ECE_APP_SOLVER(KW, R, ConformantSolver, RandomExpand, NoPartition);            \
  ECE_APP_SOLVER(KW, R, ConformantSolver, CetExpand, NoPartition);               \
  ECE_APP_SOLVER(KW, R, ConformantSolver, CeetExpand, NoPartition);              \
  ECE_APP_SOLVER(KW, R, ContingentSolver, RandomExpand, ContactPartition);       \
  ECE_APP_SOLVER(KW, R, ContingentSolver, RandomExpand, StrictContactPartition); \
  ECE_APP_SOLVER(KW, R, ContingentSolver, CetExpand, ContactPartition);          \
  ECE_APP_SOLVER(KW, R, ContingentSolver, CeetExpand, ContactPartition);         \
  ECE_APP_SOLVE_VARIANT(KW, R, CerrtVariant);                                    \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCerrtVariant);                                 \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCerrtStrictVariant);                           \
  ECE_APP_SOLVE_VARIANT(KW, R, CetVariant);                                      \
  ECE_APP_SOLVE_VARIANT(KW, R, CeetVariant);                                     \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCetVariant);                                   \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCeetVariant)

// Declared here for every includer; src/app defines each after this declaration.
ECE_APP_ROBOT_INSTANCES(extern template, ::ece::robot::PlanarGripper);
ECE_APP_ROBOT_INSTANCES(extern template, ::ece::robot::BarrettWam);

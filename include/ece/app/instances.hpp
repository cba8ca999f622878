// ece/app/instances.hpp — what ece::app compiles once for every bundled robot × variant: the
// composed planners' solveVariant, plan/tree JSON and policy executions (and the one-particle
// simulation they step with), over the solvers of app/solver_instances.hpp.
//
// Usage (any translation unit that links ece::app; app/problem_setup.hpp includes this):
//   #include "ece/app/instances.hpp"
//   ece::planning::Cerrt<ece::app::ProblemTraits<ece::robot::PlanarGripper>> planner(...);
//   planner.solve(ptc);   // links to the compiled instance; this unit does not instantiate it
//   auto plan = ece::app::planJson(planner);                   // compiled too
//
// Explicit instantiation declarations: an includer instantiates none of these again. The
// definitions are in src/app: the solvers one generated file per robot × solver, the rest one
// generated file per robot (the compositions, which depend on planning/planner.hpp). A planner
// for another robot or sensor type is instantiated where it is used, header-only.
#pragma once

#include "ece/app/execution.hpp"
#include "ece/app/plan_json.hpp"
#include "ece/app/solve.hpp"
#include "ece/app/solver_instances.hpp"
#include "ece/planning/guided.hpp"
#include "ece/planning/planner.hpp"
#include "ece/planning/variants.hpp"
#include "ece/sequencing/sequence_guided.hpp"

namespace ece::app {

/// The variants solveProblem dispatches to (and "rrt": CERRT with the baseline settings).
using BundledVariants =
    planning::VariantList<planning::CerrtVariant, planning::ConCerrtVariant,
                          planning::ConCerrtStrictVariant, planning::CetVariant,
                          planning::CeetVariant, planning::ConCetVariant, planning::ConCeetVariant,
                          sequencing::CesrtVariant, sequencing::ConCesrtVariant>;

/// Solve `problem` with variant V on `robot` (src/app/solve_variant.hxx).
template <class V, class R>
SolveResult solveVariant(const R& robot, const scene::Problem& problem, const SolveOptions& o);

}  // namespace ece::app

// KW is `extern template` (declaration) or `template` (definition, in src/app).
// NS: the namespace of the variant tag (planning; sequencing for the Π-guided ones).
#define ECE_APP_SOLVE_VARIANT_IN(KW, R, NS, V)                    \
  KW ece::app::SolveResult ece::app::solveVariant<ece::NS::V, R>( \
      const R&, const ece::scene::Problem&, const ece::app::SolveOptions&)
#define ECE_APP_SOLVE_VARIANT(KW, R, V) ECE_APP_SOLVE_VARIANT_IN(KW, R, planning, V)
// The planner type of variant V on robot R, and what every caller does with one: its plan and
// tree JSON (each variant) and its policy's executions (the contingent ones).
#define ECE_APP_PLANNER_IN(R, NS, V) ::ece::NS::V::Planner<::ece::app::ProblemTraits<R>>
#define ECE_APP_PLANNER(R, V) ECE_APP_PLANNER_IN(R, planning, V)
#define ECE_APP_PLANNER_JSON_IN(KW, R, NS, V)                           \
  KW ::ece::app::Json ece::app::planJson<ECE_APP_PLANNER_IN(R, NS, V)>( \
      const ECE_APP_PLANNER_IN(R, NS, V)&);                             \
  KW ::ece::app::Json ece::app::treeJson<ECE_APP_PLANNER_IN(R, NS, V)>( \
      const ECE_APP_PLANNER_IN(R, NS, V)&)
#define ECE_APP_PLANNER_JSON(KW, R, V) ECE_APP_PLANNER_JSON_IN(KW, R, planning, V)
#define ECE_APP_EXECUTE_CONTINGENT_IN(KW, R, NS, V)                                         \
  KW ::ece::app::ExecutionReport ece::app::executeContingent<ECE_APP_PLANNER_IN(R, NS, V)>( \
      const ECE_APP_PLANNER_IN(R, NS, V)&, const ::ece::app::ExecuteOptions&)
#define ECE_APP_EXECUTE_CONTINGENT(KW, R, V) ECE_APP_EXECUTE_CONTINGENT_IN(KW, R, planning, V)
// The execution loop of a policy graph, shared by every contingent variant on robot R.
#define ECE_APP_EXECUTE_POLICY(KW, R)                                                       \
  KW ::ece::app::ExecutionReport                                                            \
  ece::app::executePolicy<::ece::app::ProblemTraits<R>::Context, ::ece::sensing::AnySensor, \
                          ::ece::planning::PolicyGraph<::ece::app::ProblemTraits<R>>>(      \
      const ::ece::app::ProblemTraits<R>::Context&, const ::ece::sensing::AnySensor&,       \
      const ::ece::planning::PolicyGraph<::ece::app::ProblemTraits<R>>&,                    \
      const ::ece::planning::PlanningProblem<R::Configuration>&,                            \
      const ::ece::app::ExecuteOptions&)
// One particle through one action (the step of that loop). Compiled here too: a caller that
// simulates by hand (bench_variants' execution diagnosis) otherwise instantiates every local
// policy's motion code for each robot again.
#define ECE_APP_SIMULATE_PARTICLE(KW, R)                                               \
  KW ::ece::policy::Simulated<R>                                                       \
  ece::policy::simulateParticle<::ece::app::ProblemTraits<R>::Context>(                \
      const ::ece::app::ProblemTraits<R>::Context&, const ::ece::belief::Particle<R>&, \
      const ::ece::policy::Action<R>&, ::ece::belief::Rng&)
#define ECE_APP_ROBOT_INSTANCES(KW, R)                          \
  ECE_APP_EXECUTE_POLICY(KW, R);                                \
  ECE_APP_SIMULATE_PARTICLE(KW, R);                             \
  ECE_APP_SOLVE_VARIANT(KW, R, CerrtVariant);                   \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCerrtVariant);                \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCerrtStrictVariant);          \
  ECE_APP_SOLVE_VARIANT(KW, R, CetVariant);                     \
  ECE_APP_SOLVE_VARIANT(KW, R, CeetVariant);                    \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCetVariant);                  \
  ECE_APP_SOLVE_VARIANT(KW, R, ConCeetVariant);                 \
  ECE_APP_PLANNER_JSON(KW, R, CerrtVariant);                    \
  ECE_APP_PLANNER_JSON(KW, R, ConCerrtVariant);                 \
  ECE_APP_PLANNER_JSON(KW, R, ConCerrtStrictVariant);           \
  ECE_APP_PLANNER_JSON(KW, R, CetVariant);                      \
  ECE_APP_PLANNER_JSON(KW, R, CeetVariant);                     \
  ECE_APP_PLANNER_JSON(KW, R, ConCetVariant);                   \
  ECE_APP_PLANNER_JSON(KW, R, ConCeetVariant);                  \
  ECE_APP_EXECUTE_CONTINGENT(KW, R, ConCerrtVariant);           \
  ECE_APP_EXECUTE_CONTINGENT(KW, R, ConCerrtStrictVariant);     \
  ECE_APP_EXECUTE_CONTINGENT(KW, R, ConCetVariant);             \
  ECE_APP_EXECUTE_CONTINGENT(KW, R, ConCeetVariant);            \
  ECE_APP_SOLVE_VARIANT_IN(KW, R, sequencing, CesrtVariant);    \
  ECE_APP_SOLVE_VARIANT_IN(KW, R, sequencing, ConCesrtVariant); \
  ECE_APP_PLANNER_JSON_IN(KW, R, sequencing, CesrtVariant);     \
  ECE_APP_PLANNER_JSON_IN(KW, R, sequencing, ConCesrtVariant);  \
  ECE_APP_EXECUTE_CONTINGENT_IN(KW, R, sequencing, ConCesrtVariant)

// Declared here for every includer; src/app defines each after this declaration.
ECE_APP_ROBOT_INSTANCES(extern template, ::ece::robot::PlanarGripper);
ECE_APP_ROBOT_INSTANCES(extern template, ::ece::robot::BarrettWam);

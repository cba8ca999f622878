// ece/planning/variants.hpp — every planner variant as a tag, for type lists in tests and benches.
//
// Usage:
//   using All = ece::planning::VariantList<ece::planning::CerrtVariant,
//                                          ece::planning::ConCerrtVariant>;   // one word each
//   ece::io::visitRobot(problem.robot, [&](const auto& robot) {
//     auto planner = ece::planning::makePlanner<ece::planning::ConCerrtVariant>(robot, problem, 3);
//     planner.solve(ece::planning::PlannerTerminationCondition(30.0));
//   });
//
// All variants are the one Planner<Traits, Expand, Partition> template (planner.hpp); a tag only
// names the Expand × Partition pair, so a bench over a list stays one loop.
#pragma once

#include <cstdint>

#include "ece/io/robot_factory.hpp"
#include "ece/planning/contingent.hpp"
#include "ece/planning/guided.hpp"
#include "ece/planning/solve_problem.hpp"

namespace ece::planning {

template <class... Vs>
struct VariantList {};

#define ECE_PLANNER_VARIANT(Tag, Alias, Name)  \
  struct Tag {                                 \
    template <class T>                         \
    using Planner = Alias<T>;                  \
    static constexpr const char* kName = Name; \
  }

ECE_PLANNER_VARIANT(CerrtVariant, Cerrt, "cerrt");           // §4, Alg. 1
ECE_PLANNER_VARIANT(ConCerrtVariant, ConCerrt, "concerrt");  // §5, Alg. 2
ECE_PLANNER_VARIANT(ConCerrtStrictVariant, ConCerrtStrict, "concerrt_strict");
ECE_PLANNER_VARIANT(CetVariant, Cet, "cet");     // §6.3
ECE_PLANNER_VARIANT(CeetVariant, Ceet, "ceet");  // §6.3, Alg. 3
ECE_PLANNER_VARIANT(ConCetVariant, ConCet, "concet");
ECE_PLANNER_VARIANT(ConCeetVariant, ConCeet, "conceet");
#undef ECE_PLANNER_VARIANT

/// The traits every problem-file planner uses: run-time sensor and noise.
template <class R>
using ProblemTraits = PlannerTraits<R, sensing::AnySensor, policy::AnyNoise<R::kDof>>;

/// q0, σ_init, q_goal, ε_goal of a loaded problem, with a seed.
template <class R>
PlanningProblem<typename R::Configuration> planningProblem(const scene::Problem& p,
                                                           std::uint64_t seed) {
  PlanningProblem<typename R::Configuration> pp;
  pp.start = io::toConfiguration<R>(p.start.mean, "/start/mean");
  pp.sigma_init = io::toConfiguration<R>(p.start.sigma_init, "/start/sigma_init");
  pp.goal = io::toConfiguration<R>(p.goal.configuration, "/goal/configuration");
  pp.goal_tolerance = p.goal.tolerance;
  pp.seed = seed;
  return pp;
}

/// Variant V over a loaded problem (its sensor, noise and parameters).
template <class V, class R>
typename V::template Planner<ProblemTraits<R>> makePlanner(const R& robot, const scene::Problem& p,
                                                           std::uint64_t seed) {
  return typename V::template Planner<ProblemTraits<R>>(
      robot, p.scene, sensing::makeSensor(p.sensor), makeNoise<R::kDof>(p),
      planningProblem<R>(p, seed), settingsFrom(p.params));
}

/// Call f.template operator()<V>() for every V of the list.
template <class... Vs, class F>
void forEachVariant(VariantList<Vs...>, F&& f) {
  (f.template operator()<Vs>(), ...);
}

}  // namespace ece::planning

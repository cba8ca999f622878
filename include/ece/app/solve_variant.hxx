// ece/app/solve_variant.hxx — solveVariant's definition: one variant on one robot type.
// Compiled for the bundled robots in src/app; include it to solve problems of another robot.
#pragma once

#include <algorithm>

#include "ece/app/instances.hpp"
#include "ece/app/plan_json.hpp"
#include "ece/app/problem_setup.hpp"

namespace ece::app {

namespace detail {

/// The final belief of a solved conformant path: its valid particles' tools, the worst tool
/// error and whether every one touches something.
template <class R, class Pl>
void finalBelief(const R& robot, const Pl& planner, SolveResult& r) {
  const auto path = planner.solutionPath();
  if (path.empty()) return;
  const geometry::Vec3 goal_tool = robot.toolPose(planner.problem().goal).translation();
  double worst = 0.0;
  r.final_in_contact = true;
  for (const auto& p : planner.tree()[path.back()].belief.particles)
    if (p.valid) {
      r.final_tools.push_back(robot.toolPose(p.q).translation());
      worst = std::max(worst, (r.final_tools.back() - goal_tool).norm());
      r.final_in_contact = r.final_in_contact && p.inContact();
    }
  r.final_max_tool_error = worst;
}

/// The Π-guided planners record what guided them: Π, or the workspace fallback when no Π
/// reaches the goal (never presented as Π guidance). The other planners' plans are unchanged.
template <class Pl>
void guidanceBlock(const Pl& planner, SolveResult& r) {
  using E = typename Pl::ExpandType;
  if constexpr (requires { E::describe(planner.context(), planner.problem()); }) {
    const auto s = r.status;
    if (s == planning::PlannerStatus::INVALID_START || s == planning::PlannerStatus::INVALID_GOAL ||
        s == planning::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
      return;  // no expansion was built
    if constexpr (Pl::kContingent)
      r.plan["guidance"] = E::describe(planner.context(), planner.problem());
    else
      r.plan["guidance"] = planner.expansion().guidanceJson();
  }
}

}  // namespace detail

template <class V, class R>
SolveResult solveVariant(const R& robot, const scene::Problem& problem, const SolveOptions& o) {
  const bool baseline = o.planner == "rrt";
  auto pp = planningProblem<R>(problem, o.seed.value_or(problem.params.seed));
  if (baseline) pp.sigma_init = R::Configuration::Zero();
  PlannerConfiguration c = plannerConfiguration(problem.params);
  c.planner.verbose = o.verbose;
  c.planner.uncertainty_space = o.uncertainty_space;
  c.planner.certified_steps = o.certified_steps;
  if (baseline) {
    c.planner.particles = 1;
    c.planner.gamma_nn = c.planner.gamma_action = 0.0;
  }
  typename V::template Planner<ProblemTraits<R>> planner(
      robot, problem.scene, makeSensor(problem.sensor), makeNoise<R::kDof>(problem, baseline), pp,
      c.planner);
  configure(planner, c);
  if constexpr (decltype(planner)::kContingent) {
    planner.contingentSettings().expand_by_mass = o.expand_by_mass;
    planner.contingentSettings().observer = o.progress;
  }
  planning::PlannerTerminationCondition ptc(
      o.time_limit.value_or(problem.params.time_limit),
      o.max_iterations.value_or(problem.params.max_iterations));
  ptc.watch(o.interrupt);
  SolveResult r;
  r.seed = pp.seed;
  r.status = planner.solve(ptc);
  r.stop_reason = ptc.reason();
  r.p_pi = planner.probability();
  r.time = planner.planningTime();
  r.iterations = planner.iterations();
  r.tree_size = planner.searchSize();
  r.plan = planJson(planner);
  r.plan["planner"] = o.planner;
  r.plan["problem"] = problem.name;
  r.plan["robot"] = problem.robot.type;
  detail::guidanceBlock(planner, r);
  if (o.want_tree) r.tree = treeJson(planner);
  if constexpr (!decltype(planner)::kContingent) detail::finalBelief(robot, planner, r);
  return r;
}

}  // namespace ece::app

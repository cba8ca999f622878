// ece/app/problem_setup.hpp — from a loaded problem file to a configured planner.
//
// Usage:
//   auto problem = ece::io::loadProblem("data/problems/gripper_pomdp.json");
//   ece::io::visitRobot(problem.robot, [&](const auto& robot) {
//     auto planner = ece::app::makePlanner<ece::planning::ConCerrtVariant>(robot, problem, 3);
//     planner->solve(ece::planning::PlannerTerminationCondition(30.0));
//   });
//
// plannerConfiguration is the one table from the problem file's "planner" fields to the
// settings each solver reads (docs/problem-format.md, "Where each planner field goes"); every
// tool (CLI, benches, tests) builds its planners through it, so a field cannot be parsed and
// then lost. The sensor and noise are chosen at run time (AnySensor, AnyNoise).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "ece/app/instances.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/scene/problem.hpp"

namespace ece::app {

/// Every setting a solver reads that a problem file can set.
struct PlannerConfiguration {
  planning::PlannerSettings planner;
  planning::PartitionSettings partition;    ///< contingent planners only
  planning::ContingentSettings contingent;  ///< contingent planners only
};

/// The problem file's "planner" object → solver settings (time_limit, max_iterations and seed
/// go to the termination condition and the task instead; see SolveOptions).
inline PlannerConfiguration plannerConfiguration(const scene::PlannerParams& p) {
  PlannerConfiguration c;
  c.planner.particles = p.particles;
  c.planner.step = p.step;
  c.planner.gamma_nn = c.planner.gamma_action = p.gamma;
  c.planner.goal_bias = p.goal_bias;
  c.planner.epsilon = p.epsilon;
  c.planner.guarded_max_length = p.guarded_max_length;
  c.planner.beta_init = p.beta_init;
  c.planner.alpha = p.alpha;
  c.planner.slides = p.slides;
  c.partition.branching_limit = p.branching_limit;
  c.partition.probability_floor = p.min_branch_probability;
  return c;
}

/// The problem's sensor model.
inline sensing::AnySensor makeSensor(scene::SensorKind kind) {
  switch (kind) {
    case scene::SensorKind::Force:
      return {sensing::ForceSensor{}};
    case scene::SensorKind::Oracle:
      return {sensing::OracleSensor{}};
    default:
      return {sensing::TactileSensor{}};
  }
}

/// The problem's noise model for a robot with Dof joints (zero: noise-free, the RRT baseline).
template <int Dof>
policy::AnyNoise<Dof> makeNoise(const scene::Problem& p, bool zero = false) {
  using V = Eigen::Matrix<double, Dof, 1>;
  V sigma = V::Zero();
  if (!zero) {
    if (p.sigma_motion.size() != Dof)
      throw std::invalid_argument("/sigma_motion: expected " + std::to_string(Dof) +
                                  " numbers, got " + std::to_string(p.sigma_motion.size()));
    sigma = p.sigma_motion;
  }
  if (p.noise == scene::NoiseKind::GainError) return {policy::GainErrorNoise<Dof>{sigma}};
  return {policy::PaperNoise<Dof>{sigma}};
}

/// The shape of a loaded problem's b_0.
inline belief::StartDistribution startDistribution(const scene::Problem& p) {
  return p.start.uniform ? belief::StartDistribution::Uniform
                         : belief::StartDistribution::TruncatedNormal;
}

/// q0, σ_init, q_goal, ε_goal of a loaded problem, with a seed.
template <class R>
planning::PlanningProblem<typename R::Configuration> planningProblem(const scene::Problem& p,
                                                                     std::uint64_t seed) {
  planning::PlanningProblem<typename R::Configuration> pp;
  pp.start = io::toConfiguration<R>(p.start.mean, "/start/mean");
  pp.sigma_init = io::toConfiguration<R>(p.start.sigma_init, "/start/sigma_init");
  pp.start_distribution = startDistribution(p);
  pp.goal = io::toConfiguration<R>(p.goal.configuration, "/goal/configuration");
  pp.goal_tolerance = p.goal.tolerance;
  pp.seed = seed;
  return pp;
}

/// The partition and contingent settings of a configuration reach a contingent planner; a
/// conformant planner has neither.
template <class Pl>
void configure(Pl& planner, const PlannerConfiguration& c) {
  if constexpr (Pl::kContingent) {
    planner.partition().settings = c.partition;
    planner.contingentSettings() = c.contingent;
  }
}

/// Variant V over a loaded problem: its sensor, noise and every setting of its file. A planner
/// owns its search and is not movable, so it comes on the heap.
template <class V, class R>
std::unique_ptr<typename V::template Planner<ProblemTraits<R>>> makePlanner(const R& robot,
                                                                            const scene::Problem& p,
                                                                            std::uint64_t seed) {
  const PlannerConfiguration c = plannerConfiguration(p.params);
  auto planner = std::make_unique<typename V::template Planner<ProblemTraits<R>>>(
      robot, p.scene, makeSensor(p.sensor), makeNoise<R::kDof>(p), planningProblem<R>(p, seed),
      c.planner);
  configure(*planner, c);
  return planner;
}

}  // namespace ece::app

// ece/planning/solve_problem.hpp — run a named planner on a loaded Problem (CLI, benches, tests).
//
// Usage:
//   auto problem = ece::io::loadProblem("data/problems/gripper_pomdp.json");
//   ece::planning::SolveOptions o;  o.planner = "cerrt";  o.seed = 3;  o.time_limit = 10;
//   auto r = ece::planning::solveProblem(problem, o);
//   if (r.status == ece::planning::PlannerStatus::EXACT_SOLUTION) write(r.plan);
//
// The robot type comes from the problem file (io::visitRobot); sensor and noise models are
// chosen at run time through AnySensor / AnyNoise. "rrt" is the uncertainty-unaware baseline:
// CERRT with N = 1, σ_init = σ_motion = 0 and γ = 0 (plain RRT with connect actions).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/io/robot_factory.hpp"
#include "ece/planning/contingent.hpp"
#include "ece/planning/guided.hpp"
#include "ece/planning/plan_io.hpp"
#include "ece/planning/planner.hpp"
#include "ece/sensing/any_sensor.hpp"

namespace ece::planning {

struct SolveOptions {
  std::string planner = "cerrt";      ///< one of plannerNames()
  std::optional<std::uint64_t> seed;  ///< default: the problem's seed
  std::optional<double> time_limit;   ///< seconds; default: the problem's
  std::optional<std::int64_t> max_iterations;
  bool verbose = false;
  bool want_tree = false;
  belief::UncertaintySpace uncertainty_space = belief::UncertaintySpace::Tool;
  PartitionSettings partition;    ///< contingent planners: probability floor, K
  ContingentSettings contingent;  ///< contingent planners: ε_M, connect targets
};

struct SolveResult {
  PlannerStatus status = PlannerStatus::UNKNOWN;
  std::uint64_t seed = 0;
  double time = 0.0;
  std::int64_t iterations = 0;
  std::size_t tree_size = 0;
  double final_max_tool_error = -1.0;       ///< over the final belief's particles (solved only)
  std::vector<geometry::Vec3> final_tools;  ///< final belief's valid particles' tool positions
  bool final_in_contact = false;            ///< every valid final particle touches something
  double p_pi = 0.0;                        ///< P(π) (conformant: 1 when solved)
  Json plan;
  Json tree;
};

/// Every name solveProblem accepts (the CLI's --planner choices).
inline const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"cerrt", "concerrt", "concerrt_strict", "rrt",
                                              "cet",   "ceet",     "concet",          "conceet"};
  return names;
}

inline bool isKnownPlanner(const std::string& name) {
  const auto& n = plannerNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

/// The problem's noise model for a robot with Dof joints.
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

inline SolveResult solveProblem(const scene::Problem& problem, const SolveOptions& o) {
  if (!isKnownPlanner(o.planner)) {
    std::string expected;
    for (const auto& n : plannerNames()) expected += (expected.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--planner: unknown planner \"" + o.planner + "\" (expected " +
                                expected + ")");
  }
  return io::visitRobot(problem.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    using T = PlannerTraits<R, sensing::AnySensor, policy::AnyNoise<R::kDof>>;
    const bool baseline = o.planner == "rrt";
    PlanningProblem<typename R::Configuration> pp;
    pp.start = io::toConfiguration<R>(problem.start.mean, "/start/mean");
    pp.sigma_init = baseline
                        ? R::Configuration::Zero().eval()
                        : io::toConfiguration<R>(problem.start.sigma_init, "/start/sigma_init");
    pp.goal = io::toConfiguration<R>(problem.goal.configuration, "/goal/configuration");
    pp.goal_tolerance = problem.goal.tolerance;
    pp.seed = o.seed.value_or(problem.params.seed);
    PlannerSettings s = settingsFrom(problem.params);
    s.verbose = o.verbose;
    s.uncertainty_space = o.uncertainty_space;
    if (baseline) {
      s.particles = 1;
      s.gamma_nn = s.gamma_action = 0.0;
    }
    auto run = [&](auto&& planner) {
      PlannerTerminationCondition ptc(o.time_limit.value_or(problem.params.time_limit),
                                      o.max_iterations.value_or(problem.params.max_iterations));
      SolveResult r;
      r.seed = pp.seed;
      configureContingent(planner, o.partition, o.contingent);
      r.status = planner.solve(ptc);
      r.p_pi = successProbability(planner);
      r.time = planner.planningTime();
      r.iterations = planner.iterations();
      r.tree_size = searchSize(planner);
      r.plan = planJson(planner);
      r.plan["planner"] = o.planner;
      r.plan["problem"] = problem.name;
      r.plan["robot"] = problem.robot.type;
      if (o.want_tree) r.tree = treeJson(planner);
      const auto path = planner.solutionPath();
      if (!path.empty()) {
        const geometry::Vec3 goal_tool = robot.toolPose(pp.goal).translation();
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
      return r;
    };
    auto sensor = sensing::makeSensor(problem.sensor);
    auto noise = makeNoise<R::kDof>(problem, baseline);
    // Workspace-guided planners (paper §6.3): guided.hpp.
    if (o.planner == "cet") return run(Cet<T>(robot, problem.scene, sensor, noise, pp, s));
    if (o.planner == "ceet") return run(Ceet<T>(robot, problem.scene, sensor, noise, pp, s));
    if (o.planner == "concet") return run(ConCet<T>(robot, problem.scene, sensor, noise, pp, s));
    if (o.planner == "conceet") return run(ConCeet<T>(robot, problem.scene, sensor, noise, pp, s));
    if (o.planner == "concerrt")  // paper §5, Alg. 2: contingent.hpp
      return run(ConCerrt<T>(robot, problem.scene, sensor, noise, pp, s));
    if (o.planner == "concerrt_strict")
      return run(ConCerrtStrict<T>(robot, problem.scene, sensor, noise, pp, s));
    return run(Cerrt<T>(robot, problem.scene, sensor, noise, pp, s));
  });
}

}  // namespace ece::planning

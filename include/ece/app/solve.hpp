// ece/app/solve.hpp — run a named planner on a loaded problem (the CLI, benches and tests).
//
// Usage (link ece::app):
//   auto problem = ece::io::loadProblem("data/problems/gripper_pomdp.json");
//   ece::app::SolveOptions o;  o.planner = "cerrt";  o.seed = 3;  o.time_limit = 10;
//   auto r = ece::app::solveProblem(problem, o);
//   if (r.status == ece::planning::PlannerStatus::EXACT_SOLUTION) write(r.plan);
//
// The robot type comes from the problem file (io::visitRobot); the planners for the bundled
// robots are compiled once into ece::app (app/instances.hpp). "rrt" is the uncertainty-unaware
// baseline: CERRT with N = 1, σ_init = σ_motion = 0 and γ = 0 (plain RRT with connect actions).
#pragma once

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ece/belief/belief.hpp"
#include "ece/geometry/shapes.hpp"
#include "ece/planning/progress.hpp"
#include "ece/planning/status.hpp"
#include "ece/scene/problem.hpp"

namespace ece::app {

using Json = nlohmann::ordered_json;

struct SolveOptions {
  std::string planner = "cerrt";               ///< one of plannerNames()
  std::optional<std::uint64_t> seed;           ///< default: the problem's seed
  std::optional<double> time_limit;            ///< seconds; default: the problem's
  std::optional<std::int64_t> max_iterations;  ///< default: the problem's
  bool verbose = false;
  bool want_tree = false;
  /// When set, the solver also stops once it is true (StopReason::Interrupted) and returns what
  /// it has: core/interrupt.hpp's flag makes Ctrl-C end a run with its partial result.
  const std::atomic<bool>* interrupt = nullptr;
  belief::UncertaintySpace uncertainty_space = belief::UncertaintySpace::Tool;
  /// Skip the collision probe on steps proven free (same plans; off to measure the saving).
  bool certified_steps = true;
  /// Contingent planners: expand open beliefs by their reach mass (ContingentSettings).
  bool expand_by_mass = false;
  /// Contingent planners: called at each change of the verified P(π) and once at the end
  /// (ContingentSettings::observer); conformant planners never call it.
  planning::ProgressObserver progress;
};

struct SolveResult {
  planning::PlannerStatus status = planning::PlannerStatus::UNKNOWN;
  planning::StopReason stop_reason = planning::StopReason::None;  ///< which budget ended it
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
const std::vector<std::string>& plannerNames();
bool isKnownPlanner(const std::string& name);

/// Solve `problem` with the planner `o.planner`; throws std::invalid_argument naming the option
/// or the problem field on bad input (unknown planner, wrong vector sizes).
SolveResult solveProblem(const scene::Problem& problem, const SolveOptions& o);

}  // namespace ece::app

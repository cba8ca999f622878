// ece/planning/settings.hpp — what a belief-space planner is asked to solve, and how.
//
// Usage:
//   ece::planning::PlannerSettings s;            // app::plannerConfiguration reads a file's
//   s.gamma_nn = 0.5;                         // decouple the two uses of γ
//   ece::planning::PlanningProblem<R> p{q0, sigma_init, q_goal, eps_goal, seed};
#pragma once

#include <cstdint>

#include "ece/belief/belief.hpp"
#include "ece/core/defaults.hpp"

namespace ece::planning {

/// How the NN score normalises d_Σ and d_q (paper §4.2).
enum class NnNormalization {
  Candidates,  ///< by the maxima over the k candidates of this query (default)
  RunningMax,  ///< by the running maxima over the whole solve (the original implementation)
};

struct PlannerSettings {
  int particles = 20;                    ///< N
  double step = core::kDefaultStep;      ///< δ
  double gamma_nn = 0.3;                 ///< γ in NEAREST_NEIGHBOUR
  double gamma_action = 0.3;             ///< γ in SELECT_ACTION (paper: the same γ)
  double goal_bias = 0.1;                ///< P(q_rand = q_goal)
  double epsilon = 0.0;                  ///< ε of Eq. 1
  int k_nearest = 16;                    ///< kd-tree candidates re-scored with the combined metric
  double margin = core::kDefaultMargin;  ///< contact security margin
  int min_steps = 5;                     ///< shorter tree extensions fail (the original's 5)
  double guarded_max_length = 0.0;       ///< guarded/slide cap in joint units (0: 10/δ steps)
  belief::UncertaintySpace uncertainty_space = belief::UncertaintySpace::Tool;
  NnNormalization nn_normalization = NnNormalization::Candidates;
  double beta_init = 0.1;        ///< β_init (CEET, Alg. 3 line 4)
  double alpha = 0.1;            ///< α, rate of β increase (CEET)
  int start_attempts = 1000;     ///< rejection-sampling draws per initial particle
  bool certified_steps = true;   ///< policy::SimulationSettings::certified_steps
  bool verbose = false;          ///< progress to stderr, a few times per second
  double progress_period = 0.5;  ///< seconds between progress lines
  /// SELECT_ACTION may slide; false (a hand that cannot slide reliably, the paper's soft hand in
  /// the tactile localisation experiment): in contact a guarded move or a connect instead.
  bool slides = true;
};

template <class Configuration>
struct PlanningProblem {
  Configuration start = Configuration::Zero();       ///< q0
  Configuration sigma_init = Configuration::Zero();  ///< σ_init
  Configuration goal = Configuration::Zero();        ///< q_goal
  double goal_tolerance = 0.1;                       ///< ε_goal (tool position)
  std::uint64_t seed = 1;
  /// b_0's shape on ±2σ_init (last, so aggregate initialisers of the fields above still work)
  belief::StartDistribution start_distribution = belief::StartDistribution::TruncatedNormal;
};

}  // namespace ece::planning

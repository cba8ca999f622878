// ece/scene/problem.hpp — a planning problem: robot, scene, start, goal, noise, parameters.
//
// Usage:
//   ece::scene::Problem p = ece::io::loadProblem("data/problems/gripper_pomdp.json");
//   p.params.particles, p.start.mean, p.goal.configuration, p.sigma_motion ...
//
// Field names follow the paper's symbols (Table of parameters, §8): N, δ, ε_goal, γ, β_init,
// α, σ_init, σ_motion. Defaults are the paper's 2-DOF gripper column unless stated.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "ece/core/defaults.hpp"
#include "ece/robot/serial_chain.hpp"
#include "ece/scene/scene.hpp"

namespace ece::scene {

/// Which contact sensor model the planner partitions and validates with (paper §3).
enum class SensorKind { Tactile, Force, Oracle };

/// Which motion-noise model simulates actions (paper §3 default, or the original's).
enum class NoiseKind { Paper, GainError };

struct RobotSpec {
  std::string type;                                     ///< "planar_gripper" | "wam" | "urdf"
  geometry::Vec3 base_offset = geometry::Vec3::Zero();  ///< world translation of the base
  Eigen::VectorXd lower_limits;  ///< joint limits overriding the robot's own; empty: keep them
  Eigen::VectorXd upper_limits;
  /// "urdf": the chain read from the file at load (immutable, shared by copies of the problem);
  /// 7 joints, the built-in WAM's type, so the planners compiled for it serve it.
  std::shared_ptr<const robot::SerialChain<7>> chain;
};

struct StartSpec {
  Eigen::VectorXd mean;        ///< q0
  Eigen::VectorXd sigma_init;  ///< per-joint σ of N(q0, σ_init), truncated at 2σ
  bool uniform = false;        ///< "distribution": "uniform": b_0 uniform on q0 ± 2σ_init instead
};

struct GoalSpec {
  Eigen::VectorXd configuration;  ///< q_goal (its tool position is the goal point)
  double tolerance = 0.1;         ///< ε_goal: every particle's tool within this distance
};

struct PlannerParams {
  int particles = 20;                ///< N
  double step = core::kDefaultStep;  ///< δ, joint-space simulation step
  double gamma = 0.3;                ///< γ: uncertainty weight in NN and action choice
  double beta_init = 0.1;            ///< β_init (CEET)
  double alpha = 0.1;                ///< α, rate of β increase (CEET)
  double goal_bias = 0.1;            ///< probability of sampling the goal
  double epsilon = 0.0;              ///< ε of Eq. 1: admissible invalid-particle fraction
  double time_limit = 30.0;          ///< seconds
  /// None unless set: the time limit bounds a run (a cap of 10⁶ once ended 30 s runs at 10 s).
  std::int64_t max_iterations = std::numeric_limits<std::int64_t>::max();
  std::uint64_t seed = 1;
  double guarded_max_length = 0.0;      ///< cap of a guarded move in joint units (0: 10/δ steps)
  int branching_limit = 5;              ///< contingent planners: K
  double min_branch_probability = 0.1;  ///< contingent planners: floor on a part's share
  bool slides = true;                   ///< SELECT_ACTION may choose slides (false: never)
};

struct Problem {
  std::string name;
  std::string file;  ///< where it was loaded from (for messages)
  RobotSpec robot;
  Scene scene;
  StartSpec start;
  GoalSpec goal;
  Eigen::VectorXd sigma_motion;
  SensorKind sensor = SensorKind::Tactile;
  NoiseKind noise = NoiseKind::Paper;
  PlannerParams params;
};

}  // namespace ece::scene

// ece/planning/expand_cet.hpp — CET's expansion (paper §6.3): CERRT with random configurations
// restricted to those whose tool lies in the sphere sequence S.
//
// Usage:
//   ece::planning::Cet<T> planner(robot, scene, sensor, noise, problem, settings);
//   planner.solve(ptc);
//   // or on its own:
//   ece::planning::CetExpand<T> e(ctx, problem, settings);
//   auto q = e.sampleConfiguration(rng);   // goal with prob. goal_bias, else tool ∈ S
//
// Sampling (RANDOM_CONFIG, Alg. 1 line 4, restricted): a planar robot's tool fixes q (the
// gripper's tool is (q0, q1) plus a fixed offset), so a point drawn uniformly in ∪ S maps to q
// exactly through Robot::configurationAtTool. Other robots draw uniform
// configurations and keep the first whose tool is in S (at most `kRejectionAttempts`); when none
// is, the last draw is pulled by Jacobian steps (steerTool) toward a uniform point of ∪ S, which
// keeps the draw's null-space randomness without inverse kinematics. Nearest neighbour and action
// choice are CERRT's (RandomExpand), except that a vertex with more than 50 failed expansions
// leaves NN (the original ConCERRT's rule): S-restricted samples pull from the same directions,
// so a low-d_Σ vertex beside a wall outside S would otherwise win every query and fail every
// time (the stall at ~15 k failed iterations/s). S is computed once per solve, inside the
// planning time.
#pragma once

#include <optional>

#include "ece/planning/expand.hpp"
#include "ece/planning/guidance.hpp"

namespace ece::planning {

template <class T>
class CetExpand {
 public:
  using Configuration = typename T::Configuration;
  using Robot = typename T::Robot;
  static constexpr int kRejectionAttempts = 64;
  /// Robots whose tool position fixes q (Robot::configurationAtTool answers) sample S exactly.
  static constexpr bool kExactToolInverse = Robot::kPlanar;
  /// Vertices that failed more expansions leave NN by default (the original ConCERRT's 50).
  static constexpr int kDefaultMaxFailures = 50;

  CetExpand(const typename T::Context& ctx, const PlanningProblem<Configuration>& problem,
            const PlannerSettings& settings)
      : random_(ctx, problem, settings),
        guidance_(Guidance::build(ctx.robot(), ctx.scene(), problem,
                                  [&ctx] { return ctx.shouldStop(); })),
        robot_(&ctx.robot()),
        goal_(problem.goal),
        goal_bias_(settings.goal_bias) {}

  void added(const Tree<T>& tree, int v) { random_.added(tree, v); }
  /// CET's expansion is stateless: no feedback.
  void feedback(const Tree<T>&, int /*near*/, int /*first*/, int /*count*/) {}
  void excludeFailuresAbove(int n) { max_failures_ = n; }

  std::optional<Proposal<T>> propose(const Tree<T>& tree, const typename T::Context& ctx,
                                     belief::Rng& rng) {
    const Configuration q_rand = sampleConfiguration(rng);
    const int near = random_.nearestNeighbour(tree, q_rand, max_failures_);
    if (near < 0) return std::nullopt;
    return Proposal<T>{near, random_.selectAction(tree[near], q_rand, ctx, rng)};
  }

  /// RANDOM_CONFIG restricted to S: q_goal with probability goal_bias, else tool ∈ S.
  Configuration sampleConfiguration(belief::Rng& rng) const {
    if (!guidance_.solved()) return random_.sampleConfiguration(rng);
    return sampleInSequence(*robot_, guidance_, goal_, goal_bias_, rng);
  }

  /// The S-restricted draw on its own (CEET's random phase uses it too); `g` must be solved.
  static Configuration sampleInSequence(const Robot& robot, const Guidance& g,
                                        const Configuration& goal, double goal_bias,
                                        belief::Rng& rng) {
    if (belief::uniform01(rng) < goal_bias) return goal;
    if constexpr (kExactToolInverse) {
      return *robot.configurationAtTool(g.sampleInSequence(rng));
    } else {
      Configuration q;
      for (int a = 0; a < kRejectionAttempts; ++a) {
        q = uniformConfiguration(robot, rng);
        if (workspace::inSequence(g.sequence(), robot.toolPose(q).translation())) return q;
      }
      return steerTool(robot, q, g.sampleInSequence(rng), g.planar(), 64, 0.1);
    }
  }

  const Guidance& guidance() const { return guidance_; }

 private:
  static Configuration uniformConfiguration(const Robot& robot, belief::Rng& rng) {
    const Configuration lo = robot.lowerLimits(), hi = robot.upperLimits();
    Configuration q;
    for (int i = 0; i < Robot::kDof; ++i) q[i] = lo[i] + (hi[i] - lo[i]) * belief::uniform01(rng);
    return q;
  }

  RandomExpand<T> random_;
  Guidance guidance_;
  const Robot* robot_;
  Configuration goal_;
  double goal_bias_;
  int max_failures_ = kDefaultMaxFailures;
};

}  // namespace ece::planning

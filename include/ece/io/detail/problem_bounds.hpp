// ece/io/detail/problem_bounds.hpp — the plausibility bounds of a problem file that depend on
// its robot: start and goal, σ_init, σ_motion, ε_goal and the planner fields, each relative to
// the joint box (the file's limits or the robot's own) or the scene's size.
//
// Usage (at the end of parseProblem):
//   checkProblemValues(root, problem);   // LoadError naming the field, the bound and why
//
// The bounds and why each is defensible: docs/problem-format.md, "Plausible values".
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "ece/io/detail/json_reader.hpp"
#include "ece/io/detail/value_bounds.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/scene/problem.hpp"

namespace ece::io::detail {

/// Element i of a per-joint field; a number broadcast to every joint is its own element.
inline Node element(const Node& n, int i) {
  return n.value->is_array() ? n.at(static_cast<std::size_t>(i)) : n;
}

/// What the checks need of the robot a problem names: its joint box (the file's limits or the
/// robot's own) and the tool positions of the start and the goal.
struct RobotRanges {
  Eigen::VectorXd lower, upper;
  geometry::Vec3 tool_start, tool_goal;
  const char* unit = "m";
};

/// True when joint i turns (radians): the WAM's, and a URDF chain's revolute joints.
inline bool jointRevolute(const scene::Problem& p, int i) {
  if (p.robot.type == "wam") return true;
  return p.robot.type == "urdf" && p.robot.chain && !p.robot.chain->prismatic(i);
}

inline RobotRanges robotRanges(const scene::Problem& p) {
  return visitRobot(p.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    RobotRanges r;
    r.lower = robot.lowerLimits();
    r.upper = robot.upperLimits();
    r.tool_start = robot.toolPose(toConfiguration<R>(p.start.mean, "/start/mean")).translation();
    r.tool_goal = robot.toolPose(toConfiguration<R>(p.goal.configuration, "/goal/configuration"))
                      .translation();
    bool all = true, none = true;
    for (int i = 0; i < R::kDof; ++i) {
      all = all && jointRevolute(p, i);
      none = none && !jointRevolute(p, i);
    }
    r.unit = all ? "rad" : none ? "m" : "rad or m";
    return r;
  });
}

/// base_offset and explicit joint limits: metres within kMaxLength, radians within one turn.
inline void checkRobotValues(const Node& root, const scene::Problem& p) {
  const Node robot = root.child("robot");
  if (auto b = robot.optional("base_offset"))
    for (int i = 0; i < 3; ++i) worldLength(b->at(i), p.robot.base_offset[i]);
  const auto lim = robot.optional("limits");
  if (!lim) return;
  for (const char* side : {"lower", "upper"}) {
    const Node v = lim->child(side);
    const Eigen::VectorXd& q = side[0] == 'l' ? p.robot.lower_limits : p.robot.upper_limits;
    for (int i = 0; i < q.size(); ++i) {
      if (!jointRevolute(p, i)) {
        worldLength(v.at(i), q[i]);
      } else if (std::abs(q[i]) > kMaxRevoluteLimit + 1e-9) {
        v.at(i).failValue(
            "expected a revolute joint limit within ±2π rad (one turn each way; "
            "a wider range repeats the same poses)");
      }
    }
  }
}

/// q within the joint box widened by its range on each side (as plan commands are checked).
inline void checkConfiguration(const Node& n, const Eigen::VectorXd& q, const RobotRanges& r) {
  for (int i = 0; i < q.size(); ++i) {
    const double span = r.upper[i] - r.lower[i];
    if (q[i] < r.lower[i] - span || q[i] > r.upper[i] + span)
      n.at(i).failValue("expected a joint value within the limits widened by their range, [" +
                        num(r.lower[i] - span) + ", " + num(r.upper[i] + span) + "] " + r.unit +
                        " (further out is not a configuration of this robot)");
  }
}

/// σ_init per joint <= that joint's range; σ_motion <= 1.
inline void checkNoiseValues(const Node& root, const scene::Problem& p, const RobotRanges& r) {
  const Node si = root.child("start").child("sigma_init");
  for (int i = 0; i < p.start.sigma_init.size(); ++i) {
    const double span = r.upper[i] - r.lower[i];
    if (p.start.sigma_init[i] > span)
      element(si, i).failValue("expected σ_init <= the joint range " + num(span) + " " + r.unit +
                               " (a wider spread starts most particles outside the limits)");
  }
  const Node sm = root.child("sigma_motion");
  for (int i = 0; i < p.sigma_motion.size(); ++i)
    if (p.sigma_motion[i] > kMaxSigmaMotion)
      element(sm, i).failValue("expected σ_motion <= " + num(kMaxSigmaMotion) +
                               " (a gain error of 100 %: the noise as large as the motion)");
}

/// ε_goal below the diagonal of the box around the scene's obstacles and the start's and the
/// goal's tool positions: a larger tolerance accepts every tool position in it.
inline void checkTolerance(const Node& root, const scene::Problem& p, const RobotRanges& r) {
  const auto t = root.child("goal").optional("tolerance");
  if (!t) return;
  worldLength(*t, p.goal.tolerance);
  const geometry::Aabb& b = p.scene.bounds();
  if (!(b.min.x() <= b.max.x())) return;  // no bounded obstacle: no box to compare with
  const geometry::Vec3 lo = b.min.cwiseMin(r.tool_start).cwiseMin(r.tool_goal);
  const geometry::Vec3 hi = b.max.cwiseMax(r.tool_start).cwiseMax(r.tool_goal);
  const double diagonal = (hi - lo).norm();
  if (p.goal.tolerance >= diagonal)
    t->failValue("expected a tolerance < " + num(diagonal) +
                 " m, the diagonal of the scene's obstacles with the start's and goal's tool "
                 "positions (a larger one makes every tool position a goal)");
}

/// δ, the guarded-move cap, N, K and the time limit.
inline void checkPlannerValues(const Node& root, const scene::PlannerParams& pp,
                               const RobotRanges& r) {
  const auto pl = root.optional("planner");
  if (!pl) return;
  const Eigen::VectorXd span = r.upper - r.lower;
  if (auto s = pl->optional("step")) {
    if (pp.step < kMinStepOfRange * span.maxCoeff())
      s->failValue("expected a step >= " + num(kMinStepOfRange * span.maxCoeff()) + " " + r.unit +
                   ", 1e-5 of the largest joint range (a finer one needs over 10^5 "
                   "steps to cross it: the search times out)");
    if (pp.step > span.minCoeff())
      s->failValue("expected a step <= the smallest joint range " + num(span.minCoeff()) + " " +
                   r.unit + " (one step would cross the whole range)");
  }
  if (auto g = pl->optional("guarded_max_length"); g && pp.guarded_max_length > span.norm())
    g->failValue("expected at most the diagonal of the joint box, " + num(span.norm()) + " " +
                 r.unit + " (a longer straight move leaves the limits)");
  for (const char* key : {"particles", "branching_limit"})
    if (auto n = pl->optional(key); n && n->value->get<std::int64_t>() > kMaxParticles)
      n->failValue("expected at most " + std::to_string(kMaxParticles) +
                   " (every particle is simulated per extension: the paper uses 20)");
  if (auto t = pl->optional("time_limit"); t && pp.time_limit > kMaxTimeLimit)
    t->failValue("expected at most " + num(kMaxTimeLimit) + " s (116 days is not a budget)");
}

/// Every bound above that depends on the whole problem, pointing at the field it names.
inline void checkProblemValues(const Node& root, const scene::Problem& p) {
  checkRobotValues(root, p);
  const RobotRanges r = robotRanges(p);
  checkConfiguration(root.child("start").child("mean"), p.start.mean, r);
  checkConfiguration(root.child("goal").child("configuration"), p.goal.configuration, r);
  checkNoiseValues(root, p, r);
  checkTolerance(root, p, r);
  checkPlannerValues(root, p.params, r);
}

}  // namespace ece::io::detail

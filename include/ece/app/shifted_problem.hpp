// ece/app/shifted_problem.hpp — a loaded problem with one obstacle moved (and the goal with it),
// or with its start moved: the evaluation of the tactile box localisation problem
// (docs/robots.md, "Tactile box localisation"), where the box is moved by d with the robot's
// start exact, and the equivalent uncertain base yaw (the box nominal, J1 off by −d/r).
//
// Usage:
//   auto p = ece::io::loadProblem("data/problems/wam_box_localisation.json");
//   auto moved = ece::app::withObstacleMoved(p, "box", {0, 0.04, 0});   // box and goal +4 cm y
//   auto yawed = ece::app::withStartOffset(p, 0, -0.04 / 0.80);         // the same, as J1
//   // both have σ_init = 0 (the start exact), ready for executePolicyJson.
//
// The two functions are compiled in ece::app (src/app/shifted_problem.cpp): each visits both
// bundled robots and instantiates toolPointIk for them, which their callers compiled again.
#pragma once

#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/io/robot_factory.hpp"
#include "ece/scene/problem.hpp"

namespace ece::app {

/// A configuration near `q` whose tool point is `target`: damped least-squares steps on the tool
/// point's position Jacobian (orientation left free, the smallest joint change first), clamped
/// to the limits. Throws when it ends farther than `tol` from the target.
template <class R>
typename R::Configuration toolPointIk(const R& robot, typename R::Configuration q,
                                      const geometry::Vec3& target, double tol = 1e-9) {
  constexpr double kDamping = 1e-6;
  for (int it = 0; it < 200; ++it) {
    const geometry::Vec3 p = robot.toolPose(q).translation();
    const geometry::Vec3 e = target - p;
    if (e.norm() <= tol) return q;
    const auto J = robot.jacobian(q, robot.toolLink(), p);
    const Eigen::Matrix<double, 3, R::kDof> Jp = J.template topRows<3>();
    const Eigen::Matrix3d A = Jp * Jp.transpose() + kDamping * Eigen::Matrix3d::Identity();
    q += Jp.transpose() * A.ldlt().solve(e);
    q = q.cwiseMax(robot.lowerLimits()).cwiseMin(robot.upperLimits());
  }
  if ((target - robot.toolPose(q).translation()).norm() > tol)
    throw std::runtime_error("toolPointIk: the tool point does not reach the target");
  return q;
}

/// `p` with the obstacle `name` translated by `offset` (its surfaces with it, the rest of the
/// scene unchanged), the goal configuration moved so that its tool point moves by `offset` too,
/// and σ_init = 0 (the start exact). Throws std::invalid_argument for an unknown obstacle.
scene::Problem withObstacleMoved(const scene::Problem& p, const std::string& name,
                                 const geometry::Vec3& offset);

/// `p` with joint `joint` of the start mean moved by `delta` and σ_init = 0 (the start exact):
/// an uncertain joint's true value (for J1 of an arm, the base yaw).
scene::Problem withStartOffset(const scene::Problem& p, int joint, double delta);

}  // namespace ece::app

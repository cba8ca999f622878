// ece/io/robot_factory.hpp — from a problem's robot spec to a concrete robot type.
//
// Usage:
//   ece::io::visitRobot(problem.robot, [&](const auto& robot) {
//     using R = std::decay_t<decltype(robot)>;  // PlanarGripper or SerialChain<7> (WAM, URDF)
//     auto q0 = ece::io::toConfiguration<R>(problem.start.mean, "/start/mean");
//     ...
//   });
//
// The planners are templates over the robot type; this is the one place where a name read
// from a file becomes a type, so every tool dispatches the same way.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "ece/robot/planar_gripper.hpp"
#include "ece/robot/wam.hpp"
#include "ece/scene/problem.hpp"

namespace ece::io {

/// A fixed-size configuration from a dynamic vector; throws naming `what` on a size mismatch.
template <class R>
typename R::Configuration toConfiguration(const Eigen::VectorXd& v, const std::string& what) {
  if (v.size() != R::kDof)
    throw std::invalid_argument(what + ": expected " + std::to_string(R::kDof) + " numbers, got " +
                                std::to_string(v.size()));
  return v;
}

/// Calls f(robot) with the robot the spec names (limits overridden when the spec has them).
template <class F>
decltype(auto) visitRobot(const scene::RobotSpec& spec, F&& f) {
  const bool limits = spec.lower_limits.size() > 0 || spec.upper_limits.size() > 0;
  if (spec.type == "planar_gripper") {
    using R = robot::PlanarGripper;
    if (limits) {
      const R robot(spec.base_offset, toConfiguration<R>(spec.lower_limits, "/robot/limits/lower"),
                    toConfiguration<R>(spec.upper_limits, "/robot/limits/upper"));
      return std::forward<F>(f)(robot);
    }
    const R robot(spec.base_offset);
    return std::forward<F>(f)(robot);
  }
  if (spec.type == "wam") {
    using R = robot::BarrettWam;
    R wam = robot::makeBarrettWam(spec.base_offset);
    if (limits) {
      auto d = wam.description();
      d.lower = toConfiguration<R>(spec.lower_limits, "/robot/limits/lower");
      d.upper = toConfiguration<R>(spec.upper_limits, "/robot/limits/upper");
      wam = R(std::move(d));
    }
    return std::forward<F>(f)(std::as_const(wam));
  }
  if (spec.type == "urdf") {
    using R = robot::SerialChain<7>;  // = BarrettWam: one set of compiled planners for both
    if (!spec.chain) throw std::invalid_argument("/robot: the URDF chain was not loaded");
    if (!limits) return std::forward<F>(f)(*spec.chain);
    auto d = spec.chain->description();
    d.lower = toConfiguration<R>(spec.lower_limits, "/robot/limits/lower");
    d.upper = toConfiguration<R>(spec.upper_limits, "/robot/limits/upper");
    const R robot(std::move(d));
    return std::forward<F>(f)(robot);
  }
  throw std::invalid_argument("/robot/type: unknown robot type \"" + spec.type +
                              "\" (expected \"planar_gripper\", \"wam\" or \"urdf\")");
}

}  // namespace ece::io

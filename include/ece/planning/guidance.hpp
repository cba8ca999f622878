// ece/planning/guidance.hpp — what CET and CEET share (paper §6.3): the sphere sequence S of a
// planning problem, uniform draws inside S, and Jacobian steering of the tool toward a point.
//
// Usage:
//   auto g = ece::planning::Guidance::build(ctx.robot(), ctx.scene(), problem);
//   if (g.solved()) {
//     ece::geometry::Vec3 p = g.sampleInSequence(rng);                 // uniform over ∪ S
//     auto q = ece::planning::steerTool(ctx.robot(), b_near.mean, p, g.planar());   // J⁺ pull
//   }
//
// Orientation is ignored everywhere: the 2-DOF gripper has none, and the WAM's tool is a ball,
// so a uniformly drawn orientation (the paper's R_sample = U()) would never be enforced anyway.
// A failed wavefront (no path at this resolution) leaves S empty; CET and CEET then fall back to
// CERRT's random expansion, so they stay complete in the same sense as CERRT.
#pragma once

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "ece/belief/random.hpp"
#include "ece/planning/settings.hpp"
#include "ece/robot/robot.hpp"
#include "ece/workspace/robot_wavefront.hpp"

namespace ece::planning {

/// Pull q so the tool moves toward p: repeated damped-least-squares steps q += J⁺(p − x(q)) on
/// the linear rows, each at most `max_step` long in joint space, clipped to the limits; stops at
/// 1e-6 or when the error stops shrinking (EET's connect, without the collision checks: the
/// local policy simulates the motion). Planar robots ignore the z error.
template <robot::Robot R>
typename R::Configuration steerTool(const R& robot, typename R::Configuration q,
                                    const geometry::Vec3& p, bool planar, int max_iterations = 32,
                                    double max_step = 0.25) {
  constexpr int kDof = R::kDof;
  const auto lo = robot.lowerLimits(), hi = robot.upperLimits();
  auto error = [&](const typename R::Configuration& c) {
    geometry::Vec3 e = p - robot.toolPose(c).translation();
    if (planar) e.z() = 0.0;
    return e;
  };
  geometry::Vec3 e = error(q);
  for (int it = 0; it < max_iterations && e.norm() > 1e-6; ++it) {
    const Eigen::Matrix<double, 3, kDof> J =
        robot.jacobian(q, robot.toolLink(), robot.toolPose(q).translation()).template topRows<3>();
    const geometry::Mat3 A = J * J.transpose() + 1e-6 * geometry::Mat3::Identity();
    typename R::Configuration dq = J.transpose() * A.ldlt().solve(e);
    const double len = dq.norm();
    if (!(len > 1e-12)) break;
    if (len > max_step) dq *= max_step / len;
    const typename R::Configuration next = (q + dq).cwiseMax(lo).cwiseMin(hi);
    const geometry::Vec3 e_next = error(next);
    if (e_next.norm() >= e.norm()) break;
    q = next;
    e = e_next;
  }
  return q;
}

/// S and the tool points of one problem.
class Guidance {
 public:
  /// `terminate` is polled every wavefront iteration: the planner's time limit covers this
  /// preprocessing too (a stopped wavefront leaves S empty, as a failed one does).
  template <robot::Robot R, class Cfg>
  static Guidance build(const R& robot, const scene::Scene& scene,
                        const PlanningProblem<Cfg>& problem, std::function<bool()> terminate = {}) {
    Guidance g;
    g.start_ = robot.toolPose(problem.start).translation();
    g.goal_ = robot.toolPose(problem.goal).translation();
    auto wp = workspace::wavefrontParamsFor(robot, scene, g.start_, g.goal_, problem.goal_tolerance,
                                            problem.seed);
    wp.terminate = std::move(terminate);
    g.planar_ = wp.planar;
    g.wavefront_ = workspace::computeWavefront(scene, g.start_, g.goal_, wp);
    if (g.wavefront_.status == workspace::WavefrontStatus::Solved) {
      double total = 0.0;
      for (const auto& s : g.wavefront_.sequence) {
        total += g.measure(s.radius);
        g.cumulative_.push_back(total);
      }
    }
    return g;
  }

  bool solved() const { return !cumulative_.empty(); }
  bool planar() const { return planar_; }
  const workspace::SphereSequence& sequence() const { return wavefront_.sequence; }
  const workspace::WavefrontResult& wavefront() const { return wavefront_; }
  const geometry::Vec3& startTool() const { return start_; }
  const geometry::Vec3& goalTool() const { return goal_; }

  /// A sphere of S drawn with probability ∝ its area (planar) or volume.
  int sampleSphere(belief::Rng& rng) const {
    const double u = belief::uniform01(rng) * cumulative_.back();
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
    return std::min(static_cast<int>(it - cumulative_.begin()),
                    static_cast<int>(cumulative_.size()) - 1);
  }

  /// Uniform point in sphere i (a disc in the tool plane when planar).
  geometry::Vec3 sampleInSphere(int i, belief::Rng& rng) const {
    const auto& s = wavefront_.sequence[static_cast<std::size_t>(i)];
    for (;;) {
      geometry::Vec3 d(2.0 * belief::uniform01(rng) - 1.0, 2.0 * belief::uniform01(rng) - 1.0,
                       planar_ ? 0.0 : 2.0 * belief::uniform01(rng) - 1.0);
      if (d.squaredNorm() <= 1.0) return s.center + s.radius * d;
    }
  }

  /// Uniform point in the union of S: a sphere ∝ measure, a point in it, kept with probability
  /// 1/(number of spheres holding it) so overlaps are not over-sampled.
  geometry::Vec3 sampleInSequence(belief::Rng& rng) const {
    for (;;) {
      const geometry::Vec3 p = sampleInSphere(sampleSphere(rng), rng);
      int covering = 0;
      for (const auto& s : wavefront_.sequence) covering += s.contains(p) ? 1 : 0;
      if (covering <= 1 || belief::uniform01(rng) * covering < 1.0) return p;
    }
  }

 private:
  double measure(double r) const { return planar_ ? r * r : r * r * r; }

  workspace::WavefrontResult wavefront_;
  std::vector<double> cumulative_;
  geometry::Vec3 start_ = geometry::Vec3::Zero(), goal_ = geometry::Vec3::Zero();
  bool planar_ = false;
};

}  // namespace ece::planning

// ece/policy/context.hpp — everything a local policy simulation reads, plus its scratch space.
//
// Usage:
//   ece::policy::SimulationSettings s{.step = problem.params.step};
//   ece::policy::SimulationContext<R, ece::policy::AnyNoise<R::kDof>> ctx(robot, scene, noise, s);
//   ctx.setTermination(&ptc);            // long simulations poll it
//   auto out = ece::policy::Connect{}.simulate(ctx, particle, cmd, rng);
//
// The context is shared by all particles of one planner; its scratch buffers make the inner
// simulation loop allocation-free, so one context per thread.
#pragma once

#include <span>
#include <vector>

#include "ece/belief/particle.hpp"
#include "ece/core/defaults.hpp"
#include "ece/core/termination.hpp"
#include "ece/policy/noise.hpp"
#include "ece/robot/robot.hpp"
#include "ece/scene/scene.hpp"
#include "ece/sensing/contact_detector.hpp"

namespace ece::policy {

struct SimulationSettings {
  double step = core::kDefaultStep;  ///< δ, joint-space step length
  double margin =
      core::kDefaultMargin;  ///< contact security margin (touching = distance <= margin)
  /// Contact back-off precision in units of δ. Ends touch (distance <= margin) without
  /// penetrating while tol·L < margin, L the largest body speed per unit joint motion
  /// (gripper 1, WAM about 1.3): 0.02δ is 2e-4 there, ~5 halvings instead of 14 at 1e-4.
  double bisection_tolerance = 0.02;
  int max_steps = 2000;           ///< cap of guarded moves and slides (the original's 10/δ)
  int escape_steps = 3;           ///< steps a motion may stay in its initial contact
  int min_steps = 0;              ///< motions ending earlier fail (the original: 5)
  int poll_every = 32;            ///< steps between termination-condition checks
  int projection_iterations = 8;  ///< slide re-projection Newton steps
  /// Line motions skip the full probe on steps the swept-motion bounds prove free (the same
  /// answers, so the same plans; off only to measure what it saves).
  bool certified_steps = true;
};

template <robot::Robot R, class Noise>
requires NoiseModel<Noise, typename R::Configuration>
class SimulationContext {
 public:
  using Robot = R;
  using Configuration = typename R::Configuration;
  using Particle = belief::Particle<R>;
  using NoiseType = Noise;

  SimulationContext(const R& robot, const scene::Scene& scene, Noise noise,
                    SimulationSettings settings)
      : robot_(&robot),
        scene_(&scene),
        noise_(std::move(noise)),
        settings_(settings),
        detector_(robot, scene, settings.margin) {
    links_.resize(static_cast<std::size_t>(robot.linkCount()));
    body_poses_.resize(robot.bodies().size());
    pairs_.reserve(16);
  }

  const R& robot() const { return *robot_; }
  const scene::Scene& scene() const { return *scene_; }
  const Noise& noise() const { return noise_; }
  const SimulationSettings& settings() const { return settings_; }
  SimulationSettings& settings() { return settings_; }
  const sensing::ContactDetector<R>& detector() const { return detector_; }

  void setTermination(const core::PlannerTerminationCondition* ptc) { ptc_ = ptc; }
  /// Polled by long loops; a fired condition aborts the simulation in progress.
  bool shouldStop() const { return ptc_ != nullptr && (*ptc_)(); }

  /// World pose of a link (scratch-buffered FK).
  const geometry::Pose& linkPose(const Configuration& q, int link) const {
    robot_->linkPoses(q, std::span<geometry::Pose>(links_));
    return links_[static_cast<std::size_t>(link)];
  }
  /// World pose of every body (scratch-buffered FK).
  std::span<const geometry::Pose> bodyPoses(const Configuration& q) const {
    robot_->bodyPoses(q, std::span<geometry::Pose>(body_poses_));
    return body_poses_;
  }
  /// Every (body, obstacle) pair within the margin, booleans only (no normals).
  std::span<const scene::BodyContact> touchingPairs(const Configuration& q) const {
    pairs_.clear();
    scene::ContactQuery query;
    query.enable_contact = false;
    query.security_margin = settings_.margin;
    scene::collideBodies(*scene_, robot_->bodies(), bodyPoses(q), query, pairs_);
    return pairs_;
  }

 private:
  const R* robot_;
  const scene::Scene* scene_;
  Noise noise_;
  SimulationSettings settings_;
  sensing::ContactDetector<R> detector_;
  const core::PlannerTerminationCondition* ptc_ = nullptr;
  mutable std::vector<geometry::Pose> links_;
  mutable std::vector<geometry::Pose> body_poses_;
  mutable std::vector<scene::BodyContact> pairs_;
};

}  // namespace ece::policy

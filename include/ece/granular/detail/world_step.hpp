// ece/granular/detail/world_step.hpp — World's time stepping: force accumulation with the
// broad phase and body culling, velocity Verlet, energy figures. Included by world.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ece/core/config.hpp"
#include "ece/granular/world.hpp"

namespace ece::granular {

ECE_INLINE void World::growTables(std::size_t capacity) {
  ContactTable bigger;
  bigger.reserve(capacity);
  prev_.forEach([&](std::uint64_t k, const ContactState& s) { bigger.insert(k) = s; });
  prev_ = std::move(bigger);
  cur_.reserve(prev_.capacity());
}

ECE_INLINE void World::computeForces() {
  // Grow the history tables between steps if they get crowded (rare; not per step).
  if (prev_.size() * 3 > prev_.capacity()) growTables(prev_.capacity() * 4);
  cur_.clear();
  const std::size_t n = grains_.size();
  for (std::size_t i = 0; i < n; ++i) {
    // a clump member carries its clump's mass; gravity acts once on the clump (clumpForces)
    force_[i] = grains_[i].clump < 0 ? Vec3(grains_[i].mass * opt_.gravity) : Vec3::Zero();
    torque_[i].setZero();
  }
  for (Body& b : bodies_) {
    b.force.setZero();
    b.contacts = 0;
  }
  if (record_) {
    pair_force_.assign(n, Vec3::Zero());
    body_log_.clear();
  }
  if (neighborsStale()) buildNeighbors();
  for (const auto& [i, j] : nbr_) grainGrain(i, j);
  // A grain can touch a body only if its centre lies in the body's world box grown by its
  // radius; half-spaces are unbounded and always tested.
  const int nb = bodyCount();
  body_box_.resize(bodies_.size());
  for (int b = 0; b < nb; ++b) {
    const Body& bd = bodies_[static_cast<std::size_t>(b)];
    geometry::Aabb& box = body_box_[static_cast<std::size_t>(b)];
    if (bd.kind == BodyKind::Box) {
      geometry::Pose pose = geometry::Pose::Identity();
      pose.linear() = bd.rotation;
      pose.translation() = bd.center;
      box = geometry::aabb(geometry::Box{bd.half_extents}, pose);
    } else {
      box.min.setConstant(-std::numeric_limits<double>::infinity());
      box.max.setConstant(std::numeric_limits<double>::infinity());
    }
  }
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const Grain& s = grains_[static_cast<std::size_t>(i)];
    for (int b = 0; b < nb; ++b) {
      if (!bodies_[static_cast<std::size_t>(b)].enabled) continue;
      const Vec3& lo = body_box_[static_cast<std::size_t>(b)].min;
      const Vec3& hi = body_box_[static_cast<std::size_t>(b)].max;
      const double r = s.radius;
      if (s.x.x() < lo.x() - r || s.x.x() > hi.x() + r || s.x.y() < lo.y() - r ||
          s.x.y() > hi.y() + r || s.x.z() < lo.z() - r || s.x.z() > hi.z() + r)
        continue;
      grainBody(i, b);
    }
  }
  std::swap(prev_, cur_);
  if (!clumps_.empty()) clumpForces();
  forces_valid_ = true;
}

ECE_INLINE void World::step() {
  if (!finalized_) finalize();
  if (!forces_valid_) computeForces();
  // Velocity Verlet (kick-drift-kick, as LIGGGHTS nve/sphere); the velocity-dependent parts of
  // the contact force see the half-step velocity, exactly as in simulateNormalCollision().
  const std::size_t n = grains_.size();
  const double h = 0.5 * dt_;
  for (std::size_t i = 0; i < n; ++i) {
    Grain& s = grains_[i];
    if (s.clump >= 0) continue;
    s.v += (h / s.mass) * force_[i];
    s.w += (h / s.inertia) * torque_[i];
    s.x += dt_ * s.v;
  }
  for (int c = 0; c < static_cast<int>(clumps_.size()); ++c) {
    clumpKick(clumps_[static_cast<std::size_t>(c)], h);
    clumpDrift(clumps_[static_cast<std::size_t>(c)]);
    syncClump(c);  // the contacts of the next force pass see the half-step velocities
  }
  for (Body& b : bodies_) {
    if (!b.kinematic) continue;
    b.center += dt_ * b.velocity;
    const double wn = b.angular_velocity.norm();
    if (wn > 0)
      b.rotation =
          Eigen::AngleAxisd(wn * dt_, b.angular_velocity / wn).toRotationMatrix() * b.rotation;
  }
  computeForces();
  for (std::size_t i = 0; i < n; ++i) {
    Grain& s = grains_[i];
    if (s.clump >= 0) continue;
    s.v += (h / s.mass) * force_[i];
    s.w += (h / s.inertia) * torque_[i];
    if (lin_factor_ != 1.0) s.v *= lin_factor_;
    if (ang_factor_ != 1.0) s.w *= ang_factor_;
  }
  for (int c = 0; c < static_cast<int>(clumps_.size()); ++c) {
    Clump& cl = clumps_[static_cast<std::size_t>(c)];
    clumpKick(cl, h);
    if (lin_factor_ != 1.0) cl.v *= lin_factor_;
    if (ang_factor_ != 1.0) cl.L *= ang_factor_;
    syncClump(c);
  }
  time_ += dt_;
  ++steps_;
}

ECE_INLINE void World::advance(double duration) {
  if (!finalized_) finalize();
  const long k = std::lround(duration / dt_);
  for (long s = 0; s < k; ++s) step();
}

ECE_INLINE double World::kineticEnergy() const {
  double e = 0;
  for (const Grain& s : grains_)
    if (s.clump < 0) e += 0.5 * s.mass * s.v.squaredNorm() + 0.5 * s.inertia * s.w.squaredNorm();
  for (const Clump& c : clumps_) e += 0.5 * c.mass * c.v.squaredNorm() + 0.5 * c.L.dot(c.w);
  return e;
}

ECE_INLINE double World::maxSpeed() const {
  double v = 0;
  for (const Grain& s : grains_) v = std::max(v, s.v.norm());
  return v;
}

}  // namespace ece::granular

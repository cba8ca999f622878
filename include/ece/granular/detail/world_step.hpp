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

// A grain can touch a body only if its centre lies in the body's world box grown by its radius
// (half-spaces are unbounded: always tested), and a clump's members only if the clump's bounding
// sphere reaches that box, or the half-space's plane. The grains still meet their bodies in the
// order of index and body number, so the forces sum as without culling.
ECE_INLINE void World::cullBodies() {
  cull_.clear();
  body_reach_.resize(bodies_.size());
  for (int b = 0; b < bodyCount(); ++b) {
    const Body& bd = bodies_[static_cast<std::size_t>(b)];
    body_reach_[static_cast<std::size_t>(b)] = bd.half_extents.norm();
    if (!bd.enabled) continue;
    CullBody cb;
    cb.body = b;
    cb.half_space = bd.kind != BodyKind::Box;
    if (!cb.half_space) {
      geometry::Pose pose = geometry::Pose::Identity();
      pose.linear() = bd.rotation;
      pose.translation() = bd.center;
      cb.box = geometry::aabb(geometry::Box{bd.half_extents}, pose);
    } else {
      cb.box.min.setConstant(-std::numeric_limits<double>::infinity());
      cb.box.max.setConstant(std::numeric_limits<double>::infinity());
    }
    cull_.push_back(cb);
  }
  clump_near_.clear();
  clump_near_start_.assign(clumps_.size() + 1, 0);
  for (std::size_t c = 0; c < clumps_.size(); ++c) {
    const Clump& cl = clumps_[c];
    const double r = cl.bound;
    for (std::size_t k = 0; k < cull_.size(); ++k) {
      const CullBody& cb = cull_[k];
      if (cb.half_space) {
        const Body& bd = bodies_[static_cast<std::size_t>(cb.body)];
        if ((cl.x - bd.center).dot(bd.normal) >= r) continue;
      } else if ((cl.x - cb.box.min).minCoeff() < -r || (cb.box.max - cl.x).minCoeff() < -r) {
        continue;
      }
      clump_near_.push_back(static_cast<int>(k));
    }
    clump_near_start_[c + 1] = static_cast<int>(clump_near_.size());
  }
}

// The grains that are no clump's member, in index order (kept until a grain is added).
ECE_INLINE const std::vector<int>& World::freeGrains() {
  if (free_.size() + members_ != grains_.size()) {
    free_.clear();
    members_ = 0;
    for (int i = 0; i < static_cast<int>(grains_.size()); ++i) {
      if (grains_[static_cast<std::size_t>(i)].clump < 0)
        free_.push_back(i);
      else
        ++members_;
    }
  }
  return free_;
}

ECE_INLINE void World::computeForces() {
  // Grow the history tables between steps if they get crowded (rare; not per step).
  if (prev_.size() * 3 > prev_.capacity()) growTables(prev_.capacity() * 4);
  cur_.clear();
  syncMemberVelocities();  // only when the forces are wanted between steps (a clump was added)
  const std::size_t n = grains_.size();
  // a clump member carries its clump's mass; gravity acts once on the clump (clumpForces)
  std::fill(force_.begin(), force_.end(), Vec3::Zero());
  std::fill(torque_.begin(), torque_.end(), Vec3::Zero());
  for (int i : freeGrains())
    force_[static_cast<std::size_t>(i)] = grains_[static_cast<std::size_t>(i)].mass * opt_.gravity;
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
  cullBodies();
  const std::size_t none = 0;
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const Grain& s = grains_[static_cast<std::size_t>(i)];
    // a free sphere tries every enabled body; a clump member only those its clump can reach
    const bool member = s.clump >= 0;
    const std::size_t k0 =
        member ? static_cast<std::size_t>(clump_near_start_[static_cast<std::size_t>(s.clump)])
               : none;
    const std::size_t k1 =
        member ? static_cast<std::size_t>(clump_near_start_[static_cast<std::size_t>(s.clump) + 1])
               : cull_.size();
    for (std::size_t k = k0; k < k1; ++k) {
      const CullBody& cb = cull_[member ? static_cast<std::size_t>(clump_near_[k]) : k];
      if (cb.half_space) {  // grainBody's own first test, without the call
        const Body& bd = bodies_[static_cast<std::size_t>(cb.body)];
        if ((s.x - bd.center).dot(bd.normal) >= s.radius) continue;
        grainBody(i, cb.body);
        continue;
      }
      const Vec3& lo = cb.box.min;
      const Vec3& hi = cb.box.max;
      const double r = s.radius;
      if (s.x.x() < lo.x() - r || s.x.x() > hi.x() + r || s.x.y() < lo.y() - r ||
          s.x.y() > hi.y() + r || s.x.z() < lo.z() - r || s.x.z() > hi.z() + r)
        continue;
      grainBody(i, cb.body);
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
  const double h = 0.5 * dt_;
  for (int k : freeGrains()) {
    const std::size_t i = static_cast<std::size_t>(k);
    Grain& s = grains_[i];
    s.v += (h / s.mass) * force_[i];
    s.w += (h / s.inertia) * torque_[i];
    s.x += dt_ * s.v;
  }
  for (int c = 0; c < static_cast<int>(clumps_.size()); ++c) {
    clumpKick(clumps_[static_cast<std::size_t>(c)], h);
    clumpDrift(c);
    syncClump(c);  // the contacts of the next force pass see the half-step velocities
  }
  members_stale_ = false;  // every member was just set
  for (Body& b : bodies_) {
    if (!b.kinematic) continue;
    b.center += dt_ * b.velocity;
    const double wn = b.angular_velocity.norm();
    if (wn > 0)
      b.rotation =
          Eigen::AngleAxisd(wn * dt_, b.angular_velocity / wn).toRotationMatrix() * b.rotation;
  }
  computeForces();
  for (int k : free_) {
    const std::size_t i = static_cast<std::size_t>(k);
    Grain& s = grains_[i];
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
    syncClumpVelocities(c);  // positions and q are those of the first sync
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
  syncMemberVelocities();
  double v = 0;
  for (const Grain& s : grains_) v = std::max(v, s.v.norm());
  return v;
}

}  // namespace ece::granular

// ece/granular/detail/world_clump.hpp — World's rigid clumps: adding them, summing their
// members' contact forces, and the rigid-body update. Included by world.hpp.
//
// Rotation: the kicks change the world-frame angular momentum L by the torque; the drift turns
// the orientation with L held fixed, integrating q' = q (0, w_body) / 2 with
// w_body = I^-1 q^-1 L by classical Runge-Kutta in sub-steps of at most 0.05 rad, then
// normalising q. With no torque L is conserved exactly and the energy L.w / 2 up to the RK4
// error O((|w| dt)^5) per step (both asserted in test_granular_clump).
#pragma once

#include <algorithm>
#include <cmath>

#include "ece/core/config.hpp"
#include "ece/granular/world.hpp"

namespace ece::granular {

ECE_INLINE int World::addClump(const ClumpModel& model, int material, const Vec3& x,
                               const Eigen::Quaterniond& q, const Vec3& v, const Vec3& w) {
  if (model.offsets.empty() || model.offsets.size() != model.radii.size() || !(model.mass > 0) ||
      !(model.inertia.minCoeff() > 0))
    throw std::invalid_argument("World::addClump: model '" + model.name + "' is not set up");
  if (!x.allFinite() || !v.allFinite() || !w.allFinite() || !q.coeffs().allFinite() ||
      !(q.norm() > 0))
    throw std::invalid_argument("World::addClump: non-finite state for '" + model.name + "'");
  Clump c;
  c.x = x;
  c.v = v;
  c.q = q.normalized();
  c.mass = model.mass;
  c.inertia = model.inertia;
  c.material = material;
  c.first = static_cast<int>(grains_.size());
  c.count = static_cast<int>(model.offsets.size());
  const Mat3 R = c.q.toRotationMatrix();
  c.L = R * model.inertia.cwiseProduct(R.transpose() * w);
  // A little over the exact reach, so that rounding in x + R * offset never puts a member
  // outside the sphere the culling of world_step.hpp tests.
  for (std::size_t k = 0; k < model.offsets.size(); ++k)
    c.bound = std::max(c.bound, model.offsets[k].norm() + model.radii[k]);
  c.bound = c.bound * (1.0 + 1e-9) + 1e-9;
  const int id = static_cast<int>(clumps_.size());
  for (std::size_t k = 0; k < model.offsets.size(); ++k) {
    const int g = addGrain(x + R * model.offsets[k], model.radii[k], material);
    Grain& s = grains_[static_cast<std::size_t>(g)];
    s.clump = id;
    s.mass = model.mass;
    s.inertia = model.inertia.minCoeff();
    offset_[static_cast<std::size_t>(g)] = model.offsets[k];
  }
  clumps_.push_back(c);
  clump_rot_.push_back(R);
  unit_q_.push_back(Eigen::Vector4d::Zero());  // no quaternion is known to be unit yet
  syncClump(id);
  forces_valid_ = false;
  return id;
}

ECE_INLINE void World::syncClump(int id) {
  Clump& c = clumps_.at(static_cast<std::size_t>(id));
  c.q.normalize();
  const Mat3 R = c.q.toRotationMatrix();
  clump_rot_[static_cast<std::size_t>(id)] = R;
  c.w = R * (R.transpose() * c.L).cwiseQuotient(c.inertia);
  for (int k = c.first; k < c.first + c.count; ++k) {
    Grain& s = grains_[static_cast<std::size_t>(k)];
    const Vec3 r = R * offset_[static_cast<std::size_t>(k)];
    arm_[static_cast<std::size_t>(k)] = r;
    s.x = c.x + r;
    s.v = c.v + c.w.cross(r);
    s.w = c.w;
  }
}

// After the second kick only v and L changed. If normalising q leaves its bits as they are, R
// and the arms are those of the last full sync, and so are the members' positions: only omega
// is set here, and the members' velocities, with the same arithmetic as syncClump, when they
// are next read (syncMemberVelocities); the next step's first sync sets them anyway.
ECE_INLINE void World::syncClumpVelocities(int id) {
  Clump& c = clumps_[static_cast<std::size_t>(id)];
  const Eigen::Vector4d before = c.q.coeffs();
  c.q.normalize();
  if (c.q.coeffs() != before) {
    c.q.coeffs() = before;  // syncClump normalises it once, as always
    syncClump(id);
    return;
  }
  unit_q_[static_cast<std::size_t>(id)] = before;  // normalising it changes nothing
  const Mat3& R = clump_rot_[static_cast<std::size_t>(id)];
  c.w = R * (R.transpose() * c.L).cwiseQuotient(c.inertia);
  members_stale_ = true;
}

ECE_INLINE void World::syncMemberVelocities() const {
  if (!members_stale_) return;
  members_stale_ = false;
  for (const Clump& c : clumps_)
    for (int k = c.first; k < c.first + c.count; ++k) {
      Grain& s = grains_[static_cast<std::size_t>(k)];
      s.v = c.v + c.w.cross(arm_[static_cast<std::size_t>(k)]);
      s.w = c.w;
    }
}

// Members got no gravity in computeForces (they carry the clump's mass); the clump gets it once.
ECE_INLINE void World::clumpForces() {
  for (Clump& c : clumps_) {
    c.force = c.mass * opt_.gravity;
    c.torque.setZero();
    for (int k = c.first; k < c.first + c.count; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      c.force += force_[i];
      // A member without contact adds an exact zero to the torque, which leaves the sum's bits
      // as they are (the sum starts at +0 and never becomes -0): skipping it changes nothing.
      if ((force_[i].array() == 0.0).all() && (torque_[i].array() == 0.0).all()) continue;
      c.torque += (grains_[i].x - c.x).cross(force_[i]) + torque_[i];
    }
  }
}

ECE_INLINE void World::clumpKick(Clump& c, double h) {
  c.v += (h / c.mass) * c.force;
  c.L += h * c.torque;
}

ECE_INLINE void World::clumpDrift(int id) {
  Clump& c = clumps_[static_cast<std::size_t>(id)];
  c.x += dt_ * c.v;
  // |w| dt <= |L| dt / I_min: below 0.98 of the 0.05 rad limit one sub-step is certain and the
  // exact figure (a rotation and three divisions) is not needed. NaN fails the test.
  const double lim = 0.049 * c.inertia.minCoeff();
  int sub = 1;
  if (!(c.L.squaredNorm() * dt_ * dt_ < lim * lim)) {
    const Vec3 Lb0 = c.q.conjugate() * c.L;  // only for the sub-step count
    const double wmax = Lb0.cwiseQuotient(c.inertia).norm() * dt_;
    // A blown-up state (a time step far too large) must stop here, not in a cast or a loop.
    if (!(wmax < 1e4))
      throw std::runtime_error("granular: a clump turns " + std::to_string(wmax) +
                               " rad in one step (unstable; is the time step too large?)");
    sub = std::max(1, static_cast<int>(std::ceil(wmax / 0.05)));
  }
  const double h = dt_ / sub;
  // The first stage's q is the step's start; when syncClumpVelocities found it a fixed point
  // of normalisation, normalising it again would return the same bits.
  const Eigen::Vector4d unit = unit_q_[static_cast<std::size_t>(id)];
  auto qdot = [&](const Eigen::Quaterniond& q) {
    // q is not unit inside a Runge-Kutta stage; rotate by the normalised one
    const Eigen::Quaterniond qn = q.coeffs() == unit ? q : q.normalized();
    const Vec3 wb = (qn.conjugate() * c.L).cwiseQuotient(c.inertia);
    Eigen::Quaterniond d = q * Eigen::Quaterniond(0, wb.x(), wb.y(), wb.z());
    d.coeffs() *= 0.5;
    return d;
  };
  for (int s = 0; s < sub; ++s) {
    const Eigen::Quaterniond q0 = c.q;
    auto at = [&](const Eigen::Quaterniond& k, double f) {
      Eigen::Quaterniond r;
      r.coeffs() = q0.coeffs() + f * k.coeffs();
      return r;
    };
    const Eigen::Quaterniond k1 = qdot(q0), k2 = qdot(at(k1, 0.5 * h)), k3 = qdot(at(k2, 0.5 * h)),
                             k4 = qdot(at(k3, h));
    c.q.coeffs() =
        q0.coeffs() + (h / 6.0) * (k1.coeffs() + 2 * k2.coeffs() + 2 * k3.coeffs() + k4.coeffs());
    c.q.normalize();
  }
}

}  // namespace ece::granular

// ece/granular/detail/world_contact.hpp — World's contact laws: the Hertz-Mindlin contact with
// history (resolve), rolling and spinning resistance, grain-grain and grain-body geometry.
// Included by world.hpp.
#pragma once

#include <algorithm>
#include <cmath>

#include "ece/core/config.hpp"
#include "ece/granular/world.hpp"

namespace ece::granular {

namespace detail {
constexpr std::uint32_t kBodyBit = 0x80000000u;
inline std::uint64_t pairKey(std::uint32_t i, std::uint32_t j) {
  return (static_cast<std::uint64_t>(i) << 32) | j;
}
/// Keeps a history vector in the current tangent plane without changing its length. The
/// normal turns by a tiny angle per step, so the rescale uses sqrt(l2/m2) ~ 1 + (l2-m2)/(2 m2)
/// (error O(angle^4)).
inline void projectKeepLength(Vec3& v, const Vec3& n) {
  const double vn = v.dot(n);
  if (vn == 0.0) return;
  const double l2 = v.squaredNorm();
  v -= vn * n;
  const double m2 = l2 - vn * vn;
  if (m2 <= 0.0) {
    v.setZero();
  } else if (vn * vn < 1e-3 * l2) {
    v *= 1.0 + 0.5 * vn * vn / m2;
  } else {
    v *= std::sqrt(l2 / m2);
  }
}
}  // namespace detail

ECE_INLINE ContactState& World::contactState(int i, int j, std::uint64_t key) {
  const ContactState* old = prev_.find(key);
  ContactState& st = cur_.insert(key);
  if (old) {
    st = *old;
    return st;
  }
  st = ContactState{};
  // Reduced mass and inertia are constant over a contact: computed once (j < 0: a body).
  const Grain& s = grains_[static_cast<std::size_t>(i)];
  double m_star = s.mass, i_red = s.inertia;
  if (j >= 0) {
    const Grain& o = grains_[static_cast<std::size_t>(j)];
    m_star = s.mass * o.mass / (s.mass + o.mass);
    i_red = s.inertia * o.inertia / (s.inertia + o.inertia);
  }
  st.sqrt_m = std::sqrt(m_star);
  st.sqrt_i = std::sqrt(i_red);
  ++new_contacts_;
  return st;
}

// Rolling and spinning: spring-dashpot-slider on the relative rotation (EPSD / SDS), with
// k_r = 2.25 k_n arm^2 and a dashpot of rolling_damping times critical.
ECE_INLINE void World::rollAndSpin(ContactState& st, const PairParams& p, const Vec3& n,
                                   const Vec3& w_rel, double r_star, double fn, double sq,
                                   double q4, Vec3& couple) const {
  const double arm_r = p.rolling_mu * r_star + p.rolling_arm;
  const double arm_s = p.spinning_mu * r_star + p.spinning_arm;
  if (!(fn > 0 && (arm_r > 0 || arm_s > 0))) {
    st.roll.setZero();
    st.spin = 0.0;
    return;
  }
  const double kn = 2.0 * p.e_star * sq;
  const double ws = w_rel.dot(n);
  const double crit =
      opt_.rolling_damping * 2.0 * 1.5 * p.sqrt_2e * q4 * st.sqrt_i;  // 2 sqrt(I k_r) / arm
  if (arm_r > 0) {
    const Vec3 wr = w_rel - ws * n;
    const double kr = 2.25 * kn * arm_r * arm_r;
    detail::projectKeepLength(st.roll, n);
    st.roll += wr * dt_;
    Vec3 mr = -kr * st.roll - (crit * arm_r) * wr;
    const double mmax = arm_r * fn, m2 = mr.squaredNorm();
    if (m2 > mmax * mmax) {
      mr *= mmax / std::sqrt(m2);
      st.roll = -mr / kr;
    }
    couple += mr;
  }
  if (arm_s > 0) {
    const double ks = 2.25 * kn * arm_s * arm_s;
    st.spin += ws * dt_;
    double ms = -ks * st.spin - (crit * arm_s) * ws;
    const double mmax = arm_s * fn;
    if (std::abs(ms) > mmax) {
      ms = std::copysign(mmax, ms);
      st.spin = -ms / ks;
    }
    couple += ms * n;
  }
}

/// One contact of grain i (normal n from its centre into the other, overlap delta, lever a_i)
/// against a grain j or a body (j < 0) moving with v_other / w_other at the contact point.
ECE_INLINE void World::resolve(int i, const Vec3& n, double delta, double a_i, const Vec3& v_other,
                               const Vec3& w_other, double r_star, int j, const PairParams& p,
                               std::uint64_t key, Vec3& force, Vec3& torque_i, Vec3& couple) {
  const Grain& s = grains_[static_cast<std::size_t>(i)];
  const Vec3 vc = s.v + s.w.cross(a_i * n) - v_other;
  const double vn = vc.dot(n);  // > 0 while approaching
  ContactState& st = contactState(i, j, key);
  // One square root chain per step: sq = sqrt(R* d), q4 = (R* d)^{1/4}; every stiffness and
  // dashpot below is a pair constant times sq or q4 (Hertz-Mindlin scaling, contact.hpp).
  const double sq = std::sqrt(r_star * delta), q4 = std::sqrt(sq);
  const double kD = 2.0 * std::sqrt(5.0 / 6.0) * p.damping_beta;
  const double se = p.sqrt_2e, sg = p.sqrt_8g;
  double fn = 4.0 / 3.0 * p.e_star * sq * delta + kD * se * q4 * st.sqrt_m * vn;
  if (fn < 0) fn = 0;  // no tension (this is why the COR needs calibrating)

  // Mindlin tangential spring with history, capped by Coulomb friction (docs/granular.md).
  const Vec3 vt = vc - vn * n;
  const double kt = 8.0 * p.g_star * sq;
  const double gt = opt_.tangential_damping * kD * sg * q4 * st.sqrt_m;
  detail::projectKeepLength(st.shear, n);
  st.shear += vt * dt_;
  Vec3 ft = -kt * st.shear - gt * vt;
  const double fmax = p.friction * fn;
  const double ft2 = ft.squaredNorm();
  if (ft2 > fmax * fmax) {
    ft *= (ft2 > 0 ? fmax / std::sqrt(ft2) : 0.0);
    st.shear = kt > 0 ? Vec3(-ft / kt) : Vec3::Zero();
  }
  force = -fn * n + ft;
  couple.setZero();
  rollAndSpin(st, p, n, s.w - w_other, r_star, fn, sq, q4, couple);
  torque_i = a_i * n.cross(ft) + couple;
}

ECE_INLINE void World::grainGrain(int i, int j) {
  Grain& si = grains_[static_cast<std::size_t>(i)];
  Grain& sj = grains_[static_cast<std::size_t>(j)];
  const Vec3 d = sj.x - si.x;
  const double rs = si.radius + sj.radius, d2 = d.squaredNorm();
  if (d2 >= rs * rs || d2 == 0.0) return;
  const double dist = std::sqrt(d2);
  const Vec3 n = d / dist;
  const double delta = rs - dist;
  const double ai = si.radius - 0.5 * delta, aj = sj.radius - 0.5 * delta;
  const Vec3 vj = sj.v + sj.w.cross(-aj * n);
  const double r_star = si.radius * sj.radius / rs;
  const PairParams& p =
      pairs_[static_cast<std::size_t>(si.material * materialCount() + sj.material)];
  Vec3 f, ti, c;
  resolve(i, n, delta, ai, vj, sj.w, r_star, j, p,
          detail::pairKey(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)), f, ti, c);
  force_[static_cast<std::size_t>(i)] += f;
  force_[static_cast<std::size_t>(j)] -= f;
  torque_[static_cast<std::size_t>(i)] += ti;
  torque_[static_cast<std::size_t>(j)] += aj * n.cross(f) - c;
  if (record_) {
    pair_force_[static_cast<std::size_t>(i)] += f;
    pair_force_[static_cast<std::size_t>(j)] -= f;
  }
}

ECE_INLINE void World::grainBody(int i, int bi) {
  Grain& s = grains_[static_cast<std::size_t>(i)];
  Body& b = bodies_[static_cast<std::size_t>(bi)];
  Vec3 n, pc;  // n: from the sphere centre into the body; pc: contact point on the surface
  double delta;
  if (b.kind == BodyKind::HalfSpace) {
    const double dist = (s.x - b.center).dot(b.normal);
    if (dist >= s.radius) return;
    delta = s.radius - dist;
    n = -b.normal;
    pc = s.x - dist * b.normal;
  } else {
    const Vec3 rel = s.x - b.center;
    const double reach = s.radius + body_reach_[static_cast<std::size_t>(bi)];  // cullBodies()
    if (rel.squaredNorm() >= reach * reach) return;
    const Vec3 pl = b.rotation.transpose() * rel;
    Vec3 q = pl.cwiseMax(-b.half_extents).cwiseMin(b.half_extents);
    const Vec3 dl = pl - q;
    const double d2 = dl.squaredNorm();
    Vec3 nl;
    if (d2 > 0) {
      if (d2 >= s.radius * s.radius) return;
      const double dist = std::sqrt(d2);
      nl = dl / dist;
      delta = s.radius - dist;
    } else {  // centre inside the box: push out through the nearest face
      const Vec3 pen = b.half_extents - pl.cwiseAbs();
      int k = 0;
      pen.minCoeff(&k);
      nl = Vec3::Zero();
      nl[k] = pl[k] >= 0 ? 1.0 : -1.0;
      delta = s.radius + pen[k];
      q[k] = nl[k] * b.half_extents[k];
    }
    n = -(b.rotation * nl);
    pc = b.center + b.rotation * q;
  }
  const Vec3 vb = b.velocity + b.angular_velocity.cross(pc - b.center);
  const PairParams& p = pairs_[static_cast<std::size_t>(s.material * materialCount() + b.material)];
  Vec3 f, ti, c;
  resolve(i, n, delta, s.radius - 0.5 * delta, vb, b.angular_velocity, s.radius, -1, p,
          detail::pairKey(static_cast<std::uint32_t>(i),
                          detail::kBodyBit | static_cast<std::uint32_t>(bi)),
          f, ti, c);
  force_[static_cast<std::size_t>(i)] += f;
  torque_[static_cast<std::size_t>(i)] += ti;
  b.force -= f;
  ++b.contacts;
  if (record_) body_log_.push_back({i, bi, f});
}

}  // namespace ece::granular

// ece/granular/detail/world_impl.hpp — World implementation (included by world.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <ece/granular/world.hpp>

namespace ece::granular {

namespace detail {
constexpr std::uint32_t kBodyBit = 0x80000000u;
inline std::uint64_t pair_key(std::uint32_t i, std::uint32_t j) {
  return (static_cast<std::uint64_t>(i) << 32) | j;
}
/// Keeps a history vector in the current tangent plane without changing its length. The
/// normal turns by a tiny angle per step, so the rescale uses sqrt(l2/m2) ~ 1 + (l2-m2)/(2 m2)
/// (error O(angle^4)).
inline void project_keep_length(Vec3& v, const Vec3& n) {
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

inline int World::add_material(const Material& m) {
  validate(m);
  if (finalized_) throw std::logic_error("World::add_material after finalize()");
  materials_.push_back(m);
  return static_cast<int>(materials_.size()) - 1;
}

inline int World::add_sphere(const Vec3& x, double radius, int material, const Vec3& v,
                             const Vec3& w) {
  if (!(radius > 0))
    throw std::invalid_argument("World::add_sphere: radius = " + std::to_string(radius));
  if (material < 0 || material >= material_count())
    throw std::invalid_argument("World::add_sphere: material = " + std::to_string(material));
  if (finalized_) {
    bool known = false;
    for (auto& [a, b] : calibrated_) known |= (a == material || b == material);
    if (!known) throw std::logic_error("World::add_sphere: new sphere material after finalize()");
  }
  const Material& m = materials_[static_cast<std::size_t>(material)];
  Sphere s;
  s.x = x;
  s.v = v;
  s.w = w;
  s.radius = radius;
  s.mass = m.density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  s.inertia = m.inertia_factor * s.mass * radius * radius;
  s.material = material;
  spheres_.push_back(s);
  force_.push_back(Vec3::Zero());
  torque_.push_back(Vec3::Zero());
  sphere_cell_.push_back(0);
  cell_items_.push_back(0);
  if (finalized_ && prev_.capacity() < 16 * spheres_.size()) grow_tables(64 * spheres_.size());
  return static_cast<int>(spheres_.size()) - 1;
}

inline int World::add_half_space(const Vec3& point, const Vec3& normal, int material,
                                 std::string name) {
  if (material < 0 || material >= material_count())
    throw std::invalid_argument("World::add_half_space: material = " + std::to_string(material));
  if (!(normal.norm() > 0)) throw std::invalid_argument("World::add_half_space: zero normal");
  Body b;
  b.kind = BodyKind::half_space;
  b.center = point;
  b.normal = normal.normalized();
  b.material = material;
  b.name = std::move(name);
  bodies_.push_back(b);
  return static_cast<int>(bodies_.size()) - 1;
}

inline int World::add_box(const Vec3& center, const Mat3& rotation, const Vec3& half_extents,
                          int material, bool kinematic, std::string name) {
  if (material < 0 || material >= material_count())
    throw std::invalid_argument("World::add_box: material = " + std::to_string(material));
  if (!(half_extents.minCoeff() > 0))
    throw std::invalid_argument("World::add_box '" + name + "': half extents must be > 0");
  Body b;
  b.kind = BodyKind::box;
  b.center = center;
  b.rotation = rotation;
  b.half_extents = half_extents;
  b.material = material;
  b.kinematic = kinematic;
  b.name = std::move(name);
  bodies_.push_back(b);
  return static_cast<int>(bodies_.size()) - 1;
}

inline void World::set_kinematic_state(int body, const Vec3& center, const Mat3& rotation,
                                       const Vec3& velocity, const Vec3& angular_velocity) {
  Body& b = bodies_.at(static_cast<std::size_t>(body));
  if (!b.kinematic)
    throw std::invalid_argument("World::set_kinematic_state: body '" + b.name + "' is static");
  b.center = center;
  b.rotation = rotation;
  b.velocity = velocity;
  b.angular_velocity = angular_velocity;
}

inline void World::finalize() {
  if (spheres_.empty()) throw std::logic_error("World::finalize: no spheres");
  const int m = material_count();
  pairs_.assign(static_cast<std::size_t>(m * m), PairParams{});
  std::vector<int> rep(static_cast<std::size_t>(m), -1);  // representative sphere per material
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i)
    if (rep[static_cast<std::size_t>(spheres_[static_cast<std::size_t>(i)].material)] < 0)
      rep[static_cast<std::size_t>(spheres_[static_cast<std::size_t>(i)].material)] = i;
  std::vector<bool> body_mat(static_cast<std::size_t>(m), false);
  for (const Body& b : bodies_) body_mat[static_cast<std::size_t>(b.material)] = true;
  struct Used {
    int a, b;
    double r_star, m_star;
  };
  std::vector<Used> used;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      pairs_[static_cast<std::size_t>(a * m + b)] =
          combine(materials_[static_cast<std::size_t>(a)], materials_[static_cast<std::size_t>(b)],
                  opt_.rule);
      const int ra = rep[static_cast<std::size_t>(a)], rb = rep[static_cast<std::size_t>(b)];
      if (ra < 0 || b < a) continue;
      const Sphere& sa = spheres_[static_cast<std::size_t>(ra)];
      if (rb >= 0) {
        const Sphere& sb = spheres_[static_cast<std::size_t>(rb)];
        used.push_back({a, b, sa.radius * sb.radius / (sa.radius + sb.radius),
                        sa.mass * sb.mass / (sa.mass + sb.mass)});
      }
      if (body_mat[static_cast<std::size_t>(b)] && (rb < 0 || a != b))
        used.push_back({a, b, sa.radius, sa.mass});
    }
  // Also sphere material a against a body material b < a.
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < a; ++b)
      if (rep[static_cast<std::size_t>(a)] >= 0 && body_mat[static_cast<std::size_t>(b)] &&
          rep[static_cast<std::size_t>(b)] < 0) {
        const Sphere& sa = spheres_[static_cast<std::size_t>(rep[static_cast<std::size_t>(a)])];
        used.push_back({a, b, sa.radius, sa.mass});
      }
  if (opt_.dt > 0) {
    dt_ = opt_.dt;
  } else {
    dt_ = std::numeric_limits<double>::infinity();
    for (const Used& u : used) {
      const int ra = rep[static_cast<std::size_t>(u.a)];
      const Sphere& s = spheres_[static_cast<std::size_t>(ra)];
      dt_ = std::min(dt_, auto_time_step(pairs_[static_cast<std::size_t>(u.a * m + u.b)],
                                         materials_[static_cast<std::size_t>(u.a)], s.radius,
                                         u.r_star, u.m_star, opt_.max_impact_speed));
    }
  }
  calibrated_.clear();
  for (const Used& u : used) {
    PairParams& p = pairs_[static_cast<std::size_t>(u.a * m + u.b)];
    calibrate_damping(p, u.r_star, u.m_star, dt_, opt_.calibration_speed);
    pairs_[static_cast<std::size_t>(u.b * m + u.a)] = p;
    calibrated_.push_back({u.a, u.b});
  }
  if (!(opt_.neighbor_skin >= 0))
    throw std::invalid_argument("WorldOptions::neighbor_skin = " +
                                std::to_string(opt_.neighbor_skin));
  lin_factor_ = std::pow(1.0 - opt_.linear_damping, dt_);
  ang_factor_ = std::pow(1.0 - opt_.angular_damping, dt_);
  // Small tables stay in cache; compute_forces() grows them (keeping the history) if crowded.
  prev_.reserve(16 * spheres_.size() + 64);
  cur_.reserve(16 * spheres_.size() + 64);
  finalized_ = true;
}

inline void World::resolve(int i, const Vec3& n, double delta, double a_i, const Vec3& v_other,
                           const Vec3& w_other, double r_star, int j, const PairParams& p,
                           std::uint64_t key, Vec3& force, Vec3& torque_i, Vec3& couple) {
  const Sphere& s = spheres_[static_cast<std::size_t>(i)];
  const Vec3 vc = s.v + s.w.cross(a_i * n) - v_other;
  const double vn = vc.dot(n);  // > 0 while approaching
  const ContactState* old = prev_.find(key);
  ContactState& st = cur_.insert(key);
  if (old) {
    st = *old;
  } else {
    st = ContactState{};
    // Reduced mass and inertia are constant over a contact: computed once (j < 0: a body).
    double m_star = s.mass, i_red = s.inertia;
    if (j >= 0) {
      const Sphere& o = spheres_[static_cast<std::size_t>(j)];
      m_star = s.mass * o.mass / (s.mass + o.mass);
      i_red = s.inertia * o.inertia / (s.inertia + o.inertia);
    }
    st.sqrt_m = std::sqrt(m_star);
    st.sqrt_i = std::sqrt(i_red);
    ++new_contacts_;
  }
  // One square root chain per step: sq = sqrt(R* d), q4 = (R* d)^{1/4}; every stiffness and
  // dashpot below is a pair constant times sq or q4 (Hertz-Mindlin scaling, contact.hpp).
  const double sq = std::sqrt(r_star * delta), q4 = std::sqrt(sq);
  const double kD = 2.0 * std::sqrt(5.0 / 6.0) * p.damping_beta;
  const double se = p.sqrt_2e, sg = p.sqrt_8g;
  double fn = 4.0 / 3.0 * p.e_star * sq * delta + kD * se * q4 * st.sqrt_m * vn;
  if (fn < 0) fn = 0;  // no tension (this is why the COR needs calibrating)

  // Mindlin tangential spring with history, capped by Coulomb (notes §2.5).
  const Vec3 vt = vc - vn * n;
  const double kt = 8.0 * p.g_star * sq;
  const double gt = opt_.tangential_damping * kD * sg * q4 * st.sqrt_m;
  detail::project_keep_length(st.shear, n);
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

  // Rolling and spinning: spring-dashpot-slider on the relative rotation (EPSD / SDS), with
  // k_r = 2.25 k_n arm^2 and a dashpot of rolling_damping times critical.
  const double arm_r = p.rolling_mu * r_star + p.rolling_arm;
  const double arm_s = p.spinning_mu * r_star + p.spinning_arm;
  if (fn > 0 && (arm_r > 0 || arm_s > 0)) {
    const Vec3 wrel = s.w - w_other;
    const double kn = 2.0 * p.e_star * sq;
    const double ws = wrel.dot(n);
    const double crit =
        opt_.rolling_damping * 2.0 * 1.5 * se * q4 * st.sqrt_i;  // 2 sqrt(I k_r) / arm
    if (arm_r > 0) {
      const Vec3 wr = wrel - ws * n;
      const double kr = 2.25 * kn * arm_r * arm_r;
      detail::project_keep_length(st.roll, n);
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
  } else {
    st.roll.setZero();
    st.spin = 0.0;
  }
  torque_i = a_i * n.cross(ft) + couple;
}

inline void World::sphere_sphere(int i, int j) {
  Sphere& si = spheres_[static_cast<std::size_t>(i)];
  Sphere& sj = spheres_[static_cast<std::size_t>(j)];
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
      pairs_[static_cast<std::size_t>(si.material * material_count() + sj.material)];
  Vec3 f, ti, c;
  resolve(i, n, delta, ai, vj, sj.w, r_star, j, p,
          detail::pair_key(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)), f, ti, c);
  force_[static_cast<std::size_t>(i)] += f;
  force_[static_cast<std::size_t>(j)] -= f;
  torque_[static_cast<std::size_t>(i)] += ti;
  torque_[static_cast<std::size_t>(j)] += aj * n.cross(f) - c;
}

inline void World::sphere_body(int i, int bi) {
  Sphere& s = spheres_[static_cast<std::size_t>(i)];
  Body& b = bodies_[static_cast<std::size_t>(bi)];
  Vec3 n, pc;  // n: from the sphere centre into the body; pc: contact point on the surface
  double delta;
  if (b.kind == BodyKind::half_space) {
    const double dist = (s.x - b.center).dot(b.normal);
    if (dist >= s.radius) return;
    delta = s.radius - dist;
    n = -b.normal;
    pc = s.x - dist * b.normal;
  } else {
    const Vec3 rel = s.x - b.center;
    const double reach = s.radius + b.half_extents.norm();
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
  const PairParams& p =
      pairs_[static_cast<std::size_t>(s.material * material_count() + b.material)];
  Vec3 f, ti, c;
  resolve(i, n, delta, s.radius - 0.5 * delta, vb, b.angular_velocity, s.radius, -1, p,
          detail::pair_key(static_cast<std::uint32_t>(i),
                           detail::kBodyBit | static_cast<std::uint32_t>(bi)),
          f, ti, c);
  force_[static_cast<std::size_t>(i)] += f;
  torque_[static_cast<std::size_t>(i)] += ti;
  b.force -= f;
  ++b.contacts;
}

inline void World::grow_tables(std::size_t capacity) {
  ContactTable bigger;
  bigger.reserve(capacity);
  prev_.for_each([&](std::uint64_t k, const ContactState& s) { bigger.insert(k) = s; });
  prev_ = std::move(bigger);
  cur_.reserve(prev_.capacity());
}

inline void World::compute_forces() {
  // Grow the history tables between steps if they get crowded (rare; not per step).
  if (prev_.size() * 3 > prev_.capacity()) grow_tables(prev_.capacity() * 4);
  cur_.clear();
  const std::size_t n = spheres_.size();
  for (std::size_t i = 0; i < n; ++i) {
    force_[i] = spheres_[i].mass * opt_.gravity;
    torque_[i].setZero();
  }
  for (Body& b : bodies_) {
    b.force.setZero();
    b.contacts = 0;
  }
  if (neighbors_stale()) build_neighbors();
  for (const auto& [i, j] : nbr_) sphere_sphere(i, j);
  // A sphere can touch a body only if its centre lies in the body's world box grown by its
  // radius; half-spaces are unbounded and always tested.
  const int nb = body_count();
  if (body_lo_.size() != bodies_.size()) {
    body_lo_.resize(bodies_.size());
    body_hi_.resize(bodies_.size());
  }
  for (int b = 0; b < nb; ++b) {
    const Body& bd = bodies_[static_cast<std::size_t>(b)];
    Vec3& lo = body_lo_[static_cast<std::size_t>(b)];
    Vec3& hi = body_hi_[static_cast<std::size_t>(b)];
    if (bd.kind == BodyKind::box) {
      const Vec3 e = bd.rotation.cwiseAbs() * bd.half_extents;
      lo = bd.center - e;
      hi = bd.center + e;
    } else {
      lo.setConstant(-std::numeric_limits<double>::infinity());
      hi.setConstant(std::numeric_limits<double>::infinity());
    }
  }
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const Sphere& s = spheres_[static_cast<std::size_t>(i)];
    for (int b = 0; b < nb; ++b) {
      if (!bodies_[static_cast<std::size_t>(b)].enabled) continue;
      const Vec3& lo = body_lo_[static_cast<std::size_t>(b)];
      const Vec3& hi = body_hi_[static_cast<std::size_t>(b)];
      const double r = s.radius;
      if (s.x.x() < lo.x() - r || s.x.x() > hi.x() + r || s.x.y() < lo.y() - r ||
          s.x.y() > hi.y() + r || s.x.z() < lo.z() - r || s.x.z() > hi.z() + r)
        continue;
      sphere_body(i, b);
    }
  }
  std::swap(prev_, cur_);
  forces_valid_ = true;
}

inline void World::step() {
  if (!finalized_) finalize();
  if (!forces_valid_) compute_forces();
  // Velocity Verlet (kick-drift-kick, as LIGGGHTS nve/sphere); the velocity-dependent parts of
  // the contact force see the half-step velocity, exactly as in simulate_normal_collision().
  const std::size_t n = spheres_.size();
  const double h = 0.5 * dt_;
  for (std::size_t i = 0; i < n; ++i) {
    Sphere& s = spheres_[i];
    s.v += (h / s.mass) * force_[i];
    s.w += (h / s.inertia) * torque_[i];
    s.x += dt_ * s.v;
  }
  for (Body& b : bodies_) {
    if (!b.kinematic) continue;
    b.center += dt_ * b.velocity;
    const double wn = b.angular_velocity.norm();
    if (wn > 0)
      b.rotation =
          Eigen::AngleAxisd(wn * dt_, b.angular_velocity / wn).toRotationMatrix() * b.rotation;
  }
  compute_forces();
  for (std::size_t i = 0; i < n; ++i) {
    Sphere& s = spheres_[i];
    s.v += (h / s.mass) * force_[i];
    s.w += (h / s.inertia) * torque_[i];
    if (lin_factor_ != 1.0) s.v *= lin_factor_;
    if (ang_factor_ != 1.0) s.w *= ang_factor_;
  }
  time_ += dt_;
  ++steps_;
}

inline void World::advance(double duration) {
  if (!finalized_) finalize();
  const long k = std::lround(duration / dt_);
  for (long s = 0; s < k; ++s) step();
}

inline double World::kinetic_energy() const {
  double e = 0;
  for (const Sphere& s : spheres_)
    e += 0.5 * s.mass * s.v.squaredNorm() + 0.5 * s.inertia * s.w.squaredNorm();
  return e;
}

inline double World::max_speed() const {
  double v = 0;
  for (const Sphere& s : spheres_) v = std::max(v, s.v.norm());
  return v;
}

}  // namespace ece::granular

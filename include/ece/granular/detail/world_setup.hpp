// ece/granular/detail/world_setup.hpp — World construction: materials, grains, bodies and
// finalize() (pair table, time step, COR calibration). Included by world.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ece/core/config.hpp"
#include "ece/granular/world.hpp"

namespace ece::granular {

ECE_INLINE int World::addMaterial(const Material& m) {
  validate(m);
  if (finalized_) throw std::logic_error("World::addMaterial after finalize()");
  materials_.push_back(m);
  return static_cast<int>(materials_.size()) - 1;
}

ECE_INLINE int World::addGrain(const Vec3& x, double radius, int material, const Vec3& v,
                               const Vec3& w) {
  if (!(radius > 0))
    throw std::invalid_argument("World::addGrain: radius = " + std::to_string(radius));
  if (material < 0 || material >= materialCount())
    throw std::invalid_argument("World::addGrain: material = " + std::to_string(material));
  if (finalized_) {
    bool known = false;
    for (auto& [a, b] : calibrated_) known |= (a == material || b == material);
    if (!known) throw std::logic_error("World::addGrain: new sphere material after finalize()");
  }
  const Material& m = materials_[static_cast<std::size_t>(material)];
  Grain s;
  s.x = x;
  s.v = v;
  s.w = w;
  s.radius = radius;
  s.mass = m.density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  s.inertia = m.inertia_factor * s.mass * radius * radius;
  s.material = material;
  grains_.push_back(s);
  force_.push_back(Vec3::Zero());
  torque_.push_back(Vec3::Zero());
  offset_.push_back(Vec3::Zero());
  arm_.push_back(Vec3::Zero());
  sphere_cell_.push_back(0);
  cell_items_.push_back(0);
  if (finalized_ && prev_.capacity() < 16 * grains_.size()) growTables(64 * grains_.size());
  return static_cast<int>(grains_.size()) - 1;
}

ECE_INLINE int World::addHalfSpace(const Vec3& point, const Vec3& normal, int material,
                                   std::string name) {
  if (material < 0 || material >= materialCount())
    throw std::invalid_argument("World::addHalfSpace: material = " + std::to_string(material));
  if (!(normal.norm() > 0)) throw std::invalid_argument("World::addHalfSpace: zero normal");
  Body b;
  b.kind = BodyKind::HalfSpace;
  b.center = point;
  b.normal = normal.normalized();
  b.material = material;
  b.name = std::move(name);
  bodies_.push_back(b);
  return static_cast<int>(bodies_.size()) - 1;
}

ECE_INLINE int World::addBox(const Vec3& center, const Mat3& rotation, const Vec3& half_extents,
                             int material, bool kinematic, std::string name) {
  if (material < 0 || material >= materialCount())
    throw std::invalid_argument("World::addBox: material = " + std::to_string(material));
  if (!(half_extents.minCoeff() > 0))
    throw std::invalid_argument("World::addBox '" + name + "': half extents must be > 0");
  Body b;
  b.kind = BodyKind::Box;
  b.center = center;
  b.rotation = rotation;
  b.half_extents = half_extents;
  b.material = material;
  b.kinematic = kinematic;
  b.name = std::move(name);
  bodies_.push_back(b);
  return static_cast<int>(bodies_.size()) - 1;
}

ECE_INLINE void World::setKinematicState(int body, const Vec3& center, const Mat3& rotation,
                                         const Vec3& velocity, const Vec3& angular_velocity) {
  Body& b = bodies_.at(static_cast<std::size_t>(body));
  if (!b.kinematic)
    throw std::invalid_argument("World::setKinematicState: body '" + b.name + "' is static");
  b.center = center;
  b.rotation = rotation;
  b.velocity = velocity;
  b.angular_velocity = angular_velocity;
}

ECE_INLINE void World::finalize() {
  if (grains_.empty()) throw std::logic_error("World::finalize: no spheres");
  const int m = materialCount();
  pairs_.assign(static_cast<std::size_t>(m * m), PairParams{});
  std::vector<int> rep(static_cast<std::size_t>(m), -1);  // representative sphere per material
  for (int i = 0; i < static_cast<int>(grains_.size()); ++i)
    if (rep[static_cast<std::size_t>(grains_[static_cast<std::size_t>(i)].material)] < 0)
      rep[static_cast<std::size_t>(grains_[static_cast<std::size_t>(i)].material)] = i;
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
      const Grain& sa = grains_[static_cast<std::size_t>(ra)];
      if (rb >= 0) {
        const Grain& sb = grains_[static_cast<std::size_t>(rb)];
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
        const Grain& sa = grains_[static_cast<std::size_t>(rep[static_cast<std::size_t>(a)])];
        used.push_back({a, b, sa.radius, sa.mass});
      }
  if (opt_.dt > 0) {
    dt_ = opt_.dt;
  } else {
    dt_ = std::numeric_limits<double>::infinity();
    for (const Used& u : used) {
      const int ra = rep[static_cast<std::size_t>(u.a)];
      const Grain& s = grains_[static_cast<std::size_t>(ra)];
      dt_ = std::min(dt_, autoTimeStep(pairs_[static_cast<std::size_t>(u.a * m + u.b)],
                                       materials_[static_cast<std::size_t>(u.a)], s.radius,
                                       u.r_star, u.m_star, opt_.max_impact_speed));
    }
  }
  calibrated_.clear();
  for (const Used& u : used) {
    PairParams& p = pairs_[static_cast<std::size_t>(u.a * m + u.b)];
    calibrateDamping(p, u.r_star, u.m_star, dt_, opt_.calibration_speed);
    pairs_[static_cast<std::size_t>(u.b * m + u.a)] = p;
    calibrated_.push_back({u.a, u.b});
  }
  if (!(opt_.neighbor_skin >= 0))
    throw std::invalid_argument("WorldOptions::neighbor_skin = " +
                                std::to_string(opt_.neighbor_skin));
  lin_factor_ = std::pow(1.0 - opt_.linear_damping, dt_);
  ang_factor_ = std::pow(1.0 - opt_.angular_damping, dt_);
  // Small tables stay in cache; computeForces() grows them (keeping the history) if crowded.
  prev_.reserve(16 * grains_.size() + 64);
  cur_.reserve(16 * grains_.size() + 64);
  finalized_ = true;
}

}  // namespace ece::granular

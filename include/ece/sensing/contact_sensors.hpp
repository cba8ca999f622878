// ece/sensing/contact_sensors.hpp — the three contact sensor models of paper §3.
//
// Usage:
//   ece::sensing::TactileSensor tactile;                 // which sensor bodies touch
//   ece::sensing::ForceSensor force;                     // + contact normal (15° tolerance)
//   ece::sensing::OracleSensor oracle;                   // + which environment surface
//   auto o = force.observe(particle.contacts);
//
// Observations are stored inline (no heap) because the planner compares one per particle per
// simulated action. Contacts on non-sensor bodies never reach a sensor model: they make the
// particle invalid first (ContactDetector).
#pragma once

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <numbers>

#include "ece/belief/particle.hpp"
#include "ece/sensing/sensor_model.hpp"

namespace ece::sensing {

/// Two normals "differ" when the angle between them exceeds this (paper §5, force sensor).
inline constexpr double kNormalToleranceDeg = 15.0;

inline bool normalsAgree(const geometry::Vec3& a, const geometry::Vec3& b,
                         double tol_deg = kNormalToleranceDeg) {
  return a.dot(b) >= std::cos(tol_deg * std::numbers::pi / 180.0) * a.norm() * b.norm();
}

inline nlohmann::ordered_json vecJson(const geometry::Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

/// O_tactile(q) = {sensor_i in contact}: a bit per robot body (at most 64 bodies).
struct TactileSensor {
  using Observation = std::uint64_t;
  const char* name() const { return "tactile"; }
  Observation observe(const belief::ContactList& c) const {
    Observation m = 0;
    for (const auto& p : c)
      if (p.body >= 0 && p.body < 64) m |= Observation{1} << p.body;
    return m;
  }
  bool same(Observation a, Observation b) const { return a == b; }
  nlohmann::ordered_json toJson(Observation o) const {
    nlohmann::ordered_json bodies = nlohmann::ordered_json::array();
    for (int i = 0; i < 64; ++i)
      if (o & (Observation{1} << i)) bodies.push_back(i);
    return {{"sensor", "tactile"}, {"bodies", bodies}};
  }
};

/// A contact observation keyed by `key` (robot body, or body and surface), with its normal.
struct KeyedNormal {
  int body = -1;
  int key = -1;
  geometry::Vec3 normal = geometry::Vec3::Zero();
};
using KeyedNormals = belief::InlineVector<KeyedNormal, belief::kMaxContacts>;

namespace detail {

/// Same multiset of keys, each matched to a normal within tolerance (greedy one-to-one).
inline bool sameKeyed(const KeyedNormals& a, const KeyedNormals& b) {
  if (a.size() != b.size()) return false;
  std::uint32_t used = 0;
  for (const auto& x : a) {
    bool found = false;
    for (std::size_t j = 0; j < b.size() && !found; ++j) {
      if (used & (1u << j)) continue;
      if (b[j].body == x.body && b[j].key == x.key && normalsAgree(x.normal, b[j].normal)) {
        used |= 1u << j;
        found = true;
      }
    }
    if (!found) return false;
  }
  return true;
}

}  // namespace detail

/// O_force(q) = {(sensor_i, n_i)}; observations differ when normals differ by more than 15°.
struct ForceSensor {
  using Observation = KeyedNormals;
  const char* name() const { return "force"; }
  Observation observe(const belief::ContactList& c) const {
    Observation o;
    for (const auto& p : c) o.push_back({p.body, p.body, p.normal});
    return o;
  }
  bool same(const Observation& a, const Observation& b) const { return detail::sameKeyed(a, b); }
  nlohmann::ordered_json toJson(const Observation& o) const {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& x : o) list.push_back({{"body", x.body}, {"normal", vecJson(x.normal)}});
    return {{"sensor", "force"}, {"contacts", list}};
  }
};

/// O_oracle(q) = {(surface_robot, surface_EC, n)}: the robot body, the environment surface
/// (the obstacle, encoded −1 − obstacle, when no listed surface matches) and the normal.
struct OracleSensor {
  using Observation = KeyedNormals;
  const char* name() const { return "oracle"; }
  Observation observe(const belief::ContactList& c) const {
    Observation o;
    for (const auto& p : c)
      o.push_back({p.body, p.surface >= 0 ? p.surface : -1 - p.obstacle, p.normal});
    return o;
  }
  bool same(const Observation& a, const Observation& b) const { return detail::sameKeyed(a, b); }
  nlohmann::ordered_json toJson(const Observation& o) const {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& x : o) {
      nlohmann::ordered_json e = {{"body", x.body}};
      if (x.key >= 0)
        e["surface"] = x.key;
      else
        e["obstacle"] = -1 - x.key;
      e["normal"] = vecJson(x.normal);
      list.push_back(e);
    }
    return {{"sensor", "oracle"}, {"contacts", list}};
  }
};

static_assert(SensorModel<TactileSensor>);
static_assert(SensorModel<ForceSensor>);
static_assert(SensorModel<OracleSensor>);

}  // namespace ece::sensing

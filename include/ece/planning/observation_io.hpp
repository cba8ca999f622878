// ece/planning/observation_io.hpp — sensor observations read back from plan JSON.
//
// Usage:
//   ece::sensing::AnySensor s = ece::sensing::makeSensor(problem.sensor);
//   auto o = ece::planning::observationFromJson(s, step["expected_observation"], "/steps/2");
//   bool match = s.same(o, s.observe(particle.contacts));
//   double d = ece::planning::observationDistance(s, o, s.observe(particle.contacts));  // 0: same
//
// The inverse of the sensors' toJson: what a plan expects to observe after an action, compared
// with the sensor's own `same` (so force normals keep their 15° tolerance on replay).
#pragma once

#include <bit>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "ece/sensing/any_sensor.hpp"

namespace ece::planning {

namespace detail {

inline int intField(const nlohmann::ordered_json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number_integer())
    throw std::invalid_argument(where + "/" + key + ": expected an integer");
  return j[key].get<int>();
}

inline geometry::Vec3 normalField(const nlohmann::ordered_json& j, const std::string& where) {
  const std::string w = where + "/normal";
  if (!j.contains("normal") || !j["normal"].is_array() || j["normal"].size() != 3)
    throw std::invalid_argument(w + ": expected 3 numbers");
  geometry::Vec3 n;
  for (int i = 0; i < 3; ++i) {
    const auto& x = j["normal"][static_cast<std::size_t>(i)];
    if (!x.is_number()) throw std::invalid_argument(w + ": expected 3 numbers");
    n[i] = x.get<double>();
  }
  if (!(n.norm() > 0.0)) throw std::invalid_argument(w + ": zero vector");
  return n;
}

inline const nlohmann::ordered_json& contactsField(const nlohmann::ordered_json& j,
                                                   const std::string& where) {
  if (!j.contains("contacts") || !j["contacts"].is_array())
    throw std::invalid_argument(where + "/contacts: expected an array");
  if (j["contacts"].size() > belief::kMaxContacts)
    throw std::invalid_argument(where + "/contacts: more than " +
                                std::to_string(belief::kMaxContacts) + " contacts");
  return j["contacts"];
}

}  // namespace detail

/// Parse an observation written by `sensor.toJson`; the JSON's "sensor" must name `sensor`.
inline sensing::AnySensor::Observation observationFromJson(const sensing::AnySensor& sensor,
                                                           const nlohmann::ordered_json& j,
                                                           const std::string& where) {
  using Obs = sensing::AnySensor::Observation;
  if (!j.is_object() || !j.contains("sensor") || !j["sensor"].is_string())
    throw std::invalid_argument(where + "/sensor: expected a sensor name");
  const std::string name = j["sensor"].get<std::string>();
  if (name != sensor.name())
    throw std::invalid_argument(where + "/sensor: \"" + name + "\" but the problem's sensor is " +
                                sensor.name());
  switch (sensor.model.index()) {
    case 0: {
      if (!j.contains("bodies") || !j["bodies"].is_array())
        throw std::invalid_argument(where + "/bodies: expected an array of body indices");
      std::uint64_t m = 0;
      for (const auto& b : j["bodies"]) {
        if (!b.is_number_integer() || b.get<int>() < 0 || b.get<int>() >= 64)
          throw std::invalid_argument(where + "/bodies: expected body indices in [0, 64), got " +
                                      b.dump());
        m |= std::uint64_t{1} << b.get<int>();
      }
      return Obs(std::in_place_index<0>, m);
    }
    case 1: {
      sensing::ForceSensor::Observation o;
      int i = 0;
      for (const auto& c : detail::contactsField(j, where)) {
        const std::string w = where + "/contacts/" + std::to_string(i++);
        const int body = detail::intField(c, "body", w);
        o.push_back({body, body, detail::normalField(c, w)});
      }
      return Obs(std::in_place_index<1>, o);
    }
    default: {
      sensing::OracleSensor::Observation o;
      int i = 0;
      for (const auto& c : detail::contactsField(j, where)) {
        const std::string w = where + "/contacts/" + std::to_string(i++);
        const int body = detail::intField(c, "body", w);
        int key = 0;
        if (c.contains("surface"))
          key = detail::intField(c, "surface", w);
        else
          key = -1 - detail::intField(c, "obstacle", w);
        o.push_back({body, key, detail::normalField(c, w)});
      }
      return Obs(std::in_place_index<2>, o);
    }
  }
}

/// How far apart two observations are, for matching one that has no exact branch to the
/// closest (paper §5: "the policy executes the child whose belief best matches the observed
/// contact state"). Tactile: the number of patches in one set only. Force/oracle: each contact
/// of one without a partner (same body and key) in the other counts 1, a partner whose normal
/// disagrees counts (1 − cos)/2 ∈ (0, 1]. 0 exactly when `same` holds for tactile.
inline double observationDistance(const sensing::TactileSensor&, std::uint64_t a, std::uint64_t b) {
  return static_cast<double>(std::popcount(a ^ b));
}

inline double keyedDistance(const sensing::KeyedNormals& a, const sensing::KeyedNormals& b) {
  std::uint32_t used = 0;
  double d = 0.0;
  for (const auto& x : a) {
    int best = -1;
    double best_cost = 2.0;
    for (std::size_t j = 0; j < b.size(); ++j) {
      if ((used & (1u << j)) || b[j].body != x.body || b[j].key != x.key) continue;
      const double c = sensing::normalsAgree(x.normal, b[j].normal)
                           ? 0.0
                           : 0.5 * (1.0 - x.normal.normalized().dot(b[j].normal.normalized()));
      if (c < best_cost) {
        best_cost = c;
        best = static_cast<int>(j);
      }
    }
    if (best < 0) {
      d += 1.0;
    } else {
      used |= 1u << best;
      d += best_cost;
    }
  }
  return d + static_cast<double>(b.size()) - static_cast<double>(std::popcount(used));
}

inline double observationDistance(const sensing::ForceSensor&,
                                  const sensing::ForceSensor::Observation& a,
                                  const sensing::ForceSensor::Observation& b) {
  return keyedDistance(a, b);
}
inline double observationDistance(const sensing::OracleSensor&,
                                  const sensing::OracleSensor::Observation& a,
                                  const sensing::OracleSensor::Observation& b) {
  return keyedDistance(a, b);
}
inline double observationDistance(const sensing::AnySensor& s,
                                  const sensing::AnySensor::Observation& a,
                                  const sensing::AnySensor::Observation& b) {
  if (a.index() != b.index()) return 1e9;
  switch (s.model.index()) {
    case 0:
      return observationDistance(std::get<0>(s.model), std::get<0>(a), std::get<0>(b));
    case 1:
      return keyedDistance(std::get<1>(a), std::get<1>(b));
    default:
      return keyedDistance(std::get<2>(a), std::get<2>(b));
  }
}

}  // namespace ece::planning

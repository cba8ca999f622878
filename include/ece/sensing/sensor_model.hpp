// ece/sensing/sensor_model.hpp — the contact sensor model concept and belief validity (Eq. 1).
//
// Usage:
//   template <ece::sensing::SensorModel S> void f(const S& s, const ContactList& c) {
//     typename S::Observation o = s.observe(c);
//     bool same = s.same(o, s.observe(other));
//     nlohmann::ordered_json j = s.toJson(o);
//   }
//   auto v = ece::sensing::checkValidity(belief.particles, sensor, eps, /*conformant=*/true);
//
// A sensor model maps a particle's contacts to what the robot would observe (paper §3:
// tactile, force, oracle). The conformant planner (CERRT) needs every particle to share one
// observation; the contingent planners partition by it instead.
#pragma once

#include <concepts>
#include <nlohmann/json.hpp>
#include <span>

#include "ece/belief/particle.hpp"

namespace ece::sensing {

template <class S>
concept SensorModel = requires(const S& s, const belief::ContactList& c,
                               const typename S::Observation& a) {
  typename S::Observation;
  { s.observe(c) } -> std::same_as<typename S::Observation>;
  { s.same(a, a) } -> std::same_as<bool>;
  { s.toJson(a) } -> std::same_as<nlohmann::ordered_json>;
  { s.name() } -> std::convertible_to<const char*>;
};

template <class Observation>
struct Validity {
  bool valid = false;
  int valid_count = 0;
  bool consensus = true;    ///< every valid particle observes the same as the reference
  Observation observation;  ///< the reference (first valid) particle's observation
};

/// Paper Eq. 1 with particles: the valid fraction must exceed 1 − ε (ε = 0: all valid); with
/// `conformant`, every valid particle must also share one observation (CERRT, §4.2).
template <SensorModel S, class ParticleT>
Validity<typename S::Observation> checkValidity(std::span<const ParticleT> particles,
                                                const S& sensor, double epsilon, bool conformant) {
  Validity<typename S::Observation> v;
  bool have_ref = false;
  for (const auto& p : particles) {
    if (!p.valid) continue;
    ++v.valid_count;
    if (!have_ref) {
      v.observation = sensor.observe(p.contacts);
      have_ref = true;
    } else if (v.consensus && !sensor.same(v.observation, sensor.observe(p.contacts))) {
      v.consensus = false;
    }
  }
  const double n = static_cast<double>(particles.size());
  const bool enough = epsilon <= 0.0 ? (v.valid_count == static_cast<int>(particles.size()))
                                     : (v.valid_count > (1.0 - epsilon) * n);
  v.valid = have_ref && enough && (!conformant || v.consensus);
  return v;
}

}  // namespace ece::sensing

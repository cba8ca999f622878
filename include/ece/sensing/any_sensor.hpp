// ece/sensing/any_sensor.hpp — a sensor model chosen at run time (problem files name one).
//
// Usage:
//   ece::sensing::AnySensor s{ece::sensing::ForceSensor{}};   // app::makeSensor(kind) from a file
//   auto o = s.observe(p.contacts);   // a variant over the three observation types
#pragma once

#include <variant>

#include "ece/sensing/contact_sensors.hpp"

namespace ece::sensing {

struct AnySensor {
  using Model = std::variant<TactileSensor, ForceSensor, OracleSensor>;
  using Observation =
      std::variant<TactileSensor::Observation, ForceSensor::Observation, OracleSensor::Observation>;
  Model model;

  const char* name() const {
    return std::visit([](const auto& m) { return m.name(); }, model);
  }
  Observation observe(const belief::ContactList& c) const {
    // Force and oracle share an observation type, so construct by index.
    switch (model.index()) {
      case 0:
        return Observation(std::in_place_index<0>, std::get<0>(model).observe(c));
      case 1:
        return Observation(std::in_place_index<1>, std::get<1>(model).observe(c));
      default:
        return Observation(std::in_place_index<2>, std::get<2>(model).observe(c));
    }
  }
  bool same(const Observation& a, const Observation& b) const {
    if (a.index() != b.index() || a.index() != model.index()) return false;
    switch (model.index()) {
      case 0:
        return std::get<0>(model).same(std::get<0>(a), std::get<0>(b));
      case 1:
        return std::get<1>(model).same(std::get<1>(a), std::get<1>(b));
      default:
        return std::get<2>(model).same(std::get<2>(a), std::get<2>(b));
    }
  }
  nlohmann::ordered_json toJson(const Observation& o) const {
    switch (model.index()) {
      case 0:
        return std::get<0>(model).toJson(std::get<0>(o));
      case 1:
        return std::get<1>(model).toJson(std::get<1>(o));
      default:
        return std::get<2>(model).toJson(std::get<2>(o));
    }
  }
};

static_assert(SensorModel<AnySensor>);

}  // namespace ece::sensing

// ece/planning/plan_io.hpp — actions, vectors and belief summaries as JSON (nlohmann ordered_json).
//
// Usage:
//   nlohmann::ordered_json a = ece::planning::actionJson(u);           // one action
//   auto u = ece::planning::actionFromJson<R>(plan["steps"][0]);        // for `ece execute`
//   (whole plans and trees: app/plan_json.hpp)
//
// A plan step is an action (type, nominal start `from`, commanded `target`, and for slides the
// surface slid on), the event expected to end it, and the observation expected after it.
// Doubles are written with round-trip precision, so the same seed gives the same bytes.
#pragma once

#include <climits>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "ece/planning/status.hpp"
#include "ece/planning/tree.hpp"

namespace ece::planning {

using Json = nlohmann::ordered_json;

template <class V>
Json vectorJson(const V& v) {
  Json a = Json::array();
  for (int i = 0; i < static_cast<int>(v.size()); ++i) a.push_back(v[i]);
  return a;
}

template <class V>
V vectorFromJson(const Json& j, const std::string& what) {
  V v;
  if (!j.is_array() || static_cast<int>(j.size()) != static_cast<int>(v.size()))
    throw std::invalid_argument(what + ": expected " + std::to_string(v.size()) + " numbers");
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (!j[static_cast<std::size_t>(i)].is_number())
      throw std::invalid_argument(what + ": expected numbers");
    v[i] = j[static_cast<std::size_t>(i)].template get<double>();
  }
  return v;
}

template <robot::Robot R>
Json actionJson(const policy::Action<R>& u) {
  Json j;
  j["action"] = std::string(policy::actionName(u.type));
  j["from"] = vectorJson(u.from);
  j["target"] = vectorJson(u.target);
  if (u.type == policy::ActionType::GuardedMove) {
    const auto d = (u.target - u.from).normalized().eval();
    j["direction"] = vectorJson(d);
  }
  if (u.isSlide()) {
    j["slide"] = {{"body", u.slide_body},
                  {"obstacle", u.slide_obstacle},
                  {"surface", u.slide_surface},
                  {"plane_normal", vectorJson(u.plane_normal)},
                  {"plane_point", vectorJson(u.plane_point)},
                  {"contact_local", vectorJson(u.contact_local)}};
  }
  return j;
}

/// An optional integer field of a JSON object as an int (`fallback` when absent). A non-object,
/// a non-integer or a value outside int throws std::invalid_argument naming `where`/key: a
/// json::type_error (or a double cast to int) would name neither.
inline int intFieldOr(const Json& obj, const char* key, int fallback, const std::string& where) {
  if (!obj.is_object()) throw std::invalid_argument(where + ": expected an object");
  const auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  const bool fits =
      it->is_number_integer() &&
      (it->is_number_unsigned() ? it->template get<std::uint64_t>() <= std::uint64_t{INT_MAX}
                                : it->template get<std::int64_t>() >= INT_MIN &&
                                      it->template get<std::int64_t>() <= INT_MAX);
  if (!fits)
    throw std::invalid_argument(where + "/" + key + ": expected an integer, got " + it->dump());
  return it->template get<int>();
}

/// An optional number field of a JSON object (`fallback` when absent); throws like intFieldOr.
inline double numberFieldOr(const Json& obj, const char* key, double fallback,
                            const std::string& where) {
  if (!obj.is_object()) throw std::invalid_argument(where + ": expected an object");
  const auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  if (!it->is_number())
    throw std::invalid_argument(where + "/" + key + ": expected a number, got " + it->dump());
  return it->template get<double>();
}

template <robot::Robot R>
policy::Action<R> actionFromJson(const Json& j, const std::string& where = "step") {
  using Cfg = typename R::Configuration;
  policy::Action<R> u;
  if (!j.contains("action") || !j["action"].is_string() ||
      !policy::parseActionType(j["action"].get<std::string>(), u.type))
    throw std::invalid_argument(where +
                                "/action: expected connect, guarded_move, slide or "
                                "guarded_slide");
  u.from = vectorFromJson<Cfg>(j.value("from", Json()), where + "/from");
  u.target = vectorFromJson<Cfg>(j.value("target", Json()), where + "/target");
  if (u.isSlide()) {
    if (!j.contains("slide")) throw std::invalid_argument(where + "/slide: missing");
    const Json& s = j["slide"];
    u.slide_body = intFieldOr(s, "body", -1, where + "/slide");
    u.slide_obstacle = intFieldOr(s, "obstacle", -1, where + "/slide");
    u.slide_surface = intFieldOr(s, "surface", -1, where + "/slide");
    u.plane_normal = vectorFromJson<geometry::Vec3>(s.value("plane_normal", Json()),
                                                    where + "/slide/plane_normal");
    u.plane_point = vectorFromJson<geometry::Vec3>(s.value("plane_point", Json()),
                                                   where + "/slide/plane_point");
    u.contact_local = vectorFromJson<geometry::Vec3>(s.value("contact_local", Json()),
                                                     where + "/slide/contact_local");
  }
  return u;
}

template <class T>
Json beliefSummaryJson(const Vertex<T>& v) {
  return {{"mean", vectorJson(v.belief.mean)},
          {"tool_mean", vectorJson(v.belief.tool_mean)},
          {"d_sigma_tool", v.belief.uncertainty(belief::UncertaintySpace::Tool)},
          {"d_sigma_joint", v.belief.uncertainty(belief::UncertaintySpace::Joint)},
          {"particles", v.belief.size()}};
}

}  // namespace ece::planning

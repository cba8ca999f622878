// examples/cli/pile_file.hpp — the settings of an `ece pile` run, and reading them from a JSON
// pile file (data/piles/h1.json ... h3.json are the paper's three studies).
//
// Usage:
//   ece::cli::PileSettings s = ece::cli::loadPileFile("data/piles/h2.json");  // LoadError
//
// A pile file holds the study ("hypothesis"), its run options and the trial parameters the
// protocol fixes otherwise: the ball (radius, kappa), the strategy (speed, slide distance, force
// threshold, start gap, wall stop) and the shovel (width, lengths, thickness, theta in degrees).
// It is read through the bounded reader (ece/io/json_file.hpp); every refusal names the file,
// the JSON pointer and the value: unknown keys (typos), wrong types, NaN/inf (not JSON), values
// outside physically meant ranges. Every key is optional except "hypothesis"; a missing key
// keeps the built-in default, so {"hypothesis": "h1"} runs exactly `ece pile --hypothesis h1`.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "ece/granular/trial.hpp"
#include "ece/io/json_file.hpp"
#include "ece/io/load_error.hpp"

namespace ece::cli {

struct PileSettings {
  std::string hypothesis;
  int trials = 50;
  std::uint64_t seed = 1;
  std::string rule = "pybullet";
  double kappa = 0.4, dt_scale = 1.0;
  std::vector<int> balls{1, 5, 10, 14, 15};
  granular::TrialConfig base;  ///< radius, strategy and shovel (the rest is set per condition)
};

namespace detail {

class PileFields {
 public:
  explicit PileFields(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
    throw io::LoadError(file_, ptr, what);
  }
  const nlohmann::ordered_json& object(const nlohmann::ordered_json& v, const std::string& ptr,
                                       std::initializer_list<const char*> keys) const {
    if (!v.is_object()) fail(ptr, "expected an object, got " + v.dump());
    for (const auto& [k, _] : v.items()) {
      bool known = false;
      std::string list;
      for (const char* key : keys) {
        known = known || k == key;
        list += std::string(list.empty() ? "" : ", ") + key;
      }
      if (!known) fail(ptr + "/" + k, "unknown field (expected one of: " + list + ")");
    }
    return v;
  }
  /// Reads v[key] into x when present; NaN cannot occur (not JSON), inf overflows the parser.
  void number(const nlohmann::ordered_json& v, const std::string& ptr, const char* key, double lo,
              double hi, double& x) const {
    const auto it = v.find(key);
    if (it == v.end()) return;
    const std::string p = ptr + "/" + key;
    if (!it->is_number()) fail(p, "expected a number, got " + it->dump());
    const double y = it->get<double>();
    if (!std::isfinite(y) || y < lo || y > hi)
      fail(p, "expected a number in [" + nlohmann::json(lo).dump() + ", " +
                  nlohmann::json(hi).dump() + "], got " + it->dump());
    x = y;
  }
  std::int64_t integer(const nlohmann::ordered_json& v, const std::string& p, std::int64_t lo,
                       std::int64_t hi) const {
    const bool ok =
        v.is_number_integer() &&
        !(v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) &&
        v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
    if (!ok)
      fail(p, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "], got " + v.dump());
    return v.get<std::int64_t>();
  }
  std::string choice(const nlohmann::ordered_json& v, const std::string& p,
                     std::initializer_list<const char*> allowed) const {
    std::string list;
    for (const char* a : allowed) {
      if (v.is_string() && v.get<std::string>() == a) return a;
      list += std::string(list.empty() ? "" : ", ") + a;
    }
    fail(p, "expected one of " + list + ", got " + v.dump());
  }

 private:
  std::string file_;
};

/// The "strategy" and "shovel" objects of a pile or order file, into c.
inline void readStrategy(const PileFields& f, const nlohmann::ordered_json& doc,
                         granular::TrialConfig& c) {
  if (doc.contains("strategy")) {
    const auto& v = f.object(doc["strategy"], "/strategy",
                             {"speed", "slide", "force_limit", "start_gap", "wall_stop"});
    f.number(v, "/strategy", "speed", 0.001, 2.0, c.speed);
    f.number(v, "/strategy", "slide", 0.01, 2.0, c.slide);
    f.number(v, "/strategy", "force_limit", 0.01, 1000.0, c.force_limit);
    f.number(v, "/strategy", "start_gap", 0.0, 1.0, c.start_gap);
    f.number(v, "/strategy", "wall_stop", 0.0, 0.1, c.wall_stop);
  }
  if (doc.contains("shovel")) {
    const auto& v = f.object(
        doc["shovel"], "/shovel",
        {"width", "finger_length", "palm_length", "back_height", "thickness", "theta_deg"});
    granular::ShovelGeometry& g = c.shovel;
    f.number(v, "/shovel", "width", 0.01, 1.0, g.width);
    f.number(v, "/shovel", "finger_length", 0.01, 1.0, g.finger_length);
    f.number(v, "/shovel", "palm_length", 0.005, 1.0, g.palm_length);
    f.number(v, "/shovel", "back_height", 0.005, 1.0, g.back_height);
    f.number(v, "/shovel", "thickness", 0.001, 0.1, g.thickness);
    double deg = g.theta * 180.0 / std::numbers::pi;
    f.number(v, "/shovel", "theta_deg", 1.0, 80.0, deg);
    if (v.contains("theta_deg")) g.theta = deg * std::numbers::pi / 180.0;
  }
}

}  // namespace detail

inline PileSettings loadPileFile(const std::string& path, const io::ReadLimits& limits = {}) {
  const nlohmann::ordered_json doc = io::readJsonFile(path, limits);
  const detail::PileFields f(path);
  f.object(doc, "",
           {"hypothesis", "trials", "seed", "rule", "kappa", "dt_scale", "balls", "ball",
            "strategy", "shovel", "note"});
  PileSettings s;
  const auto h = doc.find("hypothesis");
  if (h == doc.end()) f.fail("/hypothesis", "missing (h1, h2, h2_cylinders or h3)");
  s.hypothesis = f.choice(*h, "/hypothesis", {"h1", "h2", "h2_cylinders", "h3"});
  if (doc.contains("note") && !doc["note"].is_string())
    f.fail("/note", "expected a string, got " + doc["note"].dump());
  if (doc.contains("trials"))
    s.trials = static_cast<int>(f.integer(doc["trials"], "/trials", 1, 100000));
  if (doc.contains("seed")) {
    const auto& v = doc["seed"];
    if (!v.is_number_unsigned()) f.fail("/seed", "expected an unsigned integer, got " + v.dump());
    s.seed = v.get<std::uint64_t>();
  }
  if (doc.contains("rule")) s.rule = f.choice(doc["rule"], "/rule", {"pybullet", "physical"});
  f.number(doc, "", "kappa", 0.05, 0.6667, s.kappa);
  f.number(doc, "", "dt_scale", 0.01, 5.0, s.dt_scale);
  if (doc.contains("balls")) {
    const auto& v = doc["balls"];
    if (!v.is_array() || v.empty() || v.size() > 100)
      f.fail("/balls", "expected 1 to 100 pile cardinalities, got " + v.dump());
    s.balls.clear();
    for (std::size_t i = 0; i < v.size(); ++i)
      s.balls.push_back(static_cast<int>(f.integer(v[i], "/balls/" + std::to_string(i), 1, 400)));
  }
  granular::TrialConfig& c = s.base;
  if (doc.contains("ball")) {
    f.object(doc["ball"], "/ball", {"radius"});
    f.number(doc["ball"], "/ball", "radius", 0.005, 0.1, c.radius);
  }
  detail::readStrategy(f, doc, c);
  return s;
}

}  // namespace ece::cli

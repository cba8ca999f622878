// examples/cli/pile_file.hpp — the settings of an `ece pile` run, and reading them from a JSON
// pile file (data/piles/h1.json ... h3.json are the paper's three studies).
//
// Usage:
//   ece::cli::PileSettings s = ece::cli::loadPileFile("data/piles/h2.json");  // LoadError
//
// A pile file holds the study ("hypothesis"), its run options and the trial parameters the
// protocol fixes otherwise: the ball (radius, kappa), the strategy (its parameters: speed, slide
// distance, force threshold, start gap, wall stop; or an ECE sequence, strategy_file.hpp) and the
// shovel (width, lengths, thickness, theta in degrees).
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
#include "pile_fields.hpp"
#include "strategy_file.hpp"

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

// examples/cli/order_file.hpp — reading a bin-picking order file (granular/order.hpp) for
// `ece pile --order FILE --orders K`; data/orders/ holds one per object of the paper's table.
//
// Usage:
//   ece::granular::OrderConfig c = ece::cli::loadOrderFile("data/orders/cylinder.json");
//
// Keys (all optional except "object"): object (cylinder, apple, lime, tennis_ball), items (the
// pile's state M), order (N), max_attempts, tilt_deg, hold_height, aim_sigma, dt (s; 0 = the
// automatic rule), rule, bin {x, y,
// wall_height}, strategy (parameters or an ECE sequence, strategy_file.hpp) and shovel as in a
// pile file (pile_file.hpp). Read through the bounded
// reader; refusals name the file, the JSON pointer and the value.
#pragma once

#include <string>

#include "ece/granular/order.hpp"
#include "pile_file.hpp"

namespace ece::cli {

inline granular::OrderConfig loadOrderFile(const std::string& path,
                                           const io::ReadLimits& limits = {}) {
  const nlohmann::ordered_json doc = io::readJsonFile(path, limits);
  const detail::PileFields f(path);
  f.object(doc, "",
           {"object", "items", "order", "max_attempts", "tilt_deg", "hold_height", "aim_sigma",
            "dt", "rule", "bin", "strategy", "shovel", "note"});
  granular::OrderConfig c;
  const auto o = doc.find("object");
  if (o == doc.end()) f.fail("/object", "missing (cylinder, apple, lime or tennis_ball)");
  c.object =
      granular::objectPreset(f.choice(*o, "/object", {"cylinder", "apple", "lime", "tennis_ball"}));
  if (doc.contains("note") && !doc["note"].is_string())
    f.fail("/note", "expected a string, got " + doc["note"].dump());
  if (doc.contains("items")) c.items = static_cast<int>(f.integer(doc["items"], "/items", 1, 60));
  if (doc.contains("order")) c.order = static_cast<int>(f.integer(doc["order"], "/order", 1, 60));
  if (c.order > c.items)
    f.fail("/order", "an order of " + std::to_string(c.order) + " from " + std::to_string(c.items) +
                         " items cannot be filled");
  if (doc.contains("max_attempts"))
    c.max_attempts = static_cast<int>(f.integer(doc["max_attempts"], "/max_attempts", 1, 1000));
  f.number(doc, "", "tilt_deg", 0.0, 30.0, c.tilt_deg);
  f.number(doc, "", "hold_height", 0.005, 0.09, c.hold_height);
  f.number(doc, "", "aim_sigma", 0.0, 0.1, c.aim_sigma);
  f.number(doc, "", "dt", 0.0, 1e-3, c.strategy.dt);  // 0: automatic
  if (doc.contains("rule"))
    c.strategy.rule = f.choice(doc["rule"], "/rule", {"pybullet", "physical"}) == "physical"
                          ? granular::CombineRule::Physical
                          : granular::CombineRule::PyBullet;
  if (doc.contains("bin")) {
    const auto& b = f.object(doc["bin"], "/bin", {"x", "y", "wall_height"});
    f.number(b, "/bin", "x", 0.1, 2.0, c.bin_x);
    f.number(b, "/bin", "y", 0.1, 2.0, c.bin_y);
    f.number(b, "/bin", "wall_height", 0.02, 1.0, c.wall_height);
  }
  detail::readStrategy(f, doc, c.strategy);
  return c;
}

}  // namespace ece::cli

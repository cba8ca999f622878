// Plan documents with a "policy" for the policy-drawing tests: hand-built nodes, a generated
// policy shaped like the planners' (runs of actions, a contingency every few nodes), and the
// policies ConCERRT wrote for the bundled problems (tests/viz/data, trimmed to what the drawing
// reads), so that the size and overlap claims are checked on real input as well.
#pragma once

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace ece_test {

using Json = nlohmann::ordered_json;
using Outcome = std::tuple<int, double, std::string>;  // target, probability, label

inline Json node(int id, const std::string& kind, double p, const std::string& label,
                 const std::vector<Outcome>& outs = {}) {
  Json j = {{"id", id}, {"kind", kind}, {"probability", p}, {"label", label}};
  if (kind != "connected") return j;
  j["action"] = {{"action", "connect"}};
  j["outcomes"] = Json::array();
  for (const auto& [t, q, l] : outs)
    j["outcomes"].push_back({{"label", l}, {"probability", q}, {"target", t}});
  return j;
}

inline Json plan(const std::vector<Json>& nodes, int root) {
  Json j = {{"planner", "concerrt"}, {"p_pi", 0.9}, {"status", "EXACT_SOLUTION"}};
  j["policy"] = {{"root", root}, {"goal_node", 0}, {"nodes", nodes}};
  return j;
}

/// An n-node policy: runs of actions, a contingency every few nodes (two or three outcomes to
/// later nodes or the goal), contact labels from a gripper and a ball; the last nodes may be open.
inline Json generatedPolicy(int n, std::uint32_t seed) {
  auto next = [&] { return (seed = seed * 1664525u + 1013904223u) >> 8; };
  const std::vector<std::string> labels = {"free", "left_tip", "right_tip",
                                           "left_finger, right_tip", "ball_sensor (0,0,-1)"};
  std::vector<Json> nodes{node(0, "goal", 1.0, "goal")};
  for (int i = 1; i < n; ++i) {
    const std::string label = labels[next() % labels.size()];
    if (i >= n - 3 && i > 1 && next() % 2 == 0) {
      nodes.push_back(node(i, "open", 0.0, label));
      continue;
    }
    std::vector<Outcome> outs;
    const int branches = next() % 4 == 0 ? 2 + static_cast<int>(next() % 2) : 1;
    for (int b = 0; b < branches; ++b) {
      int t = b == 0 ? i + 1 : i + 2 + static_cast<int>(next() % 10);
      if (t >= n) t = 0;
      outs.emplace_back(t, 1.0 / branches, labels[next() % labels.size()]);
    }
    nodes.push_back(node(i, "connected", 0.5 + 0.5 * (next() % 100) / 100.0, label, outs));
  }
  return plan(nodes, 1);
}

/// A run of n - 1 actions without a contingency from the root (node 1) to the goal.
inline Json chainPolicy(int n, const std::string& label) {
  std::vector<Json> nodes{node(0, "goal", 1.0, "goal")};
  for (int i = 1; i < n; ++i)
    nodes.push_back(node(i, "connected", 1.0, label, {{i + 1 < n ? i + 1 : 0, 1.0, label}}));
  return plan(nodes, 1);
}

/// The ConCERRT (seed 1) policies of gripper_pomdp (50 beliefs), wam_wall (49, 3 open) and
/// gripper_large_maze (90, one unreachable goal node): `ece plan PROBLEM --planner concerrt
/// --seed 1 -o plan.json`, kept to planner, p_pi, status and the policy's root, goal_node and
/// nodes (id, kind, probability, label, action.action, outcomes' target, probability, label).
/// Stored rather than planned here: wam_wall stops at its time limit, so a new run may differ.
inline const std::vector<std::string>& plannerPolicies() {
  static const std::vector<std::string> names = {
      "gripper_pomdp_concerrt_s1", "wam_wall_concerrt_s1", "gripper_large_maze_concerrt_s1"};
  return names;
}
inline Json plannerPolicy(const std::string& name) {
  std::ifstream in(std::string(ECE_VIZ_TEST_DATA) + "/" + name + ".policy.json");
  if (!in) throw std::runtime_error(name + ".policy.json: cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return Json::parse(s.str());
}

}  // namespace ece_test

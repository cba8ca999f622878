// ece/app/plan_json.hpp — a solved planner as the JSON documents `ece plan` writes.
//
// Usage:
//   planner.solve(ptc);
//   nlohmann::ordered_json plan = ece::app::planJson(planner);   // conformant: "steps" root → goal
//                                                                // contingent: "policy" graph,
//                                                                P(π)
//   nlohmann::ordered_json tree = ece::app::treeJson(planner);   // every vertex and edge
//
// A conformant plan is one action sequence whose P(π) is 1 when solved; a contingent plan is a
// policy graph keyed by observations (planning/policy_graph.hpp) with its verified P(π). Doubles
// are written with round-trip precision, so the same seed gives the same bytes.
#pragma once

#include <string>

#include "ece/planning/partition.hpp"
#include "ece/planning/plan_io.hpp"
#include "ece/planning/policy_graph.hpp"
#include "ece/planning/status.hpp"

namespace ece::app {

using planning::Json;

namespace detail {

template <class P>
Json planHeader(const P& planner) {
  Json j;
  j["schema_version"] = 1;
  j["status"] = std::string(planning::statusName(planner.status()));
  j["seed"] = planner.problem().seed;
  j["goal"] = {{"configuration", planning::vectorJson(planner.problem().goal)},
               {"tolerance", planner.problem().goal_tolerance}};
  return j;
}

template <class Tr>
Json verticesJson(const planning::Tree<Tr>& tree, const typename Tr::Sensor& sensor) {
  Json vs = Json::array();
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const auto& v = tree[static_cast<int>(i)];
    Json j = planning::beliefSummaryJson(v);
    j["id"] = i;
    j["parent"] = v.parent;
    j["goal"] = v.is_goal;
    j["covariance_trace"] = v.belief.covariance.trace();
    j["observation"] = sensor.toJson(v.observation);
    if (v.parent >= 0) {
      j["edge"] = planning::actionJson(v.action);
      j["edge"]["ends_with"] = std::string(policy::stopEventName(v.event));
    }
    Json ps = Json::array();
    for (const auto& p : v.belief.particles) {
      Json bodies = Json::array();
      for (const auto& c : p.contacts) bodies.push_back(c.body);
      ps.push_back(
          {{"q", planning::vectorJson(p.q)}, {"contact_bodies", bodies}, {"valid", p.valid}});
    }
    j["particle_list"] = std::move(ps);
    vs.push_back(std::move(j));
  }
  return vs;
}

}  // namespace detail

/// The solution: the action sequence (conformant; empty "steps" when unsolved) or the policy
/// graph with P(π) (contingent; "steps" stays empty, there is no single path).
template <class P>
Json planJson(const P& planner) {
  Json j = detail::planHeader(planner);
  if constexpr (P::kContingent) {
    const auto& ps = planner.partitionSettings();
    const auto& cs = planner.contingentSettings();
    j["p_pi"] = planner.probability();
    j["coverage"] = planner.policy().coverage();
    j["trees"] = planner.treeCount();
    j["open"] = planner.openCount();
    j["forest_size"] = planner.searchSize();
    j["partition"] = {
        {"probability_floor", ps.probability_floor},
        {"branching_limit", ps.branching_limit},
        {"small_parts",
         ps.small_parts == planning::SmallParts::Merge ? "merge into the closest part" : "drop"},
        {"refill", "with replacement from the part"},
        {"verification_particles", cs.verification_particles},
        {"mahalanobis_epsilon", cs.mahalanobis_epsilon}};
    if (cs.expand_by_mass) j["partition"]["open_selection"] = "by reach mass";  // else: in turn
    j["policy"] = planning::policyGraphJson(planner.policy(), planner.context().robot());
    j["steps"] = Json::array();
  } else {
    Json steps = Json::array();
    const auto path = planner.solutionPath();
    const auto& tree = planner.tree();
    if (!path.empty()) j["start"] = planning::beliefSummaryJson(tree[path.front()]);
    for (std::size_t i = 1; i < path.size(); ++i) {
      const auto& v = tree[path[i]];
      Json s = planning::actionJson(v.action);
      s["ends_with"] = std::string(policy::stopEventName(v.event));
      s["expected_observation"] = planner.sensor().toJson(v.observation);
      s["belief"] = planning::beliefSummaryJson(v);
      steps.push_back(std::move(s));
    }
    j["steps"] = std::move(steps);
  }
  return j;
}

/// Every vertex (belief summary and particles) and edge (parent, action); a contingent
/// planner's forest as one vertex list per tree under "trees".
template <class P>
Json treeJson(const P& planner) {
  Json j = {{"schema_version", 1}};
  if constexpr (P::kContingent) {
    j["vertices"] = Json::array();
    Json trees = Json::array();
    for (std::size_t i = 0; i < planner.treeCount(); ++i)
      trees.push_back(detail::verticesJson(planner.tree(i), planner.sensor()));
    j["trees"] = std::move(trees);
  } else {
    j["vertices"] = detail::verticesJson(planner.tree(), planner.sensor());
  }
  return j;
}

}  // namespace ece::app

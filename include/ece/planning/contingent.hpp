// ece/planning/contingent.hpp — what every planner variant reports the same way: P(π), its plan
// JSON.
//
// Usage:
//   ece::planning::ConCerrt<T> planner(robot, scene, sensor, noise, problem, settings);
//   ece::planning::configureContingent(planner, {.probability_floor = 0.1, .branching_limit = 5},
//   {}); planner.solve(ptc); double p = ece::planning::successProbability(planner);   // P(π);
//   CERRT: 1 if solved else 0 nlohmann::ordered_json j = ece::planning::planJson(planner);   //
//   "policy" graph for ConCERRT
//
// Conformant planners (CERRT, CET, CEET) return one action sequence whose P(π) is 1 when solved;
// contingent planners (ConCERRT, ConCET, ConCEET) return a policy graph keyed by observations
// (planning/policy_graph.hpp) with the particle mass that reaches the goal.
#pragma once

#include "ece/planning/plan_io.hpp"
#include "ece/planning/planner.hpp"
#include "ece/planning/policy_graph.hpp"

namespace ece::planning {

/// True for the variants whose Partition policy is contingent (Alg. 2).
template <class Pl>
inline constexpr bool kIsContingent = !Pl::PartitionType::kConformant;

/// P(π): the contingent policy's goal mass; a conformant plan's is 1 when solved, else 0.
template <class Pl>
double successProbability(const Pl& planner) {
  if constexpr (kIsContingent<Pl>)
    return planner.contingent().probability();
  else
    return planner.status() == PlannerStatus::EXACT_SOLUTION ? 1.0 : 0.0;
}

/// Partition limits and connection settings of a contingent planner (no-op for conformant ones).
template <class Pl>
void configureContingent(Pl& planner, const PartitionSettings& ps, const ContingentSettings& cs) {
  if constexpr (kIsContingent<Pl>) {
    planner.partition().settings = ps;
    planner.contingent().settings = cs;
  }
}

/// Vertices over all trees (the forest, for contingent planners).
template <class Pl>
std::size_t searchSize(const Pl& planner) {
  if constexpr (kIsContingent<Pl>)
    return planner.contingent().forestSize();
  else
    return planner.tree().size();
}

/// A contingent planner's result: the policy graph and P(π); "steps" stays empty (no single path).
template <class Pl>
requires kIsContingent<Pl> Json planJson(const Pl& planner) {
  const auto& c = planner.contingent();
  Json j;
  j["schema_version"] = 1;
  j["status"] = std::string(statusName(planner.status()));
  j["seed"] = planner.problem().seed;
  j["goal"] = {{"configuration", vectorJson(planner.problem().goal)},
               {"tolerance", planner.problem().goal_tolerance}};
  j["p_pi"] = c.probability();
  j["coverage"] = c.policy().coverage();
  j["trees"] = c.treeCount();
  j["open"] = c.openCount();
  j["forest_size"] = c.forestSize();
  j["partition"] = {{"probability_floor", c.partitionSettings().probability_floor},
                    {"branching_limit", c.partitionSettings().branching_limit},
                    {"small_parts", c.partitionSettings().small_parts == SmallParts::Merge
                                        ? "merge into the closest part"
                                        : "drop"},
                    {"refill", "with replacement from the part"},
                    {"verification_particles", c.settings.verification_particles},
                    {"mahalanobis_epsilon", c.settings.mahalanobis_epsilon}};
  j["policy"] = policyGraphJson(c.policy(), planner.context().robot());
  j["steps"] = Json::array();
  return j;
}

}  // namespace ece::planning

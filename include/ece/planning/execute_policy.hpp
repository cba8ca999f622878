// ece/planning/execute_policy.hpp — the execution check of contingent policies (honesty of P(π)).
//
// Usage:
//   planner.solve(ptc);                                          // a ConCerrt<T>
//   auto rep = ece::planning::executeContingent(planner, {.trials = 1000, .seed = 7});
//   // rep.rate() with rep.interval (Wilson 95 %) beside successProbability(planner)
//   auto rep2 = ece::planning::executePolicyJson(problem, plan_json, options);   // `ece execute`
//
// The trials run through execute.hpp's loop (executePolicy): each draws its own start from b_0's
// distribution, runs the node's action on that one configuration with the problem's noise,
// observes the contact state and follows the branch keyed by it (PolicyGraph::next).
#pragma once

#include <stdexcept>
#include <string>

#include "ece/planning/contingent.hpp"
#include "ece/planning/execute.hpp"

namespace ece::planning {

static_assert(kPlanEnd == kPolicyEnd && kNoBranch == kPolicyNoBranch,
              "PolicyGraph::next must speak execute.hpp's node codes");

/// M noisy executions of a contingent planner's policy, in the planner's own problem.
template <class Pl>
ExecutionReport executeContingent(const Pl& planner, const ExecuteOptions& o) {
  static_assert(kIsContingent<Pl>, "executeContingent: a contingent planner");
  using Ctx = typename Pl::Context;
  const Ctx& pc = planner.context();
  const Ctx ctx(pc.robot(), pc.scene(), pc.noise(), executionSettings(planner.settings()));
  return executePolicy(ctx, planner.sensor(), planner.contingent().policy(), planner.problem(), o);
}

/// A policy graph read back from a contingent plan's "policy" (AnySensor observations).
template <class T>
PolicyGraph<T> policyGraphFromJson(const typename T::Sensor& sensor, const Json& pj) {
  PolicyGraph<T> g(sensor);
  const std::string w = "plan/policy";
  if (!pj.is_object() || !pj.contains("nodes") || !pj["nodes"].is_array())
    throw std::invalid_argument(w + "/nodes: expected an array");
  const Json& nodes = pj["nodes"];
  const int n = static_cast<int>(nodes.size());
  for (int i = 1; i < n; ++i) g.addNode({});
  for (int i = 0; i < n; ++i) {
    const std::string wi = w + "/nodes/" + std::to_string(i);
    const Json& nj = nodes[static_cast<std::size_t>(i)];
    const std::string kind = nj.value("kind", std::string());
    auto& node = g.node(i);
    if (kind == "goal")
      node.kind = PolicyNodeKind::Goal;
    else if (kind == "open")
      node.kind = PolicyNodeKind::Open;
    else if (kind == "connected")
      node.kind = PolicyNodeKind::Connected;
    else
      throw std::invalid_argument(wi + "/kind: expected goal, open or connected, got \"" + kind +
                                  "\"");
    if (i == 0 && node.kind != PolicyNodeKind::Goal)
      throw std::invalid_argument(wi + "/kind: node 0 must be the goal");
    if (node.kind != PolicyNodeKind::Connected) continue;
    node.action = actionFromJson<typename T::Robot>(nj.value("action", Json()), wi + "/action");
    const Json& outs = nj.value("outcomes", Json::array());
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const std::string wk = wi + "/outcomes/" + std::to_string(k);
      const int t = outs[k].value("target", -1);
      if (t < 0 || t >= n)
        throw std::invalid_argument(wk + "/target: " + std::to_string(t) + " is not a node");
      PolicyOutcome<T> o;
      o.observation =
          observationFromJson(sensor, outs[k].value("observation", Json()), wk + "/observation");
      o.probability = outs[k].value("probability", 0.0);
      o.share = outs[k].value("share", o.probability);
      o.target = t;
      g.addOutcome(i, o);
    }
  }
  const int root = pj.value("root", -1);
  if (root < 0 || root >= n)
    throw std::invalid_argument(w + "/root: " + std::to_string(root) + " is not a node");
  g.setRoot(root);
  return g;
}

/// True when a plan JSON is a contingent policy (has "policy").
inline bool isPolicyPlan(const Json& plan) {
  return plan.is_object() && plan.contains("policy");
}

/// Execute a contingent plan JSON in a loaded problem (`ece execute` on ConCERRT output).
inline ExecutionReport executePolicyJson(const scene::Problem& problem, const Json& plan,
                                         const ExecuteOptions& o) {
  if (!isPolicyPlan(plan)) throw std::invalid_argument("plan/policy: missing");
  return io::visitRobot(problem.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    using T = PlannerTraits<R, sensing::AnySensor, policy::AnyNoise<R::kDof>>;
    const sensing::AnySensor sensor = sensing::makeSensor(problem.sensor);
    const auto pol = policyGraphFromJson<T>(sensor, plan["policy"]);
    return detail::executeInProblem(problem, robot, sensor, pol, o);
  });
}

}  // namespace ece::planning

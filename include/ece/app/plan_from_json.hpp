// ece/app/plan_from_json.hpp — plan and policy JSON read back as executable policies.
//
// Usage:
//   auto plan = ece::app::linearPlanFromJson(robot, scene, sensor, plan_json);   // "steps"
//   auto pi = ece::app::policyGraphFromJson<T>(sensor, plan_json["policy"]);     // "policy"
//   auto report = ece::app::executePolicy(ctx, sensor, plan, task, options);
//
// Every field is validated (types, sizes, indices, the sensor's observation form, commanded
// configurations far outside the joint limits) and an error names its JSON path.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/app/execution.hpp"
#include "ece/planning/observation_io.hpp"
#include "ece/planning/plan_io.hpp"
#include "ece/planning/policy_graph.hpp"
#include "ece/sensing/any_sensor.hpp"

namespace ece::app {

using planning::Json;

namespace detail {

inline std::string quoted(const Json& j) {
  return j.is_string() ? "\"" + j.get<std::string>() + "\"" : j.dump();
}

/// A commanded configuration must be finite and within the limits widened by their span:
/// anything further is not a plan of this robot, and would make step counts overflow.
template <robot::Robot R>
void checkCommand(const R& robot, const typename R::Configuration& q, const std::string& what) {
  const auto lo = robot.lowerLimits(), hi = robot.upperLimits();
  for (int i = 0; i < R::kDof; ++i) {
    const double span = hi[i] - lo[i];
    if (!std::isfinite(q[i]) || q[i] < lo[i] - span || q[i] > hi[i] + span)
      throw std::invalid_argument(what + "/" + std::to_string(i) + ": " + std::to_string(q[i]) +
                                  " is far outside the joint limits [" + std::to_string(lo[i]) +
                                  ", " + std::to_string(hi[i]) + "]");
  }
}

}  // namespace detail

/// The plan's steps as a LinearPlan (validated: types, sizes, indices, sensor).
template <robot::Robot R>
LinearPlan<R, sensing::AnySensor> linearPlanFromJson(const R& robot, const scene::Scene& scene,
                                                     const sensing::AnySensor& sensor,
                                                     const Json& plan,
                                                     bool check_observations = true) {
  using Plan = LinearPlan<R, sensing::AnySensor>;
  std::vector<typename Plan::Step> steps;
  if (!plan.is_object()) throw std::invalid_argument("plan: expected a JSON object");
  const Json& js = plan.value("steps", Json::array());
  if (!js.is_array()) throw std::invalid_argument("plan/steps: expected an array");
  for (std::size_t i = 0; i < js.size(); ++i) {
    const std::string where = "plan/steps/" + std::to_string(i);
    if (!js[i].is_object()) throw std::invalid_argument(where + ": expected an object");
    typename Plan::Step s;
    s.action = planning::actionFromJson<R>(js[i], where);
    detail::checkCommand(robot, s.action.from, where + "/from");
    detail::checkCommand(robot, s.action.target, where + "/target");
    if (s.action.isSlide()) {
      const auto& u = s.action;
      const int nb = static_cast<int>(robot.bodies().size());
      if (u.slide_body < 0 || u.slide_body >= nb)
        throw std::invalid_argument(where + "/slide/body: " + std::to_string(u.slide_body) +
                                    " is not a robot body index (0.." + std::to_string(nb - 1) +
                                    ")");
      const int no = static_cast<int>(scene.obstacles().size());
      if (u.slide_obstacle < -1 || u.slide_obstacle >= no)
        throw std::invalid_argument(where + "/slide/obstacle: " + std::to_string(u.slide_obstacle) +
                                    " is not an obstacle index");
      const int ns = static_cast<int>(scene.surfaces().size());
      if (u.slide_surface < -1 || u.slide_surface >= ns)
        throw std::invalid_argument(where + "/slide/surface: " + std::to_string(u.slide_surface) +
                                    " is not a surface index");
      const double n = u.plane_normal.norm();
      if (!(std::abs(n - 1.0) < 1e-6))
        throw std::invalid_argument(where + "/slide/plane_normal: expected a unit vector, norm " +
                                    std::to_string(n));
    }
    if (!js[i].contains("expected_observation"))
      throw std::invalid_argument(where + "/expected_observation: missing");
    s.expected = planning::observationFromJson(sensor, js[i]["expected_observation"],
                                               where + "/expected_observation");
    const Json& e = js[i].value("ends_with", Json("target"));
    bool known = false;
    for (int k = 0; k <= static_cast<int>(policy::StopEvent::Aborted) && !known; ++k)
      if (e.is_string() &&
          e.get<std::string>() == policy::stopEventName(static_cast<policy::StopEvent>(k))) {
        s.ends_with = static_cast<policy::StopEvent>(k);
        known = true;
      }
    if (!known)
      throw std::invalid_argument(where + "/ends_with: unknown event " + detail::quoted(e));
    steps.push_back(std::move(s));
  }
  return Plan(sensor, std::move(steps), check_observations);
}

/// A policy graph read back from a contingent plan's "policy" (AnySensor observations).
template <class T>
planning::PolicyGraph<T> policyGraphFromJson(const typename T::Sensor& sensor, const Json& pj) {
  planning::PolicyGraph<T> g(sensor);
  const std::string w = "plan/policy";
  if (!pj.is_object() || !pj.contains("nodes") || !pj["nodes"].is_array())
    throw std::invalid_argument(w + "/nodes: expected an array");
  const Json& nodes = pj["nodes"];
  const int n = static_cast<int>(nodes.size());
  for (int i = 1; i < n; ++i) g.addNode({});
  for (int i = 0; i < n; ++i) {
    const std::string wi = w + "/nodes/" + std::to_string(i);
    const Json& nj = nodes[static_cast<std::size_t>(i)];
    if (!nj.is_object()) throw std::invalid_argument(wi + ": expected an object");
    const std::string kind =
        nj.contains("kind") && nj["kind"].is_string() ? nj["kind"].get<std::string>() : "";
    auto& node = g.node(i);
    if (kind == "goal")
      node.kind = planning::PolicyNodeKind::Goal;
    else if (kind == "open")
      node.kind = planning::PolicyNodeKind::Open;
    else if (kind == "connected")
      node.kind = planning::PolicyNodeKind::Connected;
    else
      throw std::invalid_argument(wi + "/kind: expected goal, open or connected, got \"" + kind +
                                  "\"");
    if (i == 0 && node.kind != planning::PolicyNodeKind::Goal)
      throw std::invalid_argument(wi + "/kind: node 0 must be the goal");
    if (node.kind != planning::PolicyNodeKind::Connected) continue;
    node.action =
        planning::actionFromJson<typename T::Robot>(nj.value("action", Json()), wi + "/action");
    const Json& outs = nj.value("outcomes", Json::array());
    if (!outs.is_array()) throw std::invalid_argument(wi + "/outcomes: expected an array");
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const std::string wk = wi + "/outcomes/" + std::to_string(k);
      const int t = planning::intFieldOr(outs[k], "target", -1, wk);
      if (t < 0 || t >= n)
        throw std::invalid_argument(wk + "/target: " + std::to_string(t) + " is not a node");
      planning::PolicyOutcome<T> o;
      o.observation = planning::observationFromJson(sensor, outs[k].value("observation", Json()),
                                                    wk + "/observation");
      o.probability = planning::numberFieldOr(outs[k], "probability", 0.0, wk);
      o.share = planning::numberFieldOr(outs[k], "share", o.probability, wk);
      o.target = t;
      g.addOutcome(i, o);
    }
  }
  const int root = planning::intFieldOr(pj, "root", -1, w);
  if (root < 0 || root >= n)
    throw std::invalid_argument(w + "/root: " + std::to_string(root) + " is not a node");
  g.setRoot(root);
  return g;
}

}  // namespace ece::app

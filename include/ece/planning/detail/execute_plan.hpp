// ece/planning/detail/execute_plan.hpp — plan JSON → LinearPlan, checks, and executePlan.
// Included at the end of ece/planning/execute.hpp; not meant to be included on its own.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "ece/planning/execute.hpp"

namespace ece::planning {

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

/// Run any ExecutionPolicy (a linear plan or a policy graph) in a loaded problem: its start,
/// σ_init, goal, noise model and the execution settings of its parameters.
template <robot::Robot R, class Policy>
ExecutionReport executeInProblem(const scene::Problem& problem, const R& robot,
                                 const sensing::AnySensor& sensor, const Policy& pol,
                                 const ExecuteOptions& o) {
  PlanningProblem<typename R::Configuration> task;
  task.start = io::toConfiguration<R>(problem.start.mean, "/start/mean");
  task.sigma_init = io::toConfiguration<R>(problem.start.sigma_init, "/start/sigma_init");
  task.goal = io::toConfiguration<R>(problem.goal.configuration, "/goal/configuration");
  task.goal_tolerance = problem.goal.tolerance;
  const policy::SimulationContext<R, policy::AnyNoise<R::kDof>> ctx(
      robot, problem.scene, makeNoise<R::kDof>(problem),
      executionSettings(settingsFrom(problem.params)));
  return executePolicy(ctx, sensor, pol, task, o);
}

}  // namespace detail

/// What `ece execute` needs to reproduce the noise a plan was made for (the problem file's,
/// after command-line overrides; for the "rrt" baseline the noise it is judged under).
inline Json executionModelJson(const scene::Problem& p) {
  Json j;
  j["noise"] = p.noise == scene::NoiseKind::GainError ? "gain_error" : "paper";
  j["sigma_motion"] = vectorJson(p.sigma_motion);
  j["sigma_init"] = vectorJson(p.start.sigma_init);
  return j;
}

/// Apply a plan's "execution_model" (if any) to the problem it is executed in.
inline void applyExecutionModel(const Json& plan, scene::Problem& p) {
  if (!plan.is_object() || !plan.contains("execution_model")) return;
  const Json& m = plan["execution_model"];
  const std::string w = "plan/execution_model";
  if (!m.is_object()) throw std::invalid_argument(w + ": expected an object");
  if (m.contains("noise")) {
    const Json& n = m["noise"];
    if (n == "paper")
      p.noise = scene::NoiseKind::Paper;
    else if (n == "gain_error")
      p.noise = scene::NoiseKind::GainError;
    else
      throw std::invalid_argument(w + "/noise: expected \"paper\" or \"gain_error\", got " +
                                  detail::quoted(n));
  }
  auto vec = [&](const char* key, Eigen::VectorXd& out) {
    if (!m.contains(key)) return;
    const Json& a = m[key];
    if (!a.is_array() || static_cast<Eigen::Index>(a.size()) != out.size())
      throw std::invalid_argument(w + "/" + key + ": expected " + std::to_string(out.size()) +
                                  " numbers");
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_number() || a[i].get<double>() < 0.0)
        throw std::invalid_argument(w + "/" + key + "/" + std::to_string(i) +
                                    ": expected a non-negative number, got " + a[i].dump());
      out[static_cast<Eigen::Index>(i)] = a[i].get<double>();
    }
  };
  vec("sigma_motion", p.sigma_motion);
  vec("sigma_init", p.start.sigma_init);
}

/// Reject a plan that is not a solved plan of this problem; names the offending field.
inline void checkPlanMatches(const scene::Problem& p, const Json& plan) {
  if (!plan.is_object()) throw std::invalid_argument("plan: expected a JSON object");
  if (!plan.contains("schema_version") || plan["schema_version"] != 1)
    throw std::invalid_argument(
        "plan/schema_version: expected 1, got " +
        (plan.contains("schema_version") ? plan["schema_version"].dump() : std::string("nothing")));
  if (plan.contains("robot") && plan["robot"] != p.robot.type)
    throw std::invalid_argument("plan/robot: " + detail::quoted(plan["robot"]) +
                                " but the problem's robot is \"" + p.robot.type + "\"");
  if (plan.contains("problem") && plan["problem"] != p.name)
    throw std::invalid_argument("plan/problem: " + detail::quoted(plan["problem"]) +
                                " but the problem is \"" + p.name + "\"");
  // A contingent policy ("policy", from ConCERRT) may be partial: its P(π) is what execution
  // checks. A sequence ("steps") must be a complete solution.
  const bool graph = plan.contains("policy");
  if (!plan.contains("status") ||
      (plan["status"] != "EXACT_SOLUTION" && !(graph && plan["status"] == "APPROXIMATE_SOLUTION")))
    throw std::invalid_argument(
        "plan/status: " + (plan.contains("status") ? detail::quoted(plan["status"]) : "missing") +
        ", nothing to execute (expected \"EXACT_SOLUTION\")");
  if (!graph && (!plan.contains("steps") || !plan["steps"].is_array() || plan["steps"].empty()))
    throw std::invalid_argument("plan/steps: expected a non-empty array of actions");
  if (!plan.contains("goal") || !plan["goal"].is_object())
    throw std::invalid_argument("plan/goal: missing");
  const Json& g = plan["goal"];
  const Json& gc = g.value("configuration", Json());
  if (!gc.is_array() || static_cast<Eigen::Index>(gc.size()) != p.goal.configuration.size())
    throw std::invalid_argument("plan/goal/configuration: expected " +
                                std::to_string(p.goal.configuration.size()) + " numbers");
  for (std::size_t i = 0; i < gc.size(); ++i)
    if (!gc[i].is_number() ||
        std::abs(gc[i].get<double>() - p.goal.configuration[static_cast<Eigen::Index>(i)]) > 1e-9)
      throw std::invalid_argument(
          "plan/goal/configuration/" + std::to_string(i) + ": " + gc[i].dump() +
          " but the problem's goal has " +
          std::to_string(p.goal.configuration[static_cast<Eigen::Index>(i)]));
}

/// The plan's steps as a LinearPlan (validated: types, sizes, indices, sensor).
template <robot::Robot R>
LinearPlan<R, sensing::AnySensor> linearPlanFromJson(const R& robot, const scene::Scene& scene,
                                                     const sensing::AnySensor& sensor,
                                                     const Json& plan,
                                                     bool check_observations = true) {
  using Plan = LinearPlan<R, sensing::AnySensor>;
  std::vector<typename Plan::Step> steps;
  const Json& js = plan.value("steps", Json::array());
  if (!js.is_array()) throw std::invalid_argument("plan/steps: expected an array");
  for (std::size_t i = 0; i < js.size(); ++i) {
    const std::string where = "plan/steps/" + std::to_string(i);
    if (!js[i].is_object()) throw std::invalid_argument(where + ": expected an object");
    typename Plan::Step s;
    s.action = actionFromJson<R>(js[i], where);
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
    s.expected =
        observationFromJson(sensor, js[i]["expected_observation"], where + "/expected_observation");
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

/// Execute a plan JSON in a loaded problem (its noise model, sensor, σ_init and goal).
inline ExecutionReport executePlan(const scene::Problem& problem, const Json& plan,
                                   const ExecuteOptions& o) {
  if (o.trials <= 0)
    throw std::invalid_argument("--trials: expected a positive number, got " +
                                std::to_string(o.trials));
  checkPlanMatches(problem, plan);
  if (plan.contains("policy"))
    throw std::invalid_argument(
        "plan/policy: a contingent policy graph; execute it with executePolicyJson "
        "(execute_policy.hpp)");
  return io::visitRobot(problem.robot, [&](const auto& robot) {
    const sensing::AnySensor sensor = sensing::makeSensor(problem.sensor);
    const auto pol = linearPlanFromJson(robot, problem.scene, sensor, plan, o.check_observations);
    auto r = detail::executeInProblem(problem, robot, sensor, pol, o);
    r.check_observations = o.check_observations;
    return r;
  });
}

}  // namespace ece::planning

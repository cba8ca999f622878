// `ece execute`: plan and policy JSON checked against a problem and run in it.
#include "ece/app/execute_problem.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ece/app/plan_from_json.hpp"
#include "ece/app/problem_setup.hpp"
#include "ece/io/robot_factory.hpp"

namespace ece::app {

using planning::Json;

namespace {

/// Run any ExecutionPolicy (a linear plan or a policy graph) in a loaded problem: its start,
/// σ_init, goal, noise model and the execution settings of its parameters.
template <robot::Robot R, class Policy>
ExecutionReport executeInProblem(const scene::Problem& problem, const R& robot,
                                 const sensing::AnySensor& sensor, const Policy& pol,
                                 const ExecuteOptions& o) {
  PlanningProblem<typename R::Configuration> task;
  task.start = io::toConfiguration<R>(problem.start.mean, "/start/mean");
  task.sigma_init = io::toConfiguration<R>(problem.start.sigma_init, "/start/sigma_init");
  task.start_distribution = startDistribution(problem);
  task.goal = io::toConfiguration<R>(problem.goal.configuration, "/goal/configuration");
  task.goal_tolerance = problem.goal.tolerance;
  const policy::SimulationContext<R, policy::AnyNoise<R::kDof>> ctx(
      robot, problem.scene, makeNoise<R::kDof>(problem),
      executionSettings(plannerConfiguration(problem.params).planner));
  return executePolicy(ctx, sensor, pol, task, o);
}

}  // namespace

/// What `ece execute` needs to reproduce the noise a plan was made for (the problem file's,
/// after command-line overrides; for the "rrt" baseline the noise it is judged under).
Json executionModelJson(const scene::Problem& p) {
  Json j;
  j["noise"] = p.noise == scene::NoiseKind::GainError ? "gain_error" : "paper";
  j["sigma_motion"] = planning::vectorJson(p.sigma_motion);
  j["sigma_init"] = planning::vectorJson(p.start.sigma_init);
  if (p.start.uniform) j["start_distribution"] = "uniform";  // absent: the paper's normal
  return j;
}

/// Apply a plan's "execution_model" (if any) to the problem it is executed in.
void applyExecutionModel(const Json& plan, scene::Problem& p) {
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
  if (m.contains("start_distribution")) {
    const Json& d = m["start_distribution"];
    if (d != "uniform" && d != "normal")
      throw std::invalid_argument(
          w + "/start_distribution: expected \"normal\" or \"uniform\", got " + detail::quoted(d));
    p.start.uniform = d == "uniform";
  }
}

/// Reject a plan that is not a solved plan of this problem; names the offending field.
void checkPlanMatches(const scene::Problem& p, const Json& plan) {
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

/// Execute a plan JSON in a loaded problem (its noise model, sensor, σ_init and goal).
ExecutionReport executePlan(const scene::Problem& problem, const Json& plan,
                            const ExecuteOptions& o) {
  if (o.trials <= 0)
    throw std::invalid_argument("--trials: expected a positive number, got " +
                                std::to_string(o.trials));
  checkPlanMatches(problem, plan);
  if (plan.contains("policy"))
    throw std::invalid_argument(
        "plan/policy: a contingent policy graph; execute it with executePolicyJson "
        "(app/execute_problem.hpp)");
  return io::visitRobot(problem.robot, [&](const auto& robot) {
    const sensing::AnySensor sensor = makeSensor(problem.sensor);
    const auto pol = linearPlanFromJson(robot, problem.scene, sensor, plan, o.check_observations);
    auto r = executeInProblem(problem, robot, sensor, pol, o);
    r.check_observations = o.check_observations;
    return r;
  });
}

/// True when a plan JSON is a contingent policy (has "policy").
bool isPolicyPlan(const Json& plan) {
  return plan.is_object() && plan.contains("policy");
}

/// Execute a contingent plan JSON in a loaded problem (`ece execute` on ConCERRT output).
ExecutionReport executePolicyJson(const scene::Problem& problem, const Json& plan,
                                  const ExecuteOptions& o) {
  if (!isPolicyPlan(plan)) throw std::invalid_argument("plan/policy: missing");
  return io::visitRobot(problem.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    using T = ProblemTraits<R>;
    const sensing::AnySensor sensor = makeSensor(problem.sensor);
    const auto pol = policyGraphFromJson<T>(sensor, plan["policy"]);
    return executeInProblem(problem, robot, sensor, pol, o);
  });
}

ExecutionReport executePlanOrPolicy(const scene::Problem& problem, const Json& plan,
                                    const ExecuteOptions& o) {
  return isPolicyPlan(plan) ? executePolicyJson(problem, plan, o) : executePlan(problem, plan, o);
}

}  // namespace ece::app

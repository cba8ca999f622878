// `ece sequence`: the ECE graph and Π of a problem, compiled once for the bundled robots.
#include "ece/app/sequence_problem.hpp"

#include <chrono>

#include "ece/app/execute_problem.hpp"
#include "ece/app/problem_setup.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/sequencing/sequence_plan.hpp"

namespace ece::app {

SequenceReport sequenceProblem(const scene::Problem& problem,
                               const sequencing::SequencingSettings& settings) {
  using Clock = std::chrono::steady_clock;
  return io::visitRobot(problem.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    SequenceReport r;
    sequencing::SequencingTask<R> task;
    task.start = io::toConfiguration<R>(problem.start.mean, "/start/mean");
    task.goal = io::toConfiguration<R>(problem.goal.configuration, "/goal/configuration");
    task.sigma_init = io::toConfiguration<R>(problem.start.sigma_init, "/start/sigma_init");
    task.sigma_motion = problem.sigma_motion.size() ? problem.sigma_motion.maxCoeff() : 0.0;
    task.goal_tolerance = problem.goal.tolerance;
    // The nominal context: the problem's step, margin and caps, no noise.
    const policy::SimulationContext<R, policy::AnyNoise<R::kDof>> ctx(
        robot, problem.scene, makeNoise<R::kDof>(problem, /*zero=*/true),
        executionSettings(plannerConfiguration(problem.params).planner));
    const sensing::AnySensor sensor = makeSensor(problem.sensor);
    const auto t0 = Clock::now();
    r.graph = sequencing::buildEceGraph(ctx, task, settings);
    const auto t1 = Clock::now();
    const auto sp = sequencing::planSequence(ctx, sensor, r.graph, task);
    const auto t2 = Clock::now();
    r.build_seconds = std::chrono::duration<double>(t1 - t0).count();
    r.search_seconds = std::chrono::duration<double>(t2 - t1).count();
    r.pi = sp.pi;
    r.searches = sp.searches;
    r.disabled = static_cast<int>(sp.disabled.size());
    for (const auto& b : robot.bodies()) r.body_names.push_back(b.name);
    for (int v : sp.pi.nodes)
      r.labels.push_back(sequencing::nodeLabel(r.graph, v, problem.scene, robot.bodies()));
    for (int e : sp.pi.edges)
      r.policies.push_back(std::string(
          sequencing::edgePolicyName(r.graph.edges[static_cast<std::size_t>(e)].policy)));
    r.plan_json = sequencing::sequencePlanJson(sp, r.graph, problem.scene, robot.bodies(), task);
    r.plan_json["robot"] = problem.robot.type;
    r.plan_json["problem"] = problem.name;
    r.plan_json["planner"] = "sequence";
    r.plan_json["execution_model"] = executionModelJson(problem);
    r.graph_json = sequencing::graphJson(r.graph, problem.scene, robot.bodies());
    return r;
  });
}

}  // namespace ece::app

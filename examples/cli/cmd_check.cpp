// `ece check PROBLEM`: load a problem and print a summary (dof, shapes, start and goal
// validity) or the errors. Exit 0 when it loads and start and goal are valid, 2 otherwise.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "problem_report.hpp"

namespace {

struct CheckOptions {
  std::string problem;
  bool json = false;
};

std::string vec(const Eigen::VectorXd& v) {
  std::ostringstream o;
  o << '(';
  for (Eigen::Index i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  o << ')';
  return o.str();
}

const char* sensorName(ece::scene::SensorKind k) {
  switch (k) {
    case ece::scene::SensorKind::Tactile:
      return "tactile";
    case ece::scene::SensorKind::Force:
      return "force";
    case ece::scene::SensorKind::Oracle:
      return "oracle";
  }
  return "?";
}

void runCheck(const CheckOptions& opt) {
  const ece::scene::Problem p = ece::io::loadProblem(opt.problem, ece::cli::readLimits());
  bool ok = true;
  nlohmann::ordered_json doc;
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    const auto q0 = ece::io::toConfiguration<R>(p.start.mean, p.file + ": /start/mean");
    const auto qg =
        ece::io::toConfiguration<R>(p.goal.configuration, p.file + ": /goal/configuration");
    const auto start = ece::cli::describeConfiguration(robot, p.scene, q0);
    const auto goal = ece::cli::describeConfiguration(robot, p.scene, qg);
    ok = start.valid && goal.valid;
    int sensors = 0;
    std::string sensor_names;
    for (const auto& b : robot.bodies())
      if (b.is_sensor) sensor_names += (sensors++ ? ", " : "") + b.name;
    const Eigen::Vector3d t0 = robot.toolPose(q0).translation();
    const Eigen::Vector3d tg = robot.toolPose(qg).translation();
    doc["problem"] = p.name;
    doc["file"] = p.file;
    doc["robot"] = {{"type", p.robot.type},
                    {"dof", R::kDof},
                    {"bodies", robot.bodies().size()},
                    {"sensors", sensors}};
    doc["scene"] = {{"name", p.scene.name()},
                    {"obstacles", p.scene.obstacles().size()},
                    {"surfaces", p.scene.surfaces().size()}};
    doc["start"] = {{"valid", start.valid}, {"state", start.summary}};
    doc["goal"] = {{"valid", goal.valid}, {"state", goal.summary}};
    if (opt.json) return;
    std::cout << "problem  " << p.name << "  (" << p.file << ")\n"
              << "robot    " << p.robot.type << ": " << R::kDof << " dof, " << robot.bodies().size()
              << " bodies, sensors: " << sensor_names << "\n"
              << "limits   " << vec(robot.lowerLimits()) << " .. " << vec(robot.upperLimits())
              << "\n"
              << "scene    " << p.scene.name() << ": " << p.scene.obstacles().size()
              << " obstacles, " << p.scene.surfaces().size() << " surfaces\n"
              << "start    q0 " << vec(p.start.mean) << ", tool " << vec(t0) << ", sigma_init "
              << vec(p.start.sigma_init) << ": " << (start.valid ? "valid, " : "INVALID, ")
              << start.summary << "\n"
              << "goal     q " << vec(p.goal.configuration) << ", tool " << vec(tg)
              << ", tolerance " << p.goal.tolerance << ": "
              << (goal.valid ? "valid, " : "INVALID, ") << goal.summary << "\n"
              << "noise    sigma_motion " << vec(p.sigma_motion) << ", sensor "
              << sensorName(p.sensor) << "\n"
              << "planner  N " << p.params.particles << ", step " << p.params.step << ", gamma "
              << p.params.gamma << ", beta_init " << p.params.beta_init << ", alpha "
              << p.params.alpha << ", time limit " << p.params.time_limit << " s, seed "
              << p.params.seed << "\n";
  });
  if (opt.json) std::cout << doc.dump(2) << "\n";
  if (!ok) throw CLI::RuntimeError(p.file + ": start or goal is not a valid configuration", 2);
}

const ece::cli::Register reg{
    "check", [](CLI::App& app) {
      auto opt = std::make_shared<CheckOptions>();
      auto* sub = app.add_subcommand(
          "check",
          "Print a problem's summary (dof, shapes, start and goal validity) or its errors");
      sub->add_option("problem", opt->problem, "Problem JSON file")->required();
      sub->add_flag("--json", opt->json, "Print the summary as JSON on stdout");
      sub->callback([opt] {
        try {
          runCheck(*opt);
        } catch (const CLI::Error&) {
          throw;
        } catch (const std::exception& e) {
          throw CLI::RuntimeError(e.what(), 2);
        }
      });
    }};

}  // namespace

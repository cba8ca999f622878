// `ece draw PROBLEM -o FILE.svg`: the scene with the robot at start and goal (sensor patches
// highlighted); the planar gripper in a top view, the WAM in side and front views.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/viz/draw_problem.hpp"

namespace {

struct DrawOptions {
  std::string problem;
  std::string output;
  double width = 640;
};

void runDraw(const DrawOptions& opt) {
  const ece::scene::Problem p = ece::io::loadProblem(opt.problem, ece::cli::readLimits());
  const std::string svg = ece::io::visitRobot(p.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    ece::io::toConfiguration<R>(p.start.mean, p.file + ": /start/mean");
    ece::io::toConfiguration<R>(p.goal.configuration, p.file + ": /goal/configuration");
    return ece::viz::drawProblem(robot, p, opt.width);
  });
  ece::cli::writeOutput(opt.output, svg);
  std::cerr << "wrote " << opt.output << "\n";
}

const ece::cli::Register reg{
    "draw", [](CLI::App& app) {
      auto opt = std::make_shared<DrawOptions>();
      auto* sub = app.add_subcommand(
          "draw", "Draw a problem's scene with the robot at start and goal as SVG");
      sub->add_option("problem", opt->problem, "Problem JSON file")->required();
      sub->add_option("-o,--output", opt->output, "SVG file to write")->required();
      sub->add_option("--width", opt->width, "Width of one view in pixels")
          ->check(CLI::Range(100.0, 10000.0));
      sub->callback([opt] {
        try {
          runDraw(*opt);
        } catch (const CLI::Error&) {
          throw;
        } catch (const std::exception& e) {
          throw CLI::RuntimeError(e.what(), 2);
        }
      });
    }};

}  // namespace

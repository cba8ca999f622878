// solveProblem: a planner name and a problem file's robot become one compiled instance.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "ece/app/instances.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/robot_factory.hpp"

namespace ece::app {

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"cerrt", "concerrt", "concerrt_strict", "rrt",
                                              "cet",   "ceet",     "concet",          "conceet",
                                              "cesrt", "concesrt"};
  return names;
}

bool isKnownPlanner(const std::string& name) {
  const auto& n = plannerNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

SolveResult solveProblem(const scene::Problem& problem, const SolveOptions& o) {
  if (!isKnownPlanner(o.planner)) {
    std::string expected;
    for (const auto& n : plannerNames()) expected += (expected.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--planner: unknown planner \"" + o.planner + "\" (expected " +
                                expected + ")");
  }
  const std::string variant = o.planner == "rrt" ? "cerrt" : o.planner;
  return io::visitRobot(problem.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    SolveResult r;
    bool found = false;
    planning::forEachVariant(BundledVariants{}, [&]<class V>() {
      if (found || variant != V::kName) return;
      r = solveVariant<V, R>(robot, problem, o);
      found = true;
    });
    return r;
  });
}

}  // namespace ece::app

// ece/app/sequence_problem.hpp — `ece sequence`: the ECE graph and Π of a loaded problem, Π as a
// plan JSON that `ece execute` runs (docs/sequencing.md).
//
// Usage (link ece::app):
//   auto problem = ece::io::loadProblem("data/problems/wam_wall.json");
//   ece::app::SequenceReport r = ece::app::sequenceProblem(problem, {});
//   if (r.plan.found) write(r.plan_json.dump(2));   // then app::executePlan(problem, r.plan_json,
//   o)
//
// The graph is built in the problem's scene with its robot, sensor and step (sequencing/
// build_graph.hpp); Π is searched and simulated nominally with the problem's policies and zero
// noise (sequencing/sequence_plan.hpp). The plan records the problem's noise as its
// "execution_model", as `ece plan` does.
#pragma once

#include <string>
#include <vector>

#include "ece/planning/plan_io.hpp"
#include "ece/scene/problem.hpp"
#include "ece/sequencing/build_graph.hpp"
#include "ece/sequencing/search.hpp"

namespace ece::app {

struct SequenceReport {
  sequencing::EceGraph graph;
  sequencing::Sequence pi;          ///< the Π finally kept (found: every edge executes nominally)
  std::vector<std::string> labels;  ///< of Π's nodes
  std::vector<std::string> policies;    ///< of Π's edges
  std::vector<std::string> body_names;  ///< the robot's bodies, for labels and pictures
  planning::Json plan_json;             ///< the plan (status TIMEOUT when no Π)
  planning::Json graph_json;            ///< the whole graph
  int searches = 0;
  int disabled = 0;
  double build_seconds = 0.0;   ///< graph construction (wall clock)
  double search_seconds = 0.0;  ///< searches and nominal simulations of Π
};

/// The ECE graph and Π of `problem` (its robot, scene, sensor, noise, start, goal).
SequenceReport sequenceProblem(const scene::Problem& problem,
                               const sequencing::SequencingSettings& settings);

}  // namespace ece::app

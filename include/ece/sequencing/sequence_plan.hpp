// ece/sequencing/sequence_plan.hpp — Π as a plan: the local policies of its edges, simulated
// nominally, written as the plan JSON the planners write (so `ece execute` runs it).
//
// Usage:
//   ece::policy::SimulationContext<R, ece::policy::PaperNoise<R::kDof>> nominal(robot, scene, {},
//   s); auto sp = ece::sequencing::planSequence(nominal, sensor, graph, task);   // Π, repaired if
//   (sp.found) json = ece::sequencing::sequencePlanJson(sp, graph, scene, robot.bodies(), task);
//
// Each edge of Π becomes its actions (Start → face: connect to the approach, then a guarded move
// along −n; face or edge → face through free space: a connect to the retreat configuration off
// the source, a connect to the target's approach and the guarded move; face → edge: a guarded
// slide; → Goal: a slide or a connect), with the contact observation the
// nominal (noise-free) execution ends in as the expected observation. An edge whose nominal
// execution does not end where it should (wrong contact, no contact, goal missed) is disabled
// and Π searched again, as a lazy roadmap validates only the edges its path uses (paper §3.1:
// Π is enough if executing its local policies reaches the goal).
#pragma once

#include <string>
#include <vector>

#include "ece/planning/plan_io.hpp"
#include "ece/sequencing/build_graph.hpp"
#include "ece/sequencing/search.hpp"

namespace ece::sequencing {

template <robot::Robot R>
struct SequencePlan {
  bool found = false;
  Sequence pi;
  std::vector<policy::Action<R>> actions;
  std::vector<policy::StopEvent> events;             ///< nominal end of each action
  std::vector<nlohmann::ordered_json> observations;  ///< nominal observation after each action
  std::vector<int> action_edge;                      ///< the edge of Π each action realises
  std::vector<int> disabled;                         ///< edges found infeasible, in the order found
  int searches = 0;
};

/// Π from Start to Goal whose every edge executes nominally in `ctx` (give it zero noise).
template <class Ctx, class Sensor>
SequencePlan<typename Ctx::Robot> planSequence(const Ctx& ctx, const Sensor& sensor,
                                               const EceGraph& g,
                                               const SequencingTask<typename Ctx::Robot>& task,
                                               int max_searches = 64);

/// The plan JSON of `ece plan` (schema 1: status, seed, goal, start, steps) plus "sequence":
/// Π's nodes, policies and cost, and the graph's size.
template <robot::Robot R>
nlohmann::ordered_json sequencePlanJson(const SequencePlan<R>& sp, const EceGraph& g,
                                        const scene::Scene& scene,
                                        std::span<const robot::Body> bodies,
                                        const SequencingTask<R>& task);

}  // namespace ece::sequencing

#include "ece/sequencing/sequence_plan.hxx"

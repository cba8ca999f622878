// ece/sequencing/build_graph.hpp — the ECE graph of a scene for a robot's sensor bodies.
//
// Usage:
//   ece::policy::SimulationContext<R, Noise> ctx(robot, scene, noise, {.step = delta});
//   ece::sequencing::SequencingTask<R> task{q0, q_goal, sigma_init, 0.1, 0.1};
//   ece::sequencing::EceGraph g = ece::sequencing::buildEceGraph(ctx, task, {});
//
// Nodes (ece_graph.hpp): per exposed face region (manifolds.hpp) and sensor body, the reachable
// sample nearest where that body is at the goal: the body placed on the plane (placement.hpp)
// must classify as Contact through that body on that obstacle and nothing else (the body at the
// manifold is collision-free except at its sensors, inside the joint limits, no self-contact), and
// some standoff back along n it must be free, with a clear line onto the face. Per concave edge and
// pair of sensor bodies on one link, the configuration touching both planes, seeded from the face
// node; same checks.
//
// Edges and their uncertainty term u (m), for the sensor's position (gain-error σ: a motion of
// length L spreads the position by σ·L in every direction no contact constrains):
//   Start → face   connect to the approach, guarded move along −n   u = σ·L·(D − 1)
//                  (only when 2·s_0/√D + σ·L, the belief's spread along the face, fits within
//                  the node's distance from the region's border: every particle lands on it)
//   face/edge → face  retreat along the source's normal, connect      u = σ·L·(D − 1)
//                  to the target's approach, guarded move (only when the source's least spread,
//                  kept in the directions both manifolds leave free, plus σ·L fits within the
//                  target's depth; the retreat is the shortest standoff from which the
//                  connect's joint line is clear: detail/transfer_edges.hxx)
//   face → edge    guarded slide on the face into the edge          u = σ·L·max(D − 2, 0)
//   v → Goal       connect                                          u = σ·L·D + s_0·free(v)
//   Start → Goal   connect                                          u = σ·L·D + s_0·D
// where D is 2 (planar robot) or 3, free(v) the directions v leaves unconstrained and s_0 the start
// spread of the tool (σ_init through the tool Jacobian): a guarded move collapses the spread along
// its normal, a slide keeps it collapsed and grows it along the motion, free motion grows it in
// every direction. cost = L + λ·u. Connects are checked along their joint line every 2δ (no
// contact outside those of their ends); guarded moves and slides are checked when Π is simulated
// nominally (sequence_plan.hpp), which disables an edge that does not end where it should.
// The library's slides stop at any change of contact state, so leaving a contact they start in
// (an edge node back onto one of its faces) is not an edge here. A node's spread (Node::spread)
// is the least any path of the graph reaches it with, not the spread along Π.
#pragma once

#include <vector>

#include "ece/robot/robot.hpp"
#include "ece/sequencing/ece_graph.hpp"
#include "ece/sequencing/placement.hpp"

namespace ece::sequencing {

template <robot::Robot R>
struct SequencingTask {
  using Configuration = typename R::Configuration;
  Configuration start = Configuration::Zero();
  Configuration goal = Configuration::Zero();
  Configuration sigma_init = Configuration::Zero();
  double sigma_motion = 0.0;    ///< relative spread of a motion (largest σ_motion of the gain)
  double goal_tolerance = 0.1;  ///< ε_goal
};

struct SequencingSettings {
  ManifoldSettings manifolds;
  double lambda = 10.0;  ///< weight of the uncertainty term (1 cm of spread = 10 cm of path)
  /// m: the approach configuration off each face, the first of these whose straight joint
  /// lines from the start and onto the face are clear (a deep recess needs a longer approach).
  std::vector<double> standoffs = {0.05, 0.1, 0.2, 0.3};
  int candidates = 12;  ///< samples tried per (region, body), nearest the goal first
  /// m a node's contact keeps from its region's border (capped at the region's half-width), so
  /// that the spread of the guarded move onto it stays on it (the WAM's 0.2 m recess window).
  double border_clearance = 0.075;
};

template <class Ctx>
EceGraph buildEceGraph(const Ctx& ctx, const SequencingTask<typename Ctx::Robot>& task,
                       const SequencingSettings& settings);

}  // namespace ece::sequencing

#include "ece/sequencing/build_graph.hxx"

// ece/sequencing/task_space.hpp — C_task of paper §3.1, "the space covered by the solution of
// the sequencing", for a sequence Π of the ECE graph: the joint-space polyline through Π's
// configurations with a tube around it, and Π's edges as the steps a planner can take.
//
// Usage:
//   auto pi = ece::sequencing::shortestSequence(graph);
//   auto ts = ece::sequencing::buildTaskSpace<Cfg>(graph, pi, q0, q_goal, /*radius=*/0.15);
//   Cfg q = ts.sample(rng, lower, upper);               // uniform in a tube ball, in the limits
//   double d = ts.distance(q);                          // ≤ ts.radius for every sample
//   for (const auto& s : ts.steps) ...                  // connect / guarded move / slides
//
// Why joint space and not the sensor's workspace: Π's nodes are configurations the collision
// core accepted (the body on its manifold, the free approach off the face), and Π's plan moves
// between them on straight joint lines (connects, the guarded move along approach → contact), so
// the tube around that polyline is exactly where Π's execution goes; sampling it needs no
// inverse kinematics for the WAM (CET's workspace draws need up to 64 rejections or J⁺ pulls),
// and for the planar gripper joint space is its tool plane up to an offset.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "ece/belief/random.hpp"
#include "ece/sequencing/ece_graph.hpp"
#include "ece/sequencing/search.hpp"

namespace ece::sequencing {

/// One local policy of Π as a planner realises it (sequence_plan.hpp executes the same ones).
enum class StepKind {
  ConnectApproach,   ///< Start → face, part 1: connect to the approach off the face
  GuardedOnto,       ///< Start → face, part 2: guarded move along −n onto the face
  GuardedSlideInto,  ///< face → edge node: guarded slide on the face into the concave edge
  SlideToGoal,       ///< face → Goal: slide on the face to the goal
  ConnectToGoal      ///< node → Goal (or Start → Goal): connect
};

inline const char* stepKindName(StepKind k) {
  switch (k) {
    case StepKind::ConnectApproach:
      return "connect_approach";
    case StepKind::GuardedOnto:
      return "guarded_move";
    case StepKind::GuardedSlideInto:
      return "guarded_slide";
    case StepKind::SlideToGoal:
      return "slide";
    case StepKind::ConnectToGoal:
      return "connect";
  }
  return "?";
}

template <class Cfg>
struct SequenceStep {
  StepKind kind = StepKind::ConnectToGoal;
  int from = -1, to = -1;  ///< graph nodes of the edge
  int edge = -1;           ///< the graph edge (both parts of a guarded move share one)
  /// Where a belief must be for this step (its precondition): touching these (body, obstacle)
  /// pairs with every valid particle; none for the steps from free space.
  std::vector<std::array<int, 2>> at;
  int slide_body = -1, slide_obstacle = -1;  ///< the slides: the contact they keep
  int slide_surface = -1;                    ///< the slides: the face's plane, as Π's plan
  geometry::Vec3 plane_normal = geometry::Vec3::Zero(), plane_point = geometry::Vec3::Zero();
  Cfg approach = Cfg::Zero();  ///< GuardedOnto: where it starts (free)
  Cfg target = Cfg::Zero();    ///< the configuration the step heads for
};

template <class Cfg>
struct TaskSpace {
  std::vector<Cfg> waypoints;      ///< start, Π's configurations, goal
  std::vector<double> cumulative;  ///< joint length up to the end of each segment
  double radius = 0.0;             ///< the tube: C_task = {q : distance(q) ≤ radius}
  std::vector<SequenceStep<Cfg>> steps;

  /// A point uniform on the polyline (by joint length) plus a point uniform in the ball of
  /// `radius`, clipped to [lo, hi]: clipping to the box moves it no farther from the polyline,
  /// whose points all lie in the limits, so every draw is in C_task.
  Cfg sample(belief::Rng& rng, const Cfg& lo, const Cfg& hi) const {
    Cfg q = waypoints.front();
    const double total = cumulative.empty() ? 0.0 : cumulative.back();
    if (total > 0.0) {
      const double u = belief::uniform01(rng) * total;
      std::size_t s = static_cast<std::size_t>(
          std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
      s = std::min(s, cumulative.size() - 1);
      const double before = s == 0 ? 0.0 : cumulative[s - 1];
      const double len = cumulative[s] - before;
      const double t = len > 0.0 ? (u - before) / len : 0.0;
      q = waypoints[s] + t * (waypoints[s + 1] - waypoints[s]);
    }
    Cfg d;
    for (int i = 0; i < d.size(); ++i) d[i] = belief::standardNormal(rng);
    const double n = d.norm();
    const double rho =
        radius * std::pow(belief::uniform01(rng), 1.0 / static_cast<double>(d.size()));
    if (n > 0.0) q += (rho / n) * d;
    return q.cwiseMax(lo).cwiseMin(hi);
  }

  /// Joint distance from q to the polyline.
  double distance(const Cfg& q) const {
    double best = (q - waypoints.front()).norm();
    for (std::size_t s = 0; s + 1 < waypoints.size(); ++s) {
      const Cfg a = waypoints[s], ab = waypoints[s + 1] - a;
      const double l2 = ab.squaredNorm();
      const double t = l2 > 0.0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, (q - (a + t * ab)).norm());
    }
    return best;
  }
};

namespace detail {
template <class Cfg>
Cfg toConfiguration(const Eigen::VectorXd& v) {
  Cfg q = Cfg::Zero();
  for (int i = 0; i < q.size() && i < v.size(); ++i) q[i] = v[i];
  return q;
}

/// The (body, obstacle) pairs a belief at node n touches.
inline std::vector<std::array<int, 2>> contactsOf(const EceGraph& g, int n) {
  const Node& v = g.nodes[static_cast<std::size_t>(n)];
  std::vector<std::array<int, 2>> at;
  if (v.kind != NodeKind::Face && v.kind != NodeKind::Edge) return at;
  const int parts = v.kind == NodeKind::Edge ? 2 : 1;
  for (int k = 0; k < parts; ++k)
    at.push_back(
        {v.body[static_cast<std::size_t>(k)],
         g.regions[static_cast<std::size_t>(v.region[static_cast<std::size_t>(k)])].obstacle});
  return at;
}
}  // namespace detail

/// C_task and the steps of Π (which must be found) from `start` to `goal`.
template <class Cfg>
TaskSpace<Cfg> buildTaskSpace(const EceGraph& g, const Sequence& pi, const Cfg& start,
                              const Cfg& goal, double radius) {
  TaskSpace<Cfg> ts;
  ts.radius = radius;
  ts.waypoints.push_back(start);
  for (int ei : pi.edges) {
    const Edge& e = g.edges[static_cast<std::size_t>(ei)];
    const Node& to = g.nodes[static_cast<std::size_t>(e.to)];
    SequenceStep<Cfg> s;
    s.from = e.from;
    s.to = e.to;
    s.edge = ei;
    s.at = detail::contactsOf(g, e.from);
    s.target = e.to == EceGraph::kGoal ? goal : detail::toConfiguration<Cfg>(to.q);
    if (e.slide_region >= 0) {
      s.slide_body = g.nodes[static_cast<std::size_t>(e.from)].body[0];
      const FaceRegion& fr = g.regions[static_cast<std::size_t>(e.slide_region)];
      s.slide_obstacle = fr.obstacle;
      s.slide_surface = fr.surface;
      s.plane_normal = fr.normal;
      s.plane_point = fr.plane_point;
    }
    switch (e.policy) {
      case EdgePolicy::GuardedMove: {
        SequenceStep<Cfg> c = s;
        c.kind = StepKind::ConnectApproach;
        c.target = c.approach = detail::toConfiguration<Cfg>(to.approach);
        ts.steps.push_back(c);
        s.kind = StepKind::GuardedOnto;
        s.approach = c.approach;
        ts.waypoints.push_back(c.approach);
        break;
      }
      case EdgePolicy::GuardedSlide:
        s.kind = StepKind::GuardedSlideInto;
        break;
      case EdgePolicy::Slide:
        s.kind = StepKind::SlideToGoal;
        break;
      case EdgePolicy::Connect:
        s.kind = StepKind::ConnectToGoal;
        break;
    }
    ts.steps.push_back(s);
    ts.waypoints.push_back(s.target);
  }
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < ts.waypoints.size(); ++i) {
    total += (ts.waypoints[i + 1] - ts.waypoints[i]).norm();
    ts.cumulative.push_back(total);
  }
  return ts;
}

}  // namespace ece::sequencing

// The manifold → free space → manifold edges of the ECE graph (paper §3.1) against hand-built
// expectations: two walls facing each other across free space are joined both ways, a face
// behind a wall is not, and no edge exists when the spread would miss the target region.
#include <catch2/catch.hpp>

#include <algorithm>

#include "cartesian_ball.hpp"
#include "ece/policy/context.hpp"
#include "ece/policy/noise.hpp"
#include "ece/scene/surfaces.hpp"
#include "ece/sensing/contact_sensors.hpp"
#include "ece/sequencing/build_graph.hpp"
#include "ece/sequencing/sequence_plan.hpp"

using namespace ece;
using geometry::Vec3;
using sequencing::EdgePolicy;
using sequencing::NodeKind;
using test::CartesianBall;

namespace {

/// Three 0.1-thick walls, 0.8 × 0.8, standing across x: A (x −0.45…−0.35), B (0.35…0.45) and C
/// (0.65…0.75) behind B. Surfaces: A's +x face and B's −x face, which look at each other across
/// the free middle, and C's −x face, which B hides from A.
scene::Scene threeWalls() {
  const auto wall = [](const char* name, double x) {
    return scene::Obstacle{name, geometry::Box{Vec3(0.05, 0.4, 0.4)},
                           geometry::Pose(Eigen::Translation3d(x, 0, 0.5))};
  };
  std::vector<scene::Obstacle> obs = {wall("A", -0.4), wall("B", 0.4), wall("C", 0.7)};
  std::vector<scene::Surface> s = {scene::boxFace(obs, 0, scene::faceIndex("+x")),
                                   scene::boxFace(obs, 1, scene::faceIndex("-x")),
                                   scene::boxFace(obs, 2, scene::faceIndex("-x"))};
  return scene::Scene("three_walls", obs, s);
}

struct Fixture {
  CartesianBall robot;
  scene::Scene scene = threeWalls();
  policy::SimulationContext<CartesianBall, policy::PaperNoise<3>> ctx{
      robot, scene, policy::PaperNoise<3>{}, policy::SimulationSettings{.step = 0.005}};
  sequencing::SequencingTask<CartesianBall> task;
  explicit Fixture(double sigma_motion) {
    task.start = Vec3(0.0, 0.0, 0.5);  // between A and B
    task.goal = Vec3(0.0, 0.2, 0.6);   // the face nodes sit at its foot: 0.2 m from the border
    task.sigma_init = Vec3::Zero();
    task.sigma_motion = sigma_motion;
  }
};

/// The node of the wall (0 A, 1 B, 2 C): one region per surface, one ball.
int faceOf(const sequencing::EceGraph& g, int region) {
  for (int i = 0; i < static_cast<int>(g.nodes.size()); ++i)
    if (g.nodes[static_cast<std::size_t>(i)].kind == NodeKind::Face &&
        g.nodes[static_cast<std::size_t>(i)].region[0] == region)
      return i;
  return -1;
}

bool hasEdge(const sequencing::EceGraph& g, int from, int to, bool leaves) {
  return std::any_of(g.edges.begin(), g.edges.end(), [&](const auto& e) {
    return e.from == from && e.to == to && e.policy == EdgePolicy::GuardedMove &&
           e.leavesManifold() == leaves;
  });
}

}  // namespace

TEST_CASE("free-space edges: both ways between faces in view, none through a wall",
          "[sequencing]") {
  Fixture f(0.05);
  const auto g = sequencing::buildEceGraph(f.ctx, f.task, {});
  REQUIRE(g.regions.size() == 3);
  const int a = faceOf(g, 0), b = faceOf(g, 1), c = faceOf(g, 2);
  REQUIRE(a >= 2);
  REQUIRE(b >= 2);
  REQUIRE(c >= 2);                 // C's face has a node: reachable in the 0.2 m gap behind B
  CHECK(hasEdge(g, 0, a, false));  // guarded moves from the start onto A and B
  CHECK(hasEdge(g, 0, b, false));
  CHECK_FALSE(hasEdge(g, 0, c, false));  // B stands between the start and C
  CHECK(hasEdge(g, a, b, true));         // across the free middle, both ways
  CHECK(hasEdge(g, b, a, true));
  CHECK_FALSE(hasEdge(g, a, c, true));  // through wall B
  CHECK_FALSE(hasEdge(g, b, c, true));  // B's retreat is toward A, C is behind B itself
  // C is reached by no edge: its spread is unknown.
  CHECK_FALSE(std::isfinite(g.nodes[static_cast<std::size_t>(c)].spread));
  for (const auto& e : g.edges) {
    if (!e.leavesManifold()) continue;
    const auto& from = g.nodes[static_cast<std::size_t>(e.from)];
    const auto& to = g.nodes[static_cast<std::size_t>(e.to)];
    // The retreat is free, along the source's normal, 5 cm (the first standoff) off it.
    CHECK((Vec3(e.retreat) - Vec3(from.q)).normalized().dot(from.normal) == Approx(1.0));
    CHECK((Vec3(e.retreat) - Vec3(from.q)).norm() == Approx(0.05));
    // Retreat, connect, guarded move: the ball's path, and u = σ·L·(D − 1).
    const double L = 0.05 + (Vec3(to.approach) - Vec3(e.retreat)).norm() +
                     (Vec3(to.q) - Vec3(to.approach)).norm();
    CHECK(e.length == Approx(L));
    CHECK(e.uncertainty == Approx(0.05 * L * 2));
    // The whole belief lands on the target: its spread (the source's, carried over, and
    // σ·L) within the target node's depth.
    CHECK(from.spread + 0.05 * L <= to.depth + 1e-12);
  }
}

TEST_CASE("free-space edges: none when the spread would miss the target region", "[sequencing]") {
  // σ 0.4: the start's guarded moves (0.41 m: spread 0.16) still land within the nodes' 0.21 m
  // depth; the transfer between the walls (0.66 m more) would spread the belief past B's border.
  Fixture f(0.4);
  const auto g = sequencing::buildEceGraph(f.ctx, f.task, {});
  const int a = faceOf(g, 0), b = faceOf(g, 1);
  REQUIRE(a >= 2);
  REQUIRE(b >= 2);
  CHECK(hasEdge(g, 0, a, false));
  CHECK(hasEdge(g, 0, b, false));
  CHECK_FALSE(hasEdge(g, a, b, true));
  CHECK_FALSE(hasEdge(g, b, a, true));
}

TEST_CASE("free-space spread model: what survives a change of manifold", "[sequencing]") {
  sequencing::EceGraph g;
  sequencing::Node floor, wall, corner;
  floor.kind = wall.kind = NodeKind::Face;
  floor.normal = Vec3::UnitY();
  wall.normal = Vec3::UnitX();
  g.dims = 2;  // a planar robot: the floor's spread lies along x, the wall collapses it
  CHECK(sequencing::detail::spreadTransfer(g, floor, wall) == Approx(0.0).margin(1e-12));
  CHECK(sequencing::detail::spreadTransfer(g, floor, floor) == Approx(1.0));
  g.regions.resize(2);
  g.regions[0].normal = Vec3::UnitY();
  g.regions[1].normal = Vec3::UnitX();
  corner.kind = NodeKind::Edge;
  corner.region = {0, 1};
  CHECK(sequencing::detail::freeProjector(g, corner).norm() == 0.0);  // a 2-D corner: none left
  g.dims = 3;  // in 3-D some direction along the wall lies along the floor too
  CHECK(sequencing::detail::spreadTransfer(g, floor, wall) == Approx(1.0));
  // The concave edge's line (z) lies in the wall: all of its spread survives onto it, none of
  // it onto a face whose normal is z.
  sequencing::Node top = floor;
  top.normal = Vec3::UnitZ();
  CHECK(sequencing::detail::spreadTransfer(g, corner, wall) == Approx(1.0));
  CHECK(sequencing::detail::spreadTransfer(g, corner, top) == Approx(0.0).margin(1e-12));
}

TEST_CASE("free-space edges become retreat, connect, guarded move in the plan", "[sequencing]") {
  // The goal 8 cm in front of B. Keep only start → A, A → B through free space and B's connect
  // to the goal, so that Π must take the free-space edge, and simulate it nominally.
  Fixture f(0.05);
  f.task.goal = Vec3(0.25, 0.2, 0.6);
  const auto g = sequencing::buildEceGraph(f.ctx, f.task, {});
  const int a = faceOf(g, 0), b = faceOf(g, 1);
  REQUIRE(hasEdge(g, a, b, true));
  sequencing::EceGraph h = g;
  h.edges.clear();
  for (auto& o : h.out) o.clear();
  for (const auto& e : g.edges)
    if ((e.from == 0 && e.to == a && !e.leavesManifold()) ||
        (e.from == a && e.to == b && e.leavesManifold()) ||
        (e.from == b && e.to == sequencing::EceGraph::kGoal && e.policy == EdgePolicy::Connect))
      h.addEdge(e);
  const auto sp = sequencing::planSequence(f.ctx, sensing::TactileSensor{}, h, f.task);
  REQUIRE(sp.found);
  CHECK(sp.pi.nodes == std::vector<int>{0, a, b, sequencing::EceGraph::kGoal});
  using policy::ActionType;
  using policy::StopEvent;
  std::vector<ActionType> types;
  for (const auto& u : sp.actions) types.push_back(u.type);
  CHECK(types == std::vector<ActionType>{ActionType::Connect, ActionType::GuardedMove,
                                         ActionType::Connect, ActionType::Connect,
                                         ActionType::GuardedMove, ActionType::Connect});
  // The retreat and the connect end at their targets, free; the guarded move on B's contact.
  REQUIRE(sp.events.size() == 6);
  CHECK(sp.events[2] == StopEvent::Target);
  CHECK(sp.events[3] == StopEvent::Target);
  CHECK(sp.events[4] == StopEvent::Contact);
  CHECK(sp.observations[3]["bodies"].empty());
  CHECK(sp.action_edge[2] == sp.action_edge[4]);  // one edge of Π, three actions
}

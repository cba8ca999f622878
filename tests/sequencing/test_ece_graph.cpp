// The ECE graph (paper §3.1) of a box on a table against hand-built expectations: the faces a
// point sensor can touch, the concave edges where the box stands on the table (not the box's own
// convex edges), and the transitions between them.
#include <array>
#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <set>

#include "cartesian_ball.hpp"
#include "ece/policy/context.hpp"
#include "ece/policy/noise.hpp"
#include "ece/scene/surfaces.hpp"
#include "ece/sequencing/build_graph.hpp"
#include "ece/sequencing/search.hpp"

using namespace ece;
using geometry::Vec3;
using sequencing::EdgePolicy;
using sequencing::NodeKind;
using test::CartesianBall;

namespace {

/// A 1 × 1 × 0.2 table (top at z 0.2) with a 0.2 cube on it, centred; surfaces: the table's top
/// and the cube's five faces that are not on the table.
scene::Scene boxOnTable() {
  std::vector<scene::Obstacle> obs = {
      {"table", geometry::Box{Vec3(0.5, 0.5, 0.1)},
       geometry::Pose(Eigen::Translation3d(0, 0, 0.1))},
      {"box", geometry::Box{Vec3(0.1, 0.1, 0.1)}, geometry::Pose(Eigen::Translation3d(0, 0, 0.3))}};
  std::vector<scene::Surface> s = {scene::boxFace(obs, 0, scene::faceIndex("+z"))};
  for (const char* f : {"+x", "-x", "+y", "-y", "+z"})
    s.push_back(scene::boxFace(obs, 1, scene::faceIndex(f)));
  return scene::Scene("box_on_table", obs, s);
}

struct Fixture {
  CartesianBall robot;
  scene::Scene scene = boxOnTable();
  policy::SimulationContext<CartesianBall, policy::PaperNoise<3>> ctx{
      robot, scene, policy::PaperNoise<3>{}, policy::SimulationSettings{.step = 0.005}};
  sequencing::SequencingTask<CartesianBall> task;
  Fixture() {
    task.start = Vec3(0.3, 0.3, 0.6);
    task.goal = Vec3(0.3, 0.0, 0.2 + 0.02 + 0.0005);  // resting on the table before the box
    task.sigma_init = Vec3::Constant(0.02);
    task.sigma_motion = 0.05;
  }
};

}  // namespace

TEST_CASE("box on a table: one region per face, four concave edges", "[sequencing]") {
  Fixture f;
  const auto regions = sequencing::exposedRegions(f.scene, {});
  REQUIRE(regions.size() == 6);  // the table top (a ring around the box, one region) + 5 faces
  for (int i = 0; i < 6; ++i) CHECK(regions[static_cast<std::size_t>(i)].surface == i);
  // No table-top sample under the box.
  for (const Vec3& p : regions[0].samples)
    CHECK_FALSE((std::abs(p.x()) < 0.1 && std::abs(p.y()) < 0.1));
  const auto edges = sequencing::concaveEdges(regions, {});
  REQUIRE(edges.size() == 4);  // the table top with each side; the box's own edges are convex
  std::set<int> sides;
  for (const auto& e : edges) {
    CHECK(e.a == 0);
    sides.insert(e.b);
    CHECK(e.point.z() == Approx(0.2).margin(1e-9));  // on the table plane
    const auto& side = regions[static_cast<std::size_t>(e.b)];
    CHECK(side.normal.dot(e.point - side.plane_point) == Approx(0.0).margin(1e-9));
  }
  CHECK(sides == std::set<int>{1, 2, 3, 4});  // never the box top (5)
}

TEST_CASE("box on a table: nodes touch their manifolds, transitions as §3.1", "[sequencing]") {
  Fixture f;
  const auto g = sequencing::buildEceGraph(f.ctx, f.task, {});
  int faces = 0, corners = 0;
  for (const auto& n : g.nodes) {
    if (n.kind == NodeKind::Face) {
      ++faces;
      const auto& r = g.regions[static_cast<std::size_t>(n.region[0])];
      // The ball centre one radius (+ half the 1e-3 margin) off its face.
      CHECK(r.normal.dot(Vec3(n.q) - r.plane_point) == Approx(0.0205).margin(1e-6));
    }
    if (n.kind == NodeKind::Edge) {
      ++corners;
      CHECK(n.region[0] == 0);  // the table top and one side
      CHECK(n.free_dims == 1);  // along the edge line
      CHECK(n.q.z() == Approx(0.2205).margin(1e-6));
    }
  }
  CHECK(faces == 6);
  CHECK(corners == 4);
  int slides_in = 0;
  for (const auto& e : g.edges) {
    const auto& a = g.nodes[static_cast<std::size_t>(e.from)];
    const auto& b = g.nodes[static_cast<std::size_t>(e.to)];
    CHECK(e.cost >= e.length);
    if (e.policy == EdgePolicy::GuardedMove) {  // from the start, or off a manifold
      CHECK((a.kind == NodeKind::Start) != e.leavesManifold());
      CHECK(b.kind == NodeKind::Face);
    }
    if (e.policy == EdgePolicy::GuardedSlide) {
      ++slides_in;
      CHECK(a.kind == NodeKind::Face);
      CHECK(b.kind == NodeKind::Edge);
      CHECK((b.region[0] == a.region[0] || b.region[1] == a.region[0]));  // slid on its face
      CHECK(e.slide_region == a.region[0]);
      CHECK(a.region[0] != 5);  // the box top meets no face concavely
    }
  }
  // Each side's node slides down into its corner (4). The table's node sits at the goal's
  // foot, x 0.3, y 0: sliding toward the ±x sides meets them (2); toward ±y it passes the box.
  CHECK(slides_in == 6);
  // The goal rests on the table: the table-top node slides to it.
  const bool slide_to_goal = std::any_of(g.edges.begin(), g.edges.end(), [&](const auto& e) {
    return e.policy == EdgePolicy::Slide && e.to == sequencing::EceGraph::kGoal &&
           g.nodes[static_cast<std::size_t>(e.from)].region[0] == 0;
  });
  CHECK(slide_to_goal);
}

TEST_CASE("box on a table: Π lands on the table and slides to the goal", "[sequencing]") {
  Fixture f;
  const auto g = sequencing::buildEceGraph(f.ctx, f.task, {});
  const auto pi = sequencing::shortestSequence(g);
  REQUIRE(pi.found);
  REQUIRE(pi.nodes.size() == 3);
  CHECK(g.nodes[static_cast<std::size_t>(pi.nodes[1])].region[0] == 0);
  CHECK(g.edges[static_cast<std::size_t>(pi.edges[0])].policy == EdgePolicy::GuardedMove);
  CHECK(g.edges[static_cast<std::size_t>(pi.edges[1])].policy == EdgePolicy::Slide);
}

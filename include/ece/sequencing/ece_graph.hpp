// ece/sequencing/ece_graph.hpp — the ECE graph of paper §3.1: contact manifolds as nodes, the
// local policies that pass between them as edges.
//
// Usage:
//   ece::sequencing::EceGraph g = ece::sequencing::buildEceGraph(ctx, task);  // build_graph.hpp
//   for (const auto& e : g.edges) use(g.nodes[e.from], e.policy, e.cost, g.nodes[e.to]);
//   nlohmann::ordered_json j = ece::sequencing::graphJson(g, scene);
//
// A node Υ is one sensor body touching one contact manifold (a face region), or touching two
// that meet in a concave edge; `Start` is free space at the start belief and `Goal` the goal
// configuration. An edge Υ → Υ' exists when the manifolds intersect and the contact normal
// changes (§3.1): a guarded move from free space onto a face (from the start, or after leaving a
// face or edge node by a retreat along its normal and a connect through free space), a guarded
// slide along a face into the edge it shares with another, and a slide or connect to the goal.
// Every edge carries its length (m of sensor motion) and an uncertainty term u (m): the spread the
// motion leaves in the directions no contact has collapsed, cost = length + λ·u (build_graph.hpp
// states the model).
#pragma once

#include <Eigen/Core>
#include <array>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/scene/scene.hpp"
#include "ece/sequencing/manifolds.hpp"

namespace ece::sequencing {

enum class NodeKind { Start, Goal, Face, Edge };
enum class EdgePolicy { GuardedMove, GuardedSlide, Slide, Connect };

ECE_INLINE std::string_view nodeKindName(NodeKind k);
ECE_INLINE std::string_view edgePolicyName(EdgePolicy p);

struct Node {
  NodeKind kind = NodeKind::Face;
  /// Face: region[0] touched by body[0]. Edge: region[0] by body[0] and region[1] by body[1]
  /// (the same body for a point sensor).
  std::array<int, 2> region = {-1, -1};
  std::array<int, 2> body = {-1, -1};
  geometry::Vec3 point = geometry::Vec3::Zero();   ///< contact point (Start, Goal: sensor centre)
  geometry::Vec3 normal = geometry::Vec3::Zero();  ///< of the contact wrench; zero in free space
  int free_dims = 0;         ///< directions of the sensor's position no contact constrains
  Eigen::VectorXd q;         ///< a configuration at the manifold: valid, touching only with sensors
  Eigen::VectorXd approach;  ///< Face: free configuration a standoff off the face along n
  bool from_start = false;   ///< Face: the joint line from the start to `approach` is clear
  double depth = 0.0;        ///< Face: m from its contact to the region's border
  /// m: the least spread along the manifold any edge of the graph lands a belief here with
  /// (Start: s_0; a corner in 2-D: 0; unreached: infinity). Free-space edges leave from it.
  double spread = 0.0;
};

struct Edge {
  int from = -1, to = -1;
  EdgePolicy policy = EdgePolicy::Connect;
  int slide_region = -1;  ///< the face slid on (slides)
  double length = 0.0;    ///< m of sensor motion
  double uncertainty = 0.0;
  double cost = 0.0;
  /// Manifold → free space → manifold (a GuardedMove leaving a Face or Edge node): the free
  /// configuration a retreat along the source's normal reaches first, then the connect to the
  /// target's approach and the guarded move onto it. Empty for every other edge.
  Eigen::VectorXd retreat;
  bool leavesManifold() const { return retreat.size() > 0; }
};

struct EceGraph {
  std::vector<FaceRegion> regions;
  std::vector<ConcaveEdge> concave;
  std::vector<Node> nodes;  ///< nodes[0] Start, nodes[1] Goal
  std::vector<Edge> edges;
  std::vector<std::vector<int>> out;  ///< edge indices leaving each node, in edge order
  int dims = 3;                       ///< 2 for a planar robot
  static constexpr int kStart = 0, kGoal = 1;

  int addNode(Node n) {
    nodes.push_back(std::move(n));
    out.emplace_back();
    return static_cast<int>(nodes.size()) - 1;
  }
  void addEdge(const Edge& e) {
    out[static_cast<std::size_t>(e.from)].push_back(static_cast<int>(edges.size()));
    edges.push_back(e);
  }
};

/// "face wall_s/+y #0 by left_tip" and the like, for listings and pictures.
ECE_INLINE std::string nodeLabel(const EceGraph& g, int node, const scene::Scene& scene,
                                 std::span<const robot::Body> bodies);

/// The whole graph as JSON: regions, nodes (kind, label, point, normal, q), edges.
ECE_INLINE nlohmann::ordered_json graphJson(const EceGraph& g, const scene::Scene& scene,
                                            std::span<const robot::Body> bodies);

}  // namespace ece::sequencing

#ifndef ECE_COMPILED_LIBRARY
#include "ece/sequencing/detail/ece_graph_impl.hpp"
#endif

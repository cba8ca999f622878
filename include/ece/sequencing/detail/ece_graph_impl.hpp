// ece/sequencing/detail/ece_graph_impl.hpp — bodies of ece_graph.hpp (compiled once for
// ece::core by src/core/sequencing.cpp, or inline when header-only).
#pragma once

#include <cmath>

#include "ece/sequencing/ece_graph.hpp"

namespace ece::sequencing {

ECE_INLINE std::string_view nodeKindName(NodeKind k) {
  constexpr std::string_view names[] = {"start", "goal", "face", "edge"};
  return names[static_cast<int>(k)];
}

ECE_INLINE std::string_view edgePolicyName(EdgePolicy p) {
  constexpr std::string_view names[] = {"guarded_move", "guarded_slide", "slide", "connect"};
  return names[static_cast<int>(p)];
}

namespace detail {
inline nlohmann::ordered_json vec3Json(const geometry::Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace detail

ECE_INLINE std::string nodeLabel(const EceGraph& g, int node, const scene::Scene& scene,
                                 std::span<const robot::Body> bodies) {
  const Node& n = g.nodes[static_cast<std::size_t>(node)];
  if (n.kind == NodeKind::Start || n.kind == NodeKind::Goal)
    return std::string(nodeKindName(n.kind));
  auto part = [&](int k) {
    const int r = n.region[static_cast<std::size_t>(k)];
    const FaceRegion& fr = g.regions[static_cast<std::size_t>(r)];
    return scene.surfaces()[static_cast<std::size_t>(fr.surface)].name + " #" + std::to_string(r) +
           " by " + bodies[static_cast<std::size_t>(n.body[static_cast<std::size_t>(k)])].name;
  };
  if (n.kind == NodeKind::Face) return "face " + part(0);
  return "edge " + part(0) + " | " + part(1);
}

ECE_INLINE nlohmann::ordered_json graphJson(const EceGraph& g, const scene::Scene& scene,
                                            std::span<const robot::Body> bodies) {
  using J = nlohmann::ordered_json;
  J j;
  j["dims"] = g.dims;
  J regions = J::array();
  for (const FaceRegion& r : g.regions)
    regions.push_back({{"surface", scene.surfaces()[static_cast<std::size_t>(r.surface)].name},
                       {"samples", r.samples.size()},
                       {"centroid", detail::vec3Json(r.centroid)},
                       {"normal", detail::vec3Json(r.normal)}});
  j["regions"] = std::move(regions);
  J nodes = J::array();
  for (int i = 0; i < static_cast<int>(g.nodes.size()); ++i) {
    const Node& n = g.nodes[static_cast<std::size_t>(i)];
    J q = J::array();
    for (Eigen::Index k = 0; k < n.q.size(); ++k) q.push_back(n.q[k]);
    J jn = {{"id", i},
            {"kind", std::string(nodeKindName(n.kind))},
            {"label", nodeLabel(g, i, scene, bodies)},
            {"point", detail::vec3Json(n.point)},
            {"normal", detail::vec3Json(n.normal)},
            {"free_dims", n.free_dims},
            {"q", std::move(q)}};
    if (std::isfinite(n.spread)) jn["spread"] = n.spread;  // unreached nodes have none
    nodes.push_back(std::move(jn));
  }
  j["nodes"] = std::move(nodes);
  J edges = J::array();
  for (const Edge& e : g.edges) {
    J je = {{"from", e.from},
            {"to", e.to},
            {"policy", std::string(edgePolicyName(e.policy))},
            {"length", e.length},
            {"uncertainty", e.uncertainty},
            {"cost", e.cost}};
    if (e.leavesManifold()) {
      J r = J::array();
      for (Eigen::Index k = 0; k < e.retreat.size(); ++k) r.push_back(e.retreat[k]);
      je["retreat"] = std::move(r);
    }
    edges.push_back(std::move(je));
  }
  j["edges"] = std::move(edges);
  return j;
}

}  // namespace ece::sequencing

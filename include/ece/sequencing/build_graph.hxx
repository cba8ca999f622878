// ece/sequencing/build_graph.hxx — definitions of build_graph.hpp (templates).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

#include "ece/sequencing/build_graph.hpp"

namespace ece::sequencing {

namespace detail {

inline bool pairIn(const belief::ContactList& l, const belief::ContactPoint& c) {
  return belief::hasPair(l, c.body, c.obstacle);
}

/// The joint line a → b sampled every 2δ (ends excluded) as a connect runs it: never invalid,
/// free except within escape_steps·δ of a, where it may touch what a touches, and within 4δ of
/// b, where it may touch what b touches (a connect stops at its first new contact).
template <class Ctx>
bool lineClear(const Ctx& ctx, const typename Ctx::Configuration& a,
               const typename Ctx::Configuration& b, const belief::ContactList& at_a,
               const belief::ContactList& at_b) {
  const auto d = (b - a).eval();
  const double len = d.norm(), step = ctx.settings().step;
  const int m = static_cast<int>(std::ceil(len / (2.0 * step)));
  const double escape = ctx.settings().escape_steps * step;
  belief::ContactList c;
  for (int k = 1; k < m; ++k) {
    const double t = static_cast<double>(k) / m;
    const auto q = (a + d * t).eval();
    if (ctx.detector().classify(q, c) == sensing::ContactStatus::Invalid) return false;
    for (const auto& p : c)
      if (!(pairIn(at_a, p) && t * len <= escape) &&
          !(pairIn(at_b, p) && (1 - t) * len <= 4 * step))
        return false;
  }
  return true;
}

/// Contact at q only on the listed regions (sensor patches touching one manifold, as the
/// gripper's parallel finger sides do), each (body, region) pair among them.
template <class Ctx>
bool touchesOnly(const Ctx& ctx, const typename Ctx::Configuration& q,
                 const std::vector<FaceRegion>& regions,
                 std::initializer_list<std::pair<int, int>> body_region, belief::ContactList& c) {
  // Touching within the margin, never overlapping (a finger inside the block also "touches").
  if (ctx.detector().classify(q, c) != sensing::ContactStatus::Contact ||
      ctx.detector().penetrates(q))
    return false;
  auto on = [&](const belief::ContactPoint& p, int r) {
    const FaceRegion& fr = regions[static_cast<std::size_t>(r)];
    return p.obstacle == fr.obstacle &&
           (p.surface == fr.surface || (p.surface < 0 && p.normal.dot(fr.normal) > 0.9));
  };
  for (const auto& p : c)
    if (std::none_of(body_region.begin(), body_region.end(),
                     [&](const auto& e) { return on(p, e.second); }))
      return false;
  for (const auto& e : body_region)
    if (std::none_of(c.begin(), c.end(),
                     [&](const auto& p) { return p.body == e.first && on(p, e.second); }))
      return false;
  return true;
}

/// Where a body touches a plane of normal n: the middle of its lowest feature along −n (a box's
/// face centre, a sphere's lowest point), the body centre moved onto its lowest level.
inline geometry::Vec3 contactFeature(const geometry::Shape& shape, const geometry::Pose& X,
                                     const geometry::Vec3& n) {
  const geometry::Vec3 c = X.translation();
  return c + n * n.dot(policy::supportPoint(shape, X, n) - c);
}

template <class Cfg>
Eigen::VectorXd dyn(const Cfg& q) {
  return Eigen::VectorXd(q);
}

}  // namespace detail

}  // namespace ece::sequencing

#include "ece/sequencing/detail/graph_builder.hxx"

namespace ece::sequencing {

template <class Ctx>
EceGraph buildEceGraph(const Ctx& ctx, const SequencingTask<typename Ctx::Robot>& task,
                       const SequencingSettings& settings) {
  detail::GraphBuilder<Ctx> b(ctx, task, settings);
  b.addStartAndGoal();
  for (int r = 0; r < static_cast<int>(b.g.regions.size()); ++r)
    for (int s : b.sensors) b.addFaceNode(r, s);
  b.addEdgeNodes();
  b.addFreeEdges();
  return std::move(b.g);
}

}  // namespace ece::sequencing

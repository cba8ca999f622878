// ece/sequencing/detail/transfer_edges.hxx — the manifold → free space → manifold edges of the
// ECE graph (GraphBuilder::addTransferEdges, build_graph.hpp): leave a face or edge node by a
// retreat along its contact normal, connect through free space to another face's approach, and
// guarded-move onto it.
#pragma once

#include <Eigen/SVD>
#include <cmath>
#include <deque>
#include <limits>

#include "ece/sequencing/detail/graph_builder.hxx"

namespace ece::sequencing::detail {

/// The directions of the sensor's position a node leaves unconstrained, as a projector: all of
/// them in free space, the face's plane on a face, the edge's line at a concave edge in 3-D and
/// none at a corner of a planar robot (a planar robot moves in the x–y plane only).
inline geometry::Mat3 freeProjector(const EceGraph& g, const Node& n) {
  geometry::Mat3 P = geometry::Mat3::Identity();
  if (g.dims == 2) P(2, 2) = 0.0;
  if (n.kind == NodeKind::Face) {
    P -= n.normal * n.normal.transpose();
  } else if (n.kind == NodeKind::Edge) {
    if (g.dims == 2) return geometry::Mat3::Zero();
    const geometry::Vec3 e = g.regions[static_cast<std::size_t>(n.region[0])].normal.cross(
        g.regions[static_cast<std::size_t>(n.region[1])].normal);
    return e.normalized() * e.normalized().transpose();
  }
  if (g.dims == 2) P.row(2).setZero(), P.col(2).setZero();
  return P;
}

/// How much of a spread in node a's free directions survives in node b's: the spectral norm of
/// P_b·P_a (1 in 3-D between faces, |n_a·n_b| between the lines of two faces in 2-D).
inline double spreadTransfer(const EceGraph& g, const Node& a, const Node& b) {
  const geometry::Mat3 M = freeProjector(g, b) * freeProjector(g, a);
  return Eigen::JacobiSVD<geometry::Mat3>(M).singularValues()[0];
}

template <class Ctx>
std::vector<typename GraphBuilder<Ctx>::Cfg> GraphBuilder<Ctx>::retreatsFrom(int v) {
  const Node& n = g.nodes[static_cast<std::size_t>(v)];
  const Cfg q = n.q;
  const int b = n.body[0];
  const int link = bodies[static_cast<std::size_t>(b)].link;
  const geometry::Vec3 x = bodyAt(q, b);
  const geometry::Vec3 local = ctx.linkPose(q, link).inverse() * x;
  belief::ContactList at_v;
  ctx.detector().classify(q, at_v);
  // Every standoff whose configuration is free and whose joint line out of the contact touches
  // nothing else, shortest first: a transfer takes the first from which its connect is clear.
  std::vector<Cfg> out;
  for (double h : settings.standoffs) {
    Cfg qh = q;
    if (movePoint(ctx, qh, link, local, x + h * n.normal) &&
        ctx.detector().classify(qh, c) == sensing::ContactStatus::Free &&
        lineClear(ctx, q, qh, at_v, none))
      out.push_back(qh);
  }
  return out;
}

/// The state of addTransferEdges: the least spread of each node, and per (source, target)
/// which retreat the connect is clear from (−2 not yet known, −1 none), the sensor's path length
/// from it and how much of the source's spread survives on the target.
template <class Ctx>
struct TransferSearch {
  using Cfg = typename GraphBuilder<Ctx>::Cfg;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  GraphBuilder<Ctx>& b;
  const int N;
  const double sigma;
  std::vector<char> has_retreat;
  std::vector<std::vector<Cfg>> retreats;  // per source, computed when it is first reached
  std::vector<int> choice;
  std::vector<double> length, keep;

  explicit TransferSearch(GraphBuilder<Ctx>& builder)
      : b(builder),
        N(static_cast<int>(builder.g.nodes.size())),
        sigma(builder.task.sigma_motion),
        has_retreat(static_cast<std::size_t>(N), 0),
        retreats(static_cast<std::size_t>(N)),
        choice(static_cast<std::size_t>(N * N), -2),
        length(static_cast<std::size_t>(N * N), 0.0),
        keep(static_cast<std::size_t>(N * N), -1.0) {}

  Node& node(int i) { return b.g.nodes[static_cast<std::size_t>(i)]; }
  std::size_t at(int v, int w) const { return static_cast<std::size_t>(v * N + w); }
  bool isManifold(int i) {
    return node(i).kind == NodeKind::Face || node(i).kind == NodeKind::Edge;
  }
  bool sameRegion(int v, int w) {
    const Node& a = node(v);
    const int rw = node(w).region[0];
    return a.region[0] == rw || (a.kind == NodeKind::Edge && a.region[1] == rw);
  }
  double pathLength(int v, int w, const Cfg& qr) {
    const int s = node(w).body[0];
    const Cfg qv = node(v).q, qa = node(w).approach, qw = node(w).q;
    return (b.bodyAt(qr, s) - b.bodyAt(qv, s)).norm() + (b.bodyAt(qa, s) - b.bodyAt(qr, s)).norm() +
           (b.bodyAt(qw, s) - b.bodyAt(qa, s)).norm();
  }

  /// The spread a transfer v → w lands with, when the whole belief lands inside w's region
  /// (the test of Start → face: the spread along the face within the node's depth) and some
  /// retreat has a clear joint line to w's approach. The shortest retreat's path bounds the
  /// spread from below, so a pair that cannot land is refused before any line is checked.
  double landing(int v, int w) {
    if (!isManifold(v) || node(w).kind != NodeKind::Face || v == w || sameRegion(v, w) ||
        !std::isfinite(node(v).spread))
      return kInf;
    auto& rs = retreats[static_cast<std::size_t>(v)];
    if (!has_retreat[static_cast<std::size_t>(v)])
      rs = b.retreatsFrom(v), has_retreat[static_cast<std::size_t>(v)] = 1;
    if (rs.empty()) return kInf;
    double& k = keep[at(v, w)];
    if (k < 0.0) k = spreadTransfer(b.g, node(v), node(w));
    const double carried = node(v).spread * k, depth = node(w).depth + 1e-12;
    if (carried + sigma * pathLength(v, w, rs.front()) > depth) return kInf;
    int& ch = choice[at(v, w)];
    if (ch == -2) {
      ch = -1;
      const Cfg qa = node(w).approach;
      for (int i = 0; i < static_cast<int>(rs.size()) && ch < 0; ++i)
        if (lineClear(b.ctx, rs[static_cast<std::size_t>(i)], qa, b.none, b.none)) ch = i;
      if (ch >= 0) length[at(v, w)] = pathLength(v, w, rs[static_cast<std::size_t>(ch)]);
    }
    if (ch < 0) return kInf;
    const double s = carried + sigma * length[at(v, w)];
    return s <= depth ? s : kInf;
  }

  /// Least spreads by label correction (a FIFO of the nodes whose spread fell), the model of
  /// build_graph.hpp: b_0's 2σ per direction at the start; a guarded move keeps what lies along
  /// the face and adds σ·L; a guarded slide into a corner keeps what lies along the edge. Every
  /// step is monotone in its source's spread, and a node's spread only falls.
  void relax() {
    for (int i = 0; i < N; ++i) node(i).spread = kInf;
    node(EceGraph::kStart).spread = 2.0 * b.s0 / std::sqrt(static_cast<double>(b.g.dims));
    std::deque<int> queue = {EceGraph::kStart};
    std::vector<char> queued(static_cast<std::size_t>(N), 0);
    queued[EceGraph::kStart] = 1;
    auto lower = [&](int w, double s) {
      if (s >= node(w).spread - 1e-12) return;
      node(w).spread = s;
      if (!queued[static_cast<std::size_t>(w)])
        queue.push_back(w), queued[static_cast<std::size_t>(w)] = 1;
    };
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      queued[static_cast<std::size_t>(v)] = 0;
      for (int ei : b.g.out[static_cast<std::size_t>(v)]) {
        const Edge& e = b.g.edges[static_cast<std::size_t>(ei)];
        const double grow = sigma * e.length;
        if (e.policy == EdgePolicy::GuardedMove)  // Start → face
          lower(e.to, node(v).spread + grow);
        else if (e.policy == EdgePolicy::GuardedSlide)  // face → concave edge
          lower(e.to, node(e.to).free_dims == 0
                          ? 0.0
                          : node(v).spread * spreadTransfer(b.g, node(v), node(e.to)) + grow);
      }
      if (!isManifold(v)) continue;
      for (int w = 2; w < N; ++w) lower(w, landing(v, w));
    }
  }

  /// Every pair whose whole belief lands, in (source, target) order.
  void addEdges() {
    for (int v = 2; v < N; ++v)
      for (int w = 2; w < N; ++w) {
        if (!std::isfinite(landing(v, w))) continue;
        const double L = length[at(v, w)];
        const double u = sigma * L * node(w).free_dims;  // as Start → face: the normal collapses
        Edge e{v, w, EdgePolicy::GuardedMove, -1, L, u, b.cost(L, u), {}};
        e.retreat =
            dyn(retreats[static_cast<std::size_t>(v)][static_cast<std::size_t>(choice[at(v, w)])]);
        b.g.addEdge(e);
      }
  }
};

template <class Ctx>
void GraphBuilder<Ctx>::addTransferEdges() {
  TransferSearch<Ctx> t(*this);
  t.relax();
  t.addEdges();
}

}  // namespace ece::sequencing::detail

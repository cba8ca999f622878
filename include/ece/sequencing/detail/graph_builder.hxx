// ece/sequencing/detail/graph_builder.hxx — the steps of buildEceGraph (build_graph.hpp): start
// and goal, face nodes, edge nodes, the edges through free space.
#pragma once

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <tuple>

#include "ece/sequencing/build_graph.hpp"

namespace ece::sequencing {

namespace detail {

inline bool pairIn(const belief::ContactList& l, const belief::ContactPoint& c) {
  return belief::hasPair(l, c.body, c.obstacle);
}

/// The joint line a → b sampled every 2δ (ends excluded) as a connect runs it: never invalid,
/// free except within escape_steps·δ of a, where it may touch what a touches, and within 4δ of
/// b, where it may touch what b touches (a connect stops at its first new contact). Samples are
/// visited coarse to fine (the middle first), so a blocked line is refused after a few.
template <class Ctx>
bool lineClear(const Ctx& ctx, const typename Ctx::Configuration& a,
               const typename Ctx::Configuration& b, const belief::ContactList& at_a,
               const belief::ContactList& at_b) {
  const auto d = (b - a).eval();
  const double len = d.norm(), step = ctx.settings().step;
  const int m = static_cast<int>(std::ceil(len / (2.0 * step)));
  const double escape = ctx.settings().escape_steps * step;
  belief::ContactList c;
  int stride = 1;
  while (stride < m) stride *= 2;
  for (; stride >= 1; stride /= 2)
    for (int k = stride; k < m; k += 2 * stride) {  // the odd multiples of this stride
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

template <class Ctx>
struct GraphBuilder {
  using R = typename Ctx::Robot;
  using Cfg = typename R::Configuration;

  const Ctx& ctx;
  const SequencingTask<R>& task;
  const SequencingSettings& settings;
  std::span<const robot::Body> bodies;
  double gap;  // as a slide's compliance (policy/slide.hpp)
  ManifoldSettings ms;
  EceGraph g;
  std::vector<int> sensors;
  std::vector<int> face_node;  // per (region, body)
  belief::ContactList at_start, at_goal, c, none;
  double s0 = 0.0;  // start spread of the tool: σ_init through the tool Jacobian

  GraphBuilder(const Ctx& x, const SequencingTask<R>& t, const SequencingSettings& s)
      : ctx(x),
        task(t),
        settings(s),
        bodies(x.robot().bodies()),
        gap(0.5 * x.settings().margin),
        ms(s.manifolds) {
    g.dims = R::kPlanar ? 2 : 3;
    ms.planar = R::kPlanar;
    if (R::kPlanar) ms.planar_height = ctx.robot().toolPose(task.start).translation().z();
    g.regions = exposedRegions(ctx.scene(), ms);
    g.concave = concaveEdges(g.regions, ms);
    for (int b = 0; b < static_cast<int>(bodies.size()); ++b)
      if (bodies[static_cast<std::size_t>(b)].is_sensor) sensors.push_back(b);
    face_node.assign(g.regions.size() * bodies.size(), -1);
  }

  std::vector<Cfg> retreatsFrom(int v);  // detail/transfer_edges.hxx
  void addTransferEdges();

  double cost(double length, double u) const { return length + settings.lambda * u; }
  geometry::Vec3 toolAt(const Cfg& q) const { return ctx.robot().toolPose(q).translation(); }
  geometry::Vec3 bodyAt(const Cfg& q, int b) const {
    return ctx.bodyPoses(q)[static_cast<std::size_t>(b)].translation();
  }
  /// A planar robot's contact points drawn in its plane (a box sensor's corner is not).
  geometry::Vec3 flat(geometry::Vec3 x) const {
    if (R::kPlanar) x.z() = ms.planar_height;
    return x;
  }
  int& faceNode(int r, int b) {
    return face_node[static_cast<std::size_t>(r) * bodies.size() + static_cast<std::size_t>(b)];
  }

  void addStartAndGoal() {
    ctx.detector().classify(task.start, at_start);
    const auto goal_status = ctx.detector().classify(task.goal, at_goal);
    Node start, goal;
    start.kind = NodeKind::Start;
    goal.kind = NodeKind::Goal;
    start.point = toolAt(task.start);
    goal.point = toolAt(task.goal);
    start.free_dims = goal.free_dims = g.dims;
    start.q = dyn(task.start);
    goal.q = dyn(task.goal);
    if (goal_status == sensing::ContactStatus::Contact) {
      for (const auto& p : at_goal) goal.normal += p.normal;
      goal.normal.normalize();
      goal.free_dims = g.dims - 1;
    }
    g.addNode(start);
    g.addNode(goal);
    const Eigen::Matrix<double, 3, R::kDof> Jt =
        ctx.robot().jacobian(task.start, ctx.robot().toolLink(), start.point).template topRows<3>();
    s0 = (Jt * task.sigma_init.asDiagonal()).norm();
  }

  /// Depth of a point in region fr: its distance from the border of the samples' extent in the
  /// plane (exact for the rectangular windows and walls of the bundled scenes).
  struct Depth {
    geometry::Vec3 t1, t2;
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
    double half_step = 0.0;
    explicit Depth(const FaceRegion& fr)
        : t1(fr.normal.unitOrthogonal()), t2(fr.normal.cross(t1)), half_step(0.5 * fr.spacing) {
      for (const auto& x : fr.samples) {
        lo = lo.cwiseMin(Eigen::Vector2d(t1.dot(x), t2.dot(x)));
        hi = hi.cwiseMax(Eigen::Vector2d(t1.dot(x), t2.dot(x)));
      }
    }
    double operator()(const geometry::Vec3& x) const {
      double d = 1e300;
      const Eigen::Vector2d y(t1.dot(x), t2.dot(x));
      // A planar robot's faces are sampled along its plane only, so their other extent is
      // nil by construction; in 3-D a region one sample wide is only half a step deep there.
      for (int k = 0; k < 2; ++k)
        if (hi[k] - lo[k] > 1e-9)
          d = std::min({d, y[k] - lo[k], hi[k] - y[k]});
        else if (!R::kPlanar)
          d = 0.0;
      return d + half_step;
    }
  };

  /// Node of body b on region r at placement `on`, when it touches only this region (its
  /// contact within the body's size of a sample: the floor left of a block is not the floor
  /// right of it), `need` deep in it, and some standoff gives a free approach with a clear line
  /// onto the face.
  bool tryPlace(int r, int b, const std::optional<Cfg>& on, const Depth& depth, double need) {
    const FaceRegion& fr = g.regions[static_cast<std::size_t>(r)];
    const auto& body = bodies[static_cast<std::size_t>(b)];
    if (!on || !touchesOnly(ctx, *on, g.regions, {{b, r}}, c)) return false;
    geometry::Vec3 touch = geometry::Vec3::Zero();
    for (const auto& x : c)
      if (x.body == b) touch = x.point;
    const geometry::Aabb box = geometry::aabb(body.shape, geometry::Pose::Identity());
    const double slack = fr.spacing + 0.5 * (box.max - box.min).norm();
    const bool inside = std::any_of(fr.samples.begin(), fr.samples.end(), [&](const auto& x) {
      return (flat(x) - flat(touch)).norm() <= slack;
    });
    if (!inside || depth(touch) < need - 1e-9) return false;
    // How far the belief may drift along the face and still land on it: measured from the
    // middle of the touching feature (a finger's side touches along its length; the collision
    // core reports one corner of it).
    const double deep = depth(
        contactFeature(body.shape, ctx.bodyPoses(*on)[static_cast<std::size_t>(b)], fr.normal));
    const geometry::Vec3 local = ctx.linkPose(*on, body.link).inverse() * bodyAt(*on, b);
    std::optional<Cfg> qa;
    bool from_start = false;
    for (double h : settings.standoffs) {
      Cfg qh = *on;
      if (!movePoint(ctx, qh, body.link, local, bodyAt(*on, b) + h * fr.normal) ||
          ctx.detector().classify(qh, c) != sensing::ContactStatus::Free ||
          !lineClear(ctx, qh, *on, none, none))
        continue;
      const bool clear = lineClear(ctx, task.start, qh, at_start, none);
      if (!qa || clear) qa = qh;
      if ((from_start = clear)) break;
    }
    if (!qa) return false;
    Node n;
    n.region[0] = r;
    n.body[0] = b;
    n.point = flat(touch);
    n.normal = fr.normal;
    n.free_dims = g.dims - 1;
    n.q = dyn(*on);
    n.approach = dyn(*qa);
    n.from_start = from_start;
    n.depth = deep;
    faceNode(r, b) = g.addNode(std::move(n));
    return true;
  }

  /// Face node of sensor b on region r: first the goal (then the start) moved along n onto the
  /// plane, the node nearest the goal; then samples at growing ranks 0, 1, 2, 3, 5, 8, ... of
  /// their distance from where b's contact feature is at the goal.
  void addFaceNode(int r, int b) {
    const FaceRegion& fr = g.regions[static_cast<std::size_t>(r)];
    const auto& body = bodies[static_cast<std::size_t>(b)];
    const Depth depth(fr);
    double deepest = 0.0;
    for (const auto& x : fr.samples) deepest = std::max(deepest, depth(x));
    const double need = std::min(settings.border_clearance, deepest);
    const std::vector<Cfg> seeds = {task.goal, task.start};
    for (const Cfg& seed : seeds)
      if (tryPlace(r, b, placeOnPlanes(ctx, seed, {{b, fr.normal, fr.plane_point}}, gap), depth,
                   need))
        return;
    const geometry::Vec3 at_goal_pt = contactFeature(
        body.shape, ctx.bodyPoses(task.goal)[static_cast<std::size_t>(b)], fr.normal);
    std::vector<int> order(fr.samples.size());
    std::iota(order.begin(), order.end(), 0);
    std::erase_if(
        order, [&](int x) { return depth(fr.samples[static_cast<std::size_t>(x)]) < need - 1e-9; });
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
      return (fr.samples[static_cast<std::size_t>(x)] - at_goal_pt).squaredNorm() <
             (fr.samples[static_cast<std::size_t>(y)] - at_goal_pt).squaredNorm();
    });
    for (int t = 0, rank = 0, prev = 1;
         t < settings.candidates && rank < static_cast<int>(order.size()); ++t) {
      const geometry::Vec3& p =
          fr.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(rank)])];
      for (const Cfg& seed : seeds) {
        Cfg q = seed;
        const geometry::Pose Xb = ctx.bodyPoses(q)[static_cast<std::size_t>(b)];
        const geometry::Vec3 sp = contactFeature(body.shape, Xb, fr.normal);
        const geometry::Vec3 local = ctx.linkPose(q, body.link).inverse() * Xb.translation();
        if (movePoint(ctx, q, body.link, local, Xb.translation() + (p - sp) + gap * fr.normal) &&
            tryPlace(r, b, placeOnPlanes(ctx, q, {{b, fr.normal, fr.plane_point}}, gap), depth,
                     need))
          return;
      }
      const int next = rank + prev;
      prev = rank == 0 ? 1 : rank;
      rank = next;
    }
  }

  /// The edge node of concave edge ci with body ba on its region a and bb on b, placed from
  /// configuration qf (a face node's), or -1.
  int edgeNode(int ci, int ba, int bb, const Cfg& qf,
               std::map<std::tuple<int, int, int>, int>& known) {
    const auto key = std::make_tuple(ci, ba, bb);
    if (auto it = known.find(key); it != known.end()) return it->second;
    const ConcaveEdge& ce = g.concave[static_cast<std::size_t>(ci)];
    const FaceRegion &ra = g.regions[static_cast<std::size_t>(ce.a)],
                     &rb = g.regions[static_cast<std::size_t>(ce.b)];
    const auto q = placeOnPlanes(
        ctx, qf, {{ba, ra.normal, ra.plane_point}, {bb, rb.normal, rb.plane_point}}, gap);
    if (!q || !touchesOnly(ctx, *q, g.regions, {{ba, ce.a}, {bb, ce.b}}, c)) return -1;
    const geometry::Vec3 s =
        policy::supportPoint(bodies[static_cast<std::size_t>(ba)].shape,
                             ctx.bodyPoses(*q)[static_cast<std::size_t>(ba)], ra.normal);
    Node n;
    n.kind = NodeKind::Edge;
    n.region = {ce.a, ce.b};
    n.body = {ba, bb};
    n.point = flat(pointOnBothPlanes(ra, rb, s));
    n.normal = (ra.normal + rb.normal).normalized();
    n.free_dims = std::max(g.dims - 2, 0);
    n.q = dyn(*q);
    const int id = g.addNode(std::move(n));
    known.emplace(key, id);
    return id;
  }

  /// Per concave edge and pair of sensor bodies on one link, the edge node seeded from a face
  /// node on either side; each such face node slides into it (guarded slide).
  void addEdgeNodes() {
    std::map<std::tuple<int, int, int>, int> known;
    for (int ci = 0; ci < static_cast<int>(g.concave.size()); ++ci) {
      const ConcaveEdge& ce = g.concave[static_cast<std::size_t>(ci)];
      for (int side = 0; side < 2; ++side)
        for (int bs : sensors) {
          const int slid = side == 0 ? ce.a : ce.b;
          const int fi = faceNode(slid, bs);
          if (fi < 0) continue;
          const Cfg qf = g.nodes[static_cast<std::size_t>(fi)].q;
          for (int bo : sensors) {
            const int ei = edgeNode(ci, side == 0 ? bs : bo, side == 0 ? bo : bs, qf, known);
            if (ei < 0) continue;
            const Cfg qe = g.nodes[static_cast<std::size_t>(ei)].q;
            const double L = (bodyAt(qe, bs) - bodyAt(qf, bs)).norm();
            const double u =
                task.sigma_motion * L * g.nodes[static_cast<std::size_t>(ei)].free_dims;
            g.addEdge({fi, ei, EdgePolicy::GuardedSlide, slid, L, u, cost(L, u), {}});
          }
        }
    }
  }

  /// Start → face (connect to the approach, guarded move), face → Goal (slide, when the goal
  /// touches that face too) and every node → Goal (connect).
  void addFreeEdges() {
    const double sigma = task.sigma_motion;
    belief::ContactList at_v;
    for (int v = 2; v < static_cast<int>(g.nodes.size()); ++v) {
      const Node& n = g.nodes[static_cast<std::size_t>(v)];
      const Cfg qv = n.q;
      if (n.kind == NodeKind::Face && n.from_start) {
        const Cfg qa = n.approach;
        const int b = n.body[0];
        const double L =
            (bodyAt(qa, b) - bodyAt(task.start, b)).norm() + (bodyAt(qa, b) - bodyAt(qv, b)).norm();
        const double u = sigma * L * n.free_dims;
        // Conformant only when the whole start belief lands on the manifold: its spread along
        // the face (2σ per direction, as b_0 is truncated, plus the motion's) within the depth.
        const double spread = 2.0 * s0 / std::sqrt(static_cast<double>(g.dims)) + sigma * L;
        if (spread <= n.depth)
          g.addEdge({EceGraph::kStart, v, EdgePolicy::GuardedMove, -1, L, u, cost(L, u), {}});
      }
      ctx.detector().classify(qv, at_v);
      const double L = (toolAt(task.goal) - toolAt(qv)).norm();
      if (n.kind == NodeKind::Face &&
          belief::hasPair(at_goal, n.body[0],
                          g.regions[static_cast<std::size_t>(n.region[0])].obstacle)) {
        const double u = sigma * L * n.free_dims + s0 * n.free_dims;  // the normal stays collapsed
        g.addEdge({v, EceGraph::kGoal, EdgePolicy::Slide, n.region[0], L, u, cost(L, u), {}});
      }
      if (lineClear(ctx, qv, task.goal, at_v, at_goal)) {
        const double u = sigma * L * g.dims + s0 * n.free_dims;
        g.addEdge({v, EceGraph::kGoal, EdgePolicy::Connect, -1, L, u, cost(L, u), {}});
      }
    }
    if (lineClear(ctx, task.start, task.goal, at_start, at_goal)) {
      const double L = (toolAt(task.goal) - toolAt(task.start)).norm();
      const double u = sigma * L * g.dims + s0 * g.dims;
      g.addEdge({EceGraph::kStart, EceGraph::kGoal, EdgePolicy::Connect, -1, L, u, cost(L, u), {}});
    }
  }
};

}  // namespace detail

}  // namespace ece::sequencing

#include "ece/sequencing/detail/transfer_edges.hxx"

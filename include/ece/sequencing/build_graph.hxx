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

template <class Ctx>
EceGraph buildEceGraph(const Ctx& ctx, const SequencingTask<typename Ctx::Robot>& task,
                       const SequencingSettings& settings) {
  using R = typename Ctx::Robot;
  using Cfg = typename R::Configuration;
  const R& robot = ctx.robot();
  const auto bodies = robot.bodies();
  const double gap = 0.5 * ctx.settings().margin;  // as a slide's compliance (policy/slide.hpp)
  EceGraph g;
  g.dims = R::kPlanar ? 2 : 3;
  ManifoldSettings ms = settings.manifolds;
  ms.planar = R::kPlanar;
  if (R::kPlanar) ms.planar_height = robot.toolPose(task.start).translation().z();
  g.regions = exposedRegions(ctx.scene(), ms);
  g.concave = concaveEdges(g.regions, ms);
  std::vector<int> sensors;
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b)
    if (bodies[static_cast<std::size_t>(b)].is_sensor) sensors.push_back(b);

  // Start, Goal and the start spread s_0 of the tool (σ_init through the tool Jacobian).
  const auto toolAt = [&](const Cfg& q) { return robot.toolPose(q).translation().eval(); };
  belief::ContactList at_start, at_goal, c;
  ctx.detector().classify(task.start, at_start);
  const auto goal_status = ctx.detector().classify(task.goal, at_goal);
  Node start, goal;
  start.kind = NodeKind::Start;
  goal.kind = NodeKind::Goal;
  start.point = toolAt(task.start);
  goal.point = toolAt(task.goal);
  start.free_dims = goal.free_dims = g.dims;
  start.q = detail::dyn(task.start);
  goal.q = detail::dyn(task.goal);
  if (goal_status == sensing::ContactStatus::Contact) {
    for (const auto& p : at_goal) goal.normal += p.normal;
    goal.normal.normalize();
    goal.free_dims = g.dims - 1;
  }
  g.addNode(start);
  g.addNode(goal);
  const Eigen::Matrix<double, 3, R::kDof> Jt =
      robot.jacobian(task.start, robot.toolLink(), start.point).template topRows<3>();
  const double s0 = (Jt * task.sigma_init.asDiagonal()).norm();
  const double sigma = task.sigma_motion;
  auto cost = [&](double length, double u) { return length + settings.lambda * u; };
  // A planar robot's contact points drawn in its plane (a box sensor's lowest corner is not).
  auto flat = [&](geometry::Vec3 x) {
    if (R::kPlanar) x.z() = ms.planar_height;
    return x;
  };
  auto bodyAt = [&](const Cfg& q, int b) {
    return ctx.bodyPoses(q)[static_cast<std::size_t>(b)].translation().eval();
  };

  // Face nodes: per region and sensor body, the reachable sample nearest the body at the goal.
  std::vector<int> face_node(g.regions.size() * bodies.size(), -1);
  auto faceKey = [&](int r, int b) { return static_cast<std::size_t>(r) * bodies.size() + b; };
  const std::vector<Cfg> seeds = {task.goal, task.start};
  for (int r = 0; r < static_cast<int>(g.regions.size()); ++r) {
    const FaceRegion& fr = g.regions[static_cast<std::size_t>(r)];
    for (int b : sensors) {
      const auto& body = bodies[static_cast<std::size_t>(b)];
      const geometry::Vec3 at_goal_pt = detail::contactFeature(
          body.shape, ctx.bodyPoses(task.goal)[static_cast<std::size_t>(b)], fr.normal);
      // Depth of a point in the region: its distance from the border of the samples' extent
      // in the plane (exact for the rectangular windows and walls of the bundled scenes).
      const geometry::Vec3 t1 = fr.normal.unitOrthogonal(), t2 = fr.normal.cross(t1);
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
      for (const auto& x : fr.samples) {
        const Eigen::Vector2d y(t1.dot(x), t2.dot(x));
        lo = lo.cwiseMin(y);
        hi = hi.cwiseMax(y);
      }
      auto depth = [&](const geometry::Vec3& x) {
        double d = 1e300;
        const Eigen::Vector2d y(t1.dot(x), t2.dot(x));
        for (int k = 0; k < 2; ++k)
          if (hi[k] - lo[k] > 1e-9) d = std::min({d, y[k] - lo[k], hi[k] - y[k]});
        return d + 0.5 * fr.spacing;
      };
      double deepest = 0.0;
      for (const auto& x : fr.samples) deepest = std::max(deepest, depth(x));
      const double need = std::min(settings.border_clearance, deepest);
      std::vector<int> order(fr.samples.size());
      std::iota(order.begin(), order.end(), 0);
      std::erase_if(order, [&](int x) {
        return depth(fr.samples[static_cast<std::size_t>(x)]) < need - 1e-9;
      });
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        return (fr.samples[static_cast<std::size_t>(x)] - at_goal_pt).squaredNorm() <
               (fr.samples[static_cast<std::size_t>(y)] - at_goal_pt).squaredNorm();
      });
      const geometry::Aabb box = geometry::aabb(body.shape, geometry::Pose::Identity());
      const double slack = fr.spacing + 0.5 * (box.max - box.min).norm();
      // A placement is a node when it touches only this region (its contact within the body's
      // size of a sample: the floor left of a block is not the floor right of it) and some
      // standoff gives a free approach with a clear line onto the face.
      auto tryPlace = [&](const std::optional<Cfg>& on) {
        if (!on || !detail::touchesOnly(ctx, *on, g.regions, {{b, r}}, c)) return false;
        geometry::Vec3 touch = geometry::Vec3::Zero();
        for (const auto& x : c)
          if (x.body == b) touch = x.point;
        const bool inside = std::any_of(fr.samples.begin(), fr.samples.end(), [&](const auto& x) {
          return (flat(x) - flat(touch)).norm() <= slack;
        });
        if (!inside || depth(touch) < need - 1e-9) return false;
        const geometry::Vec3 local = ctx.linkPose(*on, body.link).inverse() * bodyAt(*on, b);
        std::optional<Cfg> qa;
        bool from_start = false;
        belief::ContactList none;
        for (double h : settings.standoffs) {
          Cfg qh = *on;
          if (!movePoint(ctx, qh, body.link, local, bodyAt(*on, b) + h * fr.normal) ||
              ctx.detector().classify(qh, c) != sensing::ContactStatus::Free ||
              !detail::lineClear(ctx, qh, *on, none, none))
            continue;
          const bool clear = detail::lineClear(ctx, task.start, qh, at_start, none);
          if (!qa || clear) qa = qh;
          if (clear) {
            from_start = true;
            break;
          }
        }
        if (!qa) return false;
        Node n;
        n.region[0] = r;
        n.body[0] = b;
        n.point = flat(touch);
        n.normal = fr.normal;
        n.free_dims = g.dims - 1;
        n.q = detail::dyn(*on);
        n.approach = detail::dyn(*qa);
        n.from_start = from_start;
        face_node[faceKey(r, b)] = g.addNode(std::move(n));
        return true;
      };
      // First the goal (then the start) moved along n onto the plane: the node nearest the goal.
      bool placed = false;
      for (const Cfg& seed : seeds)
        if (!placed)
          placed = tryPlace(placeOnPlanes(ctx, seed, {{b, fr.normal, fr.plane_point}}, gap));
      // Then samples at growing ranks 0, 1, 2, 3, 5, 8, ... of their distance from where the
      // body's contact feature is at the goal.
      for (int t = 0, rank = 0, prev = 1;
           t < settings.candidates && !placed && rank < static_cast<int>(order.size()); ++t) {
        const geometry::Vec3& p =
            fr.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(rank)])];
        for (const Cfg& seed : seeds) {
          Cfg q = seed;
          const geometry::Pose Xb = ctx.bodyPoses(q)[static_cast<std::size_t>(b)];
          const geometry::Vec3 sp = detail::contactFeature(body.shape, Xb, fr.normal);
          const geometry::Vec3 local = ctx.linkPose(q, body.link).inverse() * Xb.translation();
          if (!movePoint(ctx, q, body.link, local, Xb.translation() + (p - sp) + gap * fr.normal))
            continue;
          if ((placed = tryPlace(placeOnPlanes(ctx, q, {{b, fr.normal, fr.plane_point}}, gap))))
            break;
        }
        const int next = rank + prev;
        prev = rank == 0 ? 1 : rank;
        rank = next;
      }
    }
  }

  // Edge nodes: per concave edge and pair of sensor bodies on one link, touching both planes,
  // seeded from a face node on either side; each face node slides into it (guarded slide).
  std::map<std::tuple<int, int, int>, int> edge_node;
  for (int ci = 0; ci < static_cast<int>(g.concave.size()); ++ci) {
    const ConcaveEdge& ce = g.concave[static_cast<std::size_t>(ci)];
    const FaceRegion &ra = g.regions[static_cast<std::size_t>(ce.a)],
                     &rb = g.regions[static_cast<std::size_t>(ce.b)];
    for (int side = 0; side < 2; ++side)
      for (int bs : sensors) {
        const int fi = face_node[faceKey(side == 0 ? ce.a : ce.b, bs)];
        if (fi < 0) continue;
        const Cfg qf = g.nodes[static_cast<std::size_t>(fi)].q;
        for (int bo : sensors) {
          const int ba = side == 0 ? bs : bo, bb = side == 0 ? bo : bs;  // on ra, on rb
          const auto key = std::make_tuple(ci, ba, bb);
          int ei = -1;
          if (auto it = edge_node.find(key); it != edge_node.end()) {
            ei = it->second;
          } else {
            const auto q = placeOnPlanes(
                ctx, qf, {{ba, ra.normal, ra.plane_point}, {bb, rb.normal, rb.plane_point}}, gap);
            if (!q || !detail::touchesOnly(ctx, *q, g.regions, {{ba, ce.a}, {bb, ce.b}}, c))
              continue;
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
            n.q = detail::dyn(*q);
            ei = g.addNode(std::move(n));
            edge_node.emplace(key, ei);
          }
          const Node& e = g.nodes[static_cast<std::size_t>(ei)];
          const double L = (bodyAt(e.q, bs) - bodyAt(qf, bs)).norm();
          const double u = sigma * L * e.free_dims;
          g.addEdge({fi, ei, EdgePolicy::GuardedSlide, side == 0 ? ce.a : ce.b, L, u, cost(L, u)});
        }
      }
  }

  // Start → face (connect to the approach, guarded move) and every node → Goal (connect).
  belief::ContactList none;
  for (int v = 2; v < static_cast<int>(g.nodes.size()); ++v) {
    const Node& n = g.nodes[static_cast<std::size_t>(v)];
    const Cfg qv = n.q;
    if (n.kind == NodeKind::Face && n.from_start) {
      const Cfg qa = n.approach;
      const int b = n.body[0];
      const double L =
          (bodyAt(qa, b) - bodyAt(task.start, b)).norm() + (bodyAt(qa, b) - bodyAt(qv, b)).norm();
      const double u = sigma * L * n.free_dims;
      g.addEdge({EceGraph::kStart, v, EdgePolicy::GuardedMove, -1, L, u, cost(L, u)});
    }
    belief::ContactList at_v;
    ctx.detector().classify(qv, at_v);
    // A face the goal touches too: slide on it to the goal (the normal stays collapsed).
    if (n.kind == NodeKind::Face &&
        belief::hasPair(at_goal, n.body[0],
                        g.regions[static_cast<std::size_t>(n.region[0])].obstacle)) {
      const double L = (toolAt(task.goal) - toolAt(qv)).norm();
      const double u = sigma * L * n.free_dims + s0 * n.free_dims;
      g.addEdge({v, EceGraph::kGoal, EdgePolicy::Slide, n.region[0], L, u, cost(L, u)});
    }
    if (detail::lineClear(ctx, qv, task.goal, at_v, at_goal)) {
      const double L = (toolAt(task.goal) - toolAt(qv)).norm();
      const double u = sigma * L * g.dims + s0 * n.free_dims;
      g.addEdge({v, EceGraph::kGoal, EdgePolicy::Connect, -1, L, u, cost(L, u)});
    }
  }
  if (detail::lineClear(ctx, task.start, task.goal, at_start, at_goal)) {
    const double L = (toolAt(task.goal) - toolAt(task.start)).norm();
    const double u = sigma * L * g.dims + s0 * g.dims;
    g.addEdge({EceGraph::kStart, EceGraph::kGoal, EdgePolicy::Connect, -1, L, u, cost(L, u)});
  }
  return g;
}

}  // namespace ece::sequencing

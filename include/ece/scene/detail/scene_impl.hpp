// ece/scene/detail/scene_impl.hpp — Scene construction, broad phase and scene queries.
// Included at the end of ece/scene/scene.hpp; not meant to be included on its own.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "ece/scene/scene.hpp"

namespace ece::scene {

namespace detail {

inline bool isBounded(const geometry::Aabb& b) {
  return b.min.allFinite() && b.max.allFinite() && (b.min.array() <= b.max.array()).all();
}

/// Distance from p to an axis-aligned box (0 inside): the broad-phase lower bound.
inline double boxDistance(const geometry::Aabb& b, const geometry::Vec3& p) {
  const geometry::Vec3 d = (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0);
  return d.norm();
}

/// Exact signed distance from a point to a placed shape (negative inside). A dedicated
/// point query keeps clearance() independent of the pairwise kernels.
ECE_INLINE double pointSignedDistance(const geometry::Shape& shape, const geometry::Pose& X,
                                      const geometry::Vec3& p) {
  const geometry::Vec3 l = X.inverse() * p;
  return std::visit(
      [&](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, geometry::Sphere>) {
          return l.norm() - s.radius;
        } else if constexpr (std::is_same_v<S, geometry::Box>) {
          const geometry::Vec3 q = l.cwiseAbs() - s.half_extents;
          const double outside = q.cwiseMax(0.0).norm();
          const double inside = std::min(q.maxCoeff(), 0.0);
          return outside + inside;
        } else if constexpr (std::is_same_v<S, geometry::Capsule>) {
          const double z = std::clamp(l.z(), -s.half_length, s.half_length);
          return (l - geometry::Vec3(0, 0, z)).norm() - s.radius;
        } else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
          // As for a box: the distance to the rectangle (rho, z) <= (r, h) in the meridian plane.
          const double qr = std::hypot(l.x(), l.y()) - s.radius,
                       qz = std::abs(l.z()) - s.half_length;
          return std::hypot(std::max(qr, 0.0), std::max(qz, 0.0)) + std::min(std::max(qr, qz), 0.0);
        } else {
          return s.normal.dot(l) - s.offset;
        }
      },
      shape);
}

}  // namespace detail

ECE_INLINE Scene::Scene(std::string name, std::vector<Obstacle> obstacles,
                        std::vector<Surface> surfaces)
    : name_(std::move(name)), obstacles_(std::move(obstacles)), surfaces_(std::move(surfaces)) {
  const int n = static_cast<int>(obstacles_.size());
  boxes_.reserve(n);
  std::vector<int> bounded;
  for (int i = 0; i < n; ++i) {
    boxes_.push_back(geometry::aabb(obstacles_[i].shape, obstacles_[i].pose));
    if (detail::isBounded(boxes_.back())) {
      bounded.push_back(i);
      bounds_.extend(boxes_.back());
    } else {
      unbounded_.push_back(i);
    }
  }
  indexSurfaces();
  if (bounded.empty()) return;

  // Static BVH, built top-down: split at the median centroid along the widest centroid axis,
  // leaves of at most two obstacles.
  order_ = std::move(bounded);
  nodes_.reserve(2 * order_.size());
  auto build = [&](auto&& self, int first, int count) -> int {
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({});
    geometry::Aabb box, centroids;
    for (int k = first; k < first + count; ++k) {
      box.extend(boxes_[order_[k]]);
      centroids.extend(boxes_[order_[k]].center());
    }
    nodes_[id].box = box;
    if (count <= 2) {
      nodes_[id].first = first;
      nodes_[id].count = count;
      return id;
    }
    int axis = 0;
    (centroids.max - centroids.min).maxCoeff(&axis);
    const int half = count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + first + half,
                     order_.begin() + first + count, [&](int a, int b) {
                       const double ca = boxes_[a].center()[axis], cb = boxes_[b].center()[axis];
                       return ca < cb || (ca == cb && a < b);
                     });
    const int left = self(self, first, half);
    const int right = self(self, first + half, count - half);
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
  };
  build(build, 0, static_cast<int>(order_.size()));
}

ECE_INLINE Scene::Scene(Scene&& base, std::vector<Surface> surfaces) : Scene(std::move(base)) {
  surfaces_ = std::move(surfaces);
  indexSurfaces();
}

ECE_INLINE void Scene::indexSurfaces() {
  const int n = static_cast<int>(obstacles_.size());
  surfaces_of_.assign(n, {});
  for (int s = 0; s < static_cast<int>(surfaces_.size()); ++s) {
    const int o = surfaces_[s].obstacle;
    if (o < 0 || o >= n)
      throw std::invalid_argument("Scene '" + name_ + "': surface '" + surfaces_[s].name +
                                  "' names obstacle index " + std::to_string(o) + " of " +
                                  std::to_string(n));
    surfaces_of_[o].push_back(s);
  }
}

ECE_INLINE void Scene::candidates(const geometry::Aabb& box, double margin,
                                  std::vector<int>& out) const {
  out.clear();
  for (int i : unbounded_)
    if (boxes_[i].overlaps(box, margin)) out.push_back(i);
  if (nodes_.empty()) return;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.overlaps(box, margin)) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k)
        if (boxes_[order_[k]].overlaps(box, margin)) out.push_back(order_[k]);
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  std::sort(out.begin(), out.end());
}

// Depth-first with the box distance as a lower bound, nearer child first. A node is skipped
// only when its bound exceeds the best distance by more than rounding (1e-9 m), so the result
// is the exact minimum a scan of every obstacle would give, not one an ulp above it.
ECE_INLINE double Scene::clearance(const geometry::Vec3& p, int skip) const {
  constexpr double kRounding = 1e-9;
  double best = std::numeric_limits<double>::infinity();
  for (int i : unbounded_)
    if (i != skip)
      best =
          std::min(best, detail::pointSignedDistance(obstacles_[i].shape, obstacles_[i].pose, p));
  if (nodes_.empty()) return best;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (detail::boxDistance(node.box, p) - kRounding > best) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        if (order_[k] == skip) continue;
        const Obstacle& o = obstacles_[order_[k]];
        best = std::min(best, detail::pointSignedDistance(o.shape, o.pose, p));
      }
    } else {
      const double dl = detail::boxDistance(nodes_[node.left].box, p);
      const double dr = detail::boxDistance(nodes_[node.right].box, p);
      if (dl < dr) {
        stack[top++] = node.right;
        stack[top++] = node.left;
      } else {
        stack[top++] = node.left;
        stack[top++] = node.right;
      }
    }
  }
  return best;
}

// A point with a negative signed distance lies in the obstacle's box up to the box's rounding
// (~1e-15 of the coordinates); 1e-6 of slack is far more than that, so the obstacles left out
// are exactly those whose signed distance cannot be negative, and the answer is clearance's.
ECE_INLINE bool Scene::insideOther(const geometry::Vec3& p, int skip) const {
  constexpr double kSlack = 1e-6;
  for (int i : unbounded_)
    if (i != skip && detail::pointSignedDistance(obstacles_[i].shape, obstacles_[i].pose, p) < 0)
      return true;
  if (nodes_.empty()) return false;
  const geometry::Aabb point{p, p};
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.overlaps(point, kSlack)) continue;
    if (node.left >= 0) {
      stack[top++] = node.left;
      stack[top++] = node.right;
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k) {
      const int i = order_[k];
      if (i != skip && boxes_[i].overlaps(point, kSlack) &&
          detail::pointSignedDistance(obstacles_[i].shape, obstacles_[i].pose, p) < 0)
        return true;
    }
  }
  return false;
}

// Node boxes only prune (a missed candidate makes the test say false, which is allowed); the
// box test itself is in the box's frame against the box shrunk by 1e-7, far beyond the
// ~1e-13 rounding of the transform at scene coordinates, so its stretch is really inside.
ECE_INLINE bool Scene::rayCrossesBox(const geometry::Vec3& p, const geometry::Vec3& dir,
                                     double chord, double t_max, int skip) const {
  constexpr double kShrink = 1e-7;
  if (nodes_.empty() || !(t_max >= chord)) return false;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    double t0 = 0.0, t1 = t_max;
    if (!detail::clipRay(p.data(), dir.data(), node.box.min.data(), node.box.max.data(), t0, t1))
      continue;
    if (node.left >= 0) {
      stack[top++] = node.left;
      stack[top++] = node.right;
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k) {
      const int i = order_[k];
      const auto* box = std::get_if<geometry::Box>(&obstacles_[i].shape);
      if (i == skip || !box) continue;
      const geometry::Vec3 h = box->half_extents.array() - kShrink;
      if ((h.array() <= 0).any()) continue;
      const geometry::Pose& X = obstacles_[i].pose;
      const geometry::Vec3 l = X.linear().transpose() * (p - X.translation());
      const geometry::Vec3 ld = X.linear().transpose() * dir;
      const geometry::Vec3 lo = -h;
      double a = 0.0, b = t_max;
      if (detail::clipRay(l.data(), ld.data(), lo.data(), h.data(), a, b) && b - a >= chord)
        return true;
    }
  }
  return false;
}

// Missing every box grown by r + 1e-9 puts the segment at least r from it: a point outside a
// grown slab is farther than r from the box, and 1e-9 covers the clipping's rounding.
ECE_INLINE bool Scene::segmentClear(const geometry::Vec3& p, const geometry::Vec3& dir,
                                    double t_max, double r, int skip) const {
  const double grow = r + 1e-9;
  const geometry::Vec3 q = p + t_max * dir;
  for (int i : unbounded_) {
    if (i == skip) continue;
    const Obstacle& o = obstacles_[i];
    if (!std::holds_alternative<geometry::HalfSpace>(o.shape) ||
        !(detail::pointSignedDistance(o.shape, o.pose, p) >= grow) ||
        !(detail::pointSignedDistance(o.shape, o.pose, q) >= grow))
      return false;
  }
  if (nodes_.empty()) return true;
  auto crosses = [&](const geometry::Aabb& b) {
    const geometry::Vec3 lo = b.min.array() - grow, hi = b.max.array() + grow;
    double t0 = 0.0, t1 = t_max;
    return detail::clipRay(p.data(), dir.data(), lo.data(), hi.data(), t0, t1);
  };
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!crosses(node.box)) continue;
    if (node.left >= 0) {
      stack[top++] = node.left;
      stack[top++] = node.right;
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k) {
      const int i = order_[k];
      if (i == skip || !crosses(boxes_[i])) continue;
      const auto* box = std::get_if<geometry::Box>(&obstacles_[i].shape);
      if (!box) return false;  // near its box: no exact test for this shape here
      const geometry::Pose& X = obstacles_[i].pose;
      const geometry::Vec3 l = X.linear().transpose() * (p - X.translation());
      const geometry::Vec3 ld = X.linear().transpose() * dir;
      const geometry::Vec3 hi = box->half_extents.array() + grow, lo = -hi;
      double t0 = 0.0, t1 = t_max;
      if (detail::clipRay(l.data(), ld.data(), lo.data(), hi.data(), t0, t1)) return false;
    }
  }
  return true;
}

ECE_INLINE int Scene::surfaceOf(int obstacle, const geometry::Contact& c) const {
  if (obstacle < 0 || obstacle >= static_cast<int>(surfaces_of_.size())) return -1;
  // The contact point sits midway between the deepest points, so up to half the depth off
  // the plane; normals at edges blend two faces, hence the 45° cone.
  constexpr double kMinAlignment = 0.7071;
  const double plane_tol = 1e-3 + c.penetration_depth;
  int best = -1;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int s : surfaces_of_[obstacle]) {
    const Surface& f = surfaces_[s];
    const double align = f.normal.dot(c.normal);
    const double off = std::abs(f.normal.dot(c.point - f.point));
    if (align < kMinAlignment || off > plane_tol) continue;
    const double score = align - off;
    if (score > best_score) {
      best_score = score;
      best = s;
    }
  }
  return best;
}

ECE_INLINE bool collideBodies(const Scene& scene, std::span<const robot::Body> bodies,
                              std::span<const geometry::Pose> poses, const ContactQuery& query,
                              std::vector<BodyContact>& out) {
  if (poses.size() != bodies.size())
    throw std::invalid_argument("collideBodies: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(bodies.size()) + " bodies");
  thread_local std::vector<int> cand;
  const geometry::CollisionRequest req{query.enable_contact, query.security_margin};
  const auto obstacles = scene.obstacles();
  bool found = false;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    scene.candidates(geometry::aabb(bodies[b].shape, poses[b]), query.security_margin, cand);
    for (int o : cand) {
      geometry::CollisionResult res;
      if (geometry::collide(bodies[b].shape, poses[b], obstacles[o].shape, obstacles[o].pose, req,
                            res)) {
        out.push_back({static_cast<int>(b), o, res.contact});
        found = true;
        if (query.stop_at_first) return true;
      }
    }
  }
  return found;
}

ECE_INLINE bool selfCollides(std::span<const robot::Body> bodies,
                             std::span<const geometry::Pose> poses,
                             const robot::SelfCollisionPairs& pairs) {
  const int n = static_cast<int>(bodies.size());
  if (static_cast<int>(poses.size()) != n)
    throw std::invalid_argument("selfCollides: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(n) + " bodies");
  for (const auto& [a, b] : pairs) {
    if (a < 0 || b < 0 || a >= n || b >= n)
      throw std::invalid_argument("selfCollides: pair (" + std::to_string(a) + ", " +
                                  std::to_string(b) + ") out of range");
    if (!geometry::aabb(bodies[a].shape, poses[a])
             .overlaps(geometry::aabb(bodies[b].shape, poses[b])))
      continue;
    geometry::CollisionResult res;
    if (geometry::collide(bodies[a].shape, poses[a], bodies[b].shape, poses[b], {}, res))
      return true;
  }
  return false;
}

}  // namespace ece::scene

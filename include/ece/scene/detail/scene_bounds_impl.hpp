// ece/scene/detail/scene_bounds_impl.hpp — Scene::boxClearance, the broad phase as a distance
// bound. Included at the end of ece/scene/scene.hpp; not meant to be included on its own.
#pragma once

#include <algorithm>
#include <limits>

#include "ece/scene/scene.hpp"

namespace ece::scene {

// The gap between two boxes never exceeds the distance between what they hold, so the minimum
// over the obstacle boxes is a lower bound; the hierarchy is pruned by the same bound. A
// half-space's box is unbounded unless its normal is axis-aligned, so it is measured exactly:
// the box corner deepest along the normal.
ECE_INLINE double Scene::boxClearance(const geometry::Aabb& box) const {
  double best = std::numeric_limits<double>::infinity();
  for (int i : unbounded_) {
    const Obstacle& o = obstacles_[i];
    if (const auto* h = std::get_if<geometry::HalfSpace>(&o.shape)) {
      const geometry::Vec3 n = o.pose.linear() * h->normal;
      const double d = h->offset + n.dot(o.pose.translation());
      const geometry::Vec3 c = box.center(), e = 0.5 * (box.max - box.min);
      best = std::min(best, std::max(0.0, n.dot(c) - n.cwiseAbs().dot(e) - d));
    } else {
      best = std::min(best, boxes_[i].gap(box));
    }
  }
  if (nodes_.empty() || best <= 0.0) return std::max(best, 0.0);
  // Squared gaps from here on: one square root at the end, none per node. A small scene is
  // scanned straight through: its handful of boxes costs less than walking the hierarchy.
  double best2 = best * best;
  if (order_.size() <= 32) {
    for (int i : order_) best2 = std::min(best2, boxes_[i].squaredGap(box));
    return std::sqrt(best2);
  }
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.box.squaredGap(box) >= best2) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k)
        best2 = std::min(best2, boxes_[order_[k]].squaredGap(box));
      if (best2 <= 0.0) return 0.0;
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return std::sqrt(best2);
}

}  // namespace ece::scene

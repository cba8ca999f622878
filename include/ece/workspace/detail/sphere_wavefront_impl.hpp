// ece/workspace/detail/sphere_wavefront_impl.hpp — the best-first sphere wavefront.
// Included at the end of ece/workspace/sphere_wavefront.hpp; not meant to be included alone.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>

#include "ece/workspace/detail/sphere_index.hpp"
#include "ece/workspace/sphere_wavefront.hpp"

namespace ece::workspace {

namespace detail {

inline bool boundedBox(const geometry::Aabb& b) {
  return b.min.allFinite() && b.max.allFinite() && (b.min.array() <= b.max.array()).all();
}

inline void requireWavefront(bool ok, const std::string& field, double value,
                             const std::string& why) {
  if (!ok)
    throw std::invalid_argument("computeWavefront: " + field + " = " + std::to_string(value) + " " +
                                why);
}

struct QueuedSphere {
  double priority;
  std::int64_t order;  // FIFO among equal priorities keeps the search deterministic
  Vec3 center;
  double radius;
  int parent;
  double source_distance;
  bool operator>(const QueuedSphere& o) const {
    return priority > o.priority || (priority == o.priority && order > o.order);
  }
};

}  // namespace detail

ECE_INLINE double sphereRadius(const scene::Scene& scene, const Vec3& p, const geometry::Aabb& box,
                               double clearance_offset, bool planar) {
  double r = scene.clearance(p) - clearance_offset;
  for (int i = 0; i < (planar ? 2 : 3); ++i)
    r = std::min({r, p[i] - box.min[i], box.max[i] - p[i]});
  return r;
}

namespace detail {

// Rejects parameters the search cannot honour, naming the field and its value.
inline void validateWavefront(const Vec3& start, const Vec3& goal, const WavefrontParams& params) {
  if (!start.allFinite()) throw std::invalid_argument("computeWavefront: start is not finite");
  if (!goal.allFinite()) throw std::invalid_argument("computeWavefront: goal is not finite");
  requireWavefront(std::isfinite(params.samples) && params.samples > 0, "samples", params.samples,
                   "must be finite and > 0");
  requireWavefront(std::isfinite(params.min_radius) && params.min_radius >= 0, "min_radius",
                   params.min_radius, "must be finite and >= 0");
  requireWavefront(std::isfinite(params.clearance_offset), "clearance_offset",
                   params.clearance_offset, "must be finite");
  requireWavefront(params.range > 0, "range", params.range, "must be > 0");
  requireWavefront(std::isfinite(params.epsilon_ec) && params.epsilon_ec >= 0, "epsilon_ec",
                   params.epsilon_ec, "must be finite and >= 0");
  requireWavefront(std::isfinite(params.goal_tolerance) && params.goal_tolerance >= 0,
                   "goal_tolerance", params.goal_tolerance, "must be finite and >= 0");
  requireWavefront(params.max_spheres >= 1, "max_spheres", static_cast<double>(params.max_spheres),
                   "must be >= 1");
  requireWavefront(params.max_iterations >= 1, "max_iterations",
                   static_cast<double>(params.max_iterations), "must be >= 1");
}

// The region the spheres must stay in: the caller's box, else the scene's obstacle bounds.
inline geometry::Aabb wavefrontBox(const scene::Scene& scene, const WavefrontParams& params) {
  if (params.box) {
    if (!boundedBox(*params.box))
      throw std::invalid_argument("computeWavefront: box is empty or not finite");
    return *params.box;
  }
  if (!boundedBox(scene.bounds()))
    throw std::invalid_argument("computeWavefront: scene '" + scene.name() +
                                "' has no bounded obstacles; set WavefrontParams::box");
  return scene.bounds();
}

// Search order of a candidate sphere: which free space the wavefront (paper §6.2) explores first.
inline double wavefrontPriority(WavefrontPriority kind, const Vec3& goal, const Vec3& c, double r,
                                double source) {
  switch (kind) {
    case WavefrontPriority::GreedyDistance:
      return (goal - c).norm() - r;
    case WavefrontPriority::SourceDistance:
      return (goal - c).norm() - r + source;
    case WavefrontPriority::LargestSpace:
      break;
  }
  return 1.0 / r;
}

// A uniformly distributed unit direction: on the circle when planar, on the sphere otherwise.
// The draws are in a fixed order so that a seed gives the same wavefront.
inline Vec3 sampleDirection(bool planar, std::mt19937_64& rng,
                            std::normal_distribution<double>& gauss,
                            std::uniform_real_distribution<double>& angle) {
  if (planar) {
    const double a = angle(rng);
    return Vec3(std::cos(a), std::sin(a), 0.0);
  }
  Vec3 dir;
  do {
    dir = Vec3(gauss(rng), gauss(rng), gauss(rng));
  } while (dir.squaredNorm() < 1e-24);
  return dir.normalized();
}

// S by parent links, start → goal, then each sphere's ECs (the surfaces within reach).
inline void extractSequence(const scene::Scene& scene, const WavefrontParams& params, int last,
                            WavefrontResult& res) {
  std::vector<int> chain;
  for (int i = last; i >= 0; i = res.tree[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  for (int i : chain) res.sequence.push_back({res.tree[i].center, res.tree[i].radius, i, {}});
  const Vec3& goal = res.goal;
  if (params.append_goal_sphere && (goal - res.sequence.back().center).norm() > 0)
    res.sequence.push_back(
        {goal,
         std::max(0.0, sphereRadius(scene, goal, res.box, params.clearance_offset, params.planar)),
         -1,
         {}});
  const double max_normal_z = params.planar ? 0.5 : 1.0;
  // The offset shrank the sphere, not the distance to the walls the robot touches.
  const double eps = params.epsilon_ec + std::max(0.0, params.clearance_offset);
  for (TaskSphere& s : res.sequence)
    s.surfaces = neighbouringSurfaces(scene, s.center, s.radius, eps, max_normal_z);
}

}  // namespace detail

ECE_INLINE WavefrontResult computeWavefront(const scene::Scene& scene, const Vec3& start,
                                            const Vec3& goal_in, const WavefrontParams& params) {
  detail::validateWavefront(start, goal_in, params);
  WavefrontResult res;
  res.planar = params.planar;
  res.start = start;
  res.goal = goal_in;
  if (params.planar) res.goal.z() = start.z();
  const Vec3& goal = res.goal;
  res.box = detail::wavefrontBox(scene, params);
  const geometry::Aabb& box = res.box;
  const int dims = params.planar ? 2 : 3;
  auto radiusAt = [&](const Vec3& p) {
    return sphereRadius(scene, p, box, params.clearance_offset, params.planar);
  };
  auto priority = [&](const Vec3& c, double r, double source) {
    return detail::wavefrontPriority(params.priority, goal, c, r, source);
  };

  const double diag = (box.max - box.min).head(dims).norm();
  detail::SphereIndex index(params.min_radius > 0 ? params.min_radius
                                                  : std::max(diag * 1e-4, 1e-9));
  std::mt19937_64 rng(params.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::priority_queue<detail::QueuedSphere, std::vector<detail::QueuedSphere>, std::greater<>>
      queue;
  std::int64_t order = 0;

  // The start sphere seeds the wavefront whatever its size; only children obey min_radius.
  const double r0 = radiusAt(start);
  if (!(r0 > 0)) return res;  // the start point itself is not free: no path
  queue.push({priority(start, r0, 0.0), order++, start, r0, -1, 0.0});

  while (true) {
    if (params.terminate && params.terminate()) {
      res.status = WavefrontStatus::Terminated;
      return res;
    }
    if (queue.empty()) {
      res.status = WavefrontStatus::NoPath;
      return res;
    }
    if (res.iterations >= params.max_iterations) {
      res.status = WavefrontStatus::LimitReached;
      return res;
    }
    const detail::QueuedSphere q = queue.top();
    queue.pop();
    ++res.iterations;
    // Lazy form of "drop queued spheres whose centres a new sphere contains".
    if (q.parent >= 0 && index.containsStrictly(q.center, q.parent)) continue;
    if (static_cast<std::int64_t>(res.tree.size()) >= params.max_spheres) {
      res.status = WavefrontStatus::LimitReached;
      return res;
    }
    const int id = static_cast<int>(res.tree.size());
    res.tree.push_back({q.center, q.radius, q.parent, q.source_distance});
    index.insert(id, q.center, q.radius);
    if ((goal - q.center).norm() <= q.radius + params.goal_tolerance) {
      detail::extractSequence(scene, params, id, res);
      res.status = WavefrontStatus::Solved;
      return res;
    }
    const int n = static_cast<int>(std::ceil(params.samples * q.radius));
    for (int k = 0; k < n; ++k) {
      const Vec3 dir = detail::sampleDirection(params.planar, rng, gauss, angle);
      ++res.children;
      const Vec3 c = q.center + q.radius * dir;
      if ((c - start).norm() > params.range) continue;
      if (index.containsStrictly(c, id)) continue;
      const double r = radiusAt(c);  // negative outside the box or inside an obstacle
      if (!(r >= params.min_radius) || !(r > 0)) continue;
      const double source = q.source_distance + q.radius;
      queue.push({priority(c, r, source), order++, c, r, id, source});
    }
  }
}

}  // namespace ece::workspace

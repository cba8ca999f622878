// ece/workspace/sphere_wavefront.hpp — the workspace decomposition of CET/CEET (paper §6.2,
// Algorithm 3 line 2, WAVEFRONT): a best-first wavefront of free spheres from the start tool
// position to the goal tool position (Brock & Kavraki 2001, as in Rickert's EET).
//
// Usage:
//   using namespace ece::workspace;
//   WavefrontParams wp;
//   wp.samples = 100;  wp.min_radius = 0.05;  wp.planar = true;  // 2-DOF gripper: discs in xy
//   WavefrontResult w = computeWavefront(scene, start_tcp, goal_tcp, wp);
//   if (w.status != WavefrontStatus::Solved) fail(toString(w.status));       // "no path", ...
//   for (const TaskSphere& s : w.sequence) use(s.center, s.radius, s.surfaces);  // S and EC_s
//   int i = sphereContaining(w.sequence, tcp);  // latest sphere of S holding tcp, or -1
//
// A sphere's radius is the clearance of its centre, less `clearance_offset` (a tool bigger than
// a point cannot pass where a point can), clipped to the workspace box. Children are sampled on
// the parent's surface, so consecutive spheres of S always overlap. Every draw comes from one
// std::mt19937_64 seeded with `seed`: the same inputs give the same spheres.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/geometry/shapes.hpp"
#include "ece/scene/scene.hpp"
#include "ece/workspace/sphere_surfaces.hpp"

namespace ece::workspace {

/// Order of the best-first queue (lowest value first).
enum class WavefrontPriority {
  GreedyDistance,  ///< ‖goal − c‖ − r (RL "distance")
  SourceDistance,  ///< ‖goal − c‖ − r + accumulated radii from the start (A*-like)
  LargestSpace,    ///< 1 / r: the largest sphere first (RL's default "space")
};

enum class WavefrontStatus {
  Solved,        ///< the goal lies in a sphere (± goal_tolerance); `sequence` runs start → goal
  NoPath,        ///< the queue ran dry: the goal is unreachable at this resolution
  LimitReached,  ///< max_spheres or max_iterations hit first
  Terminated,    ///< the termination callback asked to stop
};

inline std::string_view toString(WavefrontStatus s) {
  switch (s) {
    case WavefrontStatus::Solved:
      return "solved";
    case WavefrontStatus::NoPath:
      return "no path";
    case WavefrontStatus::LimitReached:
      return "limit reached";
    case WavefrontStatus::Terminated:
      return "terminated";
  }
  return "unknown";
}

struct WavefrontParams {
  WavefrontPriority priority = WavefrontPriority::GreedyDistance;
  double samples = 100.0;         ///< children per unit of parent radius: ceil(samples · r)
  double min_radius = 0.02;       ///< children smaller than this are dropped
  double clearance_offset = 0.0;  ///< subtracted from every clearance (robot-size margin)
  double range = std::numeric_limits<double>::infinity();  ///< children within this of start
  /// Workspace box; default: the scene bounds (an open scene such as the WAM wall needs one).
  std::optional<geometry::Aabb> box;
  /// Planar problems: children on the circle in the plane z = start.z, the box clipped in x
  /// and y only, the goal projected into the plane, faces with a z-normal ignored.
  bool planar = false;
  /// ε_EC: a surface neighbours a sphere when its face is within r + clearance_offset + ε_EC.
  double epsilon_ec = 0.05;
  /// Stop when the goal is within r + goal_tolerance of a sphere: a goal in contact (the WAM's
  /// recess floor) has no free sphere around it. 0 is RL's "goal inside the sphere".
  double goal_tolerance = 0.0;
  bool append_goal_sphere = true;         ///< end S with a sphere centred at the goal (as RL does)
  std::int64_t max_spheres = 20'000;      ///< spheres kept in the tree
  std::int64_t max_iterations = 200'000;  ///< queue pops
  std::uint64_t seed = 1;
  std::function<bool()> terminate;  ///< polled every iteration; true stops the search
};

/// One sphere of the explored tree.
struct WorkspaceSphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
  int parent = -1;               ///< index into WavefrontResult::tree, -1 for the start
  double source_distance = 0.0;  ///< sum of the ancestors' radii (SourceDistance priority)
};

/// A sphere of the task-relevant sequence S with its ECs (the walls of its funnels).
struct TaskSphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
  int node = -1;  ///< index into WavefrontResult::tree (-1 for an appended goal sphere)
  std::vector<NeighbourSurface> surfaces;
  bool contains(const Vec3& p) const { return (p - center).norm() <= radius; }
};

using SphereSequence = std::vector<TaskSphere>;

struct WavefrontResult {
  WavefrontStatus status = WavefrontStatus::NoPath;
  std::vector<WorkspaceSphere> tree;  ///< every sphere kept, in the order they were expanded
  SphereSequence sequence;            ///< S, start → goal (empty unless Solved)
  geometry::Aabb box;                 ///< the workspace box used
  Vec3 start = Vec3::Zero(), goal = Vec3::Zero();  ///< goal after planar projection
  bool planar = false;
  std::int64_t iterations = 0;  ///< queue pops
  std::int64_t children = 0;    ///< children sampled (before filtering)
};

/// Algorithm 3 line 2: sphere wavefront from start to goal, the sequence S and its ECs.
/// Throws std::invalid_argument on non-finite points or bad parameters (naming the field).
ECE_INLINE WavefrontResult computeWavefront(const scene::Scene& scene, const Vec3& start,
                                            const Vec3& goal, const WavefrontParams& params);

/// Radius of a sphere at p: clearance − offset, clipped to the box (x, y only when planar).
ECE_INLINE double sphereRadius(const scene::Scene& scene, const Vec3& p, const geometry::Aabb& box,
                               double clearance_offset, bool planar);

/// Index of the latest sphere of S containing p, or -1.
inline int sphereContaining(std::span<const TaskSphere> S, const Vec3& p) {
  for (int i = static_cast<int>(S.size()) - 1; i >= 0; --i)
    if (S[i].contains(p)) return i;
  return -1;
}

/// True when p lies in some sphere of S (CET's sampling restriction, paper §6.2).
inline bool inSequence(std::span<const TaskSphere> S, const Vec3& p) {
  return sphereContaining(S, p) >= 0;
}

}  // namespace ece::workspace

#ifndef ECE_COMPILED_LIBRARY
#include "ece/workspace/detail/sphere_wavefront_impl.hpp"
#endif

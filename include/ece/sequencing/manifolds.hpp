// ece/sequencing/manifolds.hpp — where a point sensor can touch the environment: the exposed
// regions of the scene's surfaces and the concave edges where two of them meet (paper §3.1).
//
// Usage:
//   ece::sequencing::ManifoldSettings s{.planar = true, .planar_height = 0.5};
//   std::vector<ece::sequencing::FaceRegion> r = ece::sequencing::exposedRegions(scene, s);
//   std::vector<ece::sequencing::ConcaveEdge> e = ece::sequencing::concaveEdges(r, s);
//
// A surface (scene/surfaces.hpp) is a whole box face; the part a sensor can touch is the part not
// covered by other obstacles, and that part may fall apart (a wall behind two blocks). Each face
// is sampled on a grid (a line at the robot's height in a planar scene), pushed 1e-4 outward; the
// samples outside every other obstacle, joined 4-neighbour-wise, are its regions: one contact
// manifold each. Two regions meet in a concave edge (a floor and the block standing on it) when
// their planes cross and each has samples within a grid step of the other's plane, in front of
// it, that lie within a grid step of each other. At a convex edge (two faces of one box) the
// border samples lie behind the other face's plane: sliding over it loses contact, so it is no
// contact-preserving transition for a point sensor.
#pragma once

#include <vector>

#include "ece/core/config.hpp"
#include "ece/scene/scene.hpp"

namespace ece::sequencing {

struct ManifoldSettings {
  double spacing = 0.025;      ///< m between samples (coarser on faces longer than the cap)
  int max_samples = 40;        ///< per face axis
  bool planar = false;         ///< sample the in-plane edge only, at planar_height
  double planar_height = 0.0;  ///< z of the robot's plane (the gripper's tool height)
  double parallel_cos = 0.95;  ///< |n_a·n_b| above this: parallel planes never meet
};

/// One contact manifold on one surface: the exposed samples of one connected region.
struct FaceRegion {
  int surface = -1;   ///< index into scene.surfaces()
  int obstacle = -1;  ///< the surface's obstacle
  geometry::Vec3 normal = geometry::Vec3::UnitZ();
  geometry::Vec3 plane_point = geometry::Vec3::Zero();  ///< a point of the plane
  std::vector<geometry::Vec3> samples;                  ///< on the plane (not pushed)
  geometry::Vec3 centroid = geometry::Vec3::Zero();
  double spacing = 0.0;  ///< largest grid step on this face
};

/// Two regions meeting concavely; `point` on both planes, the matched samples' middle.
struct ConcaveEdge {
  int a = -1, b = -1;  ///< region indices, a < b
  geometry::Vec3 point = geometry::Vec3::Zero();
  geometry::Vec3 direction = geometry::Vec3::Zero();  ///< of the line n_a × n_b (unit)
};

/// The exposed regions of every surface of `scene`, in surface order, then region order.
ECE_INLINE std::vector<FaceRegion> exposedRegions(const scene::Scene& scene,
                                                  const ManifoldSettings& s);

/// Every concave edge between two regions (a < b, in order).
ECE_INLINE std::vector<ConcaveEdge> concaveEdges(const std::vector<FaceRegion>& regions,
                                                 const ManifoldSettings& s);

/// The point on both planes of a and b nearest p (the planes must cross).
ECE_INLINE geometry::Vec3 pointOnBothPlanes(const FaceRegion& a, const FaceRegion& b,
                                            const geometry::Vec3& p);

}  // namespace ece::sequencing

#ifndef ECE_COMPILED_LIBRARY
#include "ece/sequencing/detail/manifolds_impl.hpp"
#endif

// ece/scene/scene.hpp — the static environment: named obstacles, named surfaces, a broad phase.
//
// Usage:
//   ece::scene::Scene scene("maze", obstacles, surfaces);   // builds the broad phase once
//   std::vector<ece::scene::BodyContact> contacts;
//   ece::scene::collideBodies(scene, robot.bodies(), bodyPoses, {}, contacts);
//   double r = scene.clearance(p);                            // for the sphere wavefront
//
// A Scene is immutable after construction (Pinocchio's Model); queries are const and
// thread-safe, scratch space is caller-owned.
#pragma once

#include <algorithm>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/geometry/collision.hpp"
#include "ece/robot/robot.hpp"

namespace ece::scene {

struct Obstacle {
  std::string name;
  geometry::Shape shape;
  geometry::Pose pose = geometry::Pose::Identity();
};

/// A planar face of an obstacle usable as an environmental constraint (paper §3: an EC).
struct Surface {
  std::string name;
  int obstacle = -1;                                ///< index into Scene::obstacles()
  geometry::Vec3 normal = geometry::Vec3::UnitZ();  ///< outward unit normal
  geometry::Vec3 point = geometry::Vec3::Zero();    ///< a point on the face (its centre)
  std::vector<geometry::Vec3> polygon;  ///< face corners, counter-clockwise about normal
};

/// One contact between a robot body and an obstacle.
struct BodyContact {
  int body = -1;
  int obstacle = -1;
  geometry::Contact contact;  ///< normal out of the obstacle toward the body
};

struct ContactQuery {
  bool enable_contact = true;  ///< compute normals/depths (else boolean per pair)
  double security_margin = 0.0;
  bool stop_at_first = false;  ///< return after the first contact found
};

class Scene {
 public:
  Scene() = default;
  Scene(std::string name, std::vector<Obstacle> obstacles, std::vector<Surface> surfaces);
  /// `base` with `surfaces` in place of its own, keeping its broad phase (surfaces derived
  /// from the scene's own queries need no second build: scene::withAutoSurfaces).
  Scene(Scene&& base, std::vector<Surface> surfaces);

  const std::string& name() const { return name_; }
  std::span<const Obstacle> obstacles() const { return obstacles_; }
  std::span<const Surface> surfaces() const { return surfaces_; }
  /// Union of the bounded obstacles' boxes.
  const geometry::Aabb& bounds() const { return bounds_; }

  /// Indices of obstacles whose bounding box overlaps `box` grown by `margin` (broad phase).
  void candidates(const geometry::Aabb& box, double margin, std::vector<int>& out) const;

  /// Distance from point p to the nearest obstacle other than `skip` (negative inside one):
  /// the minimum over all obstacles, exactly, in O(log n) for a scene of small obstacles.
  double clearance(const geometry::Vec3& p, int skip = -1) const;

  /// A lower bound on the distance from anything inside `box` to any obstacle (0 when one may
  /// touch it): the obstacles' bounding boxes, and half-spaces exactly. Cheaper than any
  /// pairwise query, it certifies free motion (sensing::ContactDetector::probeStep).
  double boxClearance(const geometry::Aabb& box) const;
  /// True when p is inside (signed distance < 0) an obstacle other than `skip`: exactly
  /// clearance(p, skip) < 0, but only the obstacles whose boxes hold p are evaluated.
  bool insideOther(const geometry::Vec3& p, int skip = -1) const;

  /// True when the ray p + t·dir (dir a unit vector) runs through the inside of a box obstacle
  /// other than `skip` for a length of at least `chord`, somewhere within 0 <= t <= t_max; the
  /// box is shrunk by 1e-7 so that every point of that stretch is inside it despite rounding.
  /// A sufficient test only (other shapes never count): "auto" surfaces use it to skip a
  /// sphere trace whose outcome it proves.
  bool rayCrossesBox(const geometry::Vec3& p, const geometry::Vec3& dir, double chord, double t_max,
                     int skip) const;

  /// True when every obstacle other than `skip` is at least r from the segment p + t·dir,
  /// 0 <= t <= t_max (dir a unit vector): boxes tested in their frame, other bounded shapes by
  /// their boxes, half-spaces at both ends (their distance is linear along it); any other
  /// unbounded shape makes it false. Sufficient only, like rayCrossesBox.
  bool segmentClear(const geometry::Vec3& p, const geometry::Vec3& dir, double t_max, double r,
                    int skip) const;

  /// Index of the surface of `obstacle` whose plane best matches the contact (normal within
  /// tolerance and point on the plane), or -1.
  int surfaceOf(int obstacle, const geometry::Contact& c) const;

 private:
  std::string name_;
  std::vector<Obstacle> obstacles_;
  std::vector<geometry::Aabb> boxes_;
  std::vector<Surface> surfaces_;
  std::vector<std::vector<int>> surfaces_of_;  ///< per obstacle
  geometry::Aabb bounds_;
  // Broad phase: a static bounding-volume hierarchy over the obstacle boxes.
  struct Node {
    geometry::Aabb box;
    int left = -1, right = -1;  ///< children, or -1
    int first = 0, count = 0;   ///< leaf range into order_
  };
  std::vector<Node> nodes_;
  std::vector<int> order_;
  std::vector<int> unbounded_;  ///< half-spaces and other unbounded obstacles, always tested

  void indexSurfaces();
};

/// Collide every robot body (placed at `poses`) with the scene and append the contacts.
/// Returns true when at least one contact was found.
bool collideBodies(const Scene& scene, std::span<const robot::Body> bodies,
                   std::span<const geometry::Pose> poses, const ContactQuery& query,
                   std::vector<BodyContact>& out);

/// True when two bodies listed in `pairs` touch each other.
bool selfCollides(std::span<const robot::Body> bodies, std::span<const geometry::Pose> poses,
                  const robot::SelfCollisionPairs& pairs);

namespace detail {
/// Clips [t0, t1] to the parameters where p + t·d lies in the slabs lo..hi; false when empty.
/// A zero direction component keeps the interval when p is within that slab.
inline bool clipRay(const double* p, const double* d, const double* lo, const double* hi,
                    double& t0, double& t1) {
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) {
      if (!(p[i] >= lo[i] && p[i] <= hi[i])) return false;
      continue;
    }
    double a = (lo[i] - p[i]) / d[i], b = (hi[i] - p[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (!(t0 <= t1)) return false;
  }
  return true;
}

/// Exact signed distance from a point to a placed shape (negative inside); surfaces use it too.
ECE_INLINE double pointSignedDistance(const geometry::Shape& shape, const geometry::Pose& X,
                                      const geometry::Vec3& p);
}  // namespace detail

}  // namespace ece::scene

#ifndef ECE_COMPILED_LIBRARY
#include "ece/scene/detail/scene_bounds_impl.hpp"
#include "ece/scene/detail/scene_impl.hpp"
#endif

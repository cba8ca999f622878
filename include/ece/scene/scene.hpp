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

#include <span>
#include <string>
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
/// Exact signed distance from a point to a placed shape (negative inside); surfaces use it too.
ECE_INLINE double pointSignedDistance(const geometry::Shape& shape, const geometry::Pose& X,
                                      const geometry::Vec3& p);
}  // namespace detail

}  // namespace ece::scene

#ifndef ECE_COMPILED_LIBRARY
#include "ece/scene/detail/scene_impl.hpp"
#endif

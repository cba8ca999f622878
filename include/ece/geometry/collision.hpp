// ece/geometry/collision.hpp — narrow-phase queries between two placed shapes.
//
// Usage:
//   using namespace ece::geometry;
//   CollisionRequest req{.enable_contact = true};
//   CollisionResult res;
//   if (collide(Sphere{0.1}, Xa, Box{{1, 1, 1}}, Xb, req, res))
//     use(res.contact.normal, res.contact.penetration_depth);
//   DistanceResult d;
//   distance(Sphere{0.1}, Xa, Box{{1, 1, 1}}, Xb, DistanceRequest{}, d);
//
// Conventions (shared by every kernel, and relied on by sensing and sliding):
//  * Shapes touch when they overlap or their boundaries meet (distance <= 0); a
//    security margin m > 0 reports contact when distance <= m.
//  * contact.normal is the unit vector pointing out of shape B toward shape A: the
//    direction in which A must move to separate. Call with (robot, environment) and it is
//    the environment's outward surface normal at the contact, as CERRT expects.
//  * contact.penetration_depth >= 0 is the length A must move along normal to separate.
//  * contact.point lies midway between the two deepest points.
//  * distance() returns the signed distance: positive when separated (with the closest
//    points on each shape), negative penetration depth when overlapping (where the kernel
//    can compute it; exact for every pair here).
//  * A half-space may only appear as shape B (the environment); pass it second.
#pragma once

#include "ece/core/config.hpp"
#include "ece/geometry/shapes.hpp"

namespace ece::geometry {

struct CollisionRequest {
  bool enable_contact = false;   ///< compute normal, depth and point (else boolean only)
  double security_margin = 0.0;  ///< report contact when distance <= margin
};

struct Contact {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< out of B, toward A
  double penetration_depth = 0.0;
};

struct CollisionResult {
  bool collision = false;
  Contact contact;  ///< valid when collision && request.enable_contact
};

struct DistanceRequest {
  bool enable_closest_points = true;
};

struct DistanceResult {
  double distance = 0.0;  ///< signed: > 0 separated, < 0 penetrating
  Vec3 point_on_a = Vec3::Zero();
  Vec3 point_on_b = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit, out of B toward A (as for contacts)
};

/// Boolean (and optionally contact) query between two placed shapes. Returns res.collision.
ECE_INLINE bool collide(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb,
                        const CollisionRequest& req, CollisionResult& res);

/// Signed distance between two placed shapes. Returns res.distance.
ECE_INLINE double distance(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb,
                           const DistanceRequest& req, DistanceResult& res);

}  // namespace ece::geometry

#ifndef ECE_COMPILED_LIBRARY
#include "ece/geometry/detail/collision_dispatch.hpp"
#endif

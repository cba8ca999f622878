// tests/geometry/fcl_shapes.hpp — our shapes as FCL 0.7 collision objects (test/bench only).
//
// FCL's capsule lies along z like ours, but its lz is the full core length (2 half_length);
// its half-space {x : n.x <= d} matches ours. Its cylinder, like ours, is centred on the
// frame origin along z, with lz the full length.
#pragma once

#include <fcl/fcl.h>

#include <memory>

#include "ece/geometry/shapes.hpp"

namespace ece::geometry::testing {

inline std::shared_ptr<fcl::CollisionGeometryd> toFcl(const Shape& s) {
  if (auto* p = std::get_if<Sphere>(&s)) return std::make_shared<fcl::Sphered>(p->radius);
  if (auto* p = std::get_if<Box>(&s)) return std::make_shared<fcl::Boxd>(2.0 * p->half_extents);
  if (auto* p = std::get_if<Capsule>(&s))
    return std::make_shared<fcl::Capsuled>(p->radius, 2.0 * p->half_length);
  if (auto* p = std::get_if<Cylinder>(&s))
    return std::make_shared<fcl::Cylinderd>(p->radius, 2.0 * p->half_length);
  const auto& h = std::get<HalfSpace>(s);
  return std::make_shared<fcl::Halfspaced>(h.normal, h.offset);
}

}  // namespace ece::geometry::testing

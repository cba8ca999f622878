// ece/geometry/detail/collision_dispatch.hpp — collide() and distance() for every shape pair.
//
// One std::visit over both variants selects the kernel of the ordered pair. Kernels exist
// for (sphere|box|capsule|cylinder, halfspace), sphere-sphere, sphere-box, sphere-capsule,
// box-box, capsule-box, capsule-capsule, sphere-cylinder, cylinder-box, cylinder-cylinder and
// capsule-cylinder; the swapped pairs call the same kernel and flip the
// normal and the witness points, so collide(a, b) and collide(b, a) agree exactly.
// Boolean requests call overlap() only and never build contact data.
#pragma once

#include <concepts>
#include <stdexcept>
#include <string>

#include "ece/geometry/collision.hpp"
#include "ece/geometry/detail/kernels_box.hpp"
#include "ece/geometry/detail/kernels_cylinder.hpp"
#include "ece/geometry/detail/kernels_halfspace.hpp"
#include "ece/geometry/detail/kernels_round.hpp"

namespace ece::geometry::detail {

// A half-space as shape A is rejected rather than swapped, as collision.hpp documents.
template <class A, class B>
concept HasKernel = !std::same_as<A, HalfSpace> &&
                    requires(const A& a, const B& b, const Pose& X, DistanceResult& out) {
  signedDistance(a, X, b, X, out);
};

template <class A, class B>
concept HasContact = requires(const A& a, const B& b, const Pose& X, DistanceResult& out) {
  { contact(a, X, b, X, 0.0, out) } -> std::same_as<bool>;
};

[[noreturn]] inline void badPair(std::string_view a, std::string_view b) {
  throw std::invalid_argument(std::string("ece::geometry: no kernel for shape A = ") +
                              std::string(a) + " against shape B = " + std::string(b) +
                              " (a half-space may only be shape B)");
}

template <class A, class B>
inline void flipped(const A& a, const Pose& Xa, const B& b, const Pose& Xb, DistanceResult& out) {
  signedDistance(b, Xb, a, Xa, out);
  out.normal = -out.normal;
  std::swap(out.point_on_a, out.point_on_b);
}

template <class A, class B>
inline bool overlapPair(const A& a, const Pose& Xa, const B& b, const Pose& Xb, double m,
                        std::string_view na, std::string_view nb) {
  if constexpr (HasKernel<A, B>)
    return overlap(a, Xa, b, Xb, m);
  else if constexpr (HasKernel<B, A> && !std::same_as<A, HalfSpace>)
    return overlap(b, Xb, a, Xa, m);
  else
    badPair(na, nb);
}

template <class A, class B>
inline void distancePair(const A& a, const Pose& Xa, const B& b, const Pose& Xb,
                         DistanceResult& out, std::string_view na, std::string_view nb) {
  if constexpr (HasKernel<A, B>)
    signedDistance(a, Xa, b, Xb, out);
  else if constexpr (HasKernel<B, A> && !std::same_as<A, HalfSpace>)
    flipped(a, Xa, b, Xb, out);
  else
    badPair(na, nb);
}

/// Signed distance limited to what a contact query needs; true when distance <= m.
template <class A, class B>
inline bool contactPair(const A& a, const Pose& Xa, const B& b, const Pose& Xb, double m,
                        DistanceResult& out, std::string_view na, std::string_view nb) {
  if constexpr (HasContact<A, B>) {
    return contact(a, Xa, b, Xb, m, out);
  } else if constexpr (HasContact<B, A>) {
    if (!contact(b, Xb, a, Xa, m, out)) return false;
    out.normal = -out.normal;
    std::swap(out.point_on_a, out.point_on_b);
    return true;
  } else {
    if (!overlapPair(a, Xa, b, Xb, m, na, nb)) return false;  // cheap reject first
    distancePair(a, Xa, b, Xb, out, na, nb);
    return out.distance <= m;
  }
}

}  // namespace ece::geometry::detail

namespace ece::geometry {

ECE_INLINE bool collide(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb,
                        const CollisionRequest& req, CollisionResult& res) {
  res.collision = std::visit(
      [&](const auto& sa, const auto& sb) -> bool {
        const double m = req.security_margin;
        if (!req.enable_contact)
          return detail::overlapPair(sa, Xa, sb, Xb, m, kindName(a), kindName(b));
        DistanceResult d;
        if (!detail::contactPair(sa, Xa, sb, Xb, m, d, kindName(a), kindName(b))) return false;
        res.contact.normal = d.normal;
        res.contact.penetration_depth = d.distance < 0.0 ? -d.distance : 0.0;
        res.contact.point = 0.5 * (d.point_on_a + d.point_on_b);
        return true;
      },
      a, b);
  return res.collision;
}

ECE_INLINE double distance(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb,
                           const DistanceRequest& /*req: closest points are always free here*/,
                           DistanceResult& res) {
  std::visit(
      [&](const auto& sa, const auto& sb) {
        detail::distancePair(sa, Xa, sb, Xb, res, kindName(a), kindName(b));
      },
      a, b);
  return res.distance;
}

}  // namespace ece::geometry

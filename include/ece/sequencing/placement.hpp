// ece/sequencing/placement.hpp — a configuration that puts a sensor body on one or two contact
// planes: the inverse kinematics the ECE graph's nodes are checked with.
//
// Usage:
//   auto q = ece::sequencing::placeOnPlanes(ctx, seed, {{body, n, p0}}, gap);   // one face
//   auto q = ece::sequencing::placeOnPlanes(ctx, seed, {{a, nF, pF}, {b, nG, pG}}, gap);  // edge
//   if (q && ctx.detector().classify(*q, contacts) == ContactStatus::Contact) ...
//
// Each constraint asks a body's lowest point along −n (policy::supportPoint) to sit `gap` above
// the plane (n, p0). The bodies' link point is moved by the smallest shift in the span of the
// normals that satisfies all constraints, reached by damped least-squares steps on the position
// Jacobian (no robot here has a closed-form inverse for its sensors; the planar gripper's is one
// step), clamped to the joint limits, and repeated because a rotating link moves its lowest point.
// Every body of a call must ride on one link (a point sensor, or the gripper's rigid fingers).
#pragma once

#include <Eigen/Cholesky>
#include <limits>
#include <optional>
#include <vector>

#include "ece/policy/slide.hpp"

namespace ece::sequencing {

struct PlaneConstraint {
  int body = -1;
  geometry::Vec3 normal = geometry::Vec3::UnitZ();
  geometry::Vec3 point = geometry::Vec3::Zero();
};

/// Joint-space position IK of a point fixed to `link` (world position at q: `x`) toward `target`;
/// false when it does not converge to 1e-6 m within the limits.
template <class Ctx>
bool movePoint(const Ctx& ctx, typename Ctx::Configuration& q, int link, geometry::Vec3 local,
               geometry::Vec3 target) {
  using R = typename Ctx::Robot;
  const auto lo = ctx.robot().lowerLimits(), hi = ctx.robot().upperLimits();
  double last = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 100; ++it) {
    const geometry::Vec3 x = ctx.linkPose(q, link) * local;
    geometry::Vec3 e = target - x;
    if constexpr (R::kPlanar) e.z() = 0.0;
    const double err = e.norm();
    if (err < 1e-6) return true;
    // Stuck (a target beyond the limits, a singular arm): damped steps shrink the error by far
    // more than 1 % per step while they can reach it.
    if (err > 0.99 * last) return false;
    last = err;
    const Eigen::Matrix<double, 3, R::kDof> J =
        ctx.robot().jacobian(q, link, x).template topRows<3>();
    const geometry::Mat3 A = J * J.transpose() + 1e-6 * geometry::Mat3::Identity();
    typename Ctx::Configuration dq = J.transpose() * A.ldlt().solve(e);
    const double len = dq.norm();
    // Keep an arm's step inside the linearisation; a planar Cartesian robot's is exact.
    if (!R::kPlanar && len > 0.2) dq *= 0.2 / len;
    q = (q + dq).cwiseMax(lo).cwiseMin(hi);
  }
  return false;
}

/// A configuration near `seed` meeting every constraint (one or two), or nullopt.
template <class Ctx>
std::optional<typename Ctx::Configuration> placeOnPlanes(const Ctx& ctx,
                                                         typename Ctx::Configuration seed,
                                                         const std::vector<PlaneConstraint>& cs,
                                                         double gap) {
  if (cs.empty() || cs.size() > 2) return std::nullopt;
  const auto bodies = ctx.robot().bodies();
  const int link = bodies[static_cast<std::size_t>(cs[0].body)].link;
  for (const auto& c : cs)
    if (bodies[static_cast<std::size_t>(c.body)].link != link) return std::nullopt;
  auto q = seed;
  for (int round = 0; round < 4; ++round) {
    const auto poses = ctx.bodyPoses(q);
    double d[2] = {0.0, 0.0};
    double worst = 0.0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const auto& b = bodies[static_cast<std::size_t>(cs[i].body)];
      const geometry::Vec3 s =
          policy::supportPoint(b.shape, poses[static_cast<std::size_t>(cs[i].body)], cs[i].normal);
      d[i] = gap - cs[i].normal.dot(s - cs[i].point);
      worst = std::max(worst, std::abs(d[i]));
    }
    if (worst < 1e-6) return q;
    // Shift Δ = x·n_0 (+ y·n_1) with n_i·Δ = d_i.
    geometry::Vec3 shift = d[0] * cs[0].normal;
    if (cs.size() == 2) {
      const double k = cs[0].normal.dot(cs[1].normal), det = 1.0 - k * k;
      if (det < 1e-9) return std::nullopt;
      const double x = (d[0] - k * d[1]) / det, y = (d[1] - k * d[0]) / det;
      shift = x * cs[0].normal + y * cs[1].normal;
    }
    const geometry::Pose X = ctx.linkPose(q, link);
    const geometry::Vec3 local =
        X.inverse() * poses[static_cast<std::size_t>(cs[0].body)].translation();
    if (!movePoint(ctx, q, link, local,
                   poses[static_cast<std::size_t>(cs[0].body)].translation() + shift))
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace ece::sequencing

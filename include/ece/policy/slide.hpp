// ece/policy/slide.hpp — Slide and GuardedSlide: moving along a touched surface (paper §4.1).
//
// Usage:
//   auto cmd = ece::policy::Slide{}.prepare(ctx, action);   // the nominal motion, once
//   auto out = ece::policy::Slide{}.simulate(ctx, particle, cmd, rng);
//
// Task projection (Stilman 2007): the nominal (believed) state starts at the belief mean on the
// contact plane; each step moves the contact point toward the target projected onto the plane,
// q̇ = J⁺ v with v the tangential velocity, limited to δ. Every particle replays the same joint
// steps with its own noise (open loop, original §2.6) and is re-projected onto its own contact
// plane (compliance: it stays pressed on the surface). A particle stops at the end of the nominal
// motion (target), when the sliding contact is lost (slid off an edge: backed off to the edge by
// bisection), or at a second contact (backed off to first touch). GuardedSlide holds the
// initial tangential direction and slides until the contact state changes, at most max_steps.
#pragma once

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

#include "ece/policy/straight_line.hpp"

namespace ece::policy {

template <robot::Robot R>
struct SlideCommand {
  std::vector<typename R::Configuration> steps;  ///< nominal joint steps
  int body = -1;
  geometry::Vec3 normal = geometry::Vec3::UnitZ();
  bool guarded = false;
};

/// The point of a placed shape furthest along −n (its lowest point over a plane with normal n).
inline geometry::Vec3 supportPoint(const geometry::Shape& s, const geometry::Pose& X,
                                   const geometry::Vec3& n) {
  return std::visit(
      [&](const auto& sh) -> geometry::Vec3 {
        using S = std::decay_t<decltype(sh)>;
        const geometry::Vec3 c = X.translation();
        if constexpr (std::is_same_v<S, geometry::Sphere>) {
          return c - sh.radius * n;
        } else if constexpr (std::is_same_v<S, geometry::Box>) {
          geometry::Vec3 p = c;
          for (int i = 0; i < 3; ++i) {
            const geometry::Vec3 a = X.linear().col(i);
            const double sgn = a.dot(n) > 0 ? -1.0 : 1.0;
            p += sgn * sh.half_extents[i] * a;
          }
          return p;
        } else if constexpr (std::is_same_v<S, geometry::Capsule>) {
          const geometry::Vec3 a = X.linear().col(2);
          return c + (a.dot(n) > 0 ? -1.0 : 1.0) * sh.half_length * a - sh.radius * n;
        } else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
          // The lower cap's rim point below the centre (the cap's centre when n is the axis).
          const geometry::Vec3 a = X.linear().col(2);
          const geometry::Vec3 radial = n - a.dot(n) * a;
          const double rl = radial.norm();
          return c + (a.dot(n) > 0 ? -1.0 : 1.0) * sh.half_length * a -
                 (rl > 1e-12 ? sh.radius / rl : 0.0) * radial;
        } else {
          return c;  // half-spaces are never robot bodies
        }
      },
      s);
}

/// Move q so that `body`'s lowest point along −n sits `gap` above the plane (n, p0): Newton
/// steps on the one-row constraint n·J q̇ = −d. Returns false near a singularity.
template <class Ctx>
bool projectToPlane(const Ctx& ctx, typename Ctx::Configuration& q, int body,
                    const geometry::Vec3& n, const geometry::Vec3& p0, double gap) {
  const auto& b = ctx.robot().bodies()[static_cast<std::size_t>(body)];
  for (int it = 0; it < ctx.settings().projection_iterations; ++it) {
    const geometry::Pose X = ctx.bodyPoses(q)[static_cast<std::size_t>(body)];
    const geometry::Vec3 s = supportPoint(b.shape, X, n);
    const double d = n.dot(s - p0) - gap;
    if (std::abs(d) <= 1e-3 * ctx.settings().margin) return true;
    const auto J = ctx.robot().jacobian(q, b.link, s);
    const Eigen::Matrix<double, 1, Ctx::Robot::kDof> a = n.transpose() * J.template topRows<3>();
    const double aa = a.squaredNorm();
    if (aa < 1e-12) return false;
    q -= (d / aa) * a.transpose();
  }
  return true;
}

namespace detail {

/// Damped least-squares solve of the 3 × Dof linear Jacobian: q̇ = Jᵀ(JJᵀ + λ²I)⁻¹v, the
/// pseudo-inverse away from singularities and bounded near them (and for planar robots, whose
/// z row is zero).
template <int Dof>
Eigen::Matrix<double, Dof, 1> solveLinear(const Eigen::Matrix<double, 3, Dof>& J,
                                          const geometry::Vec3& v, double lambda = 1e-4) {
  const geometry::Mat3 A = J * J.transpose() + lambda * lambda * geometry::Mat3::Identity();
  return J.transpose() * A.ldlt().solve(v);
}

/// The contact of `p` on `body` whose normal is closest to `n`, or nullptr.
inline const belief::ContactPoint* slidingContact(const belief::ContactList& l, int body,
                                                  const geometry::Vec3& n) {
  const belief::ContactPoint* best = nullptr;
  for (const auto& c : l)
    if (c.body == body && (!best || c.normal.dot(n) > best->normal.dot(n))) best = &c;
  return best;
}

/// Plane of a contact: the listed surface's plane when known, else the contact tangent plane.
template <class Ctx>
void contactPlane(const Ctx& ctx, const belief::ContactPoint& c, geometry::Vec3& n,
                  geometry::Vec3& p0) {
  if (c.surface >= 0) {
    const auto& s = ctx.scene().surfaces()[static_cast<std::size_t>(c.surface)];
    n = s.normal;
    p0 = s.point;
  } else {
    n = c.normal;
    p0 = c.point;
  }
}

template <class Ctx>
SlideCommand<typename Ctx::Robot> prepareSlide(const Ctx& ctx, const Action<typename Ctx::Robot>& u,
                                               bool guarded) {
  using Cfg = typename Ctx::Configuration;
  constexpr int kDof = Ctx::Robot::kDof;
  SlideCommand<typename Ctx::Robot> cmd;
  cmd.body = u.slide_body;
  cmd.normal = u.plane_normal;
  cmd.guarded = guarded;
  if (u.slide_body < 0) return cmd;
  const auto& body = ctx.robot().bodies()[static_cast<std::size_t>(u.slide_body)];
  const geometry::Vec3& n = u.plane_normal;
  const double delta = ctx.settings().step;
  const double gap = 0.5 * ctx.settings().margin;
  Cfg qv = u.from;
  if (!projectToPlane(ctx, qv, u.slide_body, n, u.plane_point, gap)) return cmd;
  auto onPlane = [&](geometry::Vec3 x) { return (x - n * n.dot(x - u.plane_point)).eval(); };
  const geometry::Vec3 xt = onPlane(ctx.linkPose(u.target, body.link) * u.contact_local);
  geometry::Vec3 dir = geometry::Vec3::Zero();
  for (int k = 0; k < ctx.settings().max_steps; ++k) {
    const geometry::Vec3 x = ctx.linkPose(qv, body.link) * u.contact_local;
    geometry::Vec3 v = xt - x;
    v -= n * n.dot(v);
    if (kDof <= 2) v.z() = 0.0;  // planar robots move in the xy plane only
    if (guarded) {
      if (k == 0) dir = v.normalized();
      v = dir;
    }
    if (v.norm() < 1e-9) break;
    const Eigen::Matrix<double, 3, kDof> J =
        ctx.robot().jacobian(qv, body.link, x).template topRows<3>();
    Cfg qdot = solveLinear<kDof>(J, v);
    const double len = qdot.norm();
    if (len < 1e-12) break;
    const bool last = !guarded && len <= delta;
    if (!last) qdot *= delta / len;
    const Cfg before = qv;
    qv += qdot;
    if (!projectToPlane(ctx, qv, u.slide_body, n, u.plane_point, gap)) break;
    cmd.steps.push_back(qv - before);
    if (last) break;
  }
  return cmd;
}

template <class Ctx>
Simulated<typename Ctx::Robot> simulateSlide(const Ctx& ctx, const typename Ctx::Particle& start,
                                             const SlideCommand<typename Ctx::Robot>& cmd,
                                             Rng& rng) {
  using Cfg = typename Ctx::Configuration;
  const auto& det = ctx.detector();
  const auto& set = ctx.settings();
  Simulated<typename Ctx::Robot> out{start, StopEvent::Target, 0};
  auto& p = out.particle;
  auto fail = [&](StopEvent e) { return failWith(out, e); };
  const belief::ContactPoint* cp = slidingContact(start.contacts, cmd.body, cmd.normal);
  if (cp == nullptr || cmd.steps.empty()) return fail(StopEvent::Invalid);
  geometry::Vec3 n, p0;
  contactPlane(ctx, *cp, n, p0);
  const int obstacle = cp->obstacle;
  const double gap = 0.5 * set.margin;
  const double tol = set.bisection_tolerance * set.step;
  auto state = ctx.noise().beginAction(rng);
  // Where a trial step lands after compliance, and what it touches.
  enum class Touch { Slide, Lost, Other, Infeasible };
  auto land = [&](Cfg& q) {
    if (!projectToPlane(ctx, q, cmd.body, n, p0, gap)) return Touch::Infeasible;
    if (!det.feasible(q)) return Touch::Infeasible;
    bool sliding = false, other = false;
    for (const auto& c : ctx.touchingPairs(q)) {
      if (c.body == cmd.body && c.obstacle == obstacle)
        sliding = true;
      else
        other = true;
    }
    return other ? Touch::Other : (sliding ? Touch::Slide : Touch::Lost);
  };
  for (std::size_t k = 0; k < cmd.steps.size(); ++k) {
    if ((k + 1) % static_cast<std::size_t>(set.poll_every) == 0 && ctx.shouldStop())
      return fail(StopEvent::Aborted);
    const Cfg dq = ctx.noise().perturb(cmd.steps[k], state, rng);
    Cfg next = p.q + dq;
    const Touch t = land(next);
    out.steps = static_cast<int>(k) + 1;
    if (t == Touch::Infeasible) return fail(StopEvent::Invalid);
    if (t == Touch::Slide) {
      p.q = next;
      continue;
    }
    if (out.steps < set.min_steps) return fail(StopEvent::Invalid);  // before the back-off
    // The contact state changed within this step: find where, to within tol.
    const Cfg base = p.q;
    double lo = 0.0, hi = 1.0;
    Cfg at_hi = next;
    while ((hi - lo) * dq.norm() > tol) {
      const double mid = 0.5 * (lo + hi);
      Cfg q = base + mid * dq;
      const Touch tm = land(q);
      if (tm == Touch::Slide) {
        lo = mid;
      } else {
        hi = mid;
        at_hi = q;
      }
    }
    p.q = at_hi;
    return stopAt(ctx, out, t == Touch::Lost ? StopEvent::LostContact : StopEvent::Contact);
  }
  return finishCommanded(ctx, out, cmd.guarded);
}

}  // namespace detail

/// Fill a slide action's surface fields from a particle's contact (the surface slid on).
template <class Ctx>
void setSlideContact(const Ctx& ctx, const typename Ctx::Configuration& q,
                     const belief::ContactPoint& c, Action<typename Ctx::Robot>& u) {
  u.slide_body = c.body;
  u.slide_obstacle = c.obstacle;
  u.slide_surface = c.surface;
  detail::contactPlane(ctx, c, u.plane_normal, u.plane_point);
  const int link = ctx.robot().bodies()[static_cast<std::size_t>(c.body)].link;
  u.contact_local = ctx.linkPose(q, link).inverse() * c.point;
}

/// Slide (guarded or not) on the touched plane; both share prepareSlide and simulateSlide.
template <bool Guarded>
struct SlideMotion {
  template <class Ctx>
  SlideCommand<typename Ctx::Robot> prepare(const Ctx& ctx,
                                            const Action<typename Ctx::Robot>& u) const {
    return detail::prepareSlide(ctx, u, Guarded);
  }
  template <class Ctx>
  Simulated<typename Ctx::Robot> simulate(const Ctx& ctx, const typename Ctx::Particle& p,
                                          const SlideCommand<typename Ctx::Robot>& c,
                                          Rng& rng) const {
    return detail::simulateSlide(ctx, p, c, rng);
  }
};

/// Slide toward the target's contact point projected onto the touched plane.
struct Slide : SlideMotion<false> {};

/// Slide along the initial tangential direction until the contact state changes.
struct GuardedSlide : SlideMotion<true> {};

}  // namespace ece::policy

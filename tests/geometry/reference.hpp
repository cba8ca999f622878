// tests/geometry/reference.hpp — an independent reference for the collision kernels.
//
// It shares nothing with include/ece/geometry/detail: it only knows each shape's support
// function h(v) = max_{x in S} v.x and a point-membership test. For convex A, B the signed
// distance is  sd(A, B) = max_{|n| = 1} g(n),  g(n) = -h_A(-n) - h_B(n),
// (separation along n when positive, minus the overlap along n when negative), so
//  * any n gives a certified lower bound g(n) <= sd; the maximiser is the normal out of B;
//  * a dense direction search plus local refinement approximates sd from below.
// Half-spaces have an unbounded support function, so their reference enumerates A's extreme
// points (box corners, capsule end balls, sampled and refined cylinder rims) against the plane
// instead.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "ece/geometry/shapes.hpp"

namespace ece::geometry::reference {

inline double support(const Shape& s, const Pose& X, const Vec3& v) {
  const Vec3 c = X.translation();
  if (auto* p = std::get_if<Sphere>(&s)) return c.dot(v) + p->radius * v.norm();
  if (auto* p = std::get_if<Box>(&s)) {
    double h = c.dot(v);
    for (int i = 0; i < 3; ++i) h += p->half_extents[i] * std::abs(X.linear().col(i).dot(v));
    return h;
  }
  if (auto* p = std::get_if<Cylinder>(&s)) {
    const Vec3 a = X.linear().col(2);
    return c.dot(v) + p->half_length * std::abs(a.dot(v)) + p->radius * (v - a.dot(v) * a).norm();
  }
  const auto& k = std::get<Capsule>(s);
  return c.dot(v) + k.half_length * std::abs(X.linear().col(2).dot(v)) + k.radius * v.norm();
}

/// Lower bound on the signed distance certified by direction n (unit), out of B toward A.
inline double g(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb, const Vec3& n) {
  return -support(a, Xa, -n) - support(b, Xb, n);
}

/// Whether p lies in the placed shape, inflated by tol.
inline bool contains(const Shape& s, const Pose& X, const Vec3& p, double tol) {
  const Vec3 q = X.inverse() * p;
  if (auto* b = std::get_if<Sphere>(&s)) return q.norm() <= b->radius + tol;
  if (auto* b = std::get_if<Box>(&s)) return (q.cwiseAbs() - b->half_extents).maxCoeff() <= tol;
  if (auto* b = std::get_if<HalfSpace>(&s)) return b->normal.dot(q) <= b->offset + tol;
  if (auto* b = std::get_if<Cylinder>(&s))
    return std::abs(q.z()) <= b->half_length + tol && std::hypot(q.x(), q.y()) <= b->radius + tol;
  const auto& k = std::get<Capsule>(s);
  const double z = std::clamp(q.z(), -k.half_length, k.half_length);
  return (q - Vec3(0, 0, z)).norm() <= k.radius + tol;
}

/// Signed height of A's lowest point above the plane of half-space B (extreme points only).
inline double halfSpaceDistance(const Shape& a, const Pose& Xa, const HalfSpace& h,
                                const Pose& Xb) {
  const Vec3 n = Xb.linear() * h.normal;
  const double o = h.offset + n.dot(Xb.translation());
  double best = std::numeric_limits<double>::infinity();
  if (auto* p = std::get_if<Sphere>(&a)) return n.dot(Xa.translation()) - p->radius - o;
  if (auto* p = std::get_if<Box>(&a)) {
    for (int s = 0; s < 8; ++s) {
      const Vec3 v((s & 1 ? 1 : -1) * p->half_extents.x(), (s & 2 ? 1 : -1) * p->half_extents.y(),
                   (s & 4 ? 1 : -1) * p->half_extents.z());
      best = std::min(best, n.dot(Xa * v) - o);
    }
    return best;
  }
  if (auto* p = std::get_if<Cylinder>(&a)) {
    // Not the kernel's closed form: the height over each cap rim, sampled every 5 degrees,
    // then refined by golden-section search on the angle (the height is a sinusoid in it).
    for (double z : {-p->half_length, p->half_length}) {
      auto height = [&](double t) {
        return n.dot(Xa * Vec3(p->radius * std::cos(t), p->radius * std::sin(t), z)) - o;
      };
      int k0 = 0;
      for (int k = 1; k < 72; ++k)
        if (height(k * std::numbers::pi / 36) < height(k0 * std::numbers::pi / 36)) k0 = k;
      double lo = (k0 - 1) * std::numbers::pi / 36, hi = (k0 + 1) * std::numbers::pi / 36;
      const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
      for (int it = 0; it < 80; ++it) {
        const double m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo);
        if (height(m1) < height(m2))
          hi = m2;
        else
          lo = m1;
      }
      best = std::min({best, height(lo), height(0.5 * (lo + hi))});
    }
    return best;
  }
  const auto& k = std::get<Capsule>(a);
  for (double z : {-k.half_length, k.half_length})
    best = std::min(best, n.dot(Xa * Vec3(0, 0, z)) - k.radius - o);
  return best;
}

/// Any of our bounded shapes as c + R (box with half extents h) + segment (z, hl) + disc in
/// the xy plane (radius rc) + ball r, so one branch-free support function serves the search.
struct Convex {
  Vec3 c;
  Mat3 R;
  Vec3 h = Vec3::Zero();
  double hl = 0.0, r = 0.0, rc = 0.0;
  Convex(const Shape& s, const Pose& X) : c(X.translation()), R(X.linear()) {
    if (auto* p = std::get_if<Sphere>(&s))
      r = p->radius;
    else if (auto* p = std::get_if<Box>(&s))
      h = p->half_extents;
    else if (auto* p = std::get_if<Cylinder>(&s)) {
      hl = p->half_length;
      rc = p->radius;
    } else {
      const auto& k = std::get<Capsule>(s);
      hl = k.half_length;
      r = k.radius;
    }
  }
  double support(const Vec3& v) const {
    const Vec3 p = (R.transpose() * v).cwiseAbs();
    return c.dot(v) + h.dot(p) + hl * p.z() + r * v.norm() + rc * std::hypot(p.x(), p.y());
  }
};

/// Maximises g over the unit sphere: a Fibonacci grid of directions, then a shrinking-step
/// local search from the best grid points. g has ridges where a box or capsule axis is
/// orthogonal to n, so besides random moves the search projects onto those great circles and
/// steps along them (a random move almost never stays on a narrow ridge).
class DirectionSearch {
 public:
  explicit DirectionSearch(int grid = 64) {
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < grid; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / grid, r = std::sqrt(1.0 - z * z);
      dirs_.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
  }

  double maximise(const Shape& sa, const Pose& Xa, const Shape& sb, const Pose& Xb,
                  std::mt19937_64& rng) const {
    const Convex a(sa, Xa), b(sb, Xb);
    auto gf = [&](const Vec3& n) { return -a.support(-n) - b.support(n); };
    Vec3 kinks[6];
    int nk = 0;
    for (const Convex* s : {&a, &b}) {
      for (int i = 0; i < 3; ++i)
        if (s->h[i] > 0.0 || (i == 2 && s->hl > 0.0)) kinks[nk++] = s->R.col(i);
    }
    constexpr int kStarts = 2;
    std::array<std::pair<double, Vec3>, kStarts> starts;
    for (auto& s : starts) s.first = -std::numeric_limits<double>::infinity();
    for (const Vec3& n : dirs_) {
      const double v = gf(n);
      if (v > starts[kStarts - 1].first) {
        starts[kStarts - 1] = {v, n};
        for (int i = kStarts - 1; i > 0 && starts[i].first > starts[i - 1].first; --i)
          std::swap(starts[i], starts[i - 1]);
      }
    }
    double best = -std::numeric_limits<double>::infinity();
    std::normal_distribution<double> gauss;
    for (const auto& start : starts) {
      double v = start.first;  // plain locals: clang 14 cannot capture structured bindings
      Vec3 n = start.second;
      auto tryMove = [&](const Vec3& m) {
        const double vm = gf(m);
        if (vm > v) {
          v = vm;
          n = m;
          return true;
        }
        return false;
      };
      double step = 0.1;
      int fails = 0;
      while (step > 1e-10) {
        Vec3 w(gauss(rng), gauss(rng), gauss(rng));
        w -= w.dot(n) * n;
        if (tryMove((n + step * w.normalized()).normalized())) {
          fails = 0;
          step = std::min(0.3, step * 1.5);
          continue;
        }
        if (++fails < 5) continue;
        fails = 0;
        bool moved = false;
        for (int k = 0; k < nk; ++k) {  // ridge moves
          const Vec3& e = kinks[k];
          if (std::abs(e.dot(n)) > std::min(0.5, 10 * step)) continue;
          const Vec3 on = (n - e.dot(n) * e).normalized();
          const Vec3 along = e.cross(on);
          for (const Vec3& m :
               {on, Vec3((on + step * along).normalized()), Vec3((on - step * along).normalized())})
            moved |= tryMove(m);
        }
        if (!moved) step *= 0.5;
      }
      best = std::max(best, v);
    }
    return best;
  }

 private:
  std::vector<Vec3> dirs_;
};

}  // namespace ece::geometry::reference

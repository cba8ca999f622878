// Symmetry, transform invariance, touching / nearly touching, and input errors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "ece/geometry/collision.hpp"
#include "random_scenes.hpp"
#include "reference.hpp"

using namespace ece::geometry;
namespace tst = ece::geometry::testing;

namespace {

constexpr int kPoses = 100000;
// Swapping the arguments or moving both shapes changes rounding only: 1e-9 on distances,
// and booleans may differ only for |distance| <= 1e-9.
constexpr double kRound = 1e-9;

const std::pair<int, int> kPairs[] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};

}  // namespace

TEST_CASE("collide(a, b) equals collide(b, a) with the normal flipped", "[geometry]") {
  for (auto [ka, kb] : kPairs) {
    std::mt19937_64 rng(100 + 10 * ka + kb);
    int fails = 0;
    for (int i = 0; i < kPoses; ++i) {
      const Shape a = tst::randomShape(rng, ka), b = tst::randomShape(rng, kb);
      const Pose Xa = tst::randomPose(rng, 0.45), Xb = tst::randomPose(rng, 0.45);
      DistanceResult ab, ba;
      distance(a, Xa, b, Xb, {}, ab);
      distance(b, Xb, a, Xa, {}, ba);
      CollisionResult cab, cba;
      const CollisionRequest req{.enable_contact = true};
      collide(a, Xa, b, Xb, req, cab);
      collide(b, Xb, a, Xa, req, cba);
      bool ok = std::abs(ab.distance - ba.distance) <= kRound;
      if (std::abs(ab.distance) > kRound) ok = ok && cab.collision == cba.collision;
      if (ka != kb) {  // same kernel underneath: the flip must be exact
        ok = ok && ab.distance == ba.distance && ab.normal == -ba.normal &&
             ab.point_on_a == ba.point_on_b && ab.point_on_b == ba.point_on_a;
        if (cab.collision)
          ok = ok && cab.contact.normal == -cba.contact.normal &&
               cab.contact.penetration_depth == cba.contact.penetration_depth;
      } else if (cab.collision && cba.collision) {
        ok =
            ok && std::abs(cab.contact.penetration_depth - cba.contact.penetration_depth) <= kRound;
      }
      fails += !ok;
    }
    INFO("pair " << ka << "-" << kb);
    CHECK(fails == 0);
  }
}

TEST_CASE("results are invariant under a common rigid transform", "[geometry]") {
  for (int ka = 0; ka < 3; ++ka) {
    for (int kb = 0; kb < 4; ++kb) {
      std::mt19937_64 rng(200 + 10 * ka + kb);
      int fails = 0;
      for (int i = 0; i < kPoses / 4; ++i) {
        const Shape a = tst::randomShape(rng, ka), b = tst::randomShape(rng, kb);
        const Pose Xa = tst::randomPose(rng, 0.45), Xb = tst::randomPose(rng, 0.45);
        const Pose T = tst::randomRigid(rng);
        DistanceResult d0, d1;
        distance(a, Xa, b, Xb, {}, d0);
        distance(a, T * Xa, b, T * Xb, {}, d1);
        CollisionResult c0, c1;
        collide(a, Xa, b, Xb, {}, c0);
        collide(a, T * Xa, b, T * Xb, {}, c1);
        bool ok = std::abs(d0.distance - d1.distance) <= kRound;
        if (std::abs(d0.distance) > kRound) ok = ok && c0.collision == c1.collision;
        // Ties between equally deep axes may pick another normal; it must still certify.
        if (kb != 3)
          ok = ok &&
               ece::geometry::reference::g(a, T * Xa, b, T * Xb, d1.normal) >= d1.distance - 1e-9;
        fails += !ok;
      }
      INFO("pair " << ka << "-" << kb);
      CHECK(fails == 0);
    }
  }
}

TEST_CASE("touching and nearly touching pairs are classified by the sign of the gap",
          "[geometry]") {
  const double gaps[] = {-1e-6, -1e-7, -1e-8, -1e-9, 1e-9, 1e-8, 1e-7, 1e-6};
  for (int ka = 0; ka < 3; ++ka) {
    for (int kb = 0; kb < 4; ++kb) {
      std::mt19937_64 rng(300 + 10 * ka + kb);
      int fails = 0, tried = 0;
      for (int i = 0; i < 20000; ++i) {
        const Shape a = tst::randomShape(rng, ka), b = tst::randomShape(rng, kb);
        Pose Xa = tst::randomPose(rng, 0.45);
        const Pose Xb = tst::randomPose(rng, 0.45);
        DistanceResult d;
        distance(a, Xa, b, Xb, {}, d);
        // Slide A along the normal so the gap becomes exactly `gap` (separated side) or
        // overlaps by |gap| (the depth can only be <= |gap|: another way out may be shorter).
        const double gap = gaps[i % 8];
        Xa.translation() += (gap - d.distance) * d.normal;
        ++tried;
        DistanceResult e;
        distance(a, Xa, b, Xb, {}, e);
        CollisionResult c, cm;
        collide(a, Xa, b, Xb, {}, c);
        collide(a, Xa, b, Xb, {.security_margin = 2 * std::abs(gap)}, cm);
        bool ok = cm.collision;
        if (gap > 0)
          ok = ok && !c.collision && std::abs(e.distance - gap) <= 1e-11;
        else
          ok = ok && c.collision && e.distance <= 1e-11 && e.distance >= gap - 1e-11;
        fails += !ok;
      }
      INFO("pair " << ka << "-" << kb << " of " << tried);
      CHECK(fails == 0);
    }
  }
}

TEST_CASE("exactly touching configurations collide with zero depth", "[geometry]") {
  const Box unit{{0.5, 0.5, 0.5}};
  Pose Xa = Pose::Identity(), Xb = Pose::Identity();
  Xa.translation() = Vec3(1.0, 0.3, 0.0);  // face to face, 0.5-thick planar boxes
  CollisionResult r;
  CHECK(collide(unit, Xa, unit, Xb, {.enable_contact = true}, r));
  CHECK(r.contact.penetration_depth == Approx(0.0).margin(1e-15));
  CHECK(r.contact.normal.isApprox(Vec3::UnitX()));
  Xa.translation() = Vec3(1.0 + 1e-9, 0.3, 0.0);
  CHECK_FALSE(collide(unit, Xa, unit, Xb, {}, r));
  CHECK(collide(unit, Xa, unit, Xb, {.security_margin = 2e-9}, r));
  DistanceResult d;
  CHECK(distance(unit, Xa, unit, Xb, {}, d) == Approx(1e-9).margin(1e-15));
  CHECK(collide(Sphere{0.5}, Pose(Eigen::Translation3d(0, 0, 1)), unit, Xb, {}, r));
  CHECK(collide(Capsule{0.25, 1.0}, Pose(Eigen::Translation3d(0, 0.75, 0)), unit, Xb, {}, r));
  CHECK(collide(unit, Pose(Eigen::Translation3d(0, 0, 0.5)), HalfSpace{}, Xb, {}, r));
  CHECK_FALSE(collide(unit, Pose(Eigen::Translation3d(0, 0, 0.5 + 1e-9)), HalfSpace{}, Xb, {}, r));
}

TEST_CASE("contact normal points out of B toward A and depth separates", "[geometry]") {
  const Box unit{{0.5, 0.5, 0.25}};
  Pose Xa = Pose::Identity();
  Xa.translation() = Vec3(0.6, 0.0, 0.0);
  CollisionResult r;
  REQUIRE(collide(Sphere{0.2}, Xa, unit, Pose::Identity(), {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(Vec3::UnitX()));
  CHECK(r.contact.penetration_depth == Approx(0.1));
  CHECK(r.contact.point.isApprox(Vec3(0.45, 0, 0)));
  REQUIRE(collide(unit, Pose::Identity(), Sphere{0.2}, Xa, {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(-Vec3::UnitX()));
  Xa.translation() = Vec3(0.0, 0.0, 0.4);
  REQUIRE(collide(unit, Xa, unit, Pose::Identity(), {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(Vec3::UnitZ()));
  CHECK(r.contact.penetration_depth == Approx(0.1));
  // The SAT pads |R| by 1e-12 against parallel-edge noise, so the band is 1e-9 here.
  Xa.translation() += r.contact.penetration_depth * r.contact.normal + Vec3(0, 0, 1e-9);
  CHECK_FALSE(collide(unit, Xa, unit, Pose::Identity(), {}, r));
}

TEST_CASE("a half-space as shape A is rejected with a message naming both shapes", "[geometry]") {
  CollisionResult r;
  DistanceResult d;
  const Pose I = Pose::Identity();
  CHECK_THROWS_AS(collide(HalfSpace{}, I, Sphere{1}, I, {}, r), std::invalid_argument);
  CHECK_THROWS_WITH(distance(HalfSpace{}, I, Box{}, I, {}, d),
                    Catch::Contains("halfspace") && Catch::Contains("box"));
  CHECK_THROWS_AS(collide(HalfSpace{}, I, HalfSpace{}, I, {.enable_contact = true}, r),
                  std::invalid_argument);
}

// aabb() works on raw doubles for speed; the Eigen expressions it replaced are the reference.
// Bit-identical boxes keep every plan's bytes (the goldens), and each box must hold its shape.
TEST_CASE("aabb() equals its Eigen form bit for bit and contains the shape", "[geometry]") {
  std::mt19937_64 rng(7);
  int differ = 0, outside = 0;
  for (int i = 0; i < kPoses; ++i) {
    const int kind = i % 3;
    const Shape s = tst::randomShape(rng, kind);
    const Pose X = tst::randomRigid(rng);
    const Vec3 c = X.translation();
    Vec3 r = Vec3::Zero();
    double pad = 0.0;
    if (kind == 0) {
      pad = std::get<Sphere>(s).radius;
    } else if (kind == 1) {
      r = X.linear().cwiseAbs() * std::get<Box>(s).half_extents;
    } else {
      const auto& cap = std::get<Capsule>(s);
      r = (X.linear().col(2) * cap.half_length).cwiseAbs();
      pad = cap.radius;
    }
    const Vec3 lo = (c.array() - r.array() - pad).matrix();
    const Vec3 hi = (c.array() + r.array() + pad).matrix();
    const Aabb b = aabb(s, X);
    if (std::memcmp(b.min.data(), lo.data(), sizeof(Vec3)) != 0 ||
        std::memcmp(b.max.data(), hi.data(), sizeof(Vec3)) != 0)
      ++differ;
    // A point of the shape pushed as far as it goes along each axis lies in the box.
    for (int a = 0; a < 3; ++a) {
      for (double sign : {-1.0, 1.0}) {
        Vec3 p = c;
        if (kind == 1) {
          const Vec3 d = X.linear().transpose() * (sign * Vec3::Unit(a));
          p += X.linear() * d.cwiseSign().cwiseProduct(std::get<Box>(s).half_extents);
        } else if (kind == 2) {
          const auto& cap = std::get<Capsule>(s);
          const double z = X.linear()(a, 2) * sign >= 0 ? cap.half_length : -cap.half_length;
          p += X.linear().col(2) * z + sign * cap.radius * Vec3::Unit(a);
        } else {
          p += sign * pad * Vec3::Unit(a);
        }
        if (p[a] < b.min[a] - 1e-12 || p[a] > b.max[a] + 1e-12) ++outside;
      }
    }
  }
  CHECK(differ == 0);
  CHECK(outside == 0);
}

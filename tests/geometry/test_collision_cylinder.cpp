// Cylinder pairs (issue 18): symmetry, rigid-motion invariance, nearly touching pairs (random
// and the contact features a resting or sliding cylinder meets: cap on a face, rim on an edge,
// side along a side), hand-computed cases and the exact bounding box.
//
// Bands. The GJK/EPA pairs (cylinder-box, cylinder-cylinder, capsule-cylinder) stop at
// 1e-12 x size (GJK) and 1e-11 x size (EPA) (kernels_cylinder.hpp); next to touching GJK can
// stall on rounding and the EPA bound takes over (seen within 3.4e-9 of the gap). So
// distances must agree to kBand = 1e-8 and booleans must follow the sign of every gap of
// 1e-9 or more. Sphere-cylinder and cylinder-half-space are closed form (1e-12).
#include <catch2/catch.hpp>

#include <cstdio>

#include "ece/geometry/collision.hpp"
#include "random_scenes.hpp"
#include "reference.hpp"

using namespace ece::geometry;
namespace tst = ece::geometry::testing;
namespace ref = ece::geometry::reference;

namespace {

constexpr int kPoses = 100000;
constexpr double kBand = 1e-8;
constexpr int kCyl = 4;

Pose at(double x, double y, double z) {
  return Pose(Eigen::Translation3d(x, y, z));
}
Pose rotated(const Vec3& axis, double angle, const Vec3& t) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = t;
  return X;
}

double signedDistance(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb) {
  DistanceResult d;
  return distance(a, Xa, b, Xb, {}, d);
}
bool hits(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb, double m = 0.0) {
  CollisionResult r;
  return collide(a, Xa, b, Xb, {.security_margin = m}, r);
}

}  // namespace

TEST_CASE("cylinder pairs: collide(a, b) equals collide(b, a) flipped", "[geometry][cylinder]") {
  for (int kb : {0, 1, 2, 4}) {
    std::mt19937_64 rng(400 + kb);
    int fails = 0;
    for (int i = 0; i < kPoses; ++i) {
      const Shape a = tst::randomShape(rng, kCyl), b = tst::randomShape(rng, kb);
      const Pose Xa = tst::randomPose(rng, 0.45), Xb = tst::randomPose(rng, 0.45);
      DistanceResult ab, ba;
      distance(a, Xa, b, Xb, {}, ab);
      distance(b, Xb, a, Xa, {}, ba);
      CollisionResult cab, cba;
      const CollisionRequest req{.enable_contact = true};
      collide(a, Xa, b, Xb, req, cab);
      collide(b, Xb, a, Xa, req, cba);
      bool ok = std::abs(ab.distance - ba.distance) <= kBand;
      if (std::abs(ab.distance) > kBand) ok = ok && cab.collision == cba.collision;
      if (kb != kCyl) {  // one kernel underneath: the flip is exact
        ok = ok && ab.distance == ba.distance && ab.normal == -ba.normal &&
             ab.point_on_a == ba.point_on_b && ab.point_on_b == ba.point_on_a &&
             cab.collision == cba.collision;
      }
      fails += !ok;
    }
    INFO("cylinder against kind " << kb);
    CHECK(fails == 0);
  }
}

TEST_CASE("cylinder pairs are invariant under a common rigid transform", "[geometry][cylinder]") {
  const std::pair<int, int> pairs[] = {{4, 0}, {4, 1}, {4, 2}, {4, 3},
                                       {4, 4}, {0, 4}, {1, 4}, {2, 4}};
  for (auto [ka, kb] : pairs) {
    std::mt19937_64 rng(500 + 10 * ka + kb);
    int fails = 0;
    for (int i = 0; i < kPoses / 4; ++i) {
      const Shape a = tst::randomShape(rng, ka), b = tst::randomShape(rng, kb);
      const Pose Xa = tst::randomPose(rng, 0.45), Xb = tst::randomPose(rng, 0.45);
      const Pose T = tst::randomRigid(rng);
      DistanceResult d0, d1;
      distance(a, Xa, b, Xb, {}, d0);
      distance(a, T * Xa, b, T * Xb, {}, d1);
      bool ok = std::abs(d0.distance - d1.distance) <= kBand;
      if (std::abs(d0.distance) > kBand)
        ok = ok && hits(a, Xa, b, Xb) == hits(a, T * Xa, b, T * Xb);
      if (kb != 3) ok = ok && ref::g(a, T * Xa, b, T * Xb, d1.normal) >= d1.distance - kBand;
      fails += !ok;
    }
    INFO("pair " << ka << "-" << kb);
    CHECK(fails == 0);
  }
}

// As test_collision_properties does for the other pairs: slide A along our normal so the gap
// is exactly `gap` (or an overlap of at most |gap|), then classify.
TEST_CASE("nearly touching cylinder pairs are classified by the sign of the gap",
          "[geometry][cylinder]") {
  const double gaps[] = {-1e-6, -1e-7, -1e-8, -1e-9, 1e-9, 1e-8, 1e-7, 1e-6};
  const std::pair<int, int> pairs[] = {{4, 0}, {4, 1}, {4, 2}, {4, 3},
                                       {4, 4}, {0, 4}, {1, 4}, {2, 4}};
  for (auto [ka, kb] : pairs) {
    std::mt19937_64 rng(600 + 10 * ka + kb);
    int fails = 0;
    for (int i = 0; i < 20000; ++i) {
      const Shape a = tst::randomShape(rng, ka), b = tst::randomShape(rng, kb);
      Pose Xa = tst::randomPose(rng, 0.45);
      const Pose Xb = tst::randomPose(rng, 0.45);
      DistanceResult d;
      distance(a, Xa, b, Xb, {}, d);
      const double gap = gaps[i % 8];
      Xa.translation() += (gap - d.distance) * d.normal;
      DistanceResult e;
      distance(a, Xa, b, Xb, {}, e);
      bool ok = hits(a, Xa, b, Xb, 2 * std::abs(gap));
      if (gap > 0)
        ok = ok && !hits(a, Xa, b, Xb) && std::abs(e.distance - gap) <= kBand;
      else
        ok = ok && hits(a, Xa, b, Xb) && e.distance <= kBand && e.distance >= gap - kBand;
      fails += !ok;
    }
    INFO("pair " << ka << "-" << kb);
    CHECK(fails == 0);
  }
}

// A pose where GJK stalls 4.25e-8 above the distance (box corner against the cylinder's rim,
// 1e-6 apart): D's support points near the normal are the far corners of the box's face, so
// no new point lowers |v| beyond rounding. Found by the case above under clang; the
// alternating projections that polish a stalled GJK (gjk.hpp) reach the pair. The reference
// certifies sd >= g(n) for its best direction; ours must be a real pair's distance within
// 1e-9 of it, with a normal that certifies it to 1e-9.
TEST_CASE("a stalled GJK next to a box corner is polished to the distance",
          "[geometry][cylinder]") {
  const Box box{{0x1.07f3a50a2fec3p-2, 0x1.57fdbf7d71ca9p-2, 0x1.d9ff2a639ec07p-6}};
  const Cylinder cyl{0x1.80896e5b26392p-2, 0x1.3570702c7a45ap-4};
  const double xa[12] = {0x1.c08d5cb0c0003p-1,  0x1.7669fca3e4c68p-5,  -0x1.eb84712f4973dp-2,
                         -0x1.79050d93c1fa8p-5, 0x1.466d8eaf86bdcp-2,  -0x1.9a84b369f32d2p-1,
                         0x1.02ce0096aceb6p-1,  0x1.67fb2f3b62da3p-2,  -0x1.7270315862395p-2,
                         -0x1.31135548b8fb4p-1, -0x1.6f1b21a7d064ap-1, 0x1.bfc84d24f10a4p-4};
  const double xb[12] = {-0x1p+0,
                         -0x1.1a62633145c07p-53,
                         0.0,
                         -0x1.6eb91e97daf04p-3,
                         0x1.1a62633145c07p-53,
                         -0x1p+0,
                         0.0,
                         0x1.23901d78ed10dp-2,
                         0.0,
                         0.0,
                         0x1p+0,
                         -0x1.1f1c1a1c8e53dp-2};
  auto pose = [](const double* m) {
    Pose X = Pose::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) X.matrix()(r, c) = m[4 * r + c];
    return X;
  };
  const Pose Xa = pose(xa), Xb = pose(xb);
  std::mt19937_64 rng(7);
  const double best = ref::DirectionSearch(256).maximise(box, Xa, cyl, Xb, rng);
  DistanceResult d;
  distance(box, Xa, cyl, Xb, {}, d);
  CHECK(best > 1e-6 - 1e-9);
  CHECK(d.distance >= best);  // a real pair: an upper bound
  CHECK(d.distance - best <= 1e-9);
  CHECK(std::abs((d.point_on_a - d.point_on_b).norm() - d.distance) <= 1e-12);
  CHECK(ref::g(box, Xa, cyl, Xb, d.normal) >= d.distance - 1e-9);
  CHECK_FALSE(hits(box, Xa, cyl, Xb));
  CHECK(hits(box, Xa, cyl, Xb, 2e-6));
}

// The features a cylinder meets in a planar scene, 1e-6 apart or 1e-6 deep, with the answer
// known by hand: distance to kBand, boolean by sign, normal out of B.
TEST_CASE("cylinder contact features at +-1e-6", "[geometry][cylinder]") {
  const Cylinder cyl{0.2, 0.3};
  const Box box{{0.5, 0.5, 0.5}};
  const Pose I = Pose::Identity();
  for (double gap : {1e-6, -1e-6}) {
    INFO("gap " << gap);
    // Cap on a face: standing on the box's top.
    const Pose standing = at(0.1, -0.2, 0.5 + 0.3 + gap);
    CHECK(signedDistance(cyl, standing, box, I) == Approx(gap).margin(kBand));
    CHECK(hits(cyl, standing, box, I) == (gap < 0));
    CollisionResult r;
    if (gap < 0) {
      REQUIRE(collide(cyl, standing, box, I, {.enable_contact = true}, r));
      CHECK(r.contact.normal.isApprox(Vec3::UnitZ(), 1e-9));
      CHECK(r.contact.penetration_depth == Approx(1e-6).margin(kBand));
    }
    // Side on a face: lying along x on the top face.
    const Pose lying = rotated(Vec3::UnitY(), std::numbers::pi / 2, Vec3(0, 0.1, 0.5 + 0.2 + gap));
    CHECK(signedDistance(cyl, lying, box, I) == Approx(gap).margin(kBand));
    CHECK(hits(cyl, lying, box, I) == (gap < 0));
    // Rim on an edge: axis in the xz plane at 45 degrees over the box's +x top edge, the rim
    // point nearest the edge straight above it along the diagonal (1, 0, 1)/sqrt(2).
    const double s = std::sqrt(0.5);
    const Vec3 edge(0.5, 0.0, 0.5), diag(s, 0.0, s);
    // The rim point of the lower cap extreme along -diag is at -h a - r e with a = diag:
    // centre = edge + (gap + h) diag, so the lowest cap lies gap above the edge along diag
    // and the rim circle's nearest point to the edge line is the cap centre's offset along y.
    const Pose rim = rotated(Vec3::UnitY(), std::numbers::pi / 4, edge + (gap + 0.3) * diag);
    CHECK(signedDistance(cyl, rim, box, I) == Approx(gap).margin(kBand));
    CHECK(hits(cyl, rim, box, I) == (gap < 0));
    // Side along a side: two parallel cylinders along z, axes 2r + gap apart.
    const Cylinder other{0.15, 0.4};
    const Pose beside = at(0.2 + 0.15 + gap, 0.0, 0.1);
    CHECK(signedDistance(cyl, beside, other, I) == Approx(gap).margin(kBand));
    CHECK(hits(cyl, beside, other, I) == (gap < 0));
    // Cap on cap (coaxial), and a capsule's ball on a cylinder's cap rim.
    const Pose above = at(0.05, 0.0, 0.3 + 0.4 + gap);
    CHECK(signedDistance(cyl, above, other, I) == Approx(gap).margin(kBand));
    CHECK(hits(cyl, above, other, I) == (gap < 0));
    const Capsule cap{0.1, 0.2};
    const Vec3 corner(0.15, 0.0, 0.4), out = Vec3(1, 0, 1).normalized();
    const Pose ball(Eigen::Translation3d(corner + (0.1 + gap) * out + Vec3(0, 0, 0.2)));
    CHECK(signedDistance(cap, ball, other, I) == Approx(gap).margin(kBand));
    CHECK(hits(cap, ball, other, I) == (gap < 0));
    // Half-space: a tilted cylinder's lowest rim point.
    const Pose tilted =
        rotated(Vec3::UnitX(), 0.3, Vec3(0, 0, 0.3 * std::cos(0.3) + 0.2 * std::sin(0.3) + gap));
    CHECK(signedDistance(cyl, tilted, HalfSpace{}, I) == Approx(gap).margin(1e-12));
    CHECK(hits(cyl, tilted, HalfSpace{}, I) == (gap < 0));
    // Sphere against the cap rim of a cylinder standing at the origin.
    const Pose sphere = at(0.2 + (0.1 + gap) * s, 0.0, 0.3 + (0.1 + gap) * s);
    CHECK(signedDistance(Sphere{0.1}, sphere, cyl, I) == Approx(gap).margin(1e-12));
    CHECK(hits(Sphere{0.1}, sphere, cyl, I) == (gap < 0));
  }
}

TEST_CASE("cylinder contact normals, depths and points by hand", "[geometry][cylinder]") {
  const Cylinder cyl{0.2, 0.3};
  const Pose I = Pose::Identity();
  CollisionResult r;
  // A sphere inside near the side: pushed out radially (x), depth = r - rho + its radius.
  REQUIRE(collide(Sphere{0.05}, at(0.18, 0, 0), cyl, I, {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(Vec3::UnitX()));
  CHECK(r.contact.penetration_depth == Approx(0.07));
  CHECK(r.contact.point.isApprox(Vec3(0.165, 0, 0)));
  // The same sphere from the cylinder's side of the call: the normal flips.
  REQUIRE(collide(cyl, I, Sphere{0.05}, at(0.18, 0, 0), {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(-Vec3::UnitX()));
  // Near the cap: pushed out along +z.
  REQUIRE(collide(Sphere{0.05}, at(0, 0.05, 0.28), cyl, I, {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(Vec3::UnitZ()));
  CHECK(r.contact.penetration_depth == Approx(0.07));
  // A box pressed 0.01 into the side of a lying cylinder: out along the box's face normal.
  const Pose lying = rotated(Vec3::UnitX(), std::numbers::pi / 2, Vec3::Zero());  // axis -y
  REQUIRE(collide(Box{{0.1, 0.1, 0.1}}, at(0, 0, 0.29), cyl, lying, {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(Vec3::UnitZ(), 1e-9));
  CHECK(r.contact.penetration_depth == Approx(0.01).margin(1e-10));
  // Two crossing cylinders pressed 0.02 together along z.
  const Cylinder rod{0.1, 0.5};
  const Pose along_x = rotated(Vec3::UnitY(), std::numbers::pi / 2, Vec3(0, 0, 0.18));
  REQUIRE(collide(rod, along_x, rod, lying, {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(Vec3::UnitZ(), 1e-9));
  CHECK(r.contact.penetration_depth == Approx(0.02).margin(1e-10));
  // EPA's witness points come from its nearest face: to ~1e-7 here (the depth to 1e-11).
  CHECK((r.contact.point - Vec3(0, 0, 0.09)).norm() < 1e-6);
  // Half-space: a cylinder lying 0.01 deep, normal the plane's, point the side's middle line.
  REQUIRE(collide(cyl, rotated(Vec3::UnitY(), std::numbers::pi / 2, Vec3(0.3, 0.4, 0.19)),
                  HalfSpace{}, I, {.enable_contact = true}, r));
  CHECK(r.contact.normal.isApprox(Vec3::UnitZ()));
  CHECK(r.contact.penetration_depth == Approx(0.01));
  CHECK(r.contact.point.isApprox(Vec3(0.3, 0.4, -0.005)));
  // Far apart: the bounding balls decide, and a margin reaches exactly the gap.
  CHECK_FALSE(hits(cyl, at(5, 0, 0), Box{{0.5, 0.5, 0.5}}, I));
  CHECK(signedDistance(cyl, at(5, 0, 0), Box{{0.5, 0.5, 0.5}}, I) == Approx(4.3).margin(1e-10));
  CHECK(hits(cyl, at(5, 0, 0), Box{{0.5, 0.5, 0.5}}, I, 4.3 + 1e-9));
  CHECK_FALSE(hits(cyl, at(5, 0, 0), Box{{0.5, 0.5, 0.5}}, I, 4.3 - 1e-9));
}

// The exact box: along world axis i the extreme point is the rim point c + h sign(a_i) a +
// r (e_i - a_i a) / |e_i - a_i a|; the box must reach it and hold every sampled rim point.
TEST_CASE("aabb of a cylinder is exact", "[geometry][cylinder]") {
  std::mt19937_64 rng(8);
  int loose = 0, outside = 0;
  for (int i = 0; i < kPoses; ++i) {
    const auto cyl = std::get<Cylinder>(tst::randomShape(rng, kCyl));
    const Pose X = i % 4 == 0 ? tst::randomPose(rng, 0.45) : tst::randomRigid(rng);
    const Aabb b = aabb(cyl, X);
    const Vec3 a = X.linear().col(2), c = X.translation();
    for (int k = 0; k < 3; ++k) {
      const Vec3 radial = Vec3::Unit(k) - a[k] * a;
      const double rl = radial.norm();
      Vec3 p = c + cyl.half_length * (a[k] >= 0 ? 1.0 : -1.0) * a;
      // Tightness where the rim point is well defined: with |a_k| within 1e-16 of 1 the box
      // adds r sqrt(1 - a_k^2) ~ 1e-8 r (conservative), the rounding of a unit axis.
      if (rl < 1e-6) continue;
      p += cyl.radius / rl * radial;
      if (std::abs(p[k] - b.max[k]) > 1e-12) ++loose;
      if (std::abs((2 * c - p)[k] - b.min[k]) > 1e-12) ++loose;
    }
    for (int j = 0; j < 32; ++j) {
      const double t = j * std::numbers::pi / 16;
      for (double z : {-cyl.half_length, cyl.half_length}) {
        const Vec3 q = X * Vec3(cyl.radius * std::cos(t), cyl.radius * std::sin(t), z);
        if ((q - b.max).maxCoeff() > 1e-12 || (b.min - q).maxCoeff() > 1e-12) ++outside;
      }
    }
  }
  CHECK(loose == 0);
  CHECK(outside == 0);
}

// Random-pose comparison of every kernel with the independent reference (reference.hpp).
//
// Tolerance band: kTol = 1e-6 absolute on distances, for shapes of size 0.02 .. 1. The kernels
// are exact up to rounding (~1e-12 here); the band covers the reference, whose direction
// search converges to ~1e-9, and the 1e-7 tie tolerance used to pick a contact feature.
// Boolean results may differ from the reference only when |distance| <= kTol.
#include <catch2/catch.hpp>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "ece/geometry/collision.hpp"
#include "random_scenes.hpp"
#include "reference.hpp"

using namespace ece::geometry;
namespace ref = ece::geometry::reference;
namespace tst = ece::geometry::testing;

namespace {

constexpr double kTol = 1e-6;
#ifdef ECE_GEOMETRY_TEST_SCALE
constexpr int kPoses = ECE_GEOMETRY_TEST_SCALE;
#else
constexpr int kPoses = 100000;
#endif

struct Failures {
  std::map<std::string, int> count;
  std::string first;
  double max_ref_gap = 0.0;
  int colliding = 0;
  int search_short = 0;  // reference search stopped in a local maximum (not a kernel error)
  void fail(const std::string& what, const std::string& detail) {
    if (count[what]++ == 0) first += what + ": " + detail + "\n";
  }
  int total() const {
    int t = 0;
    for (auto& [k, v] : count) t += v;
    return t;
  }
};

std::string describe(const Shape& s, const Pose& X) {
  std::ostringstream o;
  o.precision(17);
  std::visit(
      [&](const auto& v) {
        using S = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<S, Sphere>)
          o << "Sphere{" << v.radius << "}";
        else if constexpr (std::is_same_v<S, Box>)
          o << "Box{" << v.half_extents.transpose() << "}";
        else if constexpr (std::is_same_v<S, Capsule>)
          o << "Capsule{" << v.radius << "," << v.half_length << "}";
        else if constexpr (std::is_same_v<S, Cylinder>)
          o << "Cylinder{" << v.radius << "," << v.half_length << "}";
        else
          o << "HalfSpace{" << v.normal.transpose() << "; " << v.offset << "}";
      },
      s);
  o << " at t=[" << X.translation().transpose() << "] R=[" << X.linear().row(0) << "; "
    << X.linear().row(1) << "; " << X.linear().row(2) << "]";
  return o.str();
}

/// Every check for one placed pair. `search` runs the reference direction search.
void checkPair(const Shape& a, const Pose& Xa, const Shape& b, const Pose& Xb,
               const ref::DirectionSearch& search, std::mt19937_64& rng, Failures& f) {
  auto where = [&](double ours, double theirs) {
    std::ostringstream o;
    o.precision(17);
    o << "ours " << ours << " ref " << theirs << " | A " << describe(a, Xa) << " | B "
      << describe(b, Xb);
    return o.str();
  };
  DistanceResult d;
  distance(a, Xa, b, Xb, DistanceRequest{}, d);
  const bool hs = std::holds_alternative<HalfSpace>(b);
  if (std::abs(d.normal.norm() - 1.0) > 1e-9) f.fail("normal not unit", where(d.distance, 0));

  // Reference. Separated pairs are certified two-sidedly below (a normal that attains the
  // distance and two witness points that realise it), so the direction search, the costly
  // part, runs where only it can find an error: penetrating or nearly touching pairs.
  double rd = d.distance;
  if (hs)
    rd = ref::halfSpaceDistance(a, Xa, std::get<HalfSpace>(b), Xb);
  else if (d.distance <= kTol)
    rd = search.maximise(a, Xa, b, Xb, rng);
  // rd <= true distance always. rd > ours means a direction separates A better than our
  // normal: we over-report the depth. rd < ours only means the search missed the global
  // maximum; the certificate below then proves ours is attained, so it is counted apart.
  f.max_ref_gap = std::max(f.max_ref_gap, rd - d.distance);
  if (rd > d.distance + kTol) f.fail("distance vs reference", where(d.distance, rd));
  if (rd < d.distance - kTol) ++f.search_short;
  if (rd <= 0) ++f.colliding;

  // Certificate: our normal attains our distance, i.e. moving A by the depth along the
  // normal separates it (and a separated pair is at least that far apart).
  if (!hs) {
    const double gn = ref::g(a, Xa, b, Xb, d.normal);
    if (gn < d.distance - kTol) f.fail("normal does not certify distance", where(d.distance, gn));
  } else {
    const Vec3 n = Xb.linear() * std::get<HalfSpace>(b).normal;
    if ((n - d.normal).norm() > 1e-12) f.fail("half-space normal", where(d.distance, 0));
  }
  // Witness points: on their shapes; when separated they realise the distance along n.
  if (!ref::contains(a, Xa, d.point_on_a, kTol) || !ref::contains(b, Xb, d.point_on_b, kTol)) {
    if (d.distance > 0 || hs) f.fail("witness point outside its shape", where(d.distance, 0));
  }
  if (d.distance > 0) {
    const Vec3 gap = d.point_on_a - d.point_on_b;
    // GJK pairs (a cylinder against a box, capsule or cylinder): the witness pair is a real
    // pair within 1e-12 of the distance, the normal the best certified direction; near a flat
    // contact the two can differ by ~1e-5 rad, so the pair must realise the distance along n
    // (and in length) rather than be d n exactly.
    const bool gjk = (std::holds_alternative<Cylinder>(a) || std::holds_alternative<Cylinder>(b)) &&
                     !std::holds_alternative<Sphere>(a) && !std::holds_alternative<Sphere>(b) &&
                     !hs;
    if (gjk ? std::abs(gap.norm() - d.distance) > kTol || gap.dot(d.normal) < d.distance - kTol
            : (gap - d.distance * d.normal).norm() > kTol)
      f.fail("closest points do not realise distance", where(d.distance, gap.norm()));
  }

  // Boolean, contact and margin queries agree with the reference outside the band.
  CollisionResult r;
  const bool hit = collide(a, Xa, b, Xb, CollisionRequest{}, r);
  if (std::abs(rd) > kTol && hit != (rd <= 0)) f.fail("boolean vs reference", where(hit, rd));
  CollisionResult rc;
  const bool hitc = collide(a, Xa, b, Xb, CollisionRequest{.enable_contact = true}, rc);
  if (hitc != hit) {
    if (std::abs(d.distance) > 1e-12) f.fail("contact vs boolean", where(hitc, hit));
  } else if (hitc) {
    if (std::abs(rc.contact.penetration_depth - std::max(0.0, -d.distance)) > 1e-12)
      f.fail("contact depth vs distance", where(rc.contact.penetration_depth, d.distance));
    if (!hs && ref::g(a, Xa, b, Xb, rc.contact.normal) < -rc.contact.penetration_depth - kTol)
      f.fail("moving A by depth along normal does not separate",
             where(rc.contact.penetration_depth, 0));
  }
  const double m = tst::uniform(rng, 0.0, 0.1);
  CollisionResult rm;
  const bool hitm = collide(a, Xa, b, Xb, CollisionRequest{.security_margin = m}, rm);
  if (std::abs(rd - m) > kTol && hitm != (rd <= m))
    f.fail("margin vs reference", where(hitm, rd - m));
  CollisionResult rmc;
  const bool hitmc =
      collide(a, Xa, b, Xb, CollisionRequest{.enable_contact = true, .security_margin = m}, rmc);
  if (std::abs(d.distance - m) > 1e-12 && hitmc != hitm)
    f.fail("margin contact vs boolean", where(hitmc, hitm));
}

void runPair(int ka, int kb, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const ref::DirectionSearch search;
  Failures f;
  for (int i = 0; i < kPoses; ++i) {
    const Shape a = tst::randomShape(rng, ka);
    const Shape b = tst::randomShape(rng, kb);
    const Pose Xa = tst::randomPose(rng, 0.45);
    const Pose Xb = kb == 3 ? tst::randomRigid(rng) : tst::randomPose(rng, 0.45);
    Pose XaHs = Xa;
    if (kb == 3) XaHs.translation() = Xb * (Xa.translation() * 1.5);  // near the plane
    checkPair(a, kb == 3 ? XaHs : Xa, b, Xb, search, rng, f);
  }
  std::printf("%-9s %-9s poses %d colliding %d max(ref-ours) %.3g search-short %d failures %d\n",
              kindName(tst::randomShape(rng, ka)).data(),
              kindName(tst::randomShape(rng, kb)).data(), kPoses, f.colliding, f.max_ref_gap,
              f.search_short, f.total());
  INFO(f.first);
  CHECK(f.total() == 0);
  // A mix: neither almost all colliding nor almost all free.
  CHECK(f.colliding > kPoses / 5);
  CHECK(f.colliding < 4 * kPoses / 5);
}

}  // namespace

TEST_CASE("sphere-sphere matches the reference on random poses", "[geometry]") {
  runPair(0, 0, 1);
}
TEST_CASE("sphere-box matches the reference on random poses", "[geometry]") {
  runPair(0, 1, 2);
}
TEST_CASE("sphere-capsule matches the reference on random poses", "[geometry]") {
  runPair(0, 2, 3);
}
TEST_CASE("box-box matches the reference on random poses", "[geometry]") {
  runPair(1, 1, 4);
}
TEST_CASE("capsule-box matches the reference on random poses", "[geometry]") {
  runPair(2, 1, 5);
}
TEST_CASE("capsule-capsule matches the reference on random poses", "[geometry]") {
  runPair(2, 2, 6);
}
TEST_CASE("box-sphere matches the reference on random poses", "[geometry]") {
  runPair(1, 0, 7);
}
TEST_CASE("box-capsule matches the reference on random poses", "[geometry]") {
  runPair(1, 2, 8);
}
TEST_CASE("capsule-sphere matches the reference on random poses", "[geometry]") {
  runPair(2, 0, 9);
}
TEST_CASE("sphere-halfspace matches the reference on random poses", "[geometry]") {
  runPair(0, 3, 10);
}
TEST_CASE("box-halfspace matches the reference on random poses", "[geometry]") {
  runPair(1, 3, 11);
}
TEST_CASE("capsule-halfspace matches the reference on random poses", "[geometry]") {
  runPair(2, 3, 12);
}
// Cylinder pairs (issue 18): sphere-cylinder and cylinder-half-space are closed form, the
// others GJK/EPA; the same checks and band hold (their stated precision is 1e-11 x size).
TEST_CASE("sphere-cylinder matches the reference on random poses", "[geometry][cylinder]") {
  runPair(0, 4, 13);
}
TEST_CASE("cylinder-sphere matches the reference on random poses", "[geometry][cylinder]") {
  runPair(4, 0, 14);
}
TEST_CASE("cylinder-box matches the reference on random poses", "[geometry][cylinder]") {
  runPair(4, 1, 15);
}
TEST_CASE("box-cylinder matches the reference on random poses", "[geometry][cylinder]") {
  runPair(1, 4, 16);
}
TEST_CASE("capsule-cylinder matches the reference on random poses", "[geometry][cylinder]") {
  runPair(2, 4, 17);
}
TEST_CASE("cylinder-capsule matches the reference on random poses", "[geometry][cylinder]") {
  runPair(4, 2, 18);
}
TEST_CASE("cylinder-cylinder matches the reference on random poses", "[geometry][cylinder]") {
  runPair(4, 4, 19);
}
TEST_CASE("cylinder-halfspace matches the reference on random poses", "[geometry][cylinder]") {
  runPair(4, 3, 20);
}

// Cross-check with FCL 0.7 on random poses: booleans for every pair, distances where FCL
// computes them (not against half-spaces).
//
// Bands: booleans may differ only when |our distance| <= 1e-6 (FCL's GJK/EPA-based pairs
// stop at ~1e-6 tolerance). Cylinders (issue 18): FCL has sphere-cylinder and
// cylinder-half-space in closed form, the other cylinder pairs through libccd, as above. Distances:
// FCL's sphere-*, capsule-capsule are closed form and must match to 1e-9. Box-box and capsule-box
// run libccd GJK, which stops early: its value is the length between two points on the shapes, an
// upper bound, so ours (certified exact in test_collision_random) may never exceed it by more than
// 1e-9, and at most 0.5% of the poses may differ by more than 1e-4 (we observed up to 0.25 on
// box-box with FCL 0.7).
#include <catch2/catch.hpp>

#include <cstdio>

#include "ece/geometry/collision.hpp"
#include "fcl_shapes.hpp"
#include "random_scenes.hpp"

using namespace ece::geometry;
namespace tst = ece::geometry::testing;

namespace {

constexpr int kPoses = 100000;
constexpr fcl::GJKSolverType kSolver = fcl::GST_LIBCCD;  // FCL's default

void runPair(int ka, int kb, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int bool_fail = 0, dist_fail = 0, compared = 0, colliding = 0, far = 0;
  double max_gap = 0.0;
  std::string first;
  for (int i = 0; i < kPoses; ++i) {
    const Shape a = tst::randomShape(rng, ka), b = tst::randomShape(rng, kb);
    Pose Xa = tst::randomPose(rng, 0.45);
    const Pose Xb = kb == 3 ? tst::randomRigid(rng) : tst::randomPose(rng, 0.45);
    if (kb == 3) Xa.translation() = Xb * (Xa.translation() * 1.5);
    fcl::CollisionObjectd oa(tst::toFcl(a), Xa), ob(tst::toFcl(b), Xb);
    DistanceResult d;
    distance(a, Xa, b, Xb, {}, d);
    CollisionResult r;
    const bool ours = collide(a, Xa, b, Xb, {}, r);
    colliding += ours;
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    const bool theirs = fcl::collide(&oa, &ob, creq, cres) > 0;
    if (ours != theirs && std::abs(d.distance) > 1e-6) {
      if (bool_fail++ == 0)
        first = "boolean: ours " + std::to_string(ours) + " d " + std::to_string(d.distance);
    }
    if (kb == 3 || d.distance <= 1e-6) continue;
    fcl::DistanceRequestd dreq;
    dreq.gjk_solver_type = kSolver;
    fcl::DistanceResultd dres;
    fcl::distance(&oa, &ob, dreq, dres);
    if (dres.min_distance <= 0.0) continue;  // FCL saw a collision within its tolerance
    ++compared;
    const double gap = d.distance - dres.min_distance;
    max_gap = std::max(max_gap, std::abs(gap));
    if (std::abs(gap) > 1e-4) ++far;
    // Closed form in FCL: every sphere pair and capsule-capsule; the rest is libccd GJK.
    const bool gjk = !(ka == 0 || kb == 0 || (ka == 2 && kb == 2));
    if (gjk ? gap > 1e-9 : std::abs(gap) > 1e-9) {
      if (dist_fail++ == 0)
        first += " distance: ours " + std::to_string(d.distance) + " fcl " +
                 std::to_string(dres.min_distance);
    }
  }
  std::printf(
      "%-9s %-9s poses %d colliding %d distances compared %d max|ours-fcl| %.3g (>1e-4: %d)\n",
      kindName(tst::randomShape(rng, ka)).data(), kindName(tst::randomShape(rng, kb)).data(),
      kPoses, colliding, compared, max_gap, far);
  INFO(first);
  CHECK(bool_fail == 0);
  CHECK(dist_fail == 0);
  CHECK(far <= compared / 200);  // GJK pairs: at most 0.5% beyond 1e-4
}

}  // namespace

TEST_CASE("sphere-sphere agrees with FCL", "[geometry][fcl]") {
  runPair(0, 0, 21);
}
TEST_CASE("sphere-box agrees with FCL", "[geometry][fcl]") {
  runPair(0, 1, 22);
}
TEST_CASE("sphere-capsule agrees with FCL", "[geometry][fcl]") {
  runPair(0, 2, 23);
}
TEST_CASE("box-box agrees with FCL", "[geometry][fcl]") {
  runPair(1, 1, 24);
}
TEST_CASE("capsule-box agrees with FCL", "[geometry][fcl]") {
  runPair(2, 1, 25);
}
TEST_CASE("capsule-capsule agrees with FCL", "[geometry][fcl]") {
  runPair(2, 2, 26);
}
TEST_CASE("sphere-halfspace agrees with FCL", "[geometry][fcl]") {
  runPair(0, 3, 27);
}
TEST_CASE("box-halfspace agrees with FCL", "[geometry][fcl]") {
  runPair(1, 3, 28);
}
TEST_CASE("capsule-halfspace agrees with FCL", "[geometry][fcl]") {
  runPair(2, 3, 29);
}
TEST_CASE("sphere-cylinder agrees with FCL", "[geometry][fcl][cylinder]") {
  runPair(0, 4, 30);
}
TEST_CASE("cylinder-box agrees with FCL", "[geometry][fcl][cylinder]") {
  runPair(4, 1, 31);
}
TEST_CASE("capsule-cylinder agrees with FCL", "[geometry][fcl][cylinder]") {
  runPair(2, 4, 32);
}
TEST_CASE("cylinder-cylinder agrees with FCL", "[geometry][fcl][cylinder]") {
  runPair(4, 4, 33);
}
TEST_CASE("cylinder-halfspace agrees with FCL", "[geometry][fcl][cylinder]") {
  runPair(4, 3, 34);
}

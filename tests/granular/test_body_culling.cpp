// Body culling and the clump fast paths of World's stepper (docs/granular.md, "Cylinder speed"):
// culling never drops a member's body contact, and a scene steps to the same bits it did before
// the fast paths existed.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "ece/granular/clump_presets.hpp"
#include "ece/granular/world.hpp"

using namespace ece::granular;

namespace {

// Independent reference: does a sphere overlap an axis-aligned box or lie below a plane?
bool overlapsBox(const Vec3& x, double r, const Vec3& c, const Vec3& h) {
  const Vec3 d = ((x - c).cwiseAbs() - h).cwiseMax(0.0);
  return d.squaredNorm() < r * r;
}

// FNV-1a over the bytes of every state variable the stepper writes.
std::uint64_t stateHash(const World& w) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const double* p, int n) {
    for (int k = 0; k < n; ++k) {
      std::uint64_t bits;
      std::memcpy(&bits, p + k, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
  };
  for (const Grain& g : w.grains()) {
    mix(g.x.data(), 3);
    mix(g.v.data(), 3);
    mix(g.w.data(), 3);
  }
  for (const Clump& c : w.clumps()) {
    mix(c.q.coeffs().data(), 4);
    mix(c.L.data(), 3);
    mix(c.w.data(), 3);
  }
  return h;
}

}  // namespace

TEST_CASE("body culling keeps every member's contact with boxes and the floor",
          "[granular][clump]") {
  const ObjectPreset o = cylinderPreset();
  const ClumpModel m = makeClump(o.shape, o.mass, o.name);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 box_c(0.06, 0, 0.05), box_h(0.02, 0.1, 0.05);
  int touching_box = 0, culled_checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    World w({.rule = CombineRule::Physical, .gravity = Vec3::Zero(), .dt = 1e-6});
    const int mat = w.addMaterial(tennisBall(0.06));
    const int fl = w.addMaterial(rigidSurface("floor"));
    const int floor = w.addHalfSpace({0, 0, 0}, {0, 0, 1}, fl);
    const int box = w.addBox(box_c, Mat3::Identity(), box_h, fl);
    // centres from well clear of both bodies to just touching or slightly inside them
    const Vec3 x(0.06 + 0.07 * u(rng), 0.03 * u(rng), 0.035 + 0.035 * u(rng));
    const Eigen::Quaterniond q(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized());
    w.addClump(m, mat, x, q);
    w.step();  // the forces after the drift see the members where grains() has them now
    int expect_box = 0, expect_floor = 0;
    for (const Grain& g : w.grains()) {
      expect_box += overlapsBox(g.x, g.radius, box_c, box_h) ? 1 : 0;
      expect_floor += g.x.z() < g.radius ? 1 : 0;
    }
    INFO("trial " << trial);
    CHECK(w.body(box).contacts == expect_box);
    CHECK(w.body(floor).contacts == expect_floor);
    touching_box += expect_box > 0 ? 1 : 0;
    culled_checked += expect_box == 0 ? 1 : 0;
  }
  // both sides of the culling decision were exercised
  CHECK(touching_box > 30);
  CHECK(culled_checked > 30);
}

TEST_CASE("a clump scene with a moving paddle steps to recorded bits", "[granular][clump]") {
  // Recorded with the stepper before body culling, the velocity-only second sync and the
  // one-sub-step shortcut (main f9d942e); those only skip work whose result is known, so the
  // bits must not move. IEEE double without FMA contraction (the build sets no -march), so g++
  // and clang agree.
  World w({.rule = CombineRule::PyBullet});
  const int mat = w.addMaterial(tennisBall(0.06));
  const int surf = w.addMaterial(rigidSurface("bin"));
  w.addHalfSpace({0, 0, 0}, {0, 0, 1}, surf);
  w.addBox({-0.02, 0, 0.05}, Mat3::Identity(), {0.02, 0.2, 0.05}, surf);
  const int paddle = w.addBox({0.25, 0, 0.03}, Mat3::Identity(), {0.005, 0.08, 0.03}, surf, true);
  const ClumpModel cyl = makeClump(cylinderPreset().shape, 0.045, "cylinder");
  const ClumpModel lime = makeClump(limePreset().shape, 0.087, "lime");
  for (int k = 0; k < 4; ++k) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5 + k, Vec3(1, k, 2).normalized()));
    w.addClump(k % 2 ? cyl : lime, mat, {0.03 + 0.05 * k, 0.01 * k, 0.05 + 0.01 * k}, q);
  }
  for (int k = 0; k < 3; ++k) w.addGrain({0.05 + 0.05 * k, -0.07, 0.04}, 0.02, mat);
  w.finalize();
  for (int s = 0; s < 6000; ++s) {
    const double t = w.time();
    const double vx = t > 0.2 ? -0.3 : 0.0;  // the paddle sweeps the pile toward the wall
    w.setKinematicState(paddle, w.body(paddle).center, Mat3::Identity(), {vx, 0, 0}, Vec3::Zero());
    w.step();
  }
  CHECK(w.newContacts() > 20);
  CHECK(stateHash(w) == 0x9cecfb4914da74fbull);
}

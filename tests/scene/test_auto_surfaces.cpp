// "auto" surfaces through the broad phase against their straightforward definition: a scan of
// every obstacle per sample and a sphere trace per ray (the O(n²) form of surfaces.hpp before
// the fast paths). The fast paths must give the very same surfaces, bit for bit.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "ece/io/scene_io.hpp"
#include "ece/scene/scene.hpp"
#include "ece/scene/surfaces.hpp"

using namespace ece;
using geometry::Pose;
using geometry::Vec3;

namespace {

double scanOthers(const std::vector<scene::Obstacle>& obs, int self, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(obs.size()); ++i)
    if (i != self)
      best = std::min(best, scene::detail::pointSignedDistance(obs[i].shape, obs[i].pose, p));
  return best;
}

geometry::Aabb sceneBounds(const std::vector<scene::Obstacle>& obs) {
  geometry::Aabb b;
  for (const auto& o : obs) {
    const geometry::Aabb a = geometry::aabb(o.shape, o.pose);
    if (a.min.allFinite() && a.max.allFinite()) b.extend(a);
  }
  return b;
}

bool traceEscapes(const std::vector<scene::Obstacle>& obs, int self, const geometry::Aabb& bounds,
                  Vec3 p, const Vec3& dir) {
  for (int it = 0; it < 10000; ++it) {
    if ((p.array() < bounds.min.array()).any() || (p.array() > bounds.max.array()).any())
      return true;
    const double d = scanOthers(obs, self, p);
    if (d < 1e-6) return false;
    p += std::max(d, 1e-4) * dir;
  }
  return false;
}

// The rules of surfaces.hpp, written out once more without any index.
std::vector<scene::Surface> definition(const std::vector<scene::Obstacle>& obs, bool planar) {
  const geometry::Aabb bounds = sceneBounds(obs);
  std::vector<scene::Surface> out;
  for (int i = 0; i < static_cast<int>(obs.size()); ++i) {
    if (std::holds_alternative<geometry::HalfSpace>(obs[i].shape)) {
      out.push_back(scene::halfSpacePlane(obs, i));
      continue;
    }
    if (!std::holds_alternative<geometry::Box>(obs[i].shape)) continue;
    for (int face = 0; face < 6; ++face) {
      scene::Surface f = scene::boxFace(obs, i, face);
      if (planar && std::abs(f.normal.z()) > 0.5) continue;
      const Vec3 u = f.polygon[1] - f.polygon[0], v = f.polygon[3] - f.polygon[0];
      bool exposed = false, inward = false;
      if (planar) {
        const bool u_in = std::abs(u.z()) < std::abs(v.z());
        const Vec3 e = u_in ? u : v, base = f.polygon[0] + 0.5 * (u_in ? v : u) + 1e-4 * f.normal;
        const int n = std::max(20, static_cast<int>(std::ceil(e.norm() / 0.005)));
        Vec3 dir = f.normal;
        dir.z() = 0;
        dir.normalize();
        int free_samples = 0;
        for (int a = 0; a < n; ++a) {
          const Vec3 p = base + (a + 0.5) / n * e;
          if (scanOthers(obs, i, p) < 0) continue;
          ++free_samples;
          inward = inward || !traceEscapes(obs, i, bounds, p, dir);
        }
        exposed = free_samples * e.norm() / n >= 0.02;
      } else {
        for (int a = 0; a < 20 && !exposed; ++a)
          for (int b = 0; b < 20 && !exposed; ++b)
            exposed = scanOthers(obs, i,
                                 f.polygon[0] + (a + 0.5) / 20 * u + (b + 0.5) / 20 * v +
                                     1e-4 * f.normal) >= 0;
      }
      if (!exposed || (planar && !inward)) continue;
      if (!planar) {
        int axis = 0;
        const double m = f.normal.cwiseAbs().maxCoeff(&axis);
        if (m > 1 - 1e-9 && (f.normal[axis] > 0 ? f.point[axis] >= bounds.max[axis] - 1e-9
                                                : f.point[axis] <= bounds.min[axis] + 1e-9))
          continue;
      }
      out.push_back(std::move(f));
    }
  }
  return out;
}

// Boxes of a planar (yawed only, z 0..1) or 3-D scene; `snap` puts centres and sizes on a
// 5 cm grid so that faces abut exactly (walls of a maze), else uniform clutter. Some spheres,
// a capsule and, in 3-D, a floor half-space take part in the distances.
std::vector<scene::Obstacle> randomObstacles(std::mt19937_64& rng, int n, bool planar, bool snap) {
  const double side = std::sqrt(static_cast<double>(n)) * 0.3;
  std::uniform_real_distribution<double> u(0.0, side), s(0.04, 0.4), a(-3.14159, 3.14159);
  auto grid = [&](double x) { return snap ? 0.05 * std::round(x / 0.05) : x; };
  std::vector<scene::Obstacle> obs;
  for (int i = 0; i < n; ++i) {
    Pose X = Pose::Identity();
    X.translation() = Vec3(grid(u(rng)), grid(u(rng)), planar ? 0.5 : grid(u(rng)));
    if (!snap)
      X.linear() = io::rotationRpy(planar ? Vec3(0, 0, a(rng)) : Vec3(a(rng), a(rng), a(rng)));
    geometry::Shape shape = geometry::Box{
        Vec3(grid(s(rng)) + 0.05, grid(s(rng)) + 0.05, planar ? 0.5 : grid(s(rng)) + 0.05)};
    if (i % 17 == 5) shape = geometry::Sphere{s(rng)};
    if (i % 23 == 7) shape = geometry::Capsule{0.5 * s(rng), s(rng)};
    obs.push_back({std::string("o").append(std::to_string(i)), shape, X});
  }
  if (!planar) obs.push_back({"floor", geometry::HalfSpace{Vec3::UnitZ(), -0.1}, Pose::Identity()});
  return obs;
}

bool sameSurfaces(const std::vector<scene::Surface>& a, std::span<const scene::Surface> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].name != b[k].name || a[k].obstacle != b[k].obstacle || a[k].normal != b[k].normal ||
        a[k].point != b[k].point || a[k].polygon != b[k].polygon)
      return false;
  return true;
}

}  // namespace

TEST_CASE("insideOther is exactly clearance(p, skip) < 0, near faces too", "[scene][surfaces]") {
  std::mt19937_64 rng(41);
  for (bool planar : {true, false}) {
    const auto obs = randomObstacles(rng, 200, planar, !planar);
    const scene::Scene sc("s", obs, {});
    std::uniform_int_distribution<int> pick(0, static_cast<int>(obs.size()) - 1);
    std::uniform_real_distribution<double> t(-0.1, 1.1), push(-2e-4, 2e-4);
    int inside = 0;
    for (int q = 0; q < 20000; ++q) {
      // Points on and just off face samples, where abutting boxes make the answer delicate.
      const int i = pick(rng);
      if (!std::holds_alternative<geometry::Box>(obs[i].shape)) continue;
      const scene::Surface f = scene::boxFace(obs, i, q % 6);
      const Vec3 p = f.polygon[0] + t(rng) * (f.polygon[1] - f.polygon[0]) +
                     t(rng) * (f.polygon[3] - f.polygon[0]) +
                     (q % 3 == 0 ? 1e-4 : push(rng)) * f.normal;
      const int skip = q % 5 == 0 ? -1 : i;
      const bool want = scanOthers(obs, skip, p) < 0;
      REQUIRE(sc.insideOther(p, skip) == want);
      REQUIRE((sc.clearance(p, skip) < 0) == want);
      inside += want;
    }
    REQUIRE(inside > 1000);
  }
}

TEST_CASE("rayEscapes equals the sphere trace, and both shortcuts decide", "[scene][surfaces]") {
  std::mt19937_64 rng(43);
  int crossed = 0, clear = 0, escaped = 0, blocked = 0;
  for (bool planar : {true, false}) {
    const auto obs = randomObstacles(rng, 150, planar, planar);
    const scene::Scene sc("s", obs, {});
    const geometry::Aabb& bounds = sc.bounds();
    REQUIRE(bounds.min == sceneBounds(obs).min);
    REQUIRE(bounds.max == sceneBounds(obs).max);
    std::uniform_real_distribution<double> t(0.0, 1.0), g(-1.0, 1.0);
    for (int q = 0; q < 3000; ++q) {
      const int i = q % static_cast<int>(obs.size());
      if (!std::holds_alternative<geometry::Box>(obs[i].shape)) continue;
      const scene::Surface f = scene::boxFace(obs, i, q % 6);
      const Vec3 p = f.polygon[0] + t(rng) * (f.polygon[1] - f.polygon[0]) +
                     t(rng) * (f.polygon[3] - f.polygon[0]) + 1e-4 * f.normal;
      Vec3 dir = q % 2 ? f.normal : Vec3(g(rng), g(rng), planar ? 0.0 : g(rng));
      if (planar) dir.z() = 0;
      if (dir.norm() < 1e-3) continue;
      dir.normalize();
      if (scanOthers(obs, i, p) < 0) continue;  // surfaces.hpp casts rays from free samples only
      const bool want = traceEscapes(obs, i, bounds, p, dir);
      REQUIRE(scene::detail::rayEscapes(sc, i, bounds, p, dir) == want);
      escaped += want;
      blocked += !want;
      double t0 = 0, exit = std::numeric_limits<double>::infinity();
      scene::detail::clipRay(p.data(), dir.data(), bounds.min.data(), bounds.max.data(), t0, exit);
      crossed += sc.rayCrossesBox(p, dir, 2e-4, exit, i);
      clear += sc.segmentClear(p, dir, exit, std::max(exit / 9000, 1e-5), i);
    }
  }
  REQUIRE(escaped > 100);
  REQUIRE(blocked > 100);
  REQUIRE(crossed > 100);  // the "blocked" shortcut is exercised
  REQUIRE(clear > 50);     // and the "escapes" one
}

TEST_CASE("auto surfaces equal the definition bit for bit", "[scene][surfaces]") {
  std::mt19937_64 rng(47);
  for (bool planar : {true, false})
    for (bool snap : {false, true}) {
      const auto obs = randomObstacles(rng, planar ? 120 : 60, planar, snap);
      const auto want = definition(obs, planar);
      REQUIRE(want.size() > 50);
      REQUIRE(sameSurfaces(want, scene::autoSurfaces(obs, planar)));
      // One broad phase for the surfaces and the scene: same surfaces, same lookups.
      const scene::Scene sc = scene::withAutoSurfaces(scene::Scene("s", obs, {}), planar);
      REQUIRE(sameSurfaces(want, sc.surfaces()));
      for (int s = 0; s < static_cast<int>(want.size()); ++s) {
        geometry::Contact c;
        c.normal = want[s].normal;
        c.point = want[s].point;
        REQUIRE(sc.surfaceOf(want[s].obstacle, c) == s);
      }
    }
}

// Rays placed where the shortcuts' margins matter: a wall grazed closer than the trace's hit
// threshold, one run along so closely that the trace uses up its steps, one far enough to
// escape, and a box corner clipped by chords around the 2e-4 the "blocked" shortcut needs.
TEST_CASE("rayEscapes equals the sphere trace at the shortcuts' margins", "[scene][surfaces]") {
  auto box = [](const char* name, Vec3 c, Vec3 h, double yaw = 0.0) {
    Pose X = Pose::Identity();
    X.translation() = c;
    X.linear() = io::rotationRpy(Vec3(0, 0, yaw));
    return scene::Obstacle{name, geometry::Box{h}, X};
  };
  auto check = [&](const std::vector<scene::Obstacle>& obs, bool want_escape) {
    const scene::Scene sc("s", obs, {});
    const Vec3 p(0.05 + 1e-4, 0.0, 0.5), dir = Vec3::UnitX();
    const bool want = traceEscapes(obs, 0, sc.bounds(), p, dir);
    REQUIRE(want == want_escape);
    REQUIRE(scene::detail::rayEscapes(sc, 0, sc.bounds(), p, dir) == want);
  };
  const Vec3 cube(0.05, 0.05, 0.5);
  for (const auto& [gap, escapes] : {std::pair{5e-7, false}, {2e-4, false}, {2e-3, true}}) {
    // A 3 m wall beside the ray (its -y face at y = gap), a post behind the start for bounds.
    check({box("self", Vec3(0, 0, 0.5), cube),
           box("wall", Vec3(1.6, gap + 0.05, 0.5), Vec3(1.5, 0.05, 0.5)),
           box("post", Vec3(-1, -1, 0.5), cube)},
          escapes);
  }
  int blocked = 0, escaped = 0;
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> shift(0.0, 1e-2);
  for (int k = 0; k <= 200; ++k) {
    // A cube turned 45°, its corner dipping `depth` below the ray: the chord is 2·depth. Where
    // the trace's last step lands in it depends on the approach, hence the random shifts.
    const double depth = (k % 50) * 5e-6 - 1e-5, half = 0.05, diag = half * std::sqrt(2.0);
    const std::vector<scene::Obstacle> obs = {
        box("self", Vec3(0, 0, 0.5), cube),
        box("corner", Vec3(0.7 + shift(rng), diag - depth, 0.5), Vec3(half, half, 0.5),
            0.785398163),
        box("post", Vec3(-1, -1, 0.5), cube), box("far", Vec3(3, 1, 0.5), cube)};
    const scene::Scene sc("s", obs, {});
    const Vec3 p(0.05 + 1e-4, 0.0, 0.5), dir = Vec3::UnitX();
    const bool want = traceEscapes(obs, 0, sc.bounds(), p, dir);
    REQUIRE(scene::detail::rayEscapes(sc, 0, sc.bounds(), p, dir) == want);
    blocked += !want;
    escaped += want;
  }
  REQUIRE(blocked > 10);
  REQUIRE(escaped > 0);
  // A wall 5e-5 beside the ray holds the trace to steps of 1e-4, so a thin plate across the
  // ray ahead is stepped over unless it is thicker than that: the true margin of "blocked".
  int jumped = 0;
  for (int k = 0; k < 200; ++k) {
    const double c = std::array{3e-5, 6e-5, 9e-5, 1.2e-4, 2.5e-4}[k % 5];
    const std::vector<scene::Obstacle> obs = {
        box("self", Vec3(0, 0, 0.5), cube),
        box("wall", Vec3(0.25, 5e-5 + 0.05, 0.5), Vec3(0.15, 0.05, 0.5)),
        box("plate", Vec3(0.3 + shift(rng), -0.05, 0.5), Vec3(0.5 * c, 0.05 + 2e-5, 0.5)),
        box("post", Vec3(-1, -1, 0.5), cube), box("far", Vec3(3, 1, 0.5), cube)};
    const scene::Scene sc("s", obs, {});
    const Vec3 p(0.05 + 1e-4, 0.0, 0.5), dir = Vec3::UnitX();
    const bool want = traceEscapes(obs, 0, sc.bounds(), p, dir);
    REQUIRE(scene::detail::rayEscapes(sc, 0, sc.bounds(), p, dir) == want);
    jumped += want;
  }
  REQUIRE(jumped > 20);
}

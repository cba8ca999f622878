// Sphere wavefront (paper §6.2, Algorithm 3 line 2) on hand-built box scenes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "ece/workspace/sphere_surfaces.hpp"
#include "ece/workspace/sphere_wavefront.hpp"

using namespace ece;
using geometry::Vec3;
using workspace::WavefrontParams;
using workspace::WavefrontPriority;
using workspace::WavefrontStatus;

namespace {

struct BoxSpec {
  Vec3 lo, hi;
};

// The six faces of an axis-aligned box, corners counter-clockwise about the outward normal.
void addFaces(int obstacle, const BoxSpec& b, std::vector<scene::Surface>& out) {
  const Vec3 c = 0.5 * (b.lo + b.hi), h = 0.5 * (b.hi - b.lo);
  for (int i = 0; i < 3; ++i)
    for (int s : {1, -1}) {
      const int a = (i + 1) % 3, d = (i + 2) % 3;
      scene::Surface f;
      // Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on the chained operator+.
      f.name = std::to_string(obstacle);
      f.name += s > 0 ? "+" : "-";
      f.name += std::to_string(i);
      f.obstacle = obstacle;
      f.normal = Vec3::Unit(i) * s;
      f.point = c + f.normal * h[i];
      const double su[4] = {1, -1, -1, 1}, sv[4] = {1, 1, -1, -1};
      for (int k = 0; k < 4; ++k) {
        const int kk = s > 0 ? k : 3 - k;
        f.polygon.push_back(f.point + su[kk] * h[a] * Vec3::Unit(a) +
                            sv[kk] * h[d] * Vec3::Unit(d));
      }
      out.push_back(f);
    }
}

scene::Scene makeScene(const std::vector<BoxSpec>& boxes) {
  std::vector<scene::Obstacle> obs;
  std::vector<scene::Surface> surfaces;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    scene::Obstacle o;
    o.name = "box" + std::to_string(i);
    o.shape = geometry::Box{0.5 * (boxes[i].hi - boxes[i].lo)};
    o.pose.translation() = 0.5 * (boxes[i].lo + boxes[i].hi);
    obs.push_back(o);
    addFaces(static_cast<int>(i), boxes[i], surfaces);
  }
  return scene::Scene("test", std::move(obs), std::move(surfaces));
}

// An L-shaped corridor one unit wide, one unit tall: along y = [0, 1] from x = 4 to x = 0,
// then up along x = [0, 1] to y = 4.
std::vector<BoxSpec> lCorridor() {
  return {{{1, 1, 0}, {4, 4, 1}},          // the inside of the L
          {{-0.2, -0.2, 0}, {4.2, 0, 1}},  // south wall
          {{-0.2, 0, 0}, {0, 4.2, 1}},     // west wall
          {{4, 0, 0}, {4.2, 1, 1}},        // east cap
          {{0, 4, 0}, {1, 4.2, 1}}};       // north cap
}

double bruteBoxDistance(const BoxSpec& b, const Vec3& p) {
  const Vec3 c = 0.5 * (b.lo + b.hi), h = 0.5 * (b.hi - b.lo);
  const Vec3 q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double bruteRadius(const std::vector<BoxSpec>& boxes, const geometry::Aabb& box, const Vec3& p,
                   int dims) {
  double r = 1e300;
  for (const auto& b : boxes) r = std::min(r, bruteBoxDistance(b, p));
  for (int i = 0; i < dims; ++i) r = std::min({r, p[i] - box.min[i], box.max[i] - p[i]});
  return r;
}

// Closest point of an axis-aligned rectangle face: clamp to the face's (flat) box.
double bruteFaceDistance(const scene::Surface& f, const Vec3& p) {
  Vec3 lo = f.polygon[0], hi = f.polygon[0];
  for (const auto& v : f.polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

const Vec3 kStart(3.5, 0.5, 0.5), kGoal(0.5, 3.5, 0.5);

WavefrontParams corridorParams() {
  WavefrontParams p;
  p.samples = 30;
  p.min_radius = 0.05;
  p.box = geometry::Aabb{Vec3(0, 0, 0), Vec3(4, 4, 1)};
  p.seed = 7;
  return p;
}

}  // namespace

TEST_CASE("wavefront connects start to goal through an L corridor", "[workspace]") {
  const auto boxes = lCorridor();
  const auto scene = makeScene(boxes);
  for (auto prio : {WavefrontPriority::GreedyDistance, WavefrontPriority::SourceDistance,
                    WavefrontPriority::LargestSpace}) {
    auto params = corridorParams();
    params.priority = prio;
    const auto w = workspace::computeWavefront(scene, kStart, kGoal, params);
    INFO("priority " << static_cast<int>(prio));
    REQUIRE(w.status == WavefrontStatus::Solved);
    const auto& S = w.sequence;
    REQUIRE(S.size() >= 3);
    CHECK(S.front().center == kStart);
    CHECK(S.front().node == 0);
    CHECK(S.back().contains(kGoal));
    CHECK((S.back().center - kGoal).norm() < 1e-12);  // the appended goal sphere
    // The last tree sphere of S already holds the goal.
    CHECK(S[S.size() - 2].contains(kGoal));
    for (std::size_t i = 0; i + 1 < S.size(); ++i) {
      const double d = (S[i + 1].center - S[i].center).norm();
      CHECK(d <= S[i].radius + S[i + 1].radius);
      if (S[i + 1].node >= 0) {
        CHECK(w.tree[S[i + 1].node].parent == S[i].node);
        CHECK(d == Approx(S[i].radius).epsilon(1e-9));  // child sampled on the parent's surface
      }
    }
    for (const auto& s : w.tree) {
      CHECK(s.radius == Approx(bruteRadius(boxes, w.box, s.center, 3)).margin(1e-9));
      CHECK(s.radius > 0);
      CHECK(s.radius <= 0.5 + 1e-9);  // the box is 1 tall
    }
    // Every sphere but the start obeys min_radius; the path really turns the corner.
    for (std::size_t i = 1; i < w.tree.size(); ++i) CHECK(w.tree[i].radius >= params.min_radius);
    // Each centre-to-centre segment lies in a free sphere, so the chain turns the corner: some
    // sphere of S reaches into the square x, y in [0, 1].
    CHECK(std::any_of(S.begin(), S.end(), [](const workspace::TaskSphere& s) {
      const Vec3 c = s.center;
      return (c - Vec3(std::clamp(c.x(), 0.0, 1.0), std::clamp(c.y(), 0.0, 1.0), c.z())).norm() <=
             s.radius;
    }));
  }
}

TEST_CASE("wavefront reports no path to a sealed room within its bounds", "[workspace]") {
  auto boxes = lCorridor();
  // A wall across the corridor seals the goal's end.
  boxes.push_back({{0, 2.0, 0}, {1, 2.2, 1}});
  const auto scene = makeScene(boxes);
  auto params = corridorParams();
  params.min_radius = 0.1;
  params.max_iterations = 100'000;
  const auto w = workspace::computeWavefront(scene, kStart, kGoal, params);
  CHECK(w.status == WavefrontStatus::NoPath);
  CHECK(workspace::toString(w.status) == "no path");
  CHECK(w.sequence.empty());
  CHECK(w.iterations <= params.max_iterations);
  for (const auto& s : w.tree) CHECK(s.center.y() < 2.0);  // never leaked through the seal

  // A goal inside an obstacle is as unreachable.
  const auto w2 = workspace::computeWavefront(scene, kStart, Vec3(2.5, 2.5, 0.5), params);
  CHECK(w2.status == WavefrontStatus::NoPath);

  // The bounds stop the search when the queue would take longer.
  params.min_radius = 0.01;
  params.max_iterations = 50;
  const auto w3 = workspace::computeWavefront(scene, kStart, kGoal, params);
  CHECK(w3.status == WavefrontStatus::LimitReached);
  CHECK(w3.iterations == 50);
  params.max_iterations = 100'000;
  params.max_spheres = 20;
  const auto w4 = workspace::computeWavefront(scene, kStart, kGoal, params);
  CHECK(w4.status == WavefrontStatus::LimitReached);
  CHECK(w4.tree.size() == 20);
}

TEST_CASE("wavefront stops when the termination callback says so", "[workspace]") {
  const auto scene = makeScene(lCorridor());
  auto params = corridorParams();
  int calls = 0;
  params.terminate = [&] { return ++calls > 3; };
  const auto w = workspace::computeWavefront(scene, kStart, kGoal, params);
  CHECK(w.status == WavefrontStatus::Terminated);
  CHECK(w.iterations == 3);
}

TEST_CASE("wavefront is deterministic in its seed", "[workspace]") {
  const auto scene = makeScene(lCorridor());
  auto params = corridorParams();
  const auto a = workspace::computeWavefront(scene, kStart, kGoal, params);
  const auto b = workspace::computeWavefront(scene, kStart, kGoal, params);
  REQUIRE(a.tree.size() == b.tree.size());
  for (std::size_t i = 0; i < a.tree.size(); ++i) {
    CHECK(a.tree[i].center == b.tree[i].center);
    CHECK(a.tree[i].radius == b.tree[i].radius);
    CHECK(a.tree[i].parent == b.tree[i].parent);
  }
  params.seed = 8;
  const auto c = workspace::computeWavefront(scene, kStart, kGoal, params);
  REQUIRE(c.tree.size() >= 2);
  CHECK(c.tree[1].center != a.tree[1].center);
}

TEST_CASE("planar wavefront keeps every disc in the start plane", "[workspace]") {
  const auto boxes = lCorridor();
  const auto scene = makeScene(boxes);
  auto params = corridorParams();
  params.planar = true;
  params.box.reset();  // the scene bounds; z is not clipped in planar mode
  const auto w = workspace::computeWavefront(scene, kStart, Vec3(0.5, 3.5, 9.0), params);
  REQUIRE(w.status == WavefrontStatus::Solved);
  CHECK(w.goal.z() == kStart.z());
  for (const auto& s : w.tree) {
    CHECK(s.center.z() == kStart.z());
    CHECK(s.radius == Approx(bruteRadius(boxes, w.box, s.center, 2)).margin(1e-9));
  }
  // Faces with a z normal (the tops of the walls) are never ECs of a planar problem.
  for (const auto& s : w.sequence)
    for (const auto& n : s.surfaces) CHECK(std::abs(n.normal.z()) < 0.5);
}

TEST_CASE("clearance_offset shrinks every sphere", "[workspace]") {
  const auto boxes = lCorridor();
  const auto scene = makeScene(boxes);
  auto params = corridorParams();
  params.clearance_offset = 0.2;
  params.samples = 100;  // smaller spheres, so more children to find the way out
  const auto w = workspace::computeWavefront(scene, kStart, kGoal, params);
  REQUIRE(w.status == WavefrontStatus::Solved);
  for (const auto& s : w.tree) {
    double c = 1e300;
    for (const auto& b : boxes) c = std::min(c, bruteBoxDistance(b, s.center));
    CHECK(s.radius <= c - 0.2 + 1e-9);
  }
  // Too big a tool for the corridor: no sphere of min_radius fits.
  params.clearance_offset = 0.47;
  CHECK(workspace::computeWavefront(scene, kStart, kGoal, params).status ==
        WavefrontStatus::NoPath);
}

TEST_CASE("neighbouring surfaces are exactly those within r + eps_EC", "[workspace]") {
  const auto scene = makeScene(lCorridor());
  for (double eps : {0.0, 0.05, 0.3}) {
    auto params = corridorParams();
    params.epsilon_ec = eps;
    const auto w = workspace::computeWavefront(scene, kStart, kGoal, params);
    REQUIRE(w.status == WavefrontStatus::Solved);
    int total = 0;
    for (const auto& s : w.sequence) {
      std::set<int> want, got;
      for (int i = 0; i < static_cast<int>(scene.surfaces().size()); ++i)
        if (bruteFaceDistance(scene.surfaces()[i], s.center) <= s.radius + eps) want.insert(i);
      for (const auto& n : s.surfaces) {
        got.insert(n.surface);
        CHECK(n.normal == scene.surfaces()[n.surface].normal);
        CHECK(n.distance == Approx(bruteFaceDistance(scene.surfaces()[n.surface], s.center)));
      }
      CHECK(got == want);
      total += static_cast<int>(got.size());
    }
    CHECK(total > 0);
  }
}

TEST_CASE("projectOntoSurface lands on the face and is the closest point", "[workspace]") {
  const auto scene = makeScene(lCorridor());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 5.0);
  for (const auto& f : scene.surfaces())
    for (int k = 0; k < 20; ++k) {
      const Vec3 p(u(rng), u(rng), u(rng));
      const Vec3 q = workspace::projectOntoSurface(f, p);
      CHECK(std::abs(f.normal.dot(q - f.point)) < 1e-9);  // on the plane
      CHECK(bruteFaceDistance(f, q) < 1e-9);              // inside the polygon
      CHECK((p - q).norm() == Approx(bruteFaceDistance(f, p)).margin(1e-9));
    }
  // A tilted, non-convex face: compare with a dense sampling of the face.
  scene::Surface f;
  f.normal = Vec3(1, 1, 1).normalized();
  const Vec3 a = f.normal.unitOrthogonal(), b = f.normal.cross(a);
  const double L[5][2] = {{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}};
  for (int i = 0; i < 5; ++i) f.polygon.push_back(L[i][0] * a + L[i][1] * b);
  f.point = f.polygon[0];
  auto insideV = [&](double x, double y) {  // the notched face: below both roof segments
    if (x < 0 || x > 2 || y < 0) return false;
    return x <= 1 ? y <= 2 - 1.5 * x : y <= 0.5 + 1.5 * (x - 1);
  };
  std::vector<Vec3> dense;
  for (double x = 0; x <= 2.0001; x += 0.01)
    for (double y = 0; y <= 2.0001; y += 0.01)
      if (insideV(x, y)) dense.push_back(x * a + y * b);
  for (int k = 0; k < 50; ++k) {
    const Vec3 p = Vec3(u(rng), u(rng), u(rng)) * 0.5;
    const Vec3 q = workspace::projectOntoSurface(f, p);
    double best = 1e300;
    for (const auto& d : dense) best = std::min(best, (p - d).norm());
    CHECK((p - q).norm() <= best + 1e-9);
    CHECK((p - q).norm() >= best - 0.02);
    CHECK(std::abs(f.normal.dot(q)) < 1e-9);
  }
}

TEST_CASE("sphereContaining returns the latest sphere holding a point", "[workspace]") {
  workspace::SphereSequence S(3);
  S[0].center = Vec3(0, 0, 0);
  S[0].radius = 1;
  S[1].center = Vec3(1, 0, 0);
  S[1].radius = 1;
  S[2].center = Vec3(5, 0, 0);
  S[2].radius = 0.5;
  CHECK(workspace::sphereContaining(S, Vec3(0.5, 0, 0)) == 1);
  CHECK(workspace::sphereContaining(S, Vec3(-0.5, 0, 0)) == 0);
  CHECK(workspace::sphereContaining(S, Vec3(5.2, 0, 0)) == 2);
  CHECK(workspace::sphereContaining(S, Vec3(3, 0, 0)) == -1);
  CHECK(workspace::inSequence(S, Vec3(0, 0.9, 0)));
  CHECK_FALSE(workspace::inSequence(S, Vec3(0, 1.1, 0)));
}

TEST_CASE("wavefront rejects bad input by name", "[workspace]") {
  const auto scene = makeScene(lCorridor());
  auto params = corridorParams();
  params.samples = 0;
  CHECK_THROWS_WITH(workspace::computeWavefront(scene, kStart, kGoal, params),
                    Catch::Contains("samples"));
  params = corridorParams();
  params.min_radius = -1;
  CHECK_THROWS_WITH(workspace::computeWavefront(scene, kStart, kGoal, params),
                    Catch::Contains("min_radius"));
  params = corridorParams();
  CHECK_THROWS_WITH(workspace::computeWavefront(scene, Vec3(NAN, 0, 0), kGoal, params),
                    Catch::Contains("start"));
  CHECK_THROWS_WITH(workspace::computeWavefront(scene::Scene{}, kStart, kGoal, WavefrontParams{}),
                    Catch::Contains("box"));
  // A start inside an obstacle has no free sphere: no path, not a crash.
  CHECK(workspace::computeWavefront(scene, Vec3(2.5, 2.5, 0.5), kGoal, params).status ==
        WavefrontStatus::NoPath);
}

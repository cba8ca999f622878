// Scene queries against brute force: broad phase, collideBodies, clearance, surfaceOf.
#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "ece/io/scene_io.hpp"
#include "ece/scene/scene.hpp"
#include "ece/scene/surfaces.hpp"

using namespace ece;
using geometry::Pose;
using geometry::Vec3;

namespace {

Pose randomPose(std::mt19937_64& rng, double extent, bool rotate) {
  std::uniform_real_distribution<double> u(-extent, extent), a(-3.14159, 3.14159);
  Pose X = Pose::Identity();
  X.translation() = Vec3(u(rng), u(rng), u(rng));
  if (rotate) X.linear() = io::rotationRpy(Vec3(a(rng), a(rng), a(rng)));
  return X;
}

geometry::Shape randomShape(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> s(0.05 * scale, scale);
  switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
    case 0:
      return geometry::Sphere{s(rng)};
    case 1:
      return geometry::Box{Vec3(s(rng), s(rng), s(rng))};
    default:
      return geometry::Capsule{0.5 * s(rng), s(rng)};
  }
}

scene::Scene randomScene(std::mt19937_64& rng, int n, bool with_halfspace) {
  std::vector<scene::Obstacle> obs;
  for (int i = 0; i < n; ++i)
    obs.push_back({std::string("o").append(std::to_string(i)), randomShape(rng, 0.4),
                   randomPose(rng, 5.0, i % 2)});
  if (with_halfspace)
    obs.push_back({"floor", geometry::HalfSpace{Vec3::UnitZ(), -4.5}, Pose::Identity()});
  return scene::Scene("random", std::move(obs), {});
}

}  // namespace

TEST_CASE("BVH candidates equal the brute-force overlap set", "[scene][broadphase]") {
  std::mt19937_64 rng(7);
  for (int n : {0, 1, 2, 3, 17, 300}) {
    const scene::Scene sc = randomScene(rng, n, n == 17);
    std::vector<geometry::Aabb> boxes;
    for (const auto& o : sc.obstacles()) boxes.push_back(geometry::aabb(o.shape, o.pose));
    std::uniform_real_distribution<double> half(0.0, 1.0), margin(0.0, 0.3);
    std::vector<int> got;
    const int queries = n == 300 ? 10000 : 500;
    for (int q = 0; q < queries; ++q) {
      const Vec3 c = randomPose(rng, 6.0, false).translation();
      const Vec3 r(half(rng), half(rng), half(rng));
      const geometry::Aabb box{c - r, c + r};
      const double m = q % 3 == 0 ? 0.0 : margin(rng);
      sc.candidates(box, m, got);
      std::vector<int> want;
      for (int i = 0; i < static_cast<int>(boxes.size()); ++i)
        if (boxes[i].overlaps(box, m)) want.push_back(i);
      REQUIRE(got == want);
    }
  }
}

TEST_CASE("collideBodies equals brute-force pairwise collide", "[scene][collide]") {
  std::mt19937_64 rng(11);
  const scene::Scene sc = randomScene(rng, 120, true);
  std::vector<robot::Body> bodies;
  for (int i = 0; i < 8; ++i)
    bodies.push_back({std::string("b").append(std::to_string(i)), 0, randomShape(rng, 0.5),
                      Pose::Identity(), false});
  std::vector<Pose> poses(bodies.size());
  int total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    for (auto& X : poses) X = randomPose(rng, 5.0, true);
    const double margin = trial % 2 ? 0.05 : 0.0;
    const scene::ContactQuery query{true, margin, false};
    std::vector<scene::BodyContact> got;
    const bool any = scene::collideBodies(sc, bodies, poses, query, got);
    std::vector<std::pair<int, int>> want;
    for (int b = 0; b < static_cast<int>(bodies.size()); ++b)
      for (int o = 0; o < static_cast<int>(sc.obstacles().size()); ++o) {
        geometry::CollisionResult r;
        if (geometry::collide(bodies[b].shape, poses[b], sc.obstacles()[o].shape,
                              sc.obstacles()[o].pose, {true, margin}, r)) {
          want.push_back({b, o});
        }
      }
    std::vector<std::pair<int, int>> got_pairs;
    for (const auto& c : got) got_pairs.push_back({c.body, c.obstacle});
    std::sort(got_pairs.begin(), got_pairs.end());
    REQUIRE(got_pairs == want);
    REQUIRE(any == !want.empty());
    total += static_cast<int>(want.size());
    std::vector<scene::BodyContact> first;
    REQUIRE(scene::collideBodies(sc, bodies, poses, {false, margin, true}, first) == !want.empty());
    REQUIRE(first.size() == (want.empty() ? 0u : 1u));
  }
  REQUIRE(total > 50);  // the trials do exercise contacts
}

TEST_CASE("clearance equals the brute-force minimum signed distance", "[scene][clearance]") {
  std::mt19937_64 rng(13);
  const scene::Scene sc = randomScene(rng, 150, true);
  int inside = 0;
  for (int q = 0; q < 3000; ++q) {
    const Vec3 p = randomPose(rng, 5.5, false).translation();
    double want = std::numeric_limits<double>::infinity();
    Pose X = Pose::Identity();
    X.translation() = p;
    for (const auto& o : sc.obstacles()) {
      geometry::DistanceResult d;
      want = std::min(want, geometry::distance(geometry::Sphere{0.0}, X, o.shape, o.pose, {}, d));
    }
    const double got = sc.clearance(p);
    REQUIRE(got == Approx(want).margin(1e-6));
    inside += got < 0;
  }
  REQUIRE(inside > 10);
  // An empty scene is infinitely far away.
  REQUIRE(std::isinf(scene::Scene("empty", {}, {}).clearance(Vec3::Zero())));
}

// "auto" surfaces ask the BVH for the distance to every obstacle but the face's own; pruning
// may not change the answer by even an ulp, or a surface decision at a boundary could flip.
TEST_CASE("clearance(p, skip) is exactly the minimum over every other obstacle", "[scene]") {
  std::mt19937_64 rng(29);
  const scene::Scene sc = randomScene(rng, 300, true);
  const auto obs = sc.obstacles();
  const int n = static_cast<int>(obs.size());
  for (int q = 0; q < 3000; ++q) {
    const Vec3 p = randomPose(rng, 5.5, false).translation();
    const int skip = q % (n + 1) - 1;  // -1 (none) and each obstacle in turn
    double want = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
      if (i != skip)
        want = std::min(want, scene::detail::pointSignedDistance(obs[i].shape, obs[i].pose, p));
    REQUIRE(sc.clearance(p, skip) == want);
  }
}

TEST_CASE("surfaceOf maps a contact on each box face to that face", "[scene][surfaces]") {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<scene::Obstacle> obs = {
        {"box", geometry::Box{Vec3(0.4, 0.3, 0.2)}, randomPose(rng, 1.0, trial > 0)}};
    std::vector<scene::Surface> faces;
    for (int f = 0; f < 6; ++f) faces.push_back(scene::boxFace(obs, 0, f));
    const scene::Scene sc("one box", obs, faces);
    std::uniform_real_distribution<double> t(-0.8, 0.8);
    for (int f = 0; f < 6; ++f) {
      // A small sphere pressed 5 mm into face f, away from its edges.
      const scene::Surface& face = faces[f];
      const Vec3 e1 = face.polygon[1] - face.polygon[0], e2 = face.polygon[3] - face.polygon[0];
      const Vec3 on = face.point + 0.5 * t(rng) * e1 + 0.5 * t(rng) * e2;
      Pose X = Pose::Identity();
      X.translation() = on + face.normal * (0.05 - 0.005);
      geometry::CollisionResult res;
      REQUIRE(geometry::collide(geometry::Sphere{0.05}, X, obs[0].shape, obs[0].pose, {true, 0.0},
                                res));
      REQUIRE(sc.surfaceOf(0, res.contact) == f);
      REQUIRE(sc.surfaces()[f].name == std::string("box/") + scene::kFaceNames[f]);
    }
    // A contact whose normal matches no face.
    geometry::Contact c;
    c.point = obs[0].pose.translation();
    c.normal = obs[0].pose.linear() * Vec3(1, 1, 1).normalized();
    REQUIRE(sc.surfaceOf(0, c) == -1);
    REQUIRE(sc.surfaceOf(1, c) == -1);
  }
}

TEST_CASE("box faces are outward, centred and counter-clockwise", "[scene][surfaces]") {
  std::vector<scene::Obstacle> obs = {{"b", geometry::Box{Vec3(1, 2, 3)}, Pose::Identity()}};
  for (int f = 0; f < 6; ++f) {
    const scene::Surface s = scene::boxFace(obs, 0, f);
    REQUIRE(s.polygon.size() == 4);
    const Vec3 n = (s.polygon[1] - s.polygon[0]).cross(s.polygon[2] - s.polygon[1]).normalized();
    REQUIRE(n.isApprox(s.normal));
    Vec3 mean = Vec3::Zero();
    for (const auto& p : s.polygon) mean += p / 4;
    REQUIRE(mean.isApprox(s.point));
    REQUIRE(s.point.dot(s.normal) == Approx(Vec3(1, 2, 3)[f / 2]));
  }
}

TEST_CASE("selfCollides tests only the listed pairs", "[scene][self]") {
  std::vector<robot::Body> bodies = {
      {"a", 0, geometry::Sphere{0.5}, Pose::Identity(), false},
      {"b", 1, geometry::Sphere{0.5}, Pose::Identity(), false},
      {"c", 2, geometry::Box{Vec3(0.1, 0.1, 0.1)}, Pose::Identity(), false}};
  std::vector<Pose> X(3, Pose::Identity());
  X[1].translation() = Vec3(0.9, 0, 0);  // overlaps a
  X[2].translation() = Vec3(5, 0, 0);    // far from both
  REQUIRE(scene::selfCollides(bodies, X, {{0, 1}}));
  REQUIRE_FALSE(scene::selfCollides(bodies, X, {{0, 2}, {1, 2}}));
  REQUIRE_FALSE(scene::selfCollides(bodies, X, {}));
  REQUIRE_THROWS_AS(scene::selfCollides(bodies, X, {{0, 3}}), std::invalid_argument);
}

TEST_CASE("Scene rejects a surface of an unknown obstacle", "[scene]") {
  scene::Surface s;
  s.name = "ghost";
  s.obstacle = 2;
  REQUIRE_THROWS_AS(scene::Scene("bad", {}, {s}), std::invalid_argument);
}

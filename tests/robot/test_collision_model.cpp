// The robots' collision models: WAM self-collision pairs, the ball's clearance ahead of the
// hand, and the wall tasks' start and goal configurations against the wall boxes.
#include <array>
#include <catch2/catch.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ece/geometry/collision.hpp"
#include "ece/robot/planar_gripper.hpp"
#include "ece/robot/wam.hpp"

using namespace ece;
using robot::BarrettWam;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool touch(const geometry::Shape& a, const geometry::Pose& Xa, const geometry::Shape& b,
           const geometry::Pose& Xb) {
  geometry::CollisionResult res;
  return geometry::collide(a, Xa, b, Xb, geometry::CollisionRequest{}, res);
}

struct Box {
  std::string name;
  geometry::Shape shape;
  geometry::Pose pose;
};

Box box(std::string name, double cx, double cy, double cz, double sx, double sy, double sz) {
  geometry::Pose X = geometry::Pose::Identity();
  X.translation() = geometry::Vec3(cx, cy, cz);
  return {std::move(name), geometry::Box{geometry::Vec3(sx, sy, sz) / 2}, X};
}

// notes original-implementation §5.3 (centre; size x×y×z).
std::vector<Box> realWall() {
  return {box("lower_front", 0.85, 0, -0.173, 0.06, 0.195, 0.955),
          box("back", 0.98, 0, -0.02, 0.2, 0.595, 1.25),
          box("top_bar", 0.85, 0, 0.5475, 0.06, 0.595, 0.12),
          box("side_left", 0.85, 0.1925, -0.0775, 0.06, 0.21, 1.145),
          box("side_right", 0.85, -0.1925, -0.0775, 0.06, 0.21, 1.145),
          box("distractor_1", 0.7375, -0.0825, 0.6175, 0.165, 0.34, 0.26),
          box("distractor_2", 0.71, 0.105, 0.1275, 0.22, 0.345, 0.27),
          box("distractor_3", 0.7625, 0.1675, 0.48, 0.115, 0.16, 0.255)};
}

std::vector<Box> simulatedWall() {
  return {box("lower_front", 0.85, 0, -0.2, 0.05, 0.7, 1.0),
          box("top_front", 0.85, 0, 0.65, 0.05, 0.7, 0.3),
          box("side_left", 0.85, 0.225, 0.4, 0.05, 0.25, 0.2),
          box("side_right", 0.85, -0.225, 0.4, 0.05, 0.25, 0.2),
          box("back", 0.975, 0, 0.05, 0.2, 0.7, 1.5),
          box("distractor_1", 0.775, 0, 0.75, 0.1, 0.5, 0.3),
          box("distractor_2", 0.775, -0.05, 0.15, 0.1, 0.3, 0.2),
          box("distractor_3", 0.75, 0.3, 0, 0.15, 0.4, 0.5)};
}

BarrettWam::Configuration wamDeg(double a, double b, double c, double d, double e, double f,
                                 double g) {
  BarrettWam::Configuration q;
  q << a, b, c, d, e, f, g;
  return q * kDeg;
}

BarrettWam::Configuration realGoal() {
  BarrettWam::Configuration q = wamDeg(0, 0, 0, 0, 0, -39, 90);
  q[1] = 0.704922;
  q[3] = 1.51822;
  return q;
}

std::vector<geometry::Pose> poses(const BarrettWam& wam, const BarrettWam::Configuration& q) {
  std::vector<geometry::Pose> X(wam.bodies().size());
  wam.bodyPoses(q, X);
  return X;
}

/// Names of the listed self-collision pairs in contact at q.
std::vector<std::string> selfContacts(const BarrettWam& wam, const BarrettWam::Configuration& q) {
  const auto X = poses(wam, q);
  const auto B = wam.bodies();
  std::vector<std::string> hits;
  for (const auto& [i, j] : wam.selfCollisionPairs()) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    if (touch(B[a].shape, X[a], B[b].shape, X[b])) hits.push_back(B[a].name + "/" + B[b].name);
  }
  return hits;
}

/// Names of "body/obstacle" contacts, optionally ignoring the sensors.
std::vector<std::string> wallContacts(const BarrettWam& wam, const BarrettWam::Configuration& q,
                                      const std::vector<Box>& wall, bool include_sensors) {
  const auto X = poses(wam, q);
  std::vector<std::string> hits;
  for (std::size_t i = 0; i < X.size(); ++i) {
    const auto& b = wam.bodies()[i];
    if (b.is_sensor && !include_sensors) continue;
    for (const Box& o : wall)
      if (touch(b.shape, X[i], o.shape, o.pose)) hits.push_back(b.name + "/" + o.name);
  }
  return hits;
}

template <class R>
typename R::Configuration randomConfiguration(const R& r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  typename R::Configuration q;
  for (int i = 0; i < R::kDof; ++i)
    q[i] = r.lowerLimits()[i] + u(rng) * (r.upperLimits()[i] - r.lowerLimits()[i]);
  return q;
}

}  // namespace

TEST_CASE("WAM self-collision pairs skip adjacent links", "[robot][wam][collision]") {
  const auto wam = robot::makeBarrettWam();
  const auto B = wam.bodies();
  REQUIRE_FALSE(wam.selfCollisionPairs().empty());
  for (const auto& [i, j] : wam.selfCollisionPairs()) {
    INFO(B[static_cast<std::size_t>(i)].name << "/" << B[static_cast<std::size_t>(j)].name);
    CHECK(i != j);
    CHECK(std::abs(B[static_cast<std::size_t>(i)].link - B[static_cast<std::size_t>(j)].link) >= 2);
  }
}

TEST_CASE("WAM self-collision at named configurations", "[robot][wam][collision]") {
  const auto wam = robot::makeBarrettWam();
  CHECK(selfContacts(wam, BarrettWam::Configuration::Zero()).empty());
  CHECK(selfContacts(wam, wamDeg(0, -50, 0, 130, 0, 0, 0)).empty());   // simulated-wall start
  CHECK(selfContacts(wam, wamDeg(0, -50, 0, 130, 0, 0, 90)).empty());  // real-wall start
  CHECK(selfContacts(wam, wamDeg(0, 49, 0, 87, 0, -35, 0)).empty());
  CHECK(selfContacts(wam, realGoal()).empty());
  // Elbow fully folded: the wrist lands on the upper arm, 0.09 off its axis.
  const auto folded = selfContacts(wam, wamDeg(0, 0, 0, 180, 0, 0, 0));
  CHECK_THAT(folded, Catch::Matchers::VectorContains(std::string("upper_arm/wrist")));
  // Wrist bent 90° with the elbow folded at 150°: the ball comes back onto the upper arm.
  const auto curled = selfContacts(wam, wamDeg(0, 0, 0, 150, 0, 90, 0));
  CHECK_FALSE(curled.empty());
}

TEST_CASE("WAM pairs left out overlap by construction, listed pairs can separate",
          "[robot][wam][collision]") {
  const auto wam = robot::makeBarrettWam();
  const auto B = wam.bodies();
  const std::size_t n = B.size();
  std::vector<std::vector<int>> separated(n, std::vector<int>(n, 0));
  std::mt19937_64 rng(5);
  constexpr int kSamples = 300;
  for (int s = 0; s < kSamples; ++s) {
    const auto X = poses(wam, randomConfiguration(wam, rng));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (!touch(B[i].shape, X[i], B[j].shape, X[j])) ++separated[i][j];
  }
  auto listed = [&](std::size_t i, std::size_t j) {
    for (const auto& [a, b] : wam.selfCollisionPairs())
      if ((static_cast<std::size_t>(a) == i && static_cast<std::size_t>(b) == j) ||
          (static_cast<std::size_t>(a) == j && static_cast<std::size_t>(b) == i))
        return true;
    return false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (std::abs(B[i].link - B[j].link) < 2) continue;
      INFO(B[i].name << "/" << B[j].name << " separated in " << separated[i][j] << " of "
                     << kSamples);
      if (listed(i, j))
        CHECK(separated[i][j] > 0);
      else
        CHECK(separated[i][j] == 0);
    }
  }
}

TEST_CASE("WAM ball reaches 0.07 ahead of every other body on the tool axis",
          "[robot][wam][collision]") {
  const auto wam = robot::makeBarrettWam();
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    const auto q = randomConfiguration(wam, rng);
    const auto X = poses(wam, q);
    const geometry::Pose tool = wam.toolPose(q);
    // A slab perpendicular to the tool axis whose near face is `gap` behind the ball centre.
    auto slab = [&](double gap) {
      geometry::Pose P = tool;
      P.translate(geometry::Vec3(0, 0, -gap + 0.5));
      return P;
    };
    const geometry::Shape plate = geometry::Box{geometry::Vec3(0.5, 0.5, 0.5)};
    bool hand_hits_near = false;
    for (std::size_t i = 0; i < X.size(); ++i) {
      const auto& b = wam.bodies()[i];
      if (b.is_sensor || b.link < 6) continue;  // bodies that move rigidly with the tool axis
      INFO(b.name);
      CHECK_FALSE(touch(b.shape, X[i], plate, slab(robot::kWamBallClearance - 1e-6)));
      hand_hits_near |= touch(b.shape, X[i], plate, slab(robot::kWamBallClearance + 1e-3));
    }
    CHECK(hand_hits_near);  // the clearance is tight, not a loose bound
  }
}

TEST_CASE("WAM wall tasks: starts are free, at the goals only the ball may touch",
          "[robot][wam][collision]") {
  const auto real = robot::makeBarrettWam({0, 0, -0.195});
  CHECK(wallContacts(real, wamDeg(0, -50, 0, 130, 0, 0, 90), realWall(), true).empty());
  CHECK(wallContacts(real, realGoal(), realWall(), false).empty());

  const auto sim = robot::makeBarrettWam();
  CHECK(wallContacts(sim, wamDeg(0, -50, 0, 130, 0, 0, 0), simulatedWall(), true).empty());
  CHECK(wallContacts(sim, wamDeg(0, 49, 0, 87, 0, -35, 0), simulatedWall(), false).empty());
  // The simulated goal TCP is 2 mm past the recess floor: reachable only in contact.
  CHECK(wallContacts(sim, wamDeg(0, 49, 0, 87, 0, -35, 0), simulatedWall(), true) ==
        std::vector<std::string>{"ball_sensor/back"});
}

TEST_CASE("Planar gripper straddles the block at the goal", "[robot][gripper][collision]") {
  const robot::PlanarGripper g;
  std::vector<geometry::Pose> X(g.bodies().size());
  const Box block = box("block", 0.082, -2.321, 0.5, 0.343, 0.39, 1.0);
  const Box table = box("south", 0.079, -2.55, 0.5, 3.1, 0.1, 1.0);
  g.bodyPoses({0.08, -1.65}, X);
  for (std::size_t i = 0; i < X.size(); ++i) {
    INFO(g.bodies()[i].name);
    CHECK_FALSE(touch(g.bodies()[i].shape, X[i], block.shape, block.pose));
    CHECK_FALSE(touch(g.bodies()[i].shape, X[i], table.shape, table.pose));
  }
  // Lowered 0.25 (fingers then below the table top, ignored here), only the palm (not a
  // sensor) reaches the block: the fingers straddle it.
  g.bodyPoses({0.08, -1.90}, X);
  for (std::size_t i = 0; i < X.size(); ++i) {
    INFO(g.bodies()[i].name);
    CHECK(touch(g.bodies()[i].shape, X[i], block.shape, block.pose) == (i == 0));
  }
}

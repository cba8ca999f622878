// Kinematics of the robot models: concept conformance, forward kinematics against the original
// implementation's numbers and an independent DH composition, Jacobians against central
// differences.
#include <Eigen/Geometry>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "ece/robot/planar_gripper.hpp"
#include "ece/robot/robot.hpp"
#include "ece/robot/serial_chain.hpp"
#include "ece/robot/wam.hpp"

using namespace ece;
using robot::BarrettWam;
using robot::PlanarGripper;

static_assert(robot::Robot<BarrettWam>);
static_assert(robot::Robot<PlanarGripper>);
static_assert(robot::Robot<robot::SerialChain<3>>);
static_assert(BarrettWam::kDof == 7 && PlanarGripper::kDof == 2);

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

template <class R>
typename R::Configuration randomConfiguration(const R& r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  typename R::Configuration q;
  for (int i = 0; i < R::kDof; ++i)
    q[i] = r.lowerLimits()[i] + u(rng) * (r.upperLimits()[i] - r.lowerLimits()[i]);
  return q;
}

template <class R>
geometry::Pose linkPose(const R& r, const typename R::Configuration& q, int link) {
  std::vector<geometry::Pose> X(static_cast<std::size_t>(r.linkCount()));
  r.linkPoses(q, X);
  return X[static_cast<std::size_t>(link)];
}

/// Jacobian of the point `local` (in the link frame) by central differences: linear part from
/// the point, angular part from log(R(q+h) R(q-h)^T) / 2h.
template <class R>
typename R::Jacobian numericJacobian(const R& r, const typename R::Configuration& q, int link,
                                     const geometry::Vec3& local) {
  constexpr double h = 1e-6;
  typename R::Jacobian J;
  for (int j = 0; j < R::kDof; ++j) {
    auto qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const geometry::Pose Xp = linkPose(r, qp, link), Xm = linkPose(r, qm, link);
    J.template block<3, 1>(0, j) = (Xp * local - Xm * local) / (2 * h);
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(Xp.linear() * Xm.linear().transpose()));
    J.template block<3, 1>(3, j) = aa.axis() * aa.angle() / (2 * h);
  }
  return J;
}

/// Rz(θ)·Tz(d)·Tx(a)·Rx(α) from elementary transforms, independent of SerialChain's closed form.
geometry::Pose dhElementary(double theta, const robot::DhParameters& p) {
  geometry::Pose T = geometry::Pose::Identity();
  T.rotate(Eigen::AngleAxisd(theta + p.theta_offset, geometry::Vec3::UnitZ()));
  T.translate(geometry::Vec3(0, 0, p.d));
  T.translate(geometry::Vec3(p.a, 0, 0));
  T.rotate(Eigen::AngleAxisd(p.alpha, geometry::Vec3::UnitX()));
  return T;
}

BarrettWam::Configuration wamDeg(double a, double b, double c, double d, double e, double f,
                                 double g) {
  BarrettWam::Configuration q;
  q << a, b, c, d, e, f, g;
  return q * kDeg;
}

}  // namespace

TEST_CASE("WAM forward kinematics reproduces the wall tasks' TCPs", "[robot][wam]") {
  // Simulated wall (wall-rbo2), world offset 0: goal TCP (0.877, 0, 0.451), as in the original
  // implementation.
  const auto sim = robot::makeBarrettWam();
  const geometry::Vec3 sim_goal = sim.toolPose(wamDeg(0, 49, 0, 87, 0, -35, 0)).translation();
  CHECK(sim_goal.isApprox(geometry::Vec3(0.877, 0, 0.451), 2e-3));
  CHECK((sim_goal - geometry::Vec3(0.877, 0, 0.451)).norm() < 2e-3);

  // Real wall: the original's TCPs (0.087, 0, 0.669) and (0.851, 0, 0.400) are reproduced with
  // the real-wall world offset z -0.195; with offset 0 both are 0.195 higher.
  BarrettWam::Configuration goal = wamDeg(0, 0, 0, 0, 0, -39, 90);
  goal[1] = 0.704922;
  goal[3] = 1.51822;
  const BarrettWam::Configuration start = wamDeg(0, -50, 0, 130, 0, 0, 90);
  const auto real = robot::makeBarrettWam({0, 0, -0.195});
  CHECK((real.toolPose(start).translation() - geometry::Vec3(0.087, 0, 0.669)).norm() < 2e-3);
  CHECK((real.toolPose(goal).translation() - geometry::Vec3(0.851, 0, 0.400)).norm() < 2e-3);
  CHECK(std::abs(sim.toolPose(start).translation().z() - 0.864) < 2e-3);
  CHECK(std::abs(sim.toolPose(goal).translation().z() - 0.595) < 2e-3);
}

TEST_CASE("WAM link frames follow the DH table", "[robot][wam]") {
  const geometry::Vec3 offset(0.1, -0.2, 0.3);
  const auto wam = robot::makeBarrettWam(offset);
  REQUIRE(wam.linkCount() == 8);
  REQUIRE(wam.toolLink() == 7);

  // At q = 0 the arm stands straight up: shoulder 0.346, elbow offset 0.045 in x, wrist at
  // 0.346 + 0.55 + 0.3, flange 0.06 above, ball 0.135 above that.
  std::array<geometry::Pose, 8> X;
  wam.linkPoses(BarrettWam::Configuration::Zero(), X);
  CHECK(X[0].translation().isApprox(offset));
  CHECK((X[3].translation() - offset - geometry::Vec3(0.045, 0, 0.896)).norm() < 1e-12);
  CHECK((X[5].translation() - offset - geometry::Vec3(0, 0, 1.196)).norm() < 1e-12);
  CHECK((wam.toolPose(BarrettWam::Configuration::Zero()).translation() - offset -
         geometry::Vec3(0, 0, 1.391))
            .norm() < 1e-12);

  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = randomConfiguration(wam, rng);
    wam.linkPoses(q, X);
    geometry::Pose T = geometry::Pose::Identity();
    T.translate(offset);
    for (int i = 0; i < 7; ++i) {
      T = T * dhElementary(q[i], wam.dh()[static_cast<std::size_t>(i)]);
      INFO("trial " << trial << " link " << i + 1);
      CHECK((X[static_cast<std::size_t>(i + 1)].matrix() - T.matrix()).norm() < 1e-12);
    }
    const geometry::Pose tool = wam.toolPose(q);
    CHECK((tool.matrix() - (X[7] * wam.toolOffset()).matrix()).norm() < 1e-12);
    CHECK((tool.linear().transpose() * tool.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  }
}

TEST_CASE("WAM Jacobians match central differences", "[robot][wam]") {
  const auto wam = robot::makeBarrettWam({0.2, 0.1, -0.195});
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int trial = 0; trial < 120; ++trial) {
    const auto q = randomConfiguration(wam, rng);
    // The tool point, plus an arbitrary point on every intermediate link.
    for (int link = 0; link <= 7; ++link) {
      const geometry::Vec3 local =
          link == 7 ? wam.toolOffset().translation() : geometry::Vec3(u(rng), u(rng), u(rng));
      const geometry::Vec3 p = linkPose(wam, q, link) * local;
      const auto J = wam.jacobian(q, link, p);
      const auto Jn = numericJacobian(wam, q, link, local);
      INFO("trial " << trial << " link " << link << "\nJ=\n" << J << "\nJn=\n" << Jn);
      CHECK((J - Jn).cwiseAbs().maxCoeff() < 1e-7);
      // Joints beyond the link do not move it.
      for (int j = link; j < 7; ++j) CHECK(J.col(j).isZero(0.0));
    }
    const auto Jt = wam.jacobian(q, 7, wam.toolPose(q).translation());
    CHECK((Jt - numericJacobian(wam, q, 7, wam.toolOffset().translation())).norm() < 1e-6);
  }
}

TEST_CASE("WAM joint limits", "[robot][wam]") {
  const auto rbo = robot::makeBarrettWam();
  CHECK(rbo.lowerLimits()[3] == Approx(-28.5 * kDeg));
  CHECK(rbo.upperLimits()[3] == Approx(std::numbers::pi));
  CHECK(rbo.lowerLimits()[4] == Approx(-274.5 * kDeg));
  CHECK(rbo.upperLimits()[4] == Approx(72.75 * kDeg));
  CHECK(rbo.upperLimits()[6] == Approx(134.5 * kDeg));
  CHECK(robot::withinLimits(rbo, wamDeg(0, -50, 0, 130, 0, 0, 90)));
  CHECK_FALSE(robot::withinLimits(rbo, wamDeg(0, 0, 0, -30, 0, 0, 0)));
  const auto urdf = robot::makeBarrettWam({0, 0, 0}, robot::WamLimits::Urdf);
  CHECK(urdf.lowerLimits()[3] == Approx(-0.9));
  CHECK(urdf.upperLimits()[6] == Approx(2.95));
}

TEST_CASE("WAM bodies: one sensor, the ball at the TCP", "[robot][wam]") {
  const auto wam = robot::makeBarrettWam();
  int sensors = 0;
  for (const auto& b : wam.bodies()) sensors += b.is_sensor ? 1 : 0;
  CHECK(sensors == 1);
  const int ball = wam.findBody("ball_sensor");
  REQUIRE(ball >= 0);
  const auto& bb = wam.bodies()[static_cast<std::size_t>(ball)];
  CHECK(bb.is_sensor);
  CHECK(bb.link == 7);
  REQUIRE(std::holds_alternative<geometry::Sphere>(bb.shape));
  CHECK(std::get<geometry::Sphere>(bb.shape).radius == 0.025);
  CHECK(wam.findBody("no_such_body") == -1);

  std::mt19937_64 rng(3);
  std::vector<geometry::Pose> X(wam.bodies().size());
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = randomConfiguration(wam, rng);
    wam.bodyPoses(q, X);
    CHECK((X[static_cast<std::size_t>(ball)].translation() - wam.toolPose(q).translation()).norm() <
          1e-12);
    std::array<geometry::Pose, 8> L;
    wam.linkPoses(q, L);
    for (std::size_t i = 0; i < X.size(); ++i) {
      const auto& b = wam.bodies()[i];
      CHECK((X[i].matrix() - (L[static_cast<std::size_t>(b.link)] * b.offset).matrix()).norm() <
            1e-12);
    }
  }
}

TEST_CASE("SerialChain rejects bad input with a message", "[robot][serial_chain]") {
  const auto wam = robot::makeBarrettWam();
  const BarrettWam::Configuration q = BarrettWam::Configuration::Zero();
  std::vector<geometry::Pose> few(3);
  CHECK_THROWS_WITH(wam.linkPoses(q, few), Catch::Contains("linkCount() 8"));
  CHECK_THROWS_WITH(wam.bodyPoses(q, few), Catch::Contains("bodies().size()"));
  CHECK_THROWS_WITH(wam.jacobian(q, 8, geometry::Vec3::Zero()), Catch::Contains("link 8"));
  CHECK_THROWS_WITH(wam.jacobian(q, -1, geometry::Vec3::Zero()), Catch::Contains("link -1"));

  robot::SerialChain<2>::Description d;
  d.name = "two";
  d.lower << -1, 1;
  d.upper << 1, 0;
  CHECK_THROWS_WITH(robot::SerialChain<2>(d), Catch::Contains("joint 2"));
  d.upper << 1, 2;
  d.bodies = {{"a", 3, geometry::Sphere{0.1}, geometry::Pose::Identity(), false}};
  CHECK_THROWS_WITH(robot::SerialChain<2>(d), Catch::Contains("body 'a' has link 3"));
  d.bodies[0].link = 1;
  d.self_collision_pairs = {{0, 1}};
  CHECK_THROWS_WITH(robot::SerialChain<2>(d), Catch::Contains("self-collision pair (0, 1)"));
  d.self_collision_pairs.clear();
  CHECK_NOTHROW(robot::SerialChain<2>(d));
}

TEST_CASE("pairsByLinkGap skips near links and the named pairs", "[robot][serial_chain]") {
  const geometry::Shape s = geometry::Sphere{0.1};
  const geometry::Pose I = geometry::Pose::Identity();
  const std::vector<robot::Body> bodies = {
      {"a", 0, s, I, false}, {"b", 1, s, I, false}, {"c", 2, s, I, false}, {"d", 3, s, I, false}};
  const auto all = robot::pairsByLinkGap(bodies, 2);
  CHECK(all == robot::SelfCollisionPairs{{0, 2}, {0, 3}, {1, 3}});
  const std::vector<std::pair<std::string, std::string>> never = {{"d", "a"}};
  CHECK(robot::pairsByLinkGap(bodies, 2, never) == robot::SelfCollisionPairs{{0, 2}, {1, 3}});
  const std::vector<std::pair<std::string, std::string>> bad = {{"a", "zz"}};
  CHECK_THROWS_WITH(robot::pairsByLinkGap(bodies, 2, bad), Catch::Contains("'zz'"));
}

TEST_CASE("Planar gripper kinematics and bodies", "[robot][gripper]") {
  const PlanarGripper g;
  CHECK(g.linkCount() == 1);
  CHECK(g.toolLink() == 0);
  CHECK(g.lowerLimits() == PlanarGripper::Configuration(-2.5, -2.5));
  CHECK(g.upperLimits() == PlanarGripper::Configuration(2.5, 2.5));
  CHECK(g.selfCollisionPairs().empty());

  const PlanarGripper::Configuration q(0.08, -1.65);
  const geometry::Pose tool = g.toolPose(q);
  CHECK(tool.translation().isApprox(geometry::Vec3(0.08, -1.65, 0.5)));
  CHECK(tool.linear().isIdentity(0.0));

  struct Expect {
    const char* name;
    double x, y, w, h;
    bool sensor;
  };
  const Expect table[] = {{"palm", 0, 0, 0.5, 0.5, false},
                          {"left_finger", -0.370, -0.296, 0.246, 0.759, true},
                          {"left_tip", -0.370, -0.711, 0.1326, 0.0916, true},
                          {"right_finger", 0.368, -0.290, 0.2463, 0.759, true},
                          {"right_tip", 0.371, -0.688, 0.1326, 0.0916, true}};
  REQUIRE(g.bodies().size() == 5);
  std::vector<geometry::Pose> X(5);
  g.bodyPoses(q, X);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& b = g.bodies()[i];
    INFO(table[i].name);
    CHECK(b.name == table[i].name);
    CHECK(b.is_sensor == table[i].sensor);
    CHECK(b.link == 0);
    REQUIRE(std::holds_alternative<geometry::Box>(b.shape));
    CHECK(std::get<geometry::Box>(b.shape).half_extents.isApprox(
        geometry::Vec3(table[i].w / 2, table[i].h / 2, 0.25)));
    CHECK((X[i].translation() - geometry::Vec3(0.08 + table[i].x, -1.65 + table[i].y, 0.5)).norm() <
          1e-12);
    CHECK(X[i].linear().isIdentity(0.0));
  }
  // The inner finger gap is about 0.49 (the original's 2d-gripper model).
  const double gap = (0.368 - 0.2463 / 2) - (-0.370 + 0.246 / 2);
  CHECK(gap == Approx(0.49).margin(0.005));

  const PlanarGripper shifted({1, 2, 0.25});
  CHECK(shifted.toolPose(q).translation().isApprox(geometry::Vec3(1.08, 0.35, 0.75)));
  std::array<geometry::Pose, 1> L;
  shifted.linkPoses(q, L);
  CHECK(L[0].isApprox(shifted.toolPose(q)));

  CHECK_THROWS_WITH(PlanarGripper({0, 0, 0}, {1, -1}, {0, 1}), Catch::Contains("joint 1"));
  CHECK_THROWS_WITH(g.jacobian(q, 1, geometry::Vec3::Zero()), Catch::Contains("link 1"));
  CHECK_THROWS(g.bodyPoses(q, L));
}

TEST_CASE("Planar gripper Jacobian matches central differences", "[robot][gripper]") {
  const PlanarGripper g({0.3, -0.1, 0.0});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const auto q = randomConfiguration(g, rng);
    const geometry::Vec3 local(u(rng), u(rng), u(rng));
    const auto J = g.jacobian(q, 0, g.toolPose(q) * local);
    CHECK((J - numericJacobian(g, q, 0, local)).cwiseAbs().maxCoeff() < 1e-7);
  }
}

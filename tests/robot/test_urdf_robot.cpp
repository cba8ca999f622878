// URDF robots: data/robots/barrett_wam.urdf (written from the built-in DH table) against the
// built-in WAM at 1000 random configurations; URDF-style joints (prismatic, oblique axes)
// against central differences.
#include <Eigen/Geometry>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/io/urdf_robot.hpp"
#include "ece/robot/serial_chain.hpp"
#include "ece/robot/wam.hpp"

using namespace ece;
using robot::BarrettWam;

// The URDF arm is the built-in WAM's type: no planner is compiled again for it.
static_assert(std::is_same_v<io::UrdfChain, BarrettWam>);

namespace {

const std::string kData = ECE_DATA_DIR;

double poseError(const geometry::Pose& a, const geometry::Pose& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

BarrettWam::Configuration randomQ(const BarrettWam& r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  BarrettWam::Configuration q;
  for (int i = 0; i < 7; ++i)
    q[i] = r.lowerLimits()[i] + u(rng) * (r.upperLimits()[i] - r.lowerLimits()[i]);
  return q;
}

BarrettWam urdfWam() {
  const scene::Problem p = io::loadProblem(kData + "/problems/wam_wall_urdf.json");
  REQUIRE(p.robot.type == "urdf");
  REQUIRE(p.robot.chain);
  return *p.robot.chain;
}

struct Errors {
  double tool = 0, bodies = 0, links = 0, jacobian = 0;
  long unequal = 0;  ///< entries that differ in any bit
};

Errors compare(const BarrettWam& a, const BarrettWam& b, int n) {
  std::mt19937_64 rng(7);
  Errors e;
  std::vector<geometry::Pose> Xa(a.bodies().size()), Xb(b.bodies().size());
  std::vector<geometry::Pose> La(8), Lb(8);
  auto count = [&](const auto& x, const auto& y) {
    for (Eigen::Index i = 0; i < x.size(); ++i) e.unequal += x.data()[i] != y.data()[i];
  };
  for (int k = 0; k < n; ++k) {
    const BarrettWam::Configuration q = randomQ(a, rng);
    const geometry::Pose Ta = a.toolPose(q), Tb = b.toolPose(q);
    e.tool = std::max(e.tool, poseError(Ta, Tb));
    count(Ta.matrix(), Tb.matrix());
    a.bodyPoses(q, Xa);
    b.bodyPoses(q, Xb);
    for (std::size_t i = 0; i < Xa.size(); ++i) {
      e.bodies = std::max(e.bodies, poseError(Xa[i], Xb[i]));
      count(Xa[i].matrix(), Xb[i].matrix());
    }
    a.linkPoses(q, La);
    b.linkPoses(q, Lb);
    for (std::size_t i = 0; i < 8; ++i) {
      e.links = std::max(e.links, poseError(La[i], Lb[i]));
      count(La[i].matrix(), Lb[i].matrix());
    }
    for (int link = 0; link <= 7; ++link) {
      const geometry::Vec3 p = La[static_cast<std::size_t>(link)] * geometry::Vec3(0.1, -0.2, 0.3);
      const auto Ja = a.jacobian(q, link, p), Jb = b.jacobian(q, link, p);
      e.jacobian = std::max(e.jacobian, (Ja - Jb).cwiseAbs().maxCoeff());
      count(Ja, Jb);
    }
  }
  return e;
}

}  // namespace

TEST_CASE("the URDF WAM has the built-in WAM's bodies, pairs, limits and name") {
  const BarrettWam u = urdfWam();
  const BarrettWam w = robot::makeBarrettWam();
  CHECK(u.name() == w.name());
  CHECK(u.lowerLimits() == w.lowerLimits());
  CHECK(u.upperLimits() == w.upperLimits());
  REQUIRE(u.bodies().size() == w.bodies().size());
  for (std::size_t i = 0; i < w.bodies().size(); ++i) {
    const auto &a = u.bodies()[i], &b = w.bodies()[i];
    CHECK(a.name == b.name);
    CHECK(a.link == b.link);
    CHECK(a.is_sensor == b.is_sensor);
    CHECK(a.shape.index() == b.shape.index());
    CHECK(a.offset.matrix() == b.offset.matrix());  // bit for bit (docs/robots.md)
  }
  CHECK(u.selfCollisionPairs() == w.selfCollisionPairs());
  CHECK(u.toolOffset().matrix() == w.toolOffset().matrix());
}

TEST_CASE("the URDF WAM equals the built-in WAM at 1000 configurations to 1e-9") {
  // Link frames: the URDF reader's frame i is the frame joint i+1 moves in, which for a URDF
  // written from a DH table is DH frame i itself (wam_flange = frame 7), so no mapping is needed.
  const Errors e = compare(urdfWam(), robot::makeBarrettWam(), 1000);
  std::printf(
      "URDF vs DH WAM, 1000 configurations: max |error| tool %.3g, bodies %.3g, "
      "links %.3g, Jacobian %.3g; entries differing in any bit: %ld\n",
      e.tool, e.bodies, e.links, e.jacobian, e.unequal);
  CHECK(e.tool <= 1e-9);
  CHECK(e.bodies <= 1e-9);
  CHECK(e.links <= 1e-9);
  CHECK(e.jacobian <= 1e-9);
}

TEST_CASE("the URDF WAM reproduces the DH frames bit for bit") {
  // What makes the plans of wam_wall and wam_wall_urdf the same bytes: quarter-turn rpy rebuilt
  // from cos/sin, Rz(q) applied to two rows, the same 3x3 product per joint as the DH loop.
  CHECK(compare(urdfWam(), robot::makeBarrettWam(), 1000).unequal == 0);
}

TEST_CASE("URDF-style joints: prismatic and oblique axes match central differences") {
  using Chain = robot::SerialChain<3>;
  Chain::Description d;
  d.name = "mixed";
  std::array<robot::AxisJoint, 3> j;
  j[0].axis = geometry::Vec3(1, 1, 0).normalized();
  j[0].post.translation() = geometry::Vec3(0.1, 0.0, 0.3);
  j[1].type = robot::JointType::Prismatic;
  j[1].axis = geometry::Vec3(0, 0, -1);
  j[1].post.linear() = Eigen::AngleAxisd(0.4, geometry::Vec3::UnitX()).toRotationMatrix();
  j[2].axis = -geometry::Vec3::UnitY();
  j[2].post.translation() = geometry::Vec3(0.0, 0.2, 0.05);
  d.joints = j;
  d.lower = Chain::Configuration::Constant(-1);
  d.upper = Chain::Configuration::Constant(1);
  d.tool.translation() = geometry::Vec3(0.0, 0.0, 0.1);
  const Chain c(std::move(d));
  CHECK(c.prismatic(1));
  CHECK_FALSE(c.prismatic(0));
  const Chain::Configuration q(0.3, -0.2, 0.7);
  const geometry::Vec3 p = c.toolPose(q).translation();
  const auto J = c.jacobian(q, 3, p);
  constexpr double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Chain::Configuration qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const geometry::Vec3 v =
        (c.toolPose(qp).translation() - c.toolPose(qm).translation()) / (2 * h);
    CHECK((J.block<3, 1>(0, k) - v).norm() < 1e-7);
    const Eigen::AngleAxisd w(
        Eigen::Matrix3d(c.toolPose(qp).linear() * c.toolPose(qm).linear().transpose()));
    CHECK((J.block<3, 1>(3, k) - w.axis() * w.angle() / (2 * h)).norm() < 1e-7);
  }
  // A prismatic joint moves the tool along its axis (here -z of frame 1) by q.
  Chain::Configuration q2 = q;
  q2[1] += 0.25;
  std::array<geometry::Pose, 4> X;
  c.linkPoses(q, X);
  const geometry::Vec3 axis = X[1].linear() * geometry::Vec3(0, 0, -1);
  CHECK((c.toolPose(q2).translation() - c.toolPose(q).translation() - 0.25 * axis).norm() < 1e-12);
}

TEST_CASE("the Panda URDF: published limits, flange at (0.088, 0, 0.926) pointing down at q = 0") {
  io::UrdfRobotSpec s;
  s.file = kData + "/robots/panda.urdf";
  s.tool = "panda_link8";
  s.sensors = {"peg_tip"};
  const io::UrdfChain panda = io::loadUrdfChain(s);
  CHECK(panda.name() == "panda");
  CHECK(panda.lowerLimits()[3] == -3.0718);
  CHECK(panda.upperLimits()[5] == 3.7525);
  REQUIRE(panda.bodies().size() == 12);  // the collision model: tests/robot/test_panda.cpp
  CHECK(panda.bodies().back().is_sensor);
  const geometry::Pose F = panda.toolPose(io::UrdfChain::Configuration::Zero());
  CHECK((F.translation() - geometry::Vec3(0.088, 0, 0.926)).norm() < 1e-12);
  CHECK((F.linear().col(2) - geometry::Vec3(0, 0, -1)).norm() < 1e-12);
}

// The tactile box localisation problem (data/problems/wam_box_localisation.json): it loads, its
// start is valid, only the two fingertips may touch, the evaluation's shifted problems move the
// box and the goal together, the J1 model of the shift meets the box where a moved box is met
// (events within a stated band), and ConCET's policy branches on the fingertip events and holds at
// every shift.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

#include "ece/app/execute_problem.hpp"
#include "ece/app/shifted_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/policy/context.hpp"
#include "ece/policy/straight_line.hpp"
#include "ece/sensing/contact_detector.hpp"

namespace ea = ece::app;
using Arm = ece::robot::SerialChain<7>;
using ece::geometry::Vec3;

namespace {

const std::string kFile = std::string(ECE_DATA_DIR) + "/problems/wam_box_localisation.json";

const Arm& arm(const ece::scene::Problem& p) {
  REQUIRE(p.robot.chain);
  return *p.robot.chain;
}

int bodyIndex(const Arm& robot, const std::string& name) {
  const auto bodies = robot.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  FAIL("no body " << name);
  return -1;
}

Arm::Configuration config(const Eigen::VectorXd& v) {
  return ece::io::toConfiguration<Arm>(v, "test");
}

/// The scene with one small sphere (r 5 mm) at the world centre of body `name` at q.
ece::scene::Scene probeAt(const Arm& robot, const Arm::Configuration& q, const std::string& name) {
  std::vector<ece::geometry::Pose> X(robot.bodies().size());
  robot.bodyPoses(q, X);
  ece::scene::Obstacle o{"probe", ece::geometry::Sphere{0.005}, ece::geometry::Pose::Identity()};
  o.pose.translation() = X[static_cast<std::size_t>(bodyIndex(robot, name))].translation();
  return ece::scene::Scene("probe", {o}, {});
}

}  // namespace

TEST_CASE("wam_box_localisation loads with a free start and the fingertips as its only sensors") {
  const auto p = ece::io::loadProblem(kFile);
  CHECK(p.robot.type == "urdf");
  CHECK(p.sensor == ece::scene::SensorKind::Tactile);
  CHECK_FALSE(p.params.slides);
  const Arm& robot = arm(p);
  int sensors = 0;
  for (const auto& b : robot.bodies()) {
    INFO(b.name);
    CHECK(b.is_sensor == (b.name == "index_tip" || b.name == "little_tip"));
    sensors += b.is_sensor;
  }
  CHECK(sensors == 2);
  // σ_init on J1 only: ±6 cm at the box face (r 0.80 m) is 2σ.
  CHECK(p.start.sigma_init[0] * 2.0 * 0.80 == Approx(0.07).epsilon(1e-3));  // ±6 cm and 1 cm more
  CHECK(p.start.uniform);                                                   // a bound, not a spread
  for (int i = 1; i < 7; ++i) CHECK(p.start.sigma_init[i] == 0.0);
  const ece::sensing::ContactDetector<Arm> det(robot, p.scene, 1e-3);
  ece::belief::ContactList c;
  CHECK(det.classify(config(p.start.mean), c) == ece::sensing::ContactStatus::Free);
  // The start stays free over the whole ±2σ of J1.
  for (double s : {-2.0, 2.0}) {
    auto q = config(p.start.mean);
    q[0] += s * p.start.sigma_init[0];
    CHECK(det.classify(q, c) == ece::sensing::ContactStatus::Free);
  }
}

TEST_CASE("wam_box_localisation: the goal touches the box face with both fingertips only") {
  const auto p = ece::io::loadProblem(kFile);
  const Arm& robot = arm(p);
  const ece::sensing::ContactDetector<Arm> det(robot, p.scene, 1e-3);
  ece::belief::ContactList c;
  REQUIRE(det.classify(config(p.goal.configuration), c) == ece::sensing::ContactStatus::Contact);
  REQUIRE(c.size() == 2);
  for (const auto& pt : c) {
    const std::string body = robot.bodies()[static_cast<std::size_t>(pt.body)].name;
    CHECK((body == "index_tip" || body == "little_tip"));
    CHECK(p.scene.obstacles()[static_cast<std::size_t>(pt.obstacle)].name == "box");
  }
  CHECK(c[0].body != c[1].body);
  // Centred: the tool point lies on the box's centre line (y 0), 2 mm past its face (x 0.80).
  const Vec3 tool = robot.toolPose(config(p.goal.configuration)).translation();
  CHECK(tool.y() == Approx(0.0).margin(1e-6));
  CHECK(tool.x() + 0.012 == Approx(0.802).margin(1e-4));
}

TEST_CASE("wam_box_localisation: a palm touch invalidates a particle, a fingertip touch does not") {
  const auto p = ece::io::loadProblem(kFile);
  const Arm& robot = arm(p);
  const auto q = config(p.start.mean);
  ece::belief::ContactList c;
  for (const char* name : {"palm", "hand"}) {
    const auto scene = probeAt(robot, q, name);
    const ece::sensing::ContactDetector<Arm> det(robot, scene, 1e-3);
    INFO(name);
    CHECK(det.classify(q, c) == ece::sensing::ContactStatus::Invalid);
  }
  for (const char* name : {"index_tip", "little_tip"}) {
    const auto scene = probeAt(robot, q, name);
    const ece::sensing::ContactDetector<Arm> det(robot, scene, 1e-3);
    INFO(name);
    REQUIRE(det.classify(q, c) == ece::sensing::ContactStatus::Contact);
    REQUIRE(c.size() == 1);
    CHECK(robot.bodies()[static_cast<std::size_t>(c[0].body)].name == name);
  }
}

TEST_CASE("withObstacleMoved moves the box, its surfaces and the goal tool point together") {
  const auto p = ece::io::loadProblem(kFile);
  const Arm& robot = arm(p);
  const Vec3 offset(0.0, 0.04, 0.0);
  const auto moved = ea::withObstacleMoved(p, "box", offset);
  const auto& before = p.scene.obstacles();
  const auto& after = moved.scene.obstacles();
  REQUIRE(after.size() == before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    const Vec3 d = after[i].pose.translation() - before[i].pose.translation();
    CHECK((d - (before[i].name == "box" ? offset : Vec3::Zero())).norm() < 1e-12);
  }
  REQUIRE(moved.scene.surfaces().size() == p.scene.surfaces().size());
  for (std::size_t i = 0; i < p.scene.surfaces().size(); ++i) {
    const auto& s0 = p.scene.surfaces()[i];
    const bool box = before[static_cast<std::size_t>(s0.obstacle)].name == "box";
    const Vec3 d = moved.scene.surfaces()[i].point - s0.point;
    CHECK((d - (box ? offset : Vec3::Zero())).norm() < 1e-12);
  }
  const Vec3 g0 = robot.toolPose(config(p.goal.configuration)).translation();
  const Vec3 g1 = robot.toolPose(config(moved.goal.configuration)).translation();
  CHECK((g1 - g0 - offset).norm() < 1e-8);
  CHECK(moved.start.sigma_init.isZero());
  CHECK(moved.start.mean == p.start.mean);
  // The moved goal still touches the moved box's face with both fingertips.
  const ece::sensing::ContactDetector<Arm> det(robot, moved.scene, 1e-3);
  ece::belief::ContactList c;
  CHECK(det.classify(config(moved.goal.configuration), c) == ece::sensing::ContactStatus::Contact);
  CHECK(c.size() == 2);
  CHECK_THROWS_WITH(ea::withObstacleMoved(p, "no_such_box", offset),
                    Catch::Contains("no_such_box"));
}

TEST_CASE("withStartOffset moves one joint of the start and makes it exact") {
  const auto p = ece::io::loadProblem(kFile);
  const auto yawed = ea::withStartOffset(p, 0, -0.05);
  CHECK(yawed.start.mean[0] == Approx(p.start.mean[0] - 0.05));
  for (int i = 1; i < 7; ++i) CHECK(yawed.start.mean[i] == p.start.mean[i]);
  CHECK(yawed.start.sigma_init.isZero());
  CHECK(yawed.goal.configuration == p.goal.configuration);
  CHECK_THROWS(ea::withStartOffset(p, 7, 0.1));
}

namespace {

/// The radius of the J1 model: the box face's distance from the base axis.
constexpr double kRadius = 0.80;

struct Approach {
  std::set<std::string> tips;  ///< fingertips touching at the end
  Vec3 tool;                   ///< tool point relative to the box's centre
  bool contact = false;        ///< the guarded move ended in contact (and valid)
};

/// The nominal approach (a noise-free guarded move along start → goal of `nominal`) in the
/// problem `p`, from p's start mean. The world is the box's frame in both models (the J1 model
/// turns the arm, not the box), so the tool relative to the box is its world position minus the
/// box's centre.
Approach approach(const ece::scene::Problem& p, const ece::scene::Problem& nominal) {
  const Arm& robot = arm(p);
  ece::policy::SimulationSettings s;
  s.step = p.params.step;
  const ece::policy::SimulationContext<Arm, ece::policy::NoNoise<7>> ctx(robot, p.scene, {}, s);
  ece::policy::Action<Arm> u;
  u.type = ece::policy::ActionType::GuardedMove;
  u.from = config(nominal.start.mean);
  u.target = config(nominal.goal.configuration);
  ece::belief::Particle<Arm> start;
  start.q = config(p.start.mean);
  ece::belief::Rng rng(1);
  const auto cmd = ece::policy::GuardedMove{}.prepare(ctx, u);
  const auto out = ece::policy::GuardedMove{}.simulate(ctx, start, cmd, rng);
  Approach a;
  a.contact = out.event == ece::policy::StopEvent::Contact && out.particle.valid;
  for (const auto& c : out.particle.contacts)
    a.tips.insert(robot.bodies()[static_cast<std::size_t>(c.body)].name);
  Vec3 box = Vec3::Zero();
  for (const auto& o : p.scene.obstacles())
    if (o.name == "box") box = o.pose.translation();
  a.tool = robot.toolPose(out.particle.q).translation() - box;
  return a;
}

}  // namespace

TEST_CASE("the J1 model meets the box where a moved box is met, events within a stated band") {
  // A box moved by d (start exact) against the start's J1 off by −d/r (box nominal), for
  // d = −7..7 cm. Stated tolerance: the tool ends within 3 mm of the same point relative to the
  // box (measured 2.9 mm at 7 cm: the turned hand stops 0.03·sin(d/r) early, its tool point on a
  // radius 1.7 % short of r), and the fingertip events agree for |d| >= 2 cm (only the tip on the
  // box's side). For |d| <= 1.5 cm the moved box, square to the hand, is touched by both tips; the
  // turned arm meets the face at the angle d/r, so one tip touches 0.06·sin(d/r) before the other
  // and the J1 model sees the tip on the box's side only (both at d = 0 exactly).
  const auto p = ece::io::loadProblem(kFile);
  int both = 0;
  for (int mm = -70; mm <= 70; mm += 5) {
    const double d = mm * 1e-3;
    INFO("d " << d);
    const auto box = approach(ea::withObstacleMoved(p, "box", {0.0, d, 0.0}), p);
    const auto yaw = approach(ea::withStartOffset(p, 0, -d / kRadius), p);
    REQUIRE(box.contact);
    REQUIRE(yaw.contact);
    CHECK((box.tool - yaw.tool).norm() < 3e-3);
    CHECK(box.tool.y() == Approx(-d).margin(1e-6));  // the hand did not move: the box did
    const std::string side = d > 0.0 ? "index_tip" : "little_tip";
    if (std::abs(d) >= 0.02 - 1e-9) {
      CHECK(box.tips == std::set<std::string>{side});
      CHECK(yaw.tips == box.tips);
    } else {
      CHECK(box.tips == std::set<std::string>{"index_tip", "little_tip"});
      both += 1;
      if (mm != 0) CHECK(yaw.tips == std::set<std::string>{side});
    }
  }
  CHECK(both == 7);  // |d| <= 1.5 cm
}

TEST_CASE("ConCET's policy branches on the fingertip events and executes at every box shift") {
  const auto p = ece::io::loadProblem(kFile);
  ea::SolveOptions o;
  o.planner = "concet";
  o.seed = 1;
  o.max_iterations = 500;  // seed 1 solves in 66
  const auto r = ea::solveProblem(p, o);
  REQUIRE(r.status == ece::planning::PlannerStatus::EXACT_SOLUTION);
  REQUIRE(ea::isPolicyPlan(r.plan));
  std::set<std::string> labels;
  int branching = 0;
  for (const auto& n : r.plan["policy"]["nodes"]) {
    if (!n.contains("action")) continue;
    const std::string a = n["action"]["action"].get<std::string>();
    CHECK((a == "connect" || a == "guarded_move"));  // planner.slides false
    branching += n["outcomes"].size() > 1;
    for (const auto& out : n["outcomes"]) labels.insert(out["label"].get<std::string>());
  }
  CHECK(branching >= 2);
  CHECK(labels.count("index_tip") == 1);
  CHECK(labels.count("little_tip") == 1);
  CHECK(labels.count("index_tip, little_tip") == 1);
  // Executed with the box truly moved and in the J1 model, at every shift the paper evaluated
  // (the bench gives 200 executions per shift over 20 seeds, docs/robots.md).
  ea::ExecuteOptions eo;
  eo.trials = 100;
  eo.seed = 7;
  for (double d : {-0.06, -0.04, -0.02, 0.0, 0.02, 0.04, 0.06}) {
    INFO("d " << d);
    const auto box =
        ea::executePolicyJson(ea::withObstacleMoved(p, "box", {0.0, d, 0.0}), r.plan, eo);
    const auto yaw = ea::executePolicyJson(ea::withStartOffset(p, 0, -d / kRadius), r.plan, eo);
    CHECK(box.rate() >= 0.9);
    CHECK(yaw.rate() >= 0.9);
  }
  // And the policy does not succeed where it cannot: the box 12 cm away, outside its b_0.
  const auto far =
      ea::executePolicyJson(ea::withObstacleMoved(p, "box", {0.0, 0.12, 0.0}), r.plan, eo);
  CHECK(far.rate() < 0.5);
}

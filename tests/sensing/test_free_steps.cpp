// Certified free steps (ContactDetector::probeStep): the swept-motion bounds of every bundled
// robot hold, Scene::boxClearance never exceeds a true distance, and probeStep answers exactly
// what probe does on every step of random lines through every bundled problem.
#include <catch2/catch.hpp>
#include <random>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "ece/app/solve.hpp"
#include "ece/core/defaults.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/sensing/contact_detector.hpp"

using namespace ece;

namespace {

const std::string kData = ECE_DATA_DIR;
const char* const kProblems[] = {"gripper_pomdp", "gripper_maze",  "gripper_large_maze",
                                 "wam_wall",      "wam_wall_urdf", "panda_peg"};

template <class R>
typename R::Configuration randomConfiguration(const R& robot, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  typename R::Configuration q;
  for (int j = 0; j < R::kDof; ++j)
    q[j] = robot.lowerLimits()[j] + u(rng) * (robot.upperLimits()[j] - robot.lowerLimits()[j]);
  return q;
}

// Points of a body in its own frame that reach its bounding radius: the centre and the
// extreme points along each axis (box corners for a box).
std::vector<geometry::Vec3> probePoints(const geometry::Shape& shape) {
  std::vector<geometry::Vec3> pts{geometry::Vec3::Zero()};
  if (const auto* b = std::get_if<geometry::Box>(&shape)) {
    for (int k = 0; k < 8; ++k)
      pts.emplace_back((k & 1 ? 1 : -1) * b->half_extents.x(),
                       (k & 2 ? 1 : -1) * b->half_extents.y(),
                       (k & 4 ? 1 : -1) * b->half_extents.z());
    return pts;
  }
  const double r = geometry::boundingRadius(shape);
  for (int a = 0; a < 3; ++a) {
    pts.push_back(r * geometry::Vec3::Unit(a));
    pts.push_back(-r * geometry::Vec3::Unit(a));
  }
  return pts;
}

}  // namespace

TEST_CASE("no body point moves farther than the swept-motion bound of a joint-space step") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const char* name : kProblems) {
    const scene::Problem p = io::loadProblem(kData + "/problems/" + name + ".json");
    io::visitRobot(p.robot, [&](const auto& robot) {
      using R = std::decay_t<decltype(robot)>;
      constexpr int dof = R::kDof;
      const auto bodies = robot.bodies();
      const auto bounds = robot.motionBounds();
      REQUIRE(bounds.size() == bodies.size() * dof);
      std::vector<geometry::Pose> X0(bodies.size()), X1(bodies.size());
      double tightest = 0.0;  // the largest observed displacement over its bound
      for (int trial = 0; trial < 2000; ++trial) {
        const typename R::Configuration q = randomConfiguration(robot, rng);
        typename R::Configuration dq;
        for (int j = 0; j < dof; ++j) dq[j] = 0.05 * n(rng);
        robot.bodyPoses(q, X0);
        robot.bodyPoses(typename R::Configuration(q + dq), X1);
        for (std::size_t b = 0; b < bodies.size(); ++b) {
          double bound = 0.0;
          for (int j = 0; j < dof; ++j) bound += std::abs(dq[j]) * bounds[b * dof + j];
          for (const geometry::Vec3& x : probePoints(bodies[b].shape)) {
            const double moved = (X1[b] * x - X0[b] * x).norm();
            INFO(name << " body " << bodies[b].name << " trial " << trial);
            REQUIRE(moved <= bound + 1e-12);
            if (bound > 0.0) tightest = std::max(tightest, moved / bound);
          }
        }
      }
      // Sound but not vacuous: some step uses a fair share of its bound.
      INFO(name);
      CHECK(tightest > 0.3);
    });
  }
}

TEST_CASE("boxClearance is a lower bound on the distance from a box to every obstacle") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : {"gripper_maze", "wam_wall", "panda_peg"}) {
    const scene::Problem p = io::loadProblem(kData + "/problems/" + name + ".json");
    const scene::Scene& s = p.scene;
    const geometry::Aabb world = s.bounds();
    int touching = 0, clear = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      geometry::Vec3 c, h;
      for (int a = 0; a < 3; ++a) {
        const double span = world.max[a] - world.min[a];
        c[a] = world.min[a] - 0.2 * span + 1.4 * span * u(rng);
        h[a] = 0.002 + 0.1 * span * u(rng);
      }
      geometry::Pose X = geometry::Pose::Identity();
      X.translation() = c;
      const geometry::Shape box = geometry::Box{h};
      const double bound = s.boxClearance(geometry::aabb(box, X));
      double exact = std::numeric_limits<double>::infinity();
      for (const auto& o : s.obstacles()) {
        geometry::DistanceResult d;
        exact = std::min(exact, geometry::distance(box, X, o.shape, o.pose, {false}, d));
      }
      INFO(name << " trial " << trial << " bound " << bound << " exact " << exact);
      REQUIRE(bound >= 0.0);
      REQUIRE(bound <= std::max(exact, 0.0) + 1e-12);
      (bound == 0.0 ? touching : clear) += 1;
    }
    CHECK(touching > 100);
    CHECK(clear > 100);
  }
}

TEST_CASE("probeStep gives probe's answer on every step of random lines, bundled problems") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const char* name : kProblems) {
    const scene::Problem p = io::loadProblem(kData + "/problems/" + name + ".json");
    io::visitRobot(p.robot, [&](const auto& robot) {
      using R = std::decay_t<decltype(robot)>;
      using Cfg = typename R::Configuration;
      const sensing::ContactDetector<R> stepper(robot, p.scene, core::kDefaultMargin);
      const sensing::ContactDetector<R> full(robot, p.scene, core::kDefaultMargin);
      long steps = 0, touches = 0, infeasible = 0;
      for (int line = 0; line < 300; ++line) {
        // From the start (free, near the problem's obstacles) or from anywhere in the limits.
        Cfg q = line % 2 == 0 ? Cfg(p.start.mean) : randomConfiguration(robot, rng);
        Cfg dq;
        for (int j = 0; j < R::kDof; ++j) dq[j] = n(rng);
        dq *= p.params.step / dq.norm();
        stepper.beginMotion();
        int touched = 0;
        for (int k = 0; k < 400; ++k) {
          // Per-step noise, as the noise models perturb the commanded step.
          const Cfg step = dq + 0.2 * p.params.step * Cfg::NullaryExpr([&] { return n(rng); });
          const Cfg next = q + step;
          const sensing::Probe a = stepper.probeStep(next, step);
          const sensing::Probe b = full.probe(next);
          INFO(name << " line " << line << " step " << k);
          REQUIRE(a == b);
          ++steps;
          if (b == sensing::Probe::Infeasible) {
            ++infeasible;
            break;
          }
          // A motion leaving its initial contact steps on through a few touches (the
          // certificate of the motion must account for them); the others stop at the first.
          if (b == sensing::Probe::Touch) {
            ++touches;
            if (line % 3 != 0 || ++touched > 3) break;
          }
          q = next;
        }
      }
      INFO(name << ": " << steps << " steps, " << touches << " touches, " << infeasible
                << " infeasible, " << stepper.certifiedSteps() << " certified");
      CHECK(touches + infeasible > 50);
      CHECK(stepper.certifiedSteps() > steps / 10);  // the certificate did answer
    });
  }
}

TEST_CASE("feasible answers as scene::selfCollides on random configurations") {
  // The detector tests each pair with boxes computed once per configuration; the answer must
  // be the scene's pairwise test's, on every bundled robot, both ways.
  std::mt19937_64 rng(5);
  for (const char* name : kProblems) {
    const scene::Problem p = io::loadProblem(kData + "/problems/" + name + ".json");
    io::visitRobot(p.robot, [&](const auto& robot) {
      using R = std::decay_t<decltype(robot)>;
      const sensing::ContactDetector<R> det(robot, p.scene, core::kDefaultMargin);
      std::vector<geometry::Pose> X(robot.bodies().size());
      int colliding = 0;
      for (int trial = 0; trial < 3000; ++trial) {
        const auto q = randomConfiguration(robot, rng);
        robot.bodyPoses(q, std::span<geometry::Pose>(X));
        const bool hit = scene::selfCollides(robot.bodies(), X, robot.selfCollisionPairs());
        INFO(name << " trial " << trial);
        REQUIRE(det.feasible(q) == !hit);
        colliding += hit;
      }
      INFO(name << ": " << colliding << " of 3000 self-collide");
      CHECK((robot.selfCollisionPairs().empty() || colliding > 0));
    });
  }
}

TEST_CASE("plans are the same bytes with certified steps on and off") {
  for (const auto& [name, planner, iterations] :
       {std::tuple{"gripper_pomdp", "cerrt", 3000}, std::tuple{"wam_wall", "cerrt", 600},
        std::tuple{"wam_wall", "concerrt", 300}, std::tuple{"panda_peg", "cet", 300}}) {
    const scene::Problem p = io::loadProblem(kData + "/problems/" + name + ".json");
    app::SolveOptions o;
    o.planner = planner;
    o.seed = 2;
    o.time_limit = 1e6;
    o.max_iterations = iterations;
    o.want_tree = true;
    const auto on = app::solveProblem(p, o);
    o.certified_steps = false;
    const auto off = app::solveProblem(p, o);
    INFO(name << " " << planner);
    CHECK(on.iterations == off.iterations);
    CHECK(on.tree.dump() == off.tree.dump());
    CHECK(on.plan.dump() == off.plan.dump());
  }
}

// Uses the installed headers only (ece::ece, nothing compiled): a sphere resting on a box touches
// it and a gap separates them; then CERRT for the planar gripper with a tactile sensor and the
// paper's noise (a combination ece::app does not compile) is instantiated here and solves a
// free-space task beside a wall.
#include <cstdio>
#include <ece/geometry/collision.hpp>
#include <ece/planning/planner.hpp>
#include <ece/robot/planar_gripper.hpp>
#include <ece/sensing/contact_sensors.hpp>

namespace {

bool collisionKernels() {
  using namespace ece::geometry;
  Pose box = Pose::Identity();
  Pose ball = Pose::Identity();
  ball.translation() << 0, 0, 1.1;
  CollisionRequest req;
  req.enable_contact = true;
  CollisionResult res;
  const bool touching = collide(Sphere{0.2}, ball, Box{{1, 1, 1}}, box, req, res);
  DistanceResult d;
  ball.translation() << 0, 0, 1.5;
  distance(Sphere{0.2}, ball, Box{{1, 1, 1}}, box, DistanceRequest{}, d);
  std::printf("touching=%d depth=%.3f gap=%.3f\n", touching, res.contact.penetration_depth,
              d.distance);
  return touching && d.distance > 0.29 && d.distance < 0.31;
}

bool headerOnlyPlanner() {
  using ece::robot::PlanarGripper;
  using T = ece::planning::PlannerTraits<PlanarGripper, ece::sensing::TactileSensor,
                                         ece::policy::PaperNoise<2>>;
  ece::scene::Obstacle wall{"wall", ece::geometry::Box{{0.1, 1.0, 0.5}},
                            ece::geometry::Pose::Identity()};
  wall.pose.translation() << 2.2, 0.0, 0.5;
  const ece::scene::Scene scene("wall", {wall}, {});
  const PlanarGripper robot;
  ece::planning::PlanningProblem<PlanarGripper::Configuration> task;
  task.start << -1.0, 0.0;
  task.sigma_init << 0.05, 0.05;
  task.goal << 1.0, 0.5;
  task.goal_tolerance = 0.2;
  ece::planning::PlannerSettings settings;
  settings.step = 0.01;
  ece::planning::Cerrt<T> planner(robot, scene, {}, ece::policy::PaperNoise<2>{{0.02, 0.02}}, task,
                                  settings);
  const auto status = planner.solve(ece::planning::PlannerTerminationCondition(30.0, 20000));
  std::printf("header-only cerrt: %s, %zu vertices\n",
              std::string(ece::planning::statusName(status)).c_str(), planner.searchSize());
  return status == ece::planning::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace

int main() {
  return collisionKernels() && headerOnlyPlanner() ? 0 : 1;
}

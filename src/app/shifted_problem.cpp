// A loaded problem with one obstacle moved, or its start moved (ece/app/shifted_problem.hpp).
#include "ece/app/shifted_problem.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ece::app {

scene::Problem withObstacleMoved(const scene::Problem& p, const std::string& name,
                                 const geometry::Vec3& offset) {
  std::vector<scene::Obstacle> obstacles(p.scene.obstacles().begin(), p.scene.obstacles().end());
  int index = -1;
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].name == name) index = static_cast<int>(i);
  if (index < 0)
    throw std::invalid_argument("withObstacleMoved: no obstacle \"" + name + "\" in scene \"" +
                                p.scene.name() + "\"");
  obstacles[static_cast<std::size_t>(index)].pose.translation() += offset;
  std::vector<scene::Surface> surfaces(p.scene.surfaces().begin(), p.scene.surfaces().end());
  for (auto& s : surfaces) {
    if (s.obstacle != index) continue;
    s.point += offset;
    for (auto& c : s.polygon) c += offset;
  }
  scene::Problem out = p;
  out.scene = scene::Scene(p.scene.name(), std::move(obstacles), std::move(surfaces));
  io::visitRobot(p.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    const auto q = io::toConfiguration<R>(p.goal.configuration, "/goal/configuration");
    const geometry::Vec3 target = robot.toolPose(q).translation() + offset;
    out.goal.configuration = toolPointIk(robot, q, target);
  });
  out.start.sigma_init.setZero();
  return out;
}

scene::Problem withStartOffset(const scene::Problem& p, int joint, double delta) {
  if (joint < 0 || joint >= p.start.mean.size())
    throw std::invalid_argument("withStartOffset: joint " + std::to_string(joint) +
                                " out of range");
  scene::Problem out = p;
  out.start.mean[joint] += delta;
  out.start.sigma_init.setZero();
  return out;
}

}  // namespace ece::app

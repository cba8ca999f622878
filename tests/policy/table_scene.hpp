// A wide table under the planar gripper: the smallest scene where contact collapses uncertainty.
#pragma once

#include "ece/robot/planar_gripper.hpp"
#include "ece/scene/scene.hpp"
#include "ece/scene/surfaces.hpp"

namespace ece::test {

/// Table top at y = −2.5, 10 wide; optional wall whose face (normal −x) is at x = wall_x.
inline scene::Scene tableScene(double wall_x = 100.0) {
  std::vector<scene::Obstacle> obs;
  obs.push_back({"table", geometry::Box{{5.0, 0.05, 0.5}},
                 geometry::Pose(Eigen::Translation3d(0.0, -2.55, 0.5))});
  obs.push_back({"wall", geometry::Box{{0.05, 2.0, 0.5}},
                 geometry::Pose(Eigen::Translation3d(wall_x + 0.05, -1.0, 0.5))});
  std::vector<scene::Surface> surf;
  surf.push_back(scene::boxFace(obs, 0, scene::faceIndex("+y")));
  surf.push_back(scene::boxFace(obs, 1, scene::faceIndex("-x")));
  return scene::Scene("table", std::move(obs), std::move(surf));
}

}  // namespace ece::test

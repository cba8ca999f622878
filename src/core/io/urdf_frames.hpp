// Private to src/core/io: what the URDF reader's two units (urdf_robot.cpp: the joints,
// urdf_bodies.cpp: the collision bodies) share. Not installed; names urdfdom types.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>
#include <utility>
#include <vector>

#include "ece/io/load_error.hpp"
#include "ece/io/urdf_robot.hpp"

namespace ece::io::urdf_detail {

std::string num(double x);
std::string vecText(const geometry::Vec3& v);

/// A URDF link that carries bodies: its chain frame index and its pose in that frame.
struct ChainLink {
  urdf::LinkConstSharedPtr link;
  int index = 0;
  geometry::Pose in_frame = geometry::Pose::Identity();
};

struct Context {
  const UrdfRobotSpec* spec = nullptr;
  urdf::ModelInterfaceSharedPtr model;
  std::vector<ChainLink> links;         ///< root to tool, fixed side links after their parent
  std::vector<std::string> path_links;  ///< the links on the path root → tool

  /// An error in the URDF: its file and the element.
  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw LoadError(spec->file, element, message);
  }
  /// An error in the problem's robot object: the problem file and the JSON pointer.
  [[noreturn]] void failSpec(const std::string& pointer, const std::string& message) const {
    throw LoadError(spec->problem_file.empty() ? spec->file : spec->problem_file, pointer, message);
  }
  std::string jointName(const urdf::Joint& j) const { return "joint \"" + j.name + "\""; }

  /// A joint's <origin> as a pose; quarter-turn rpy are rebuilt exactly (see urdf_bodies.cpp).
  geometry::Pose origin(const urdf::Joint& j) const;
  /// Records `link` (and the links hanging off it by fixed joints) in chain frame `index`.
  void addLink(const urdf::LinkConstSharedPtr& link, int index, const geometry::Pose& in_frame);
};

/// Entries within 1e-15 of 0 or ±1 become exactly that (a product of a frame and its inverse).
geometry::Pose snapped(const geometry::Pose& p);
/// urdfdom's pose (position, quaternion) as ours; `element` names it in errors.
geometry::Pose poseOf(const Context& c, const urdf::Pose& p, const std::string& element);

void buildJoints(Context& c, const urdf::LinkConstSharedPtr& root,
                 const urdf::LinkConstSharedPtr& tool, UrdfChain::Description& d);
/// Bodies, sensors and self-collision pairs of d from c.links and the spec's lists.
void buildBodies(const Context& c, UrdfChain::Description& d);

}  // namespace ece::io::urdf_detail

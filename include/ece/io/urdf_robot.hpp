// ece/io/urdf_robot.hpp — a serial arm from a URDF file: the chain from a root link to a tool
// link, its collision primitives (or the problem file's overrides), sensors and allowed pairs.
//
// Usage (link ece::core; the parser, urdfdom, stays in src/core/io/, not in any header):
//   ece::io::UrdfRobotSpec s;
//   s.file = "data/robots/barrett_wam.urdf"; s.root = "wam_base"; s.tool = "wam_flange";
//   s.sensors = {"ball_sensor"};
//   ece::robot::SerialChain<7> arm = ece::io::loadUrdfChain(s);   // LoadError on bad input
//
// In a problem file this is "robot": {"type": "urdf", ...} (docs/robots.md). Only 7-joint
// chains are compiled (the same type as the built-in WAM, so no planner is instantiated again);
// another count is an error naming the file and the count.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ece/geometry/shapes.hpp"
#include "ece/io/bounded_read.hpp"
#include "ece/io/load_error.hpp"
#include "ece/robot/serial_chain.hpp"

namespace ece::io {

/// The joint counts a URDF chain may have: the SerialChain<N> the planners are compiled for.
inline constexpr int kUrdfDof = 7;
using UrdfChain = robot::SerialChain<kUrdfDof>;

/// One primitive replacing a link's URDF collision geometry.
struct UrdfShape {
  std::string name;  ///< body name ("" : the link's name, with _<k> when it has several)
  geometry::Shape shape;
  geometry::Pose origin = geometry::Pose::Identity();  ///< in the URDF link frame
};

struct UrdfLinkOverride {
  std::string link;
  std::vector<UrdfShape> shapes;  ///< empty: the link has no collision bodies
};

struct UrdfRobotSpec {
  std::string file;  ///< the URDF path (a problem file's is resolved against it)
  std::string root;  ///< "" : the URDF's root link
  std::string tool;  ///< the link whose frame is the last link frame (required)
  geometry::Pose tool_offset = geometry::Pose::Identity();  ///< TCP in the tool link frame
  geometry::Vec3 base_offset = geometry::Vec3::Zero();      ///< world translation of the root
  std::vector<std::string> sensors;                         ///< body or link names
  std::vector<UrdfLinkOverride> overrides;
  std::vector<std::pair<std::string, std::string>> allowed;  ///< body or link names
  /// Where the spec came from, for messages about its own fields ("" : the URDF file).
  std::string problem_file;
};

/// Reads the URDF within `limits` and builds the chain. Errors about the URDF name its file and
/// element (`link "x"`, `joint "y"`); errors about the spec's lists name the problem file and
/// the JSON pointer (/robot/sensors/1). Defined in src/core/io/urdf_robot.cpp.
UrdfChain loadUrdfChain(const UrdfRobotSpec& spec, const ReadLimits& limits = {});

/// loadUrdfChain with the URDF's text given (spec.file only names it in messages); the size cap
/// of `limits` applies to the text.
UrdfChain parseUrdfChain(const UrdfRobotSpec& spec, const std::string& text,
                         const ReadLimits& limits = {});

}  // namespace ece::io

// The URDF reader behind ece/io/urdf_robot.hpp, compiled once for ece::core: urdfdom parses
// the XML, this file walks the chain from the root link to the tool link, folds fixed joints
// into the neighbouring transforms (robot/axis_joint.hpp says which way and why) and turns
// collision primitives into bodies. urdfdom stays here, out of every public header.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ece/io/bounded_read.hpp"
#include "ece/io/urdf_robot.hpp"
#include "urdf_frames.hpp"

namespace ece::io {
namespace urdf_detail {

namespace {

/// urdfdom reports why it refuses a file through console_bridge (to stderr by default); this
/// collects the errors while one file is parsed so the LoadError carries them. console_bridge's
/// handler is process-wide: loading URDF files from several threads at once would mix messages.
class Capture : public console_bridge::OutputHandler {
 public:
  Capture() { console_bridge::useOutputHandler(this); }
  ~Capture() override { console_bridge::restorePreviousOutputHandler(); }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

/// The joints from root down to tool, in order; throws when tool is not below root.
std::vector<urdf::JointConstSharedPtr> pathJoints(const Context& c,
                                                  const urdf::LinkConstSharedPtr& root,
                                                  const urdf::LinkConstSharedPtr& tool) {
  std::vector<urdf::JointConstSharedPtr> up;
  for (urdf::LinkConstSharedPtr l = tool; l != root; l = l->getParent()) {
    if (!l->getParent())
      c.fail("link \"" + c.spec->tool + "\"",
             "no path from the root link \"" + root->name +
                 "\" to the tool link (the tool is not "
                 "below the root in the URDF tree; a serial chain runs from the root down to the "
                 "tool)");
    up.push_back(l->parent_joint);
  }
  return {up.rbegin(), up.rend()};
}

void checkJointType(const Context& c, const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
    case urdf::Joint::PRISMATIC:
    case urdf::Joint::FIXED:
      return;
    case urdf::Joint::FLOATING:
      c.fail(c.jointName(j),
             "joint type \"floating\" is not supported (a serial chain has "
             "revolute, continuous, prismatic and fixed joints)");
    case urdf::Joint::PLANAR:
      c.fail(c.jointName(j),
             "joint type \"planar\" is not supported (a serial chain has "
             "revolute, continuous, prismatic and fixed joints)");
    default:
      c.fail(c.jointName(j), "joint type is unknown");
  }
}

/// Joint limits: continuous joints get ±2π (one turn each way, the problem files' bound for a
/// revolute limit); `robot.limits` in the problem narrows them.
void jointLimits(const Context& c, const urdf::Joint& j, double& lo, double& hi) {
  if (j.type == urdf::Joint::CONTINUOUS) {
    lo = -2 * std::numbers::pi;
    hi = 2 * std::numbers::pi;
    return;
  }
  if (!j.limits) c.fail(c.jointName(j), "has no <limit> (revolute and prismatic joints need one)");
  lo = j.limits->lower;
  hi = j.limits->upper;
  if (!std::isfinite(lo) || !std::isfinite(hi))
    c.fail(c.jointName(j) + " <limit>",
           "expected finite lower and upper limits, got [" + num(lo) + ", " + num(hi) + "]");
  if (!(lo < hi))
    c.fail(c.jointName(j) + " <limit>",
           "expected lower < upper, got [" + num(lo) + ", " + num(hi) + "]");
}

geometry::Vec3 jointAxis(const Context& c, const urdf::Joint& j) {
  geometry::Vec3 a(j.axis.x, j.axis.y, j.axis.z);
  if (!a.allFinite())
    c.fail(c.jointName(j) + " <axis>", "expected finite numbers, got " + vecText(a));
  const double n = a.norm();
  if (!(n > 1e-9)) c.fail(c.jointName(j) + " <axis>", "is the zero vector");
  if (std::abs(n - 1.0) > 1e-12) a /= n;
  return a;
}

}  // namespace

/// Walks the chain: the moving joints with their posts, the base and every link's frame in the
/// chain frame that carries it (Context::links).
void buildJoints(Context& c, const urdf::LinkConstSharedPtr& root,
                 const urdf::LinkConstSharedPtr& tool, UrdfChain::Description& d) {
  const auto path = pathJoints(c, root, tool);
  c.path_links = {root->name};
  for (const auto& j : path) c.path_links.push_back(j->child_link_name);
  int moving = 0;
  for (const auto& j : path) {
    checkJointType(c, *j);
    moving += j->type != urdf::Joint::FIXED;
  }
  if (moving != kUrdfDof)
    c.fail("chain \"" + root->name + "\" -> \"" + tool->name + "\"",
           "has " + std::to_string(moving) + " moving joints; only " + std::to_string(kUrdfDof) +
               "-joint chains are compiled (SerialChain<7>, the built-in WAM's type, so no "
               "planner is instantiated again)");
  d.joints.emplace();
  // acc: the fixed transform from the last chain frame's moving link to the current link.
  geometry::Pose acc = geometry::Pose::Identity();
  std::vector<std::pair<urdf::LinkConstSharedPtr, geometry::Pose>> pending{{root, acc}};
  int k = 0;  // moving joints passed
  auto close = [&](const geometry::Pose& post) {
    // The chain frame k is now known: every link collected since the last one sits at
    // post^-1 · (its fixed transform) in it.
    const geometry::Pose inv = post.inverse(Eigen::Isometry);
    for (const auto& [link, at] : pending) c.addLink(link, k, inv * at);
    pending.clear();
  };
  for (const auto& j : path) {
    const geometry::Pose o = c.origin(*j);
    acc = acc * o;
    if (j->type == urdf::Joint::FIXED) {
      pending.emplace_back(c.model->getLink(j->child_link_name), acc);
      continue;
    }
    if (k == 0)
      d.base = acc;  // the world translation is applied by the caller
    else
      (*d.joints)[static_cast<std::size_t>(k - 1)].post = acc;
    close(acc);
    auto& joint = (*d.joints)[static_cast<std::size_t>(k)];
    joint.type = j->type == urdf::Joint::PRISMATIC ? robot::JointType::Prismatic
                                                   : robot::JointType::Revolute;
    joint.axis = jointAxis(c, *j);
    jointLimits(c, *j, d.lower[k], d.upper[k]);
    ++k;
    acc = geometry::Pose::Identity();
    pending.emplace_back(c.model->getLink(j->child_link_name), acc);
  }
  (*d.joints)[static_cast<std::size_t>(k - 1)].post = acc;
  close(acc);
}

}  // namespace urdf_detail

UrdfChain loadUrdfChain(const UrdfRobotSpec& spec, const ReadLimits& limits) {
  return parseUrdfChain(spec, readFileBounded(spec.file, limits), limits);
}

UrdfChain parseUrdfChain(const UrdfRobotSpec& spec, const std::string& text,
                         const ReadLimits& limits) {
  checkTextSize(spec.file, text.size(), limits);
  urdf_detail::Context c;
  c.spec = &spec;
  std::string why;
  try {
    const urdf_detail::Capture capture;
    c.model = urdf::parseURDF(text);
    why = capture.errors;
  } catch (const std::exception& e) {
    throw LoadError(spec.file, "", std::string("not a valid URDF: ") + e.what());
  }
  if (!c.model)
    throw LoadError(spec.file, "",
                    "not a valid URDF: " + (why.empty() ? std::string("urdfdom refused it") : why));
  const urdf::LinkConstSharedPtr root =
      spec.root.empty() ? c.model->getRoot() : c.model->getLink(spec.root);
  if (!root) c.failSpec("/robot/root", "no link \"" + spec.root + "\" in " + spec.file);
  if (spec.tool.empty()) c.failSpec("/robot/tool", "missing the tool link");
  const urdf::LinkConstSharedPtr tool = c.model->getLink(spec.tool);
  if (!tool) c.failSpec("/robot/tool", "no link \"" + spec.tool + "\" in " + spec.file);

  UrdfChain::Description d;
  d.name = c.model->getName().empty() ? "urdf" : c.model->getName();
  urdf_detail::buildJoints(c, root, tool, d);
  geometry::Pose world = geometry::Pose::Identity();
  world.translation() = spec.base_offset;
  d.base = world * d.base;
  d.tool = spec.tool_offset;
  urdf_detail::buildBodies(c, d);
  try {
    return UrdfChain(std::move(d));
  } catch (const std::invalid_argument& e) {
    throw LoadError(spec.file, "", e.what());
  }
}

}  // namespace ece::io

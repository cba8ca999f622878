// ece/io/detail/urdf_spec_io.hpp — a problem file's "robot": {"type": "urdf", ...} object read
// into an UrdfRobotSpec (fields: docs/problem-format.md, docs/robots.md), and the chain loaded
// from it when ece::core is linked (the URDF parser is compiled there only).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "ece/io/detail/json_reader.hpp"
#include "ece/io/detail/value_bounds.hpp"
#include "ece/io/scene_io.hpp"
#include "ece/io/urdf_robot.hpp"

namespace ece::io::detail {

/// {"xyz": [3], "rpy": [3]}, both optional (metres, radians, R = Rz(yaw)·Ry(pitch)·Rx(roll)).
inline geometry::Pose parseOrigin(const Node& n) {
  n.allowOnly({"xyz", "rpy"});
  geometry::Pose p = geometry::Pose::Identity();
  if (auto x = n.optional("xyz")) {
    p.translation() = x->vector(3);
    for (int i = 0; i < 3; ++i) worldLength(x->at(i), p.translation()[i]);
  }
  if (auto r = n.optional("rpy")) p.linear() = rotationRpy(r->vector(3));
  return p;
}

/// One override primitive: {"name", "type": "sphere"|"box"|"capsule"|"cylinder", sizes,
/// "origin"}; sizes as in scene files (box "size" full edges, capsule and cylinder "length" full).
inline UrdfShape parseUrdfShape(const Node& n) {
  n.requireObject();
  UrdfShape s;
  const Node type = n.child("type");
  const std::string t = type.string();
  if (auto nm = n.optional("name")) s.name = nm->string();
  if (auto o = n.optional("origin")) s.origin = parseOrigin(*o);
  if (t == "sphere") {
    n.allowOnly({"name", "type", "origin", "radius"});
    const Node r = n.child("radius");
    s.shape = geometry::Sphere{sizeLength(r, r.positive())};
  } else if (t == "box") {
    n.allowOnly({"name", "type", "origin", "size"});
    const Node size = n.child("size");
    const Eigen::VectorXd v = size.vector(3);
    for (int i = 0; i < 3; ++i) sizeLength(size.at(i), size.at(i).positive());
    s.shape = geometry::Box{0.5 * geometry::Vec3(v[0], v[1], v[2])};
  } else if (t == "capsule") {
    n.allowOnly({"name", "type", "origin", "radius", "length"});
    const Node r = n.child("radius"), len = n.child("length");
    s.shape =
        geometry::Capsule{sizeLength(r, r.positive()), 0.5 * worldLength(len, len.nonNegative())};
  } else if (t == "cylinder") {
    n.allowOnly({"name", "type", "origin", "radius", "length"});
    const Node r = n.child("radius"), len = n.child("length");
    s.shape =
        geometry::Cylinder{sizeLength(r, r.positive()), 0.5 * sizeLength(len, len.positive())};
  } else {
    type.failValue(
        "unknown collision primitive (expected \"sphere\", \"box\", \"capsule\" or "
        "\"cylinder\")");
  }
  return s;
}

inline std::vector<std::string> parseNames(const Node& n) {
  if (!n.value->is_array()) n.failValue("expected an array of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(n.at(i).string());
  return out;
}

/// The spec of a "urdf" robot object; the URDF path is resolved against the problem file.
inline UrdfRobotSpec parseUrdfSpec(const Node& robot, const std::string& problem_file) {
  UrdfRobotSpec s;
  s.problem_file = problem_file;
  const std::filesystem::path rel = robot.child("file").string();
  s.file = (rel.is_absolute() ? rel : std::filesystem::path(problem_file).parent_path() / rel)
               .lexically_normal()
               .string();
  if (auto r = robot.optional("root")) s.root = r->string();
  s.tool = robot.child("tool").string();
  if (auto t = robot.optional("tool_offset")) s.tool_offset = parseOrigin(*t);
  if (auto b = robot.optional("base_offset")) s.base_offset = b->vector(3);
  if (auto v = robot.optional("sensors")) s.sensors = parseNames(*v);
  if (auto v = robot.optional("collision_overrides")) {
    if (!v->value->is_array()) v->failValue("expected an array of {\"link\", \"shapes\"}");
    for (std::size_t i = 0; i < v->size(); ++i) {
      const Node o = v->at(i);
      o.allowOnly({"link", "shapes"});
      UrdfLinkOverride ov;
      ov.link = o.child("link").string();
      const Node shapes = o.child("shapes");
      if (!shapes.value->is_array()) shapes.failValue("expected an array of primitives");
      for (std::size_t k = 0; k < shapes.size(); ++k)
        ov.shapes.push_back(parseUrdfShape(shapes.at(k)));
      s.overrides.push_back(std::move(ov));
    }
  }
  if (auto v = robot.optional("allowed_collisions")) {
    if (!v->value->is_array()) v->failValue("expected an array of [name, name] pairs");
    for (std::size_t i = 0; i < v->size(); ++i) {
      const std::vector<std::string> pair = parseNames(v->at(i));
      if (pair.size() != 2) v->at(i).failValue("expected a pair [name, name]");
      s.allowed.emplace_back(pair[0], pair[1]);
    }
  }
  return s;
}

/// The chain of a "urdf" robot object, read once at load (errors are load errors). With `files`
/// (a problem parsed from memory), the URDF's text is looked up there by its resolved path, as
/// the scene is: nothing is read from the disk.
template <class Files>
std::shared_ptr<const UrdfChain> loadUrdfRobot(const Node& robot, const std::string& problem_file,
                                               const ReadLimits& limits, const Files* files) {
  const UrdfRobotSpec spec = parseUrdfSpec(robot, problem_file);
#ifdef ECE_COMPILED_LIBRARY
  if (!files) return std::make_shared<const UrdfChain>(loadUrdfChain(spec, limits));
  const auto it = files->find(spec.file);
  if (it == files->end())
    robot.child("file").failValue("URDF file not found (resolved to " + spec.file + ")");
  return std::make_shared<const UrdfChain>(parseUrdfChain(spec, it->second, limits));
#else
  (void)limits;
  (void)files;
  robot.child("type").failValue(
      "robot type \"urdf\" needs the compiled library: link ece::core (URDF files are parsed "
      "by urdfdom there, not in the headers)");
#endif
}

}  // namespace ece::io::detail

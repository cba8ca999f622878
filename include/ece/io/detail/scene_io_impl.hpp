// ece/io/detail/scene_io_impl.hpp — the definitions behind ece/io/scene_io.hpp (compiled once in
// src/core when ECE_COMPILED_LIBRARY is set, else included by the header).
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ece/io/detail/json_reader.hpp"
#include "ece/io/detail/value_bounds.hpp"
#include "ece/io/scene_io.hpp"
#include "ece/scene/scene.hpp"
#include "ece/scene/surfaces.hpp"

namespace ece::io {

/// Rotation from roll, pitch, yaw (radians), fixed axes x then y then z.
ECE_INLINE geometry::Mat3 rotationRpy(const geometry::Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), geometry::Vec3::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), geometry::Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), geometry::Vec3::UnitX()))
      .toRotationMatrix();
}

namespace detail {

inline scene::Obstacle parseObstacle(const Node& n) {
  n.requireObject();
  scene::Obstacle o;
  o.name = n.child("name").string();
  if (o.name.empty()) n.child("name").failValue("expected a non-empty name");
  const Node type_node = n.child("type");
  const std::string type = type_node.string();
  geometry::Vec3 centre = geometry::Vec3::Zero(), rpy = geometry::Vec3::Zero();
  if (auto c = n.optional("center")) {
    centre = c->vector(3);
    for (int i = 0; i < 3; ++i) worldLength(c->at(i), centre[i]);
  } else if (type != "halfspace")
    n.child("center");  // required except for half-spaces
  if (auto r = n.optional("rpy")) rpy = r->vector(3);
  o.pose = geometry::Pose::Identity();
  o.pose.translation() = centre;
  o.pose.linear() = rotationRpy(rpy);
  if (type == "box") {
    n.allowOnly({"name", "type", "center", "rpy", "size"});
    const Node size = n.child("size");
    const Eigen::VectorXd s = size.vector(3);
    for (int i = 0; i < 3; ++i) {
      if (!(s[i] > 0)) size.at(i).failValue("expected a box size > 0");
      sizeLength(size.at(i), s[i]);
    }
    o.shape = geometry::Box{0.5 * geometry::Vec3(s[0], s[1], s[2])};
  } else if (type == "sphere") {
    n.allowOnly({"name", "type", "center", "rpy", "radius"});
    const Node r = n.child("radius");
    o.shape = geometry::Sphere{sizeLength(r, r.positive())};
  } else if (type == "capsule") {
    n.allowOnly({"name", "type", "center", "rpy", "radius", "length"});
    const Node r = n.child("radius"), len = n.child("length");
    o.shape =
        geometry::Capsule{sizeLength(r, r.positive()), 0.5 * worldLength(len, len.nonNegative())};
  } else if (type == "cylinder") {
    // The full "length", as a capsule's and as URDF's <cylinder length>; the shape stores half.
    n.allowOnly({"name", "type", "center", "rpy", "radius", "length"});
    const Node r = n.child("radius"), len = n.child("length");
    o.shape =
        geometry::Cylinder{sizeLength(r, r.positive()), 0.5 * sizeLength(len, len.positive())};
  } else if (type == "halfspace") {
    n.allowOnly({"name", "type", "center", "rpy", "normal", "offset"});
    const Node nn = n.child("normal");
    const Eigen::VectorXd v = nn.vector(3);
    if (!(v.norm() > 1e-12)) nn.failValue("expected a non-zero normal");
    // The plane's distance from the frame origin is offset / |normal|.
    const auto off = n.optional("offset");
    const double offset = off ? worldLength(*off, off->number() / v.norm()) : 0.0;
    o.shape = geometry::HalfSpace{geometry::Vec3(v / v.norm()), offset};
  } else {
    type_node.failValue(
        "unknown obstacle type (expected \"box\", \"sphere\", \"capsule\", \"cylinder\" or "
        "\"halfspace\")");
  }
  return o;
}

inline scene::Scene parseScene(const Node& root, const std::string& default_name) {
  root.requireObject();
  root.allowOnly({"name", "planar", "obstacles", "surfaces"});
  const std::string name = root.optional("name") ? root.child("name").string() : default_name;
  const bool planar = root.optional("planar") ? root.child("planar").boolean() : false;
  const Node list = root.child("obstacles");
  if (!list.value->is_array()) list.failValue("expected an array of obstacles");
  std::vector<scene::Obstacle> obstacles;
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < list.size(); ++i) {
    obstacles.push_back(parseObstacle(list.at(i)));
    if (!index.emplace(obstacles.back().name, static_cast<int>(i)).second)
      list.at(i).child("name").failValue("duplicate obstacle name");
  }
  std::vector<scene::Surface> surfaces;
  const auto sn = root.optional("surfaces");
  if (!sn || (sn->value->is_string() && sn->string() == "auto")) {
    // One broad phase serves the surface queries and the scene.
    return scene::withAutoSurfaces(scene::Scene(name, std::move(obstacles), {}), planar);
  } else if (sn->value->is_array()) {
    for (std::size_t i = 0; i < sn->size(); ++i) {
      const Node f = sn->at(i);
      f.requireObject();
      f.allowOnly({"name", "obstacle", "face"});
      const Node on = f.child("obstacle");
      const auto it = index.find(on.string());
      if (it == index.end()) on.failValue("surface names an unknown obstacle");
      const scene::Obstacle& o = obstacles[it->second];
      scene::Surface s;
      if (std::holds_alternative<geometry::HalfSpace>(o.shape)) {
        if (auto fn = f.optional("face"); fn && fn->string() != "plane")
          fn->failValue("a halfspace has only the face \"plane\"");
        s = halfSpacePlane(obstacles, it->second);
      } else if (std::holds_alternative<geometry::Box>(o.shape)) {
        const Node fn = f.child("face");
        const int face = scene::faceIndex(fn.string());
        if (face < 0)
          fn.failValue("unknown face (expected \"+x\", \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\")");
        s = scene::boxFace(obstacles, it->second, face);
      } else {
        on.failValue("surfaces can be faces of boxes or half-space planes only; obstacle is a " +
                     std::string(geometry::kindName(o.shape)));
      }
      if (auto nm = f.optional("name")) s.name = nm->string();
      surfaces.push_back(std::move(s));
    }
  } else {
    sn->failValue("expected \"auto\" or an array of surfaces");
  }
  return scene::Scene(name, std::move(obstacles), std::move(surfaces));
}

}  // namespace detail

/// Loads a scene file within `limits`. Throws LoadError naming the file, pointer and value.
ECE_INLINE scene::Scene loadScene(const std::string& path, const ReadLimits& limits) {
  const detail::Doc doc = detail::readDocument(path, limits);
  return detail::parseScene(detail::Node{&doc.file, &doc.root, ""},
                            std::filesystem::path(path).stem().string());
}

/// Parses a scene from JSON text with the checks and limits of loadScene.
ECE_INLINE scene::Scene parseSceneText(const std::string& text, const std::string& file,
                                       const ReadLimits& limits) {
  checkTextSize(file, text.size(), limits);
  const detail::json root = detail::parseDocument(file, text, limits);
  return detail::parseScene(detail::Node{&file, &root, ""},
                            std::filesystem::path(file).stem().string());
}

}  // namespace ece::io

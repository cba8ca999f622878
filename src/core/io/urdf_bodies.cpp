// The collision bodies of a URDF chain (ece/io/urdf_robot.hpp): URDF primitives or the
// problem's overrides, placed in the chain frames urdf_robot.cpp found; sensors and the
// self-collision pairs.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "ece/robot/serial_chain.hpp"
#include "urdf_frames.hpp"

namespace ece::io::urdf_detail {

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string vecText(const geometry::Vec3& v) {
  // A stream, not "[" + ...: GCC 12 warns (-Wrestrict) inside that chain of operator+.
  std::ostringstream s;
  s.precision(17);
  s << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  return s.str();
}

geometry::Pose snapped(const geometry::Pose& p) {
  constexpr double eps = 1e-15;
  geometry::Pose out = p;
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      double& x = out.linear()(r, col);
      for (const double v : {0.0, 1.0, -1.0})
        if (std::abs(x - v) <= eps) x = v;
    }
    if (std::abs(out.translation()[r]) <= eps) out.translation()[r] = 0.0;
  }
  return out;
}

namespace {

/// R = Rz(y)·Ry(p)·Rx(r) in closed form, zeros without sign (so a DH table's Rx(α) written as
/// an rpy is the matrix the DH loop builds from cos α and sin α).
geometry::Mat3 rpyMatrix(double r, double p, double y) {
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p);
  const double cy = std::cos(y), sy = std::sin(y);
  geometry::Mat3 R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return (R.array() + 0.0).matrix();
}

/// The multiple of π/2 within 1e-12 of a, or a.
double quarterTurn(double a, bool& snapped_all) {
  const double h = std::numbers::pi / 2;
  const double k = std::round(a / h);
  if (std::abs(a - k * h) <= 1e-12) return k * h;
  snapped_all = false;
  return a;
}

/// The shape of one URDF <collision> geometry. The one place URDF geometry types map to ours.
geometry::Shape shapeFromUrdf(const Context& c, const std::string& link, std::size_t index,
                              const urdf::Geometry& g) {
  const std::string where = "link \"" + link + "\" <collision> " + std::to_string(index);
  auto size = [&](double x, const char* what) {
    if (!std::isfinite(x) || !(x > 0))
      c.fail(where, std::string("expected a finite ") + what + " > 0, got " + num(x));
    return x;
  };
  switch (g.type) {
    case urdf::Geometry::SPHERE:
      return geometry::Sphere{size(static_cast<const urdf::Sphere&>(g).radius, "radius")};
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(g).dim;
      return geometry::Box{
          geometry::Vec3(size(d.x, "box size"), size(d.y, "box size"), size(d.z, "box size")) / 2};
    }
    case urdf::Geometry::CYLINDER: {  // URDF's length is the full height along local z
      const auto& y = static_cast<const urdf::Cylinder&>(g);
      return geometry::Cylinder{size(y.radius, "radius"), 0.5 * size(y.length, "length")};
    }
    case urdf::Geometry::MESH:
      c.fail(where, "is a mesh (" + static_cast<const urdf::Mesh&>(g).filename +
                        "); ece collides primitives only: give the link spheres, boxes or "
                        "capsules in the problem's robot \"collision_overrides\" "
                        "(docs/robots.md)");
  }
  c.fail(where, "has an unknown geometry type");
}

std::string bodyName(const std::string& given, const std::string& link, std::size_t k,
                     std::size_t n) {
  if (!given.empty()) return given;
  return n == 1 ? link : link + "_" + std::to_string(k);
}

}  // namespace

geometry::Pose poseOf(const Context& c, const urdf::Pose& p, const std::string& element) {
  const geometry::Vec3 t(p.position.x, p.position.y, p.position.z);
  const Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  if (!t.allFinite() || !q.coeffs().allFinite())
    c.fail(element + " <origin>", "expected finite numbers, got xyz " + vecText(t));
  geometry::Pose out = geometry::Pose::Identity();
  out.translation() = t;
  out.linear() = q.normalized().toRotationMatrix();
  // urdfdom keeps an rpy as a quaternion; a quarter turn read back and rebuilt from cos and
  // sin is the matrix a DH table gives (cos(π/2) = 6.1e-17, not the quaternion's 2.2e-16),
  // used only when it is the same rotation (getRPY is coarse near pitch ±π/2).
  double r = 0, pi = 0, y = 0;
  p.rotation.getRPY(r, pi, y);
  bool all = true;
  const geometry::Mat3 R =
      rpyMatrix(quarterTurn(r, all), quarterTurn(pi, all), quarterTurn(y, all));
  if (all && (R - out.linear()).cwiseAbs().maxCoeff() < 1e-9) out.linear() = R;
  return out;
}

geometry::Pose Context::origin(const urdf::Joint& j) const {
  return poseOf(*this, j.parent_to_joint_origin_transform, jointName(j));
}

void Context::addLink(const urdf::LinkConstSharedPtr& link, int index,
                      const geometry::Pose& in_frame) {
  links.push_back({link, index, in_frame});
  for (const auto& j : link->child_joints) {
    if (std::find(path_links.begin(), path_links.end(), j->child_link_name) != path_links.end())
      continue;
    if (j->type != urdf::Joint::FIXED)
      fail(jointName(*j), "moves and branches off the chain at link \"" + link->name +
                              "\" (a serial chain from \"" + path_links.front() + "\" to \"" +
                              path_links.back() +
                              "\" only; choose another tool link or fix the joint)");
    addLink(model->getLink(j->child_link_name), index, in_frame * origin(*j));
  }
}

namespace {

/// Bodies of one link: the override's shapes if it has one, else its URDF primitives.
void linkBodies(const Context& c, const ChainLink& l, std::vector<robot::Body>& out) {
  const std::string& name = l.link->name;
  const auto& ov = c.spec->overrides;
  const auto it = std::find_if(ov.begin(), ov.end(), [&](const auto& o) { return o.link == name; });
  if (it != ov.end()) {
    for (std::size_t k = 0; k < it->shapes.size(); ++k) {
      const UrdfShape& s = it->shapes[k];
      out.push_back({bodyName(s.name, name, k, it->shapes.size()), l.index, s.shape,
                     snapped(l.in_frame * s.origin), false});
    }
    return;
  }
  const auto& cols = l.link->collision_array;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const std::string where = "link \"" + name + "\" <collision> " + std::to_string(k);
    if (!cols[k]->geometry) c.fail(where, "has no geometry");
    const geometry::Shape shape = shapeFromUrdf(c, name, k, *cols[k]->geometry);
    const geometry::Pose at = poseOf(c, cols[k]->origin, where);
    out.push_back({bodyName(cols[k]->name, name, k, cols.size()), l.index, shape,
                   snapped(l.in_frame * at), false});
  }
}

/// Indices of the bodies a name means: the body of that name, else every body of that link.
std::vector<std::size_t> named(const Context& c, const std::vector<robot::Body>& bodies,
                               const std::vector<std::string>& owner, const std::string& n,
                               const std::string& pointer) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == n) out.push_back(i);
  if (out.empty())
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (owner[i] == n) out.push_back(i);
  if (out.empty())
    c.failSpec(pointer, "no collision body or chain link with bodies named \"" + n + "\"");
  return out;
}

}  // namespace

void buildBodies(const Context& c, UrdfChain::Description& d) {
  const UrdfRobotSpec& s = *c.spec;
  for (std::size_t i = 0; i < s.overrides.size(); ++i) {
    const bool known = std::any_of(c.links.begin(), c.links.end(), [&](const auto& l) {
      return l.link->name == s.overrides[i].link;
    });
    if (!known)
      c.failSpec("/robot/collision_overrides/" + std::to_string(i) + "/link",
                 "no link \"" + s.overrides[i].link + "\" on the chain in " + s.file);
  }
  std::vector<std::string> owner;  // the URDF link of each body
  for (const ChainLink& l : c.links) {
    linkBodies(c, l, d.bodies);
    owner.resize(d.bodies.size(), l.link->name);
  }
  for (std::size_t i = 0; i < d.bodies.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (d.bodies[i].name == d.bodies[j].name)
        c.failSpec("/robot", "two collision bodies are named \"" + d.bodies[i].name +
                                 "\" (name the overrides' shapes or the URDF <collision>s apart)");
  for (std::size_t i = 0; i < s.sensors.size(); ++i)
    for (std::size_t b :
         named(c, d.bodies, owner, s.sensors[i], "/robot/sensors/" + std::to_string(i)))
      d.bodies[b].is_sensor = true;
  std::vector<std::pair<std::string, std::string>> never;
  for (std::size_t i = 0; i < s.allowed.size(); ++i) {
    const std::string at = "/robot/allowed_collisions/" + std::to_string(i) + "/";
    for (std::size_t a : named(c, d.bodies, owner, s.allowed[i].first, at + "0"))
      for (std::size_t b : named(c, d.bodies, owner, s.allowed[i].second, at + "1"))
        if (a != b) never.emplace_back(d.bodies[a].name, d.bodies[b].name);
  }
  // Bodies of adjacent links (and of one link) touch through their joint by construction.
  d.self_collision_pairs = robot::pairsByLinkGap(d.bodies, 2, never);
}

}  // namespace ece::io::urdf_detail

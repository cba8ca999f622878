// ece/io/detail/problem_io_impl.hpp — the definitions behind ece/io/problem_io.hpp (compiled once
// in src/core when ECE_COMPILED_LIBRARY is set, else included by the header).
#pragma once

#include <filesystem>
#include <numbers>
#include <string>

#include "ece/io/detail/json_reader.hpp"
#include "ece/io/detail/problem_bounds.hpp"
#include "ece/io/detail/scene_io_impl.hpp"
#include "ece/io/detail/urdf_spec_io.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/scene_io.hpp"
#include "ece/scene/problem.hpp"

namespace ece::io {

/// Degrees of freedom of a robot type name, or -1 when the type is unknown.
ECE_INLINE int robotDof(const std::string& type) {
  if (type == "planar_gripper") return 2;
  if (type == "wam") return 7;
  if (type == "urdf") return kUrdfDof;  // the only count compiled; others fail at load
  return -1;
}

namespace detail {

/// start.distribution: "normal" (default, the paper's truncated normal) or "uniform" (true).
inline bool uniformStart(const Node& start) {
  const auto d = start.optional("distribution");
  if (!d) return false;
  const std::string v = d->string();
  if (v != "normal" && v != "uniform")
    d->failValue("unknown start distribution (expected \"normal\" or \"uniform\")");
  return v == "uniform";
}

/// Scale for angles of an object with an optional sibling "unit": "rad" (default) | "deg".
/// `revolute`: every joint is (a URDF chain with a prismatic joint takes radians and metres).
inline double angleScale(const Node& obj, bool revolute) {
  const auto u = obj.optional("unit");
  if (!u) return 1.0;
  const std::string unit = u->string();
  if (unit == "rad") return 1.0;
  if (unit == "deg") {
    if (!revolute)
      u->failValue("\"deg\" applies to all-revolute robots only (this one has a prismatic joint)");
    return std::numbers::pi / 180.0;
  }
  u->failValue("unknown unit (expected \"rad\" or \"deg\")");
}

inline void parsePlanner(const Node& n, scene::PlannerParams& p) {
  n.allowOnly({"particles", "step", "gamma", "beta_init", "alpha", "goal_bias", "epsilon",
               "time_limit", "max_iterations", "seed", "guarded_max_length", "branching_limit",
               "min_branch_probability", "slides"});
  if (auto v = n.optional("particles")) p.particles = static_cast<int>(v->integer(1, 1 << 20));
  if (auto v = n.optional("step")) p.step = v->positive();
  if (auto v = n.optional("gamma")) p.gamma = v->inRange(0, 1);
  if (auto v = n.optional("beta_init")) p.beta_init = v->inRange(0, 1);
  if (auto v = n.optional("alpha")) p.alpha = v->nonNegative();
  if (auto v = n.optional("goal_bias")) p.goal_bias = v->inRange(0, 1);
  if (auto v = n.optional("epsilon")) p.epsilon = v->inRange(0, 1);
  if (auto v = n.optional("time_limit")) p.time_limit = v->positive();
  if (auto v = n.optional("max_iterations"))
    p.max_iterations = v->integer(1, std::numeric_limits<std::int64_t>::max());
  if (auto v = n.optional("seed")) p.seed = v->unsignedInteger();
  if (auto v = n.optional("guarded_max_length")) p.guarded_max_length = v->nonNegative();
  if (auto v = n.optional("branching_limit"))
    p.branching_limit = static_cast<int>(v->integer(1, 1 << 20));
  if (auto v = n.optional("min_branch_probability")) p.min_branch_probability = v->inRange(0, 1);
  if (auto v = n.optional("slides")) p.slides = v->boolean();
}

/// The problem's "scene": a path resolved against the problem file, read from the disk or, with
/// `scenes`, looked up there; or an inline scene object.
inline scene::Scene parseSceneField(const Node& sc, const std::string& file,
                                    const std::string& name, const ReadLimits& limits,
                                    const SceneFiles* scenes) {
  if (sc.value->is_object()) return parseScene(sc, name);
  if (!sc.value->is_string()) sc.failValue("expected a scene file path or an inline scene object");
  const std::filesystem::path rel = sc.string();
  const std::string path =
      (rel.is_absolute() ? rel : std::filesystem::path(file).parent_path() / rel)
          .lexically_normal()
          .string();
  const auto notFound = [&] { sc.failValue("scene file not found (resolved to " + path + ")"); };
  if (scenes) {
    const auto it = scenes->find(path);
    if (it == scenes->end()) notFound();
    return parseSceneText(it->second, path, limits);
  }
  if (!std::filesystem::exists(path)) notFound();
  return loadScene(path, limits);
}

inline scene::Problem parseProblem(const Node& root, const std::string& file,
                                   const ReadLimits& limits, const SceneFiles* scenes) {
  root.requireObject();
  root.allowOnly(
      {"name", "robot", "scene", "start", "goal", "sigma_motion", "sensor", "noise", "planner"});
  scene::Problem p;
  p.file = file;
  p.name = root.optional("name") ? root.child("name").string()
                                 : std::filesystem::path(file).stem().string();

  const Node robot = root.child("robot");
  const Node type = robot.child("type");
  p.robot.type = type.string();
  const int dof = robotDof(p.robot.type);
  if (dof < 0)
    type.failValue("unknown robot type (expected \"planar_gripper\", \"wam\" or \"urdf\")");
  bool revolute = p.robot.type == "wam";
  if (p.robot.type == "urdf") {
    robot.allowOnly({"type", "base_offset", "limits", "file", "root", "tool", "tool_offset",
                     "sensors", "collision_overrides", "allowed_collisions"});
    p.robot.chain = loadUrdfRobot(robot, file, limits, scenes);
    revolute = true;
    for (int i = 0; i < dof; ++i) revolute = revolute && !p.robot.chain->prismatic(i);
  } else {
    robot.allowOnly({"type", "base_offset", "limits"});
  }
  if (auto b = robot.optional("base_offset")) p.robot.base_offset = b->vector(3);
  if (auto lim = robot.optional("limits")) {
    lim->allowOnly({"lower", "upper", "unit"});
    const double k = angleScale(*lim, revolute);
    p.robot.lower_limits = lim->child("lower").vector(dof) * k;
    p.robot.upper_limits = lim->child("upper").vector(dof) * k;
    for (int i = 0; i < dof; ++i)
      if (!(p.robot.lower_limits[i] < p.robot.upper_limits[i]))
        lim->child("upper").at(i).failValue("expected an upper limit > lower limit " +
                                            json(lim->child("lower").at(i).number()).dump());
  }

  p.scene = parseSceneField(root.child("scene"), file, p.name, limits, scenes);

  const Node start = root.child("start");
  start.allowOnly({"mean", "sigma_init", "distribution", "unit"});
  const double ks = angleScale(start, revolute);
  p.start.mean = start.child("mean").vector(dof) * ks;
  p.start.sigma_init = start.child("sigma_init").nonNegativeVector(dof, true) * ks;
  p.start.uniform = uniformStart(start);

  const Node goal = root.child("goal");
  goal.allowOnly({"configuration", "tolerance", "unit"});
  p.goal.configuration = goal.child("configuration").vector(dof) * angleScale(goal, revolute);
  if (auto t = goal.optional("tolerance")) p.goal.tolerance = t->positive();

  p.sigma_motion = root.child("sigma_motion").nonNegativeVector(dof, true);

  if (auto s = root.optional("sensor")) {
    const std::string v = s->string();
    if (v == "tactile")
      p.sensor = scene::SensorKind::Tactile;
    else if (v == "force")
      p.sensor = scene::SensorKind::Force;
    else if (v == "oracle")
      p.sensor = scene::SensorKind::Oracle;
    else
      s->failValue("unknown sensor (expected \"tactile\", \"force\" or \"oracle\")");
  }
  if (auto s = root.optional("noise")) {
    const std::string v = s->string();
    if (v == "paper")
      p.noise = scene::NoiseKind::Paper;
    else if (v == "gain_error")
      p.noise = scene::NoiseKind::GainError;
    else
      s->failValue("unknown noise model (expected \"paper\" or \"gain_error\")");
  }
  if (auto pl = root.optional("planner")) parsePlanner(*pl, p.params);
  checkProblemValues(root, p);
  return p;
}

}  // namespace detail

/// Loads a problem file and the scene it names (a path relative to the problem file), both
/// within `limits`. Throws LoadError naming the file, the JSON pointer and the value.
ECE_INLINE scene::Problem loadProblem(const std::string& path, const ReadLimits& limits) {
  const detail::Doc doc = detail::readDocument(path, limits);
  return detail::parseProblem(detail::Node{&doc.file, &doc.root, ""}, path, limits, nullptr);
}

/// Parses a problem from JSON text; `file` names it in messages and anchors a relative scene
/// path.
ECE_INLINE scene::Problem parseProblemText(const std::string& text, const std::string& file,
                                           const ReadLimits& limits) {
  checkTextSize(file, text.size(), limits);
  const detail::json root = detail::parseDocument(file, text, limits);
  return detail::parseProblem(detail::Node{&file, &root, ""}, file, limits, nullptr);
}

/// parseProblemText with the scene file taken from `scenes` instead of the disk.
ECE_INLINE scene::Problem parseProblemText(const std::string& text, const std::string& file,
                                           const SceneFiles& scenes, const ReadLimits& limits) {
  checkTextSize(file, text.size(), limits);
  const detail::json root = detail::parseDocument(file, text, limits);
  return detail::parseProblem(detail::Node{&file, &root, ""}, file, limits, &scenes);
}

}  // namespace ece::io

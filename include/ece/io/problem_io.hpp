// ece/io/problem_io.hpp — load a planning Problem (robot, scene, start, goal, noise, planner
// parameters) from a JSON problem file. Schema, units and defaults: docs/problem-format.md.
//
// Usage:
//   ece::scene::Problem p = ece::io::loadProblem("data/problems/gripper_maze.json");
//   ece::scene::Scene s = ece::io::loadScene("data/scenes/gripper_maze.json");
//   // bad input throws ece::io::LoadError, e.g.
//   //   gripper_maze.json: /start/mean: expected 2 numbers, got 3
//
// In memory (tests, fuzzing, a service that holds its files): the scene a problem names is
// looked up by its resolved path instead of read from the disk, with the same checks:
//   ece::io::SceneFiles scenes{{"mem/scene.json", scene_text}};
//   auto q = ece::io::parseProblemText(problem_text, "mem/problem.json", scenes);
//
// A start or goal in collision is not a load error (the planner and `ece check` report it).
#pragma once

#include <functional>
#include <map>
#include <string>

#include "ece/core/config.hpp"
#include "ece/io/bounded_read.hpp"
#include "ece/io/load_error.hpp"
#include "ece/io/scene_io.hpp"
#include "ece/scene/problem.hpp"

namespace ece::io {

/// Degrees of freedom of a robot type name, or -1 when the type is unknown.
ECE_INLINE int robotDof(const std::string& type);

/// Loads a problem file and the scene it names (a path relative to the problem file), both
/// within `limits`. Throws LoadError naming the file, the JSON pointer and the value.
ECE_INLINE scene::Problem loadProblem(const std::string& path, const ReadLimits& limits = {});

/// Parses a problem from JSON text; `file` names it in messages and anchors a relative scene
/// path.
ECE_INLINE scene::Problem parseProblemText(const std::string& text, const std::string& file,
                                           const ReadLimits& limits = {});

/// Scene texts by path: the key is the scene path a problem names resolved against the
/// problem file and made lexically normal (the path a "scene file not found" error shows).
using SceneFiles = std::map<std::string, std::string, std::less<>>;

/// parseProblemText with a scene file (and a "urdf" robot's file) taken from `scenes` instead of
/// the disk: parsed with
/// `limits` (the size cap applies to its text) and the same messages as loadScene; a path that
/// is not a key is "scene file not found", as on the disk. An inline scene needs no entry.
ECE_INLINE scene::Problem parseProblemText(const std::string& text, const std::string& file,
                                           const SceneFiles& scenes, const ReadLimits& limits = {});

}  // namespace ece::io

#ifndef ECE_COMPILED_LIBRARY
#include "ece/io/detail/problem_io_impl.hpp"
#endif

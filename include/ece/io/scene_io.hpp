// ece/io/scene_io.hpp — load a Scene from a JSON scene file (schema: docs/problem-format.md).
//
// Usage:
//   ece::scene::Scene s = ece::io::loadScene("data/scenes/gripper_maze.json");
//   // throws ece::io::LoadError("<file>: <json pointer>: <problem>") on bad input
//   ece::scene::Scene t = ece::io::parseSceneText(text, "memory/scene.json");  // same checks
//
// Obstacles are boxes (full sizes), spheres, capsules (full segment length along the local z
// axis), cylinders (radius and half_length along the local z axis) and half-spaces, placed by a
// centre and optional roll-pitch-yaw (R = Rz·Ry·Rx).
#pragma once

#include <string>

#include "ece/core/config.hpp"
#include "ece/geometry/shapes.hpp"
#include "ece/io/bounded_read.hpp"
#include "ece/io/load_error.hpp"
#include "ece/scene/scene.hpp"

namespace ece::io {

/// Rotation from roll, pitch, yaw (radians), fixed axes x then y then z.
ECE_INLINE geometry::Mat3 rotationRpy(const geometry::Vec3& rpy);

/// Loads a scene file within `limits`. Throws LoadError naming the file, the JSON pointer and
/// the value.
ECE_INLINE scene::Scene loadScene(const std::string& path, const ReadLimits& limits = {});

/// Parses a scene from JSON text with the checks and limits of loadScene (the size cap applies
/// to the text); `file` names it in messages and gives the default name (its stem).
ECE_INLINE scene::Scene parseSceneText(const std::string& text, const std::string& file,
                                       const ReadLimits& limits = {});

}  // namespace ece::io

#ifndef ECE_COMPILED_LIBRARY
#include "ece/io/detail/scene_io_impl.hpp"
#endif

// ece/granular/clump.hpp — rigid multi-sphere shapes (clumps): mass properties of the union of
// the member balls, overlaps counted once, and the rigid-body model World::addClump() takes.
//
// Usage:
//   ece::granular::ClumpShape s{{{0, 0, -0.01}, {0, 0, 0.01}}, {0.02, 0.02}};
//   ece::granular::ClumpModel m = ece::granular::makeClump(s, 0.05);  // 50 g
//   int c = world.addClump(m, material, {0, 0, 0.1});
//
// The union is integrated exactly along x (each grid row is a union of ball chords, merged) and
// by the midpoint rule over a square grid in (y, z), so the only error is the 2-D quadrature of
// a smooth-but-kinked boundary; unionMassProperties' resolution sets it (docs/granular.md gives
// the measured error for a ball at the default resolution).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/geometry/shapes.hpp"

namespace ece::granular {

using geometry::Mat3;
using geometry::Vec3;

/// Member balls of a clump in its own frame.
struct ClumpShape {
  std::vector<Vec3> centers;
  std::vector<double> radii;
};

/// Volume [m^3], centre of volume and second moment tensor about it for unit density, i.e. the
/// inertia tensor divided by the density.
struct MassProperties {
  double volume = 0.0;
  Vec3 center = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

/// A clump ready for World::addClump: members relative to the centre of mass in the principal
/// frame, so the inertia tensor is diagonal there.
struct ClumpModel {
  std::string name;
  std::vector<Vec3> offsets;  ///< member centres, principal frame [m]
  std::vector<double> radii;
  double mass = 0.0;
  Vec3 inertia = Vec3::Zero();   ///< principal moments [kg m^2], ascending
  Mat3 axes = Mat3::Identity();  ///< columns: principal axes in the shape's own frame
  Vec3 center = Vec3::Zero();    ///< centre of mass in the shape's own frame
  double volume = 0.0;           ///< union volume [m^3]
};

/// Throws std::invalid_argument naming the ball when a radius or centre is not finite and positive.
ECE_INLINE void validate(const ClumpShape& s);

/// Mass properties of the union of the balls (overlaps once) on a resolution x resolution grid
/// over the (y, z) extent, exact along x.
ECE_INLINE MassProperties unionMassProperties(const ClumpShape& s, int resolution = 400);

/// Centres the shape on its centre of mass and turns it into its principal frame; the density
/// is mass / union volume.
ECE_INLINE ClumpModel makeClump(const ClumpShape& s, double mass, std::string name = {},
                                int resolution = 400);

}  // namespace ece::granular

#ifndef ECE_COMPILED_LIBRARY
#include "ece/granular/detail/clump_impl.hpp"
#endif

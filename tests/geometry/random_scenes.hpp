// tests/geometry/random_scenes.hpp — random shapes and poses for the collision tests.
//
// Poses mix generic rotations with the degenerate cases the planners hit most: rotations
// about z only (planar problems, 0.5-thick boxes on one plane, so faces and edges are
// parallel) and axis-aligned orientations.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

#include "ece/geometry/shapes.hpp"

namespace ece::geometry::testing {

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Mat3 randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  return q.normalized().toRotationMatrix();
}

/// A pose near the origin; kind 0 generic, 1 planar (about z, z = 0), 2 axis-aligned.
inline Pose randomPose(std::mt19937_64& rng, double spread) {
  Pose X = Pose::Identity();
  const double u = uniform(rng, 0.0, 1.0);
  X.translation() = Vec3(uniform(rng, -spread, spread), uniform(rng, -spread, spread),
                         uniform(rng, -spread, spread));
  if (u < 0.6) {
    X.linear() = randomRotation(rng);
  } else if (u < 0.85) {
    X.linear() = Eigen::AngleAxisd(uniform(rng, -std::numbers::pi, std::numbers::pi), Vec3::UnitZ())
                     .toRotationMatrix();
    X.translation().z() = 0.0;
  } else {
    const int k = std::uniform_int_distribution<int>(0, 3)(rng);
    X.linear() = Eigen::AngleAxisd(k * std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  }
  return X;
}

inline Pose randomRigid(std::mt19937_64& rng) {
  Pose X = Pose::Identity();
  X.linear() = randomRotation(rng);
  X.translation() = Vec3(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
  return X;
}

/// Shape of the given variant index (0 sphere, 1 box, 2 capsule, 3 half-space, 4 cylinder).
inline Shape randomShape(std::mt19937_64& rng, int kind) {
  switch (kind) {
    case 0:
      return Sphere{uniform(rng, 0.05, 0.5)};
    case 1:
      return Box{Vec3(uniform(rng, 0.02, 0.5), uniform(rng, 0.02, 0.5), uniform(rng, 0.02, 0.5))};
    case 2:  // a few capsules degenerate to spheres
      return Capsule{uniform(rng, 0.03, 0.3),
                     uniform(rng, 0.0, 1.0) < 0.05 ? 0.0 : uniform(rng, 0.0, 0.5)};
    case 4:  // from flat discs to long rods
      return Cylinder{uniform(rng, 0.03, 0.4), uniform(rng, 0.01, 0.5)};
    default: {
      std::normal_distribution<double> gauss;
      Vec3 n(gauss(rng), gauss(rng), gauss(rng));
      return HalfSpace{n.normalized(), uniform(rng, -0.5, 0.5)};
    }
  }
}

}  // namespace ece::geometry::testing

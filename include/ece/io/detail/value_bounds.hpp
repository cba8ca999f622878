// ece/io/detail/value_bounds.hpp — the loaders' plausibility bounds: a value of the right type
// that cannot be meant (a planner step of 1e-300, a box of 1e300 m, σ_init of many joint ranges)
// is refused with a message naming the field, the bound and why, instead of a planner that
// runs a million iterations to a TIMEOUT or a surface sampler that never ends.
//
// Usage (inside the loaders):
//   worldLength(centre.at(i), c[i]);     // |x| <= 1 km
//   sizeLength(radius, r);               // 1 µm <= r <= 1 km
// The problem's checks relative to its robot are in detail/problem_bounds.hpp.
//
// The bounds and why each is defensible: docs/problem-format.md, "Plausible values".
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>

#include "ece/io/detail/json_reader.hpp"

namespace ece::io::detail {

inline constexpr double kMaxLength = 1e3;  ///< m: any coordinate, size or offset of the world
inline constexpr double kMinSize = 1e-6;   ///< m: the smallest box edge or radius
inline constexpr double kMaxRevoluteLimit = 2 * std::numbers::pi;  ///< rad: |limit|, revolute
inline constexpr double kMinStepOfRange = 1e-5;       ///< δ >= this × the largest joint range
inline constexpr double kMaxSigmaMotion = 1.0;        ///< σ_motion: noise as large as the motion
inline constexpr std::int64_t kMaxParticles = 10000;  ///< N and K
inline constexpr double kMaxTimeLimit = 1e7;          ///< s: 116 days

inline std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// A length of the world in metres (a coordinate, an offset): |x| <= kMaxLength.
inline double worldLength(const Node& n, double x) {
  if (!(std::abs(x) <= kMaxLength))
    n.failValue("expected at most " + num(kMaxLength) +
                " m in magnitude (a scene is a robot's workspace; a kilometre is far beyond any "
                "reach)");
  return x;
}

/// A size in metres (a box edge, a radius): kMinSize <= x <= kMaxLength.
inline double sizeLength(const Node& n, double x) {
  if (x < kMinSize)
    n.failValue("expected a size >= " + num(kMinSize) +
                " m (a micrometre: below every contact and collision tolerance)");
  return worldLength(n, x);
}

}  // namespace ece::io::detail

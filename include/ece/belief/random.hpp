// ece/belief/random.hpp — the one random-number generator type and the draws built on it.
//
// Usage:
//   ece::belief::Rng rng(problem.params.seed);       // one stream per planner run
//   double e = ece::belief::truncatedNormal(rng, 0.2);  // N(0, 0.2²) cut at ±2σ (paper §3)
//
// Every random draw in planning flows from one explicit std::mt19937_64 passed by
// reference, so the same seed gives the same plan byte for byte.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace ece::belief {

using Rng = std::mt19937_64;

/// One N(0, 1) draw.
inline double standardNormal(Rng& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return n(rng);
}

/// Two independent N(0, 1) draws (Marsaglia's polar method). std::normal_distribution built per
/// call, as standardNormal does, throws its cached second value away; per-step motion noise
/// draws Dof normals per step per particle, so pairs halve the log/sqrt cost.
inline void standardNormalPair(Rng& rng, double& a, double& b) {
  for (;;) {
    const double u = 2.0 * std::generate_canonical<double, 53>(rng) - 1.0;
    const double v = 2.0 * std::generate_canonical<double, 53>(rng) - 1.0;
    const double s = u * u + v * v;
    if (s >= 1.0 || s == 0.0) continue;
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    a = u * f;
    b = v * f;
    return;
  }
}

/// One uniform draw in [0, 1).
inline double uniform01(Rng& rng) {
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

/// N(0, σ²) redrawn until |e| <= bound·σ (original §2.2: truncated at 2σ). σ = 0 gives 0.
inline double truncatedNormal(Rng& rng, double sigma, double bound = 2.0) {
  if (!(sigma > 0.0)) return 0.0;
  for (;;) {
    const double e = standardNormal(rng);
    if (e >= -bound && e <= bound) return sigma * e;
  }
}

/// How b_0 spreads each joint around q0 (paper §3: a normal truncated at 2σ). Uniform keeps the
/// same support, ±2σ, for a quantity known only to lie within bounds ("the box is within ±6 cm"):
/// its edges then carry as much mass as its middle.
enum class StartDistribution { TruncatedNormal, Uniform };

/// One joint's offset from q0 under `d`. σ = 0 draws nothing, so exact joints consume no numbers.
inline double startOffset(Rng& rng, double sigma, StartDistribution d) {
  if (d == StartDistribution::TruncatedNormal) return truncatedNormal(rng, sigma);
  if (!(sigma > 0.0)) return 0.0;
  return sigma * (4.0 * uniform01(rng) - 2.0);
}

/// Uniform integer in [0, n).
inline int uniformIndex(Rng& rng, int n) {
  return std::uniform_int_distribution<int>(0, n - 1)(rng);
}

}  // namespace ece::belief

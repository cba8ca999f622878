// ece/planning/partition.hpp — the Partition policy: validity and splitting of a new belief.
//
// Usage:
//   std::vector<ece::planning::Cell<T>> cells;
//   ece::planning::NoPartition<T>{}.split(sensor, b_new, epsilon, cells);   // 0 or 1 cell
//   ece::planning::ContactPartition<T> cp;   // cp.settings.probability_floor = 0.1
//   cp.split(sensor, b_new, epsilon, cells);   // one cell per observation; refill(cell, N, rng)
//
// CERRT is conformant (paper §4.2): b_new is kept only when valid (Eq. 1) and every particle
// shares one observation. The contingent planners (paper Alg. 2, ConCERRT) instead partition
// b_new by observation into several cells with probability |cell|/N; they plug in here with
// kConformant = false and the planner adds every cell as a sibling child.
#pragma once

#include <algorithm>
#include <concepts>
#include <span>
#include <vector>

#include "ece/belief/random.hpp"
#include "ece/planning/observation_io.hpp"
#include "ece/planning/tree.hpp"
#include "ece/sensing/sensor_model.hpp"

namespace ece::planning {

template <class T>
struct Cell {
  typename T::Belief belief;
  typename T::Observation observation{};
  double probability = 1.0;
};

/// What a Partition policy provides: whether it is conformant, and IS_VALID with splitting.
template <class P, class T>
concept PartitionPolicy = requires(const P& p, const typename T::Sensor& s, typename T::Belief& b,
                                   double eps, std::vector<Cell<T>>& out) {
  { P::kConformant } -> std::convertible_to<bool>;
  p.split(s, b, eps, out);
};

/// A conformant partition keeps one cell or none: the planner runs Algorithm 1.
template <class P, class T>
concept ConformantPartition = PartitionPolicy<P, T> && P::kConformant;

/// Conformant validity, no partitioning (CERRT).
template <class T>
struct NoPartition {
  static constexpr bool kConformant = true;

  /// IS_VALID (Alg. 1 line 8): one cell when b ∈ B_valid with a common observation, else none.
  void split(const typename T::Sensor& sensor, typename T::Belief& b, double eps,
             std::vector<Cell<T>>& out) const {
    out.clear();
    using P = belief::Particle<typename T::Robot>;
    const auto v = sensing::checkValidity<typename T::Sensor, P>(std::span<const P>(b.particles),
                                                                 sensor, eps, true);
    if (!v.valid) return;
    Cell<T> c;
    c.observation = v.observation;
    c.probability = static_cast<double>(v.valid_count) / static_cast<double>(b.particles.size());
    if (v.valid_count != static_cast<int>(b.particles.size())) b.pruneInvalid();
    c.belief = std::move(b);
    out.push_back(std::move(c));
  }
};

/// What happens to a part whose share is below the floor.
enum class SmallParts {
  Merge,  ///< its particles join the kept part with the closest observation (no mass lost)
  Drop,   ///< it is removed and its mass is lost to P(π) (the original's per-cluster check)
};

/// Limits of contingent partitioning (the original implementation's K_contingency_limit and 10 %).
struct PartitionSettings {
  double probability_floor = 0.1;  ///< parts with a smaller share do not split off
  int branching_limit = 5;         ///< K: Σ(#parts − 1) accumulated along a root → leaf path
  SmallParts small_parts = SmallParts::Merge;
};

/// A contingent partition splits by observation: the planner runs Algorithm 2, which also
/// reads and sets its limits and refills each part to N particles.
template <class P, class T>
concept ContingentPartition = PartitionPolicy<P, T> && !P::kConformant &&
                              requires(P & p, Cell<T>& c, int n, belief::Rng& rng) {
  { p.settings } -> std::convertible_to<PartitionSettings&>;
  P::refill(c, n, rng);
};

/// Contingent validity (ConCERRT, paper §5.2): b_new is split by observation into parts.
/// A part's probability is its share of b_new's particles, p(b_i | b_near, u) ≈ |Q(b_i)|/N.
/// Tactile observations are clustered by the exact set of touching patches, force observations
/// by normals within 15° (`sensor.same`, greedy against each part's first particle). A part below
/// the floor does not split off (the original's "a branch under 10 % stops the split"): by default
/// its particles stay with the kept part whose observation is closest — the branch execution
/// follows when it observes that contact state (PolicyGraph::next) — so no mass is lost.
/// Parts keep their own particles; `refill` tops them up to N.
template <class T>
struct ContactPartition {
  static constexpr bool kConformant = false;
  PartitionSettings settings{};

  /// IS_VALID + BELIEF_PARTITIONING (paper §5.2, after Alg. 1 line 8).
  void split(const typename T::Sensor& sensor, typename T::Belief& b, double eps,
             std::vector<Cell<T>>& out) const {
    splitWith(settings, sensor, b, eps, out);
  }

  /// Eq. 1 on the whole belief, then one cell per observation class holding at least the floor.
  static void splitWith(const PartitionSettings& ps, const typename T::Sensor& sensor,
                        typename T::Belief& b, double eps, std::vector<Cell<T>>& out) {
    out.clear();
    const int n = static_cast<int>(b.particles.size());
    int valid = 0;
    for (const auto& p : b.particles) valid += p.valid ? 1 : 0;
    const bool enough = eps <= 0.0 ? valid == n : valid > (1.0 - eps) * n;
    if (valid == 0 || !enough) return;
    for (auto& p : b.particles) {
      if (!p.valid) continue;
      const auto o = sensor.observe(p.contacts);
      std::size_t c = 0;
      while (c < out.size() && !sensor.same(out[c].observation, o)) ++c;
      if (c == out.size()) {
        out.emplace_back();
        out.back().observation = o;
      }
      out[c].belief.particles.push_back(std::move(p));
    }
    // 1e-12: a share equal to the floor (2 of 20 at 10 %) is kept despite rounding.
    auto small = [&](const Cell<T>& c) {
      return static_cast<double>(c.belief.particles.size()) <
             (ps.probability_floor - 1e-12) * static_cast<double>(n);
    };
    if (ps.small_parts == SmallParts::Merge && out.size() > 1) {
      std::size_t largest = 0;
      for (std::size_t c = 1; c < out.size(); ++c)
        if (out[c].belief.particles.size() > out[largest].belief.particles.size()) largest = c;
      std::vector<char> keep(out.size());
      for (std::size_t c = 0; c < out.size(); ++c) keep[c] = c == largest || !small(out[c]);
      for (std::size_t c = 0; c < out.size(); ++c) {
        if (keep[c]) continue;
        std::size_t to = largest;  // closest observation, ties to the larger part
        double best = 1e300;
        for (std::size_t k = 0; k < out.size(); ++k) {
          if (!keep[k]) continue;
          const double d = observationDistance(sensor, out[c].observation, out[k].observation);
          if (d < best ||
              (d == best && out[k].belief.particles.size() > out[to].belief.particles.size())) {
            best = d;
            to = k;
          }
        }
        for (auto& p : out[c].belief.particles) out[to].belief.particles.push_back(std::move(p));
        out[c].belief.particles.clear();
      }
      std::erase_if(out, [](const Cell<T>& c) { return c.belief.particles.empty(); });
    }
    for (auto& c : out)
      c.probability = static_cast<double>(c.belief.particles.size()) / static_cast<double>(n);
    if (ps.small_parts == SmallParts::Drop) std::erase_if(out, small);
  }

  /// Resample a part back to n particles, drawing with replacement from its own particles
  /// (the original's resampleMissingParticles); copies diverge under the next action's noise.
  static void refill(Cell<T>& c, int n, belief::Rng& rng) {
    auto& ps = c.belief.particles;
    const int m = static_cast<int>(ps.size());
    if (m == 0) return;
    ps.reserve(static_cast<std::size_t>(n));
    while (static_cast<int>(ps.size()) < n)
      ps.push_back(ps[static_cast<std::size_t>(belief::uniformIndex(rng, m))]);
  }
};

/// The drop reading made lossless: an extension that would drop a part below the floor is
/// invalid as a whole, so every solved path keeps all its particles and P(π) = 1 is reachable.
template <class T>
struct StrictContactPartition : ContactPartition<T> {
  void split(const typename T::Sensor& sensor, typename T::Belief& b, double eps,
             std::vector<Cell<T>>& out) const {
    auto ps = this->settings;
    ps.small_parts = SmallParts::Drop;
    ContactPartition<T>::splitWith(ps, sensor, b, eps, out);
    double mass = 0.0;
    for (const auto& c : out) mass += c.probability;
    if (mass < 1.0 - 1e-9 && eps <= 0.0) out.clear();
  }
};

}  // namespace ece::planning

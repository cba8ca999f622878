// ece/belief/belief.hpp — a particle belief b = (Q, O) and its uncertainty measures (paper §4.2).
//
// Usage:
//   auto b0 = ece::belief::sampleInitialBelief(robot, q0, sigma_init, 20, rng,
//                                              [&](auto& p) { return detector.admit(p); });
//   if (!b0) throw ...("invalid start");
//   b0->computeStatistics(robot);
//   double u = b0->uncertainty(ece::belief::UncertaintySpace::Tool);   // d_Σ = sqrt(tr Σ)
//
// d_Σ is measured in tool-position space by default (the original implementation's
// sqrt(tr Σ_ee)); UncertaintySpace::Joint uses the joint-space covariance instead (the paper's
// wording). Covariances use the divisor n−1 and are zero for a single particle.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "ece/belief/particle.hpp"
#include "ece/belief/random.hpp"
#include "ece/robot/robot.hpp"

namespace ece::belief {

/// Where d_Σ = sqrt(tr Σ) is measured.
enum class UncertaintySpace { Tool, Joint };

template <robot::Robot R>
struct Belief {
  using Configuration = typename R::Configuration;
  using JointCovariance = Eigen::Matrix<double, R::kDof, R::kDof>;

  std::vector<Particle<R>> particles;

  // Statistics over the valid particles, filled by computeStatistics().
  Configuration mean = Configuration::Zero();
  JointCovariance covariance = JointCovariance::Zero();
  geometry::Vec3 tool_mean = geometry::Vec3::Zero();
  geometry::Mat3 tool_covariance = geometry::Mat3::Zero();
  int valid_count = 0;

  std::size_t size() const { return particles.size(); }

  /// Sample mean and covariance (n−1) in joint space and of the tool position (FK per particle).
  /// Allocation-free (it runs after every simulated action): the tool moments are accumulated
  /// in one pass, Σ = (Σ t tᵀ − n·t̄ t̄ᵀ)/(n−1), about the first tool position to keep the
  /// cancellation small; the joint moments use two passes.
  void computeStatistics(const R& robot) {
    mean.setZero();
    tool_mean.setZero();
    valid_count = 0;
    geometry::Vec3 origin = geometry::Vec3::Zero();
    geometry::Mat3 tool_sq = geometry::Mat3::Zero();
    for (const auto& p : particles) {
      if (!p.valid) continue;
      const geometry::Vec3 t = robot.toolPose(p.q).translation();
      if (valid_count == 0) origin = t;
      ++valid_count;
      mean += p.q;
      const geometry::Vec3 e = t - origin;
      tool_mean += e;
      tool_sq.noalias() += e * e.transpose();
    }
    covariance.setZero();
    tool_covariance.setZero();
    if (valid_count == 0) return;
    mean /= valid_count;
    tool_mean /= valid_count;
    if (valid_count >= 2) {
      for (const auto& p : particles) {
        if (!p.valid) continue;
        const Configuration d = p.q - mean;
        covariance.noalias() += d * d.transpose();
      }
      covariance /= (valid_count - 1);
      tool_covariance =
          (tool_sq - valid_count * tool_mean * tool_mean.transpose()) / (valid_count - 1);
    }
    tool_mean += origin;
  }

  /// d_Σ = sqrt(tr Σ) (paper §4.2, nearest neighbour).
  double uncertainty(UncertaintySpace space) const {
    const double t = space == UncertaintySpace::Tool ? tool_covariance.trace() : covariance.trace();
    return std::sqrt(std::max(t, 0.0));
  }

  /// Index of the first valid particle, or -1.
  int reference() const {
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles[i].valid) return static_cast<int>(i);
    return -1;
  }

  /// Drop invalid particles (after an ε > 0 validity test, Eq. 1).
  void pruneInvalid() {
    std::erase_if(particles, [](const Particle<R>& p) { return !p.valid; });
  }
};

/// b_0: N particles from N(q0, σ_init) per joint truncated at 2σ (redraw the joint; or uniform on
/// ±2σ, `dist`), whole
/// samples rejected while `valid(particle)` is false (it may fill the particle's contacts), at most
/// `max_attempts` draws per particle (paper §3; original §2.2). Returns nullopt when a particle
/// cannot be drawn ("invalid start").
template <robot::Robot R, class ValidFn>
std::optional<Belief<R>> sampleInitialBelief(
    const R& robot, const typename R::Configuration& q0,
    const typename R::Configuration& sigma_init, int n, Rng& rng, ValidFn&& valid,
    int max_attempts = 1000, StartDistribution dist = StartDistribution::TruncatedNormal) {
  Belief<R> b;
  b.particles.resize(static_cast<std::size_t>(n));
  for (auto& p : b.particles) {
    bool ok = false;
    for (int attempt = 0; attempt < max_attempts && !ok; ++attempt) {
      for (int i = 0; i < R::kDof; ++i) p.q[i] = q0[i] + startOffset(rng, sigma_init[i], dist);
      p.contacts.clear();
      ok = valid(p);
    }
    if (!ok) return std::nullopt;
  }
  b.computeStatistics(robot);
  return b;
}

}  // namespace ece::belief

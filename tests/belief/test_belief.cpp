// Belief statistics (mean, n−1 covariance, d_Σ in joint and tool space) and b_0 sampling.
#include <catch2/catch.hpp>

#include "ece/belief/belief.hpp"
#include "ece/robot/planar_gripper.hpp"
#include "ece/robot/wam.hpp"

using ece::belief::Belief;
using ece::belief::Particle;
using ece::belief::UncertaintySpace;
using ece::robot::PlanarGripper;

TEST_CASE("belief statistics use the n-1 divisor and are zero for one particle") {
  PlanarGripper g;
  Belief<PlanarGripper> b;
  b.particles.resize(1);
  b.particles[0].q = {0.3, -0.2};
  b.computeStatistics(g);
  CHECK(b.mean.isApprox(Eigen::Vector2d(0.3, -0.2)));
  CHECK(b.covariance.isZero());
  CHECK(b.uncertainty(UncertaintySpace::Tool) == 0.0);

  b.particles.resize(3);
  b.particles[0].q = {0.0, 0.0};
  b.particles[1].q = {1.0, 0.0};
  b.particles[2].q = {2.0, 3.0};
  b.computeStatistics(g);
  CHECK(b.mean.isApprox(Eigen::Vector2d(1.0, 1.0)));
  // var x = (1 + 0 + 1) / 2 = 1, var y = (1 + 1 + 4) / 2 = 3, cov = (1·1·... ) / 2
  CHECK(b.covariance(0, 0) == Approx(1.0));
  CHECK(b.covariance(1, 1) == Approx(3.0));
  CHECK(b.covariance(0, 1) == Approx(((-1) * (-1) + 0 * (-1) + 1 * 2) / 2.0));
  CHECK(b.uncertainty(UncertaintySpace::Joint) == Approx(2.0));
  // The gripper's tool is q shifted, so tool-space spread equals joint-space spread.
  CHECK(b.uncertainty(UncertaintySpace::Tool) == Approx(2.0));
}

TEST_CASE("invalid particles are left out of the statistics") {
  PlanarGripper g;
  Belief<PlanarGripper> b;
  b.particles.resize(3);
  b.particles[0].q = {0.0, 0.0};
  b.particles[1].q = {2.0, 0.0};
  b.particles[2].q = {100.0, 100.0};
  b.particles[2].valid = false;
  b.computeStatistics(g);
  CHECK(b.valid_count == 2);
  CHECK(b.mean.isApprox(Eigen::Vector2d(1.0, 0.0)));
  b.pruneInvalid();
  CHECK(b.size() == 2);
}

TEST_CASE("tool-space uncertainty of a WAM differs from joint space") {
  auto wam = ece::robot::makeBarrettWam();
  Belief<ece::robot::BarrettWam> b;
  b.particles.resize(2);
  b.particles[0].q.setZero();
  b.particles[1].q.setZero();
  b.particles[1].q[1] = 0.1;  // shoulder pitch moves the tool ~0.1 rad × reach
  b.computeStatistics(wam);
  const double joint = b.uncertainty(UncertaintySpace::Joint);
  const double tool = b.uncertainty(UncertaintySpace::Tool);
  CHECK(joint == Approx(0.1 / std::sqrt(2.0)));
  CHECK(tool > 0.0);
  CHECK(std::abs(tool - joint) > 1e-3);
}

TEST_CASE("initial belief is truncated at 2 sigma and rejects invalid samples") {
  PlanarGripper g;
  ece::belief::Rng rng(7);
  const Eigen::Vector2d q0(0.5, -1.0), sigma(0.2, 0.1);
  int calls = 0;
  auto b =
      ece::belief::sampleInitialBelief(g, q0, sigma, 500, rng, [&](Particle<PlanarGripper>& p) {
        ++calls;
        return p.q.x() < 0.6;  // reject the right part of the distribution
      });
  REQUIRE(b);
  CHECK(calls > 500);
  for (const auto& p : b->particles) {
    CHECK(std::abs(p.q.x() - q0.x()) <= 2 * sigma.x() + 1e-12);
    CHECK(std::abs(p.q.y() - q0.y()) <= 2 * sigma.y() + 1e-12);
    CHECK(p.q.x() < 0.6);
  }
  // Truncation at 2σ keeps ~88% of the mass: sample std of y ≈ 0.88 σ.
  CHECK(std::sqrt(b->covariance(1, 1)) == Approx(0.088).margin(0.01));

  auto none = ece::belief::sampleInitialBelief(
      g, q0, sigma, 5, rng, [](Particle<PlanarGripper>&) { return false; }, 50);
  CHECK_FALSE(none);
}

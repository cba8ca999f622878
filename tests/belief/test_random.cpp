// The paired normal draw behind the per-step motion noise: N(0, 1) marginals, independent.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "ece/belief/random.hpp"

TEST_CASE("standardNormalPair: unit variance, zero mean, uncorrelated, deterministic") {
  ece::belief::Rng rng(7);
  const int n = 200000;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int tail = 0;
  for (int i = 0; i < n; ++i) {
    double a, b;
    ece::belief::standardNormalPair(rng, a, b);
    sa += a;
    sb += b;
    saa += a * a;
    sbb += b * b;
    sab += a * b;
    tail += std::abs(a) > 1.959964;
  }
  CHECK(sa / n == Approx(0.0).margin(0.01));
  CHECK(sb / n == Approx(0.0).margin(0.01));
  CHECK(saa / n == Approx(1.0).margin(0.01));
  CHECK(sbb / n == Approx(1.0).margin(0.01));
  CHECK(sab / n == Approx(0.0).margin(0.01));
  CHECK(tail / double(n) == Approx(0.05).margin(0.003));  // the normal's 5 % two-sided tail
  ece::belief::Rng r1(3), r2(3);
  double a1, b1, a2, b2;
  ece::belief::standardNormalPair(r1, a1, b1);
  ece::belief::standardNormalPair(r2, a2, b2);
  CHECK(a1 == a2);
  CHECK(b1 == b2);
}

TEST_CASE("startOffset: uniform on ±2σ fills its support evenly, and σ = 0 draws nothing") {
  using ece::belief::StartDistribution;
  ece::belief::Rng rng(11);
  const int n = 100000;
  const double sigma = 0.5;
  int bins[4] = {0, 0, 0, 0};  // quarters of [-2σ, 2σ]
  double s = 0, ss = 0, lo = 1, hi = -1;
  for (int i = 0; i < n; ++i) {
    const double e = ece::belief::startOffset(rng, sigma, StartDistribution::Uniform);
    REQUIRE(std::abs(e) <= 2 * sigma);
    s += e;
    ss += e * e;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
    ++bins[std::min(3, static_cast<int>((e + 2 * sigma) / sigma))];
  }
  for (int b : bins) CHECK(b / double(n) == Approx(0.25).margin(0.01));  // a normal: 0.14/0.36
  CHECK(s / n == Approx(0.0).margin(0.01));
  CHECK(std::sqrt(ss / n) == Approx(2 * sigma / std::sqrt(3.0)).margin(0.005));
  CHECK(lo < -0.99);  // the edges are reached, not only approached as under the normal
  CHECK(hi > 0.99);

  ece::belief::Rng a(5), b(5);
  CHECK(ece::belief::startOffset(a, 0.0, StartDistribution::Uniform) == 0.0);
  CHECK(a() == b());  // nothing consumed for an exact joint
  ece::belief::Rng c(5), d(5);
  CHECK(ece::belief::startOffset(c, sigma, StartDistribution::TruncatedNormal) ==
        ece::belief::truncatedNormal(d, sigma));  // the paper's default is unchanged
}

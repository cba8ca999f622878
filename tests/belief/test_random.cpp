// The paired normal draw behind the per-step motion noise: N(0, 1) marginals, independent.
#include <catch2/catch.hpp>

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

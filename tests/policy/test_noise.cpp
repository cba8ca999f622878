// Motion-noise models: per-step paper noise adds variance |Δq|·σ²; gain error scales motion.
#include <catch2/catch.hpp>

#include "ece/policy/noise.hpp"

using Vec = Eigen::Vector2d;

TEST_CASE("paper noise: variance of a straight motion grows as length times sigma squared") {
  ece::policy::PaperNoise<2> noise{Vec(0.2, 0.05)};
  ece::belief::Rng rng(3);
  const int trials = 4000, steps = 100;
  const Vec step(0.01, 0.0);  // L = 1.0
  double sx = 0, sxx = 0, sy = 0, syy = 0;
  for (int t = 0; t < trials; ++t) {
    auto s = noise.beginAction(rng);
    Vec q = Vec::Zero();
    for (int k = 0; k < steps; ++k) q += noise.perturb(step, s, rng);
    sx += q.x();
    sxx += q.x() * q.x();
    sy += q.y();
    syy += q.y() * q.y();
  }
  const double mx = sx / trials, vx = sxx / trials - mx * mx;
  const double vy = syy / trials - (sy / trials) * (sy / trials);
  CHECK(mx == Approx(1.0).margin(0.02));
  CHECK(vx == Approx(0.2 * 0.2 * 1.0).epsilon(0.08));
  CHECK(vy == Approx(0.05 * 0.05 * 1.0).epsilon(0.08));
}

TEST_CASE("paper noise does not depend on the step length") {
  ece::policy::PaperNoise<2> noise{Vec(0.1, 0.1)};
  ece::belief::Rng rng(5);
  auto var = [&](int steps) {
    double s = 0, ss = 0;
    for (int t = 0; t < 3000; ++t) {
      auto st = noise.beginAction(rng);
      double x = 0;
      for (int k = 0; k < steps; ++k) x += noise.perturb(Vec(2.0 / steps, 0.0), st, rng).x();
      s += x;
      ss += x * x;
    }
    return ss / 3000 - (s / 3000) * (s / 3000);
  };
  CHECK(var(10) == Approx(0.02).epsilon(0.1));
  CHECK(var(400) == Approx(0.02).epsilon(0.1));
}

TEST_CASE("gain-error noise: one gain per action, each joint moves (1+eps) times its command") {
  ece::policy::GainErrorNoise<2> noise{Vec(0.1, 0.0)};
  ece::belief::Rng rng(11);
  double s = 0, ss = 0;
  for (int t = 0; t < 4000; ++t) {
    auto st = noise.beginAction(rng);
    const Vec a = noise.perturb(Vec(0.01, 0.02), st, rng);
    const Vec b = noise.perturb(Vec(0.01, 0.02), st, rng);
    CHECK(a == b);         // same gain for the whole action
    CHECK(a.y() == 0.02);  // σ = 0 on joint 1
    const double g = a.x() / 0.01 - 1.0;
    s += g;
    ss += g * g;
  }
  CHECK(s / 4000 == Approx(0.0).margin(0.01));
  CHECK(std::sqrt(ss / 4000) == Approx(0.1).epsilon(0.05));
}

TEST_CASE("AnyNoise dispatches to the chosen model") {
  ece::policy::AnyNoise<2> any{ece::policy::GainErrorNoise<2>{Vec(0.0, 0.0)}};
  ece::belief::Rng rng(1);
  auto st = any.beginAction(rng);
  CHECK(any.perturb(Vec(0.3, 0.4), st, rng) == Vec(0.3, 0.4));
  ece::policy::AnyNoise<2> paper{ece::policy::PaperNoise<2>{Vec(0.5, 0.5)}};
  auto st2 = paper.beginAction(rng);
  CHECK(paper.perturb(Vec(0.3, 0.4), st2, rng) != Vec(0.3, 0.4));
}

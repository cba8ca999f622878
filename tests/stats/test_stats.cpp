// Textbook values for the §7 statistics.
#include <catch2/catch.hpp>

#include <ece/stats/fisher.hpp>
#include <ece/stats/logistic.hpp>
#include <ece/stats/mean_interval.hpp>
#include <ece/stats/spearman.hpp>
#include <ece/stats/wilson.hpp>

TEST_CASE("spearman matches the IQ / TV-hours example", "[stats]") {
  // Classic example (10 people, IQ vs hours of TV per week): rho = -29/165.
  std::vector<double> iq{106, 86, 100, 101, 99, 103, 97, 113, 112, 110};
  std::vector<double> tv{7, 0, 27, 50, 28, 29, 20, 12, 6, 17};
  CHECK(ece::stats::spearman(iq, tv) == Approx(-29.0 / 165.0).epsilon(1e-12));
}

TEST_CASE("spearman averages tied ranks", "[stats]") {
  auto r = ece::stats::averageRanks({10, 20, 20, 30});
  CHECK(r == std::vector<double>{1, 2.5, 2.5, 4});
  CHECK(ece::stats::spearman({1, 2, 3, 4}, {1, 3, 3, 9}) == Approx(0.9486832981).epsilon(1e-9));
  CHECK(ece::stats::spearman({1, 2, 3}, {3, 2, 1}) == Approx(-1.0));
  CHECK_THROWS_AS(ece::stats::spearman({1, 2}, {1}), std::invalid_argument);
}

TEST_CASE("logistic regression reproduces the Challenger O-ring fit", "[stats]") {
  // 23 pre-Challenger flights: launch temperature (F) and whether any O-ring was damaged.
  // The textbook maximum-likelihood fit is logit p = 15.0429 - 0.2322 T.
  std::vector<double> t{53, 57, 58, 63, 66, 67, 67, 67, 68, 69, 70, 70,
                        70, 70, 72, 73, 75, 75, 76, 76, 78, 79, 81};
  std::vector<double> y{1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0};
  auto f = ece::stats::fitLogistic(t, y);
  CHECK(f.converged);
  CHECK_FALSE(f.separated);
  CHECK(f.intercept == Approx(15.0429).margin(5e-4));
  CHECK(f.slope == Approx(-0.2322).margin(5e-5));
  CHECK(f.se_slope == Approx(0.1082).margin(5e-4));
  CHECK(f.predict(31) > 0.99);
}

TEST_CASE("logistic regression flags separable data", "[stats]") {
  auto f = ece::stats::fitLogistic({1, 2, 3, 4}, {0, 0, 1, 1});
  CHECK(f.separated);
  CHECK(ece::stats::fitLogistic({1, 2, 3}, {0, 0, 0}).separated);
  CHECK_THROWS_AS(ece::stats::fitLogistic({1, 2}, {0, 2}), std::invalid_argument);
}

TEST_CASE("Fisher's exact test: lady tasting tea", "[stats]") {
  // Fisher's own example: 8 cups, 4 milk-first; all 4 right p = 1/70, 3 of 4 right p = 17/70.
  CHECK(ece::stats::fisherExactGreater(4, 0, 0, 4) == Approx(1.0 / 70));
  CHECK(ece::stats::fisherExactGreater(3, 1, 1, 3) == Approx(17.0 / 70));
  CHECK(ece::stats::fisherExactLess(3, 1, 1, 3) == Approx(69.0 / 70));
  CHECK(ece::stats::fisherExactGreater(0, 5, 5, 0) == Approx(1.0));
  CHECK_THROWS_AS(ece::stats::fisherExactGreater(-1, 1, 1, 1), std::invalid_argument);
}

TEST_CASE("Wilson interval matches Newcombe (1998)", "[stats]") {
  // Newcombe, Stat. Med. 17:857, method 3 examples.
  auto a = ece::stats::wilsonInterval(81, 263);
  CHECK(a.low == Approx(0.2553).margin(1e-4));
  CHECK(a.high == Approx(0.3662).margin(1e-4));
  auto b = ece::stats::wilsonInterval(15, 148);
  CHECK(b.low == Approx(0.0624).margin(1e-4));
  CHECK(b.high == Approx(0.1605).margin(1e-4));
  auto c = ece::stats::wilsonInterval(0, 10);
  CHECK(c.low == 0.0);
  CHECK(c.high == Approx(0.2775).margin(1e-4));
  CHECK_THROWS_AS(ece::stats::wilsonInterval(3, 2), std::invalid_argument);
}

// Student's t quantiles from the standard table (and the expansion past 30 against the table's
// 40 and 120 rows), and a mean interval computed by hand: {1, 2, 3, 4}, mean 2.5, s = 1.291,
// half width t(3) · s / 2 = 3.182 · 0.6455 = 2.054.
TEST_CASE("Student-t mean interval matches the t table") {
  using ece::stats::studentT975;
  CHECK(studentT975(1) == Approx(12.706));
  CHECK(studentT975(3) == Approx(3.182));
  CHECK(studentT975(30) == Approx(2.042));
  CHECK(studentT975(40) == Approx(2.021).margin(1e-3));
  CHECK(studentT975(120) == Approx(1.980).margin(1e-3));
  const auto m = ece::stats::meanInterval({1.0, 2.0, 3.0, 4.0});
  CHECK(m.n == 4);
  CHECK(m.mean == Approx(2.5));
  CHECK(m.high - m.mean == Approx(2.054).margin(1e-3));
  CHECK(m.mean - m.low == Approx(m.high - m.mean));
  const auto one = ece::stats::meanInterval({7.0});
  CHECK((one.low == 7.0 && one.high == 7.0));
}

// ece/stats/fisher.hpp — Fisher's exact test on a 2x2 table, one-sided.
//
// Usage:   //            success  failure
//   //  group A      a        b
//   //  group B      c        d
//   double p = ece::stats::fisherExactGreater(a, b, c, d);  // P(A's success count >= a)
//
// The paper's §7 H2 uses the one-sided test (p = 0.041 for heavy balls, pile- vs object-centred).
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ece::stats {

namespace detail {
inline double logChoose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}
inline void checkTable(int a, int b, int c, int d) {
  if (a < 0 || b < 0 || c < 0 || d < 0)
    throw std::invalid_argument("fisher: table cells must be >= 0, got a=" + std::to_string(a) +
                                " b=" + std::to_string(b) + " c=" + std::to_string(c) +
                                " d=" + std::to_string(d));
}
/// Hypergeometric probability of the top-left cell being x with the margins fixed.
inline double hyper(int x, int row1, int col1, int n) {
  return std::exp(logChoose(col1, x) + logChoose(n - col1, row1 - x) - logChoose(n, row1));
}
}  // namespace detail

/// One-sided p: probability, with margins fixed, that group A has >= a successes
/// (alternative: A's success rate is greater than B's).
inline double fisherExactGreater(int a, int b, int c, int d) {
  detail::checkTable(a, b, c, d);
  const int row1 = a + b, col1 = a + c, n = a + b + c + d;
  const int hi = std::min(row1, col1);
  double p = 0;
  for (int x = a; x <= hi; ++x) p += detail::hyper(x, row1, col1, n);
  return std::min(1.0, p);
}

/// One-sided p for the alternative that A's success rate is less than B's.
inline double fisherExactLess(int a, int b, int c, int d) {
  detail::checkTable(a, b, c, d);
  const int row1 = a + b, col1 = a + c, n = a + b + c + d;
  const int lo = std::max(0, row1 + col1 - n);
  double p = 0;
  for (int x = lo; x <= a; ++x) p += detail::hyper(x, row1, col1, n);
  return std::min(1.0, p);
}

}  // namespace ece::stats

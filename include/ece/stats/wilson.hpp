// ece/stats/wilson.hpp — Wilson score interval for a binomial proportion.
//
// Usage:
//   auto ci = ece::stats::wilsonInterval(7, 50);   // 95 % by default
//   // ci.low, ci.high
//
// Used for every success rate in the §7 tables; unlike the Wald interval it stays inside
// [0, 1] and is sensible at 0/n and n/n.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace ece::stats {

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

inline Interval wilsonInterval(int successes, int trials, double z = 1.959963984540054) {
  if (trials <= 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("wilsonInterval: need 0 <= successes <= trials, trials > 0; got " +
                                std::to_string(successes) + "/" + std::to_string(trials));
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace ece::stats

// ece/stats/mean_interval.hpp — mean with a Student-t 95 % confidence interval.
//
// Usage:
//   auto m = ece::stats::meanInterval({1.2, 0.9, 1.4});   // m.mean, m.low, m.high, m.n
//
// Planning times over a handful of seeds: with n = 3 the normal 1.96 would understate the
// interval by a factor 2.2, so the t quantile of n − 1 degrees of freedom is used.
#pragma once

#include <cmath>
#include <vector>

namespace ece::stats {

struct MeanInterval {
  double mean = 0.0;
  double low = 0.0;   ///< equal to mean when n < 2
  double high = 0.0;  ///< equal to mean when n < 2
  int n = 0;
};

/// Two-sided 97.5 % quantile of Student's t with `dof` degrees of freedom (dof ≥ 1); exact to
/// the 3 printed digits of the tables for dof ≤ 30, the normal limit's series beyond.
inline double studentT975(int dof) {
  static constexpr double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                     2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                     2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                     2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return std::nan("");
  if (dof <= 30) return table[dof - 1];
  const double z = 1.959963984540054, v = dof;  // Cornish–Fisher expansion in 1/v
  return z + (z * z * z + z) / (4 * v) +
         (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * v * v);
}

inline MeanInterval meanInterval(const std::vector<double>& x) {
  MeanInterval m;
  m.n = static_cast<int>(x.size());
  if (x.empty()) return m;
  double sum = 0.0;
  for (double v : x) sum += v;
  m.mean = sum / m.n;
  m.low = m.high = m.mean;
  if (m.n < 2) return m;
  double ss = 0.0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  const double half = studentT975(m.n - 1) * std::sqrt(ss / (m.n - 1) / m.n);
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

}  // namespace ece::stats

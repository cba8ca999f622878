// ece/stats/spearman.hpp — Spearman rank correlation with average ranks for ties.
//
// Usage:
//   std::vector<double> x{1, 5, 10}, y{0.1, 0.3, 0.2};
//   double rho = ece::stats::spearman(x, y);   // Pearson correlation of the ranks
//
// Used for the paper's §7 trend claims (H1: rho 0.99 between cardinality and roll success;
// H3: rho > 0.94 between wall support and grasp success).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace ece::stats {

/// Ranks 1..n; tied values get the mean of the ranks they span.
inline std::vector<double> averageRanks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    const double r = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[idx[k]] = r;
    i = j + 1;
  }
  return rank;
}

/// Pearson correlation; NaN when either sample is constant.
inline double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2)
    throw std::invalid_argument("pearson: need two samples of equal size >= 2, got " +
                                std::to_string(x.size()) + " and " + std::to_string(y.size()));
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0 || syy == 0) return std::nan("");
  return sxy / std::sqrt(sxx * syy);
}

inline double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("spearman: sizes differ (" + std::to_string(x.size()) + " vs " +
                                std::to_string(y.size()) + ")");
  return pearson(averageRanks(x), averageRanks(y));
}

}  // namespace ece::stats

// ece/stats/logistic.hpp — one-predictor logistic regression fitted by Newton's method (IRLS).
//
// Usage:
//   auto fit = ece::stats::fitLogistic(x, y);      // y in {0,1}
//   double p = fit.predict(12.0);                    // sigmoid(b0 + b1 * 12)
//
// The paper's §7 H1 fits roll success against pile cardinality with this model.
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace ece::stats {

struct LogisticFit {
  double intercept = 0.0;
  double slope = 0.0;
  double se_intercept = 0.0;  ///< from the inverse Fisher information at the optimum
  double se_slope = 0.0;
  double log_likelihood = 0.0;
  int iterations = 0;
  bool converged = false;
  /// True when the data are (quasi-)separable and the MLE runs off to infinity.
  bool separated = false;
  double predict(double x) const { return 1.0 / (1.0 + std::exp(-(intercept + slope * x))); }
};

inline LogisticFit fitLogistic(const std::vector<double>& x, const std::vector<double>& y,
                               int max_iterations = 100, double tolerance = 1e-10) {
  if (x.size() != y.size() || x.empty())
    throw std::invalid_argument("fitLogistic: x and y need equal non-zero size, got " +
                                std::to_string(x.size()) + " and " + std::to_string(y.size()));
  for (double v : y)
    if (v != 0.0 && v != 1.0)
      throw std::invalid_argument("fitLogistic: y must be 0 or 1, got " + std::to_string(v));
  LogisticFit f;
  double ysum = 0;
  for (double v : y) ysum += v;
  if (ysum == 0 || ysum == static_cast<double>(y.size())) {  // all one class: MLE at infinity
    f.separated = true;
    f.intercept = ysum == 0 ? -std::numeric_limits<double>::infinity()
                            : std::numeric_limits<double>::infinity();
    return f;
  }
  double b0 = 0, b1 = 0;
  double h00 = 0, h01 = 0, h11 = 0;
  for (f.iterations = 1; f.iterations <= max_iterations; ++f.iterations) {
    double g0 = 0, g1 = 0;
    h00 = h01 = h11 = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double p = 1.0 / (1.0 + std::exp(-(b0 + b1 * x[i])));
      const double w = p * (1 - p);
      g0 += y[i] - p;
      g1 += (y[i] - p) * x[i];
      h00 += w;
      h01 += w * x[i];
      h11 += w * x[i] * x[i];
    }
    const double det = h00 * h11 - h01 * h01;
    if (!(det > 1e-300)) {
      f.separated = true;
      break;
    }
    const double d0 = (h11 * g0 - h01 * g1) / det;
    const double d1 = (-h01 * g0 + h00 * g1) / det;
    b0 += d0;
    b1 += d1;
    if (std::abs(b1) > 1e3 || std::abs(b0) > 1e4) {
      f.separated = true;
      break;
    }
    if (std::abs(d0) + std::abs(d1) < tolerance) {
      f.converged = true;
      break;
    }
  }
  f.intercept = b0;
  f.slope = b1;
  const double det = h00 * h11 - h01 * h01;
  if (det > 0) {
    f.se_intercept = std::sqrt(h11 / det);
    f.se_slope = std::sqrt(h00 / det);
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double p = f.predict(x[i]);
    f.log_likelihood +=
        y[i] > 0.5 ? std::log(std::max(p, 1e-300)) : std::log(std::max(1 - p, 1e-300));
  }
  return f;
}

}  // namespace ece::stats

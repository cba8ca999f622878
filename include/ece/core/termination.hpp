// ece/core/termination.hpp — when to stop planning (OMPL's PlannerTerminationCondition).
//
// Usage:
//   ece::core::PlannerTerminationCondition ptc(/*seconds=*/10.0, /*max_iterations=*/100000);
//   while (!ptc()) { ptc.countIteration(); ... }
//
// Checked in the planner loop and, every few dozen steps, inside long simulations, so a time
// limit holds even when one action takes long (ompl#852). A limit of 0 seconds stops at once.
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>

namespace ece::core {

class PlannerTerminationCondition {
 public:
  using Clock = std::chrono::steady_clock;

  explicit PlannerTerminationCondition(
      double seconds = std::numeric_limits<double>::infinity(),
      std::int64_t max_iterations = std::numeric_limits<std::int64_t>::max())
      : start_(Clock::now()), seconds_(seconds), max_iterations_(max_iterations) {}

  /// True when the time or the iteration budget is spent (or terminate() was called).
  bool operator()() const {
    if (stopped_) return true;
    if (iterations_ >= max_iterations_) return stopped_ = true;
    if (!(seconds_ > 0.0) || elapsed() >= seconds_) return stopped_ = true;
    return false;
  }
  void countIteration() { ++iterations_; }
  void terminate() { stopped_ = true; }
  std::int64_t iterations() const { return iterations_; }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double timeLimit() const { return seconds_; }

 private:
  Clock::time_point start_;
  double seconds_;
  std::int64_t max_iterations_;
  std::int64_t iterations_ = 0;
  mutable bool stopped_ = false;
};

}  // namespace ece::core

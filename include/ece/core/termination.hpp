// ece/core/termination.hpp — when to stop planning (OMPL's PlannerTerminationCondition).
//
// Usage:
//   ece::core::PlannerTerminationCondition ptc(/*seconds=*/10.0, /*max_iterations=*/100000);
//   while (!ptc()) { ptc.countIteration(); ... }
//
// Checked in the planner loop and, every few dozen steps, inside long simulations, so a time
// limit holds even when one action takes long (ompl#852). A limit of 0 seconds stops at once.
// watch(&flag) makes it also stop when an atomic flag is raised (core/interrupt.hpp: Ctrl-C).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string_view>

namespace ece::core {

/// What ended the work. Reported beside the status: OMPL's TIMEOUT says that no solution was
/// found in the budget, not which budget ran out.
enum class StopReason { None, TimeLimit, IterationLimit, Terminated, Interrupted };

inline std::string_view stopReasonName(StopReason r) {
  constexpr std::string_view names[] = {"none", "time_limit", "iteration_limit", "terminated",
                                        "interrupted"};
  return names[static_cast<int>(r)];
}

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
    if (interrupt_ && interrupt_->load(std::memory_order_relaxed))
      return stop(StopReason::Interrupted);
    if (iterations_ >= max_iterations_) return stop(StopReason::IterationLimit);
    if (!(seconds_ > 0.0) || elapsed() >= seconds_) return stop(StopReason::TimeLimit);
    return false;
  }
  void countIteration() { ++iterations_; }
  /// Also stop (reason Interrupted) once `flag` is true; nullptr stops watching. The flag must
  /// outlive the condition.
  void watch(const std::atomic<bool>* flag) { interrupt_ = flag; }
  void terminate() { stop(StopReason::Terminated); }
  /// Stops for `why` unless already stopped (a solver that reserves time for a last step
  /// reports the time limit it stopped early for).
  bool stop(StopReason why) const {
    if (!stopped_) reason_ = why;
    return stopped_ = true;
  }
  /// Why the work stopped; None while it runs, or when it ended by itself (solved).
  StopReason reason() const { return reason_; }
  std::int64_t iterations() const { return iterations_; }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double timeLimit() const { return seconds_; }
  /// The wall-clock limit has passed or the watched flag is raised. Unlike operator() it
  /// ignores the iteration cap and an earlier stop: work that must end by the deadline but may
  /// still run after the search stopped (a final verification) polls this.
  bool outOfTime() const {
    return (interrupt_ && interrupt_->load(std::memory_order_relaxed)) || !(seconds_ > 0.0) ||
           elapsed() >= seconds_;
  }

 private:
  Clock::time_point start_;
  double seconds_;
  std::int64_t max_iterations_;
  std::int64_t iterations_ = 0;
  const std::atomic<bool>* interrupt_ = nullptr;
  mutable bool stopped_ = false;
  mutable StopReason reason_ = StopReason::None;
};

}  // namespace ece::core

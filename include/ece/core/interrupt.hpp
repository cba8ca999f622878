// ece/core/interrupt.hpp — Ctrl-C (SIGINT) and SIGTERM as a request to stop and keep the work.
//
// Usage (a program, not the library, installs the handlers):
//   ece::core::installInterruptHandlers();
//   ece::planning::PlannerTerminationCondition ptc(60.0);
//   ptc.watch(&ece::core::interruptFlag());  // the solver stops at its next check
//   ...  write the partial result;  if (ece::core::interrupted()) return 130;
//
// The first signal only raises the flag, so every loop that checks its termination condition
// ends at its next check and the caller writes what exists. A second signal of the same kind
// ends the process at once (the default action), for work that stopped listening.
#pragma once

#include <atomic>
#include <csignal>

namespace ece::core {

/// The process-wide flag the handlers raise. Lock-free, so setting it is async-signal-safe.
inline std::atomic<bool>& interruptFlag() {
  static std::atomic<bool> flag{false};
  static_assert(std::atomic<bool>::is_always_lock_free);
  return flag;
}

/// True once SIGINT or SIGTERM arrived (or requestInterrupt() was called).
inline bool interrupted() {
  return interruptFlag().load(std::memory_order_relaxed);
}

/// Raise the flag as a signal would (tests; a GUI's stop button).
inline void requestInterrupt() {
  interruptFlag().store(true, std::memory_order_relaxed);
}

/// Lower the flag again (tests that interrupt and then carry on in the same process).
inline void clearInterrupt() {
  interruptFlag().store(false, std::memory_order_relaxed);
}

namespace detail {
extern "C" inline void onInterruptSignal(int sig) {
  if (interruptFlag().exchange(true)) {  // the second one: do what the signal does by default
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}
}  // namespace detail

/// SIGINT and SIGTERM raise interruptFlag() instead of ending the process.
inline void installInterruptHandlers() {
  std::signal(SIGINT, detail::onInterruptSignal);
  std::signal(SIGTERM, detail::onInterruptSignal);
}

/// The exit code of a run that ended on an interrupt (128 + SIGINT, as shells report it).
inline constexpr int kInterruptedExitCode = 130;

}  // namespace ece::core

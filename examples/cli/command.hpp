// examples/cli/command.hpp — how each `ece` subcommand registers itself.
//
// Usage (in cmd_NAME.cpp, compiled into the ece executable):
//   static const ece::cli::Register reg{"check", [](CLI::App& app) {
//     auto* sub = app.add_subcommand("check", "Print a problem summary or its errors");
//     ...
//     sub->callback([=] { if (bad) throw CLI::RuntimeError("why", 2); });
//   }};
// A subcommand reports failure by throwing CLI::RuntimeError(message, code) (code != 0);
// main() prints the message to stderr and exits with the code. A long command takes
// watchInterrupts() before its work starts (SIGINT/SIGTERM then raise core::interruptFlag()),
// passes the flag to the work, writes what finished marked "interrupted", and calls
// exitIfInterrupted() (exit code 130). Short commands keep the default: Ctrl-C ends them.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ece/core/interrupt.hpp"
#include "ece/io/atomic_write.hpp"
#include "ece/io/bounded_read.hpp"

namespace ece::cli {

struct Command {
  std::string name;
  std::function<void(CLI::App&)> setup;
};

inline std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

/// The bounds every file a command reads obeys; the global `--max-file-size` raises the cap.
inline io::ReadLimits& readLimits() {
  static io::ReadLimits limits;
  return limits;
}

/// Writes an output file atomically (ece/io/atomic_write.hpp); a failure exits with code 2.
inline void writeOutput(const std::string& path, std::string_view text) {
  try {
    io::writeFileAtomic(path, text);
  } catch (const std::exception& e) {
    throw CLI::RuntimeError(e.what(), 2);
  }
}

/// Refuses, before any long work, an output path whose directory does not exist.
inline void checkOutputPath(const std::string& path) {
  if (path.empty()) return;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw CLI::RuntimeError(path + ": cannot write: directory " + dir.string() + " does not exist",
                            2);
}

/// From here on the first SIGINT/SIGTERM stops the work at its next check (a second one kills):
/// the flag to pass to the work. Only commands that poll it call this, so Ctrl-C still ends
/// `ece check` or `ece draw` at once.
inline const std::atomic<bool>* watchInterrupts() {
  core::installInterruptHandlers();
  return &core::interruptFlag();
}

/// After the partial results are written: an interrupted run ends with exit code 130.
inline void exitIfInterrupted(const std::string& what) {
  if (core::interrupted())
    throw CLI::RuntimeError(what + ": interrupted; the work finished so far was written",
                            core::kInterruptedExitCode);
}

struct Register {
  Register(std::string name, std::function<void(CLI::App&)> setup) {
    registry().push_back({std::move(name), std::move(setup)});
  }
};

}  // namespace ece::cli

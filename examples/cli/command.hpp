// examples/cli/command.hpp — how each `ece` subcommand registers itself.
//
// Usage (in cmd_NAME.cpp, compiled into the ece executable):
//   static const ece::cli::Register reg{"check", [](CLI::App& app) {
//     auto* sub = app.add_subcommand("check", "Print a problem summary or its errors");
//     ...
//     sub->callback([=] { if (bad) throw CLI::RuntimeError("why", 2); });
//   }};
// A subcommand reports failure by throwing CLI::RuntimeError(message, code) (code != 0);
// main() prints the message to stderr and exits with the code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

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

struct Register {
  Register(std::string name, std::function<void(CLI::App&)> setup) {
    registry().push_back({std::move(name), std::move(setup)});
  }
};

}  // namespace ece::cli

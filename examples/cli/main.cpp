// The `ece` command-line tool: one binary, one subcommand per file (cmd_*.cpp).
#include <algorithm>
#include <iostream>
#include <string>

#include "command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ece — motion generation with environmental constraints"};
  app.set_version_flag("--version", "ece 0.1.0");
  app.require_subcommand(1);
  // Global, so it may follow the subcommand too (fallthrough): `ece plan big.json
  // --max-file-size 1GiB`. A size may carry a unit (KiB, MiB, GiB; kB = 1000 bytes).
  app.add_option("--max-file-size", ece::cli::readLimits().max_bytes,
                 "Largest input file read, in bytes (default 64 MiB)")
      ->transform(CLI::AsSizeValue(true))  // true: kB = 1000, KiB = 1024
      ->check(CLI::PositiveNumber);
  app.fallthrough();
  auto& commands = ece::cli::registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : commands) c.setup(app);
  // CLI11 would only say "A subcommand is required" for a misspelt one: name it instead.
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(commands.begin(), commands.end(),
                   [&](const auto& c) { return c.name == argv[1]; })) {
    std::string known;
    for (const auto& c : commands) known += (known.empty() ? "" : ", ") + c.name;
    std::cerr << "ece: error: unknown command \"" << argv[1] << "\" (expected " << known << ")\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // CLI11's exit() prints nothing for RuntimeError; our subcommands put the reason in it.
    if (*e.what() != '\0') std::cerr << "ece: error: " << e.what() << "\n";
    return e.get_exit_code();
  } catch (const CLI::Error& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "ece: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

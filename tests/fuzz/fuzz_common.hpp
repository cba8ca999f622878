// tests/fuzz/fuzz_common.hpp — what every fuzz target shares: the documented errors a loader may
// throw (anything else escapes and libFuzzer reports it as a crash), the bundled problems the
// plan targets run against, and the bounded reading of an input.
//
// Usage, in a target:
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
//     ece::fuzz::guarded([&] { ece::io::parseSceneText(ece::fuzz::text(data, size), "s.json"); });
//     return 0;
//   }
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "ece/io/bounded_read.hpp"
#include "ece/io/detail/json_reader.hpp"
#include "ece/io/load_error.hpp"
#include "ece/io/problem_io.hpp"

namespace ece::fuzz {

/// The limits of the real loaders (64 MiB, depth 128): the fuzzer's -max_len keeps inputs small.
inline const io::ReadLimits kLimits{};

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A plan or policy input read as ece::io::readJsonFile reads a file (size cap, depth cap,
/// comments, key order kept); a LoadError when it is not JSON.
inline nlohmann::ordered_json planDocument(const std::string& text) {
  io::checkTextSize("fuzz_plan.json", text.size(), kLimits);
  return io::detail::parseDocument<nlohmann::ordered_json>("fuzz_plan.json", text, kLimits);
}

/// Runs f and swallows the errors the loaders document: LoadError (files), invalid_argument
/// (plans, policies, problem checks). A json::exception is not documented and escapes.
template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const io::LoadError&) {
  } catch (const std::invalid_argument&) {
  }
}

/// A bundled problem, loaded once (its scene from the disk, as `ece` does).
inline const scene::Problem& bundled(const std::string& name) {
  static const scene::Problem gripper =
      io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
  static const scene::Problem wam =
      io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/wam_wall.json");
  return name == "wam" ? wam : gripper;
}

}  // namespace ece::fuzz

// Fuzz target: a problem file (ece::io::parseProblemText) whose scene is resolved from memory.
// The input is the problem text, optionally followed by a line "//--scene--" and the text of
// the scene file it may name as "scene.json" (an in-memory ece::io::SceneFiles entry); any
// other scene path is "scene file not found", as on a disk without it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ece/io/problem_io.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = ece::fuzz::text(data, size);
  const std::string mark = "//--scene--";
  const std::size_t cut = input.find(mark);
  ece::io::SceneFiles scenes;
  if (cut != std::string::npos) scenes["fuzz/scene.json"] = input.substr(cut + mark.size());
  ece::fuzz::guarded([&] {
    (void)ece::io::parseProblemText(input.substr(0, cut), "fuzz/problem.json", scenes,
                                    ece::fuzz::kLimits);
  });
  return 0;
}

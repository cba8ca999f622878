// Fuzz target: a scene file (ece::io::parseSceneText, the parser behind loadScene) with the
// loaders' limits. Only LoadError may come out.
#include <cstddef>
#include <cstdint>

#include "ece/io/scene_io.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ece::fuzz::guarded(
      [&] { (void)ece::io::parseSceneText(ece::fuzz::text(data, size), "fuzz/scene.json"); });
  return 0;
}

// ece/io/bounded_read.hpp — every JSON file the project reads goes through these bounds.
//
// Usage:
//   ece::io::ReadLimits limits;                    // 64 MiB, nesting depth 128
//   limits.max_bytes = 1ull << 30;                 // a 1 GiB scene from a perception pipeline
//   auto p = ece::io::loadProblem(path, limits);   // the scene it names is read with them too
//
// A loader must never read forever or recurse without bound: only regular files are read (a
// device, a FIFO or a directory is refused before a byte is read), a file over max_bytes is
// refused without being read past the cap, and the nesting depth is counted by a linear scan
// before the parser (which would recurse once per level) sees the text. Each refusal is a
// LoadError that names the file and the limit.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "ece/core/config.hpp"
#include "ece/io/load_error.hpp"

namespace ece::io {

struct ReadLimits {
  std::uint64_t max_bytes = std::uint64_t{64} << 20;  ///< largest file accepted (64 MiB)
  int max_depth = 128;  ///< deepest nesting of arrays and objects accepted
};

/// The whole content of a regular file of at most `limits.max_bytes`. Throws LoadError.
ECE_INLINE std::string readFileBounded(const std::string& path, const ReadLimits& limits);

/// Throws LoadError (naming `file` and the limit) when `bytes` exceeds `limits.max_bytes`: the
/// size cap of a file, applied to text that did not come from one (an in-memory scene).
ECE_INLINE void checkTextSize(const std::string& file, std::uint64_t bytes,
                              const ReadLimits& limits);

/// Throws LoadError (naming `file`, the line and the limit) when the JSON text nests arrays and
/// objects deeper than `max_depth`. Brackets inside strings, escapes included, do not count.
ECE_INLINE void checkJsonDepth(const std::string& file, std::string_view text, int max_depth);

}  // namespace ece::io

#ifndef ECE_COMPILED_LIBRARY
#include "ece/io/detail/bounded_read_impl.hpp"
#endif

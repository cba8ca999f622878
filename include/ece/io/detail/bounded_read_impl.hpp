// ece/io/detail/bounded_read_impl.hpp — definitions for ece/io/bounded_read.hpp.
// Included at the end of that header (header-only use) or compiled once into ece::core.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "ece/io/bounded_read.hpp"

namespace ece::io {

ECE_INLINE void checkTextSize(const std::string& file, std::uint64_t bytes,
                              const ReadLimits& limits) {
  if (bytes > limits.max_bytes)
    throw LoadError(file, "",
                    "file of " + std::to_string(bytes) + " bytes exceeds the limit of " +
                        std::to_string(limits.max_bytes) +
                        " bytes (raise it with --max-file-size)");
}

ECE_INLINE std::string readFileBounded(const std::string& path, const ReadLimits& limits) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw LoadError(path, "", "cannot open file for reading");
  if (!fs::is_regular_file(st))
    throw LoadError(path, "",
                    fs::is_directory(st) ? "is a directory, not a file"
                                         : "is not a regular file (a device, FIFO or socket is "
                                           "never read: it could be endless)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec) checkTextSize(path, size, limits);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, "", "cannot open file for reading");
  // Read at most one byte past the cap: a file that grows while it is read is still bounded.
  std::string text;
  std::size_t want = static_cast<std::size_t>(limits.max_bytes) + 1;
  char buffer[1 << 16];
  while (want > 0 && in) {
    in.read(buffer, static_cast<std::streamsize>(std::min<std::size_t>(sizeof buffer, want)));
    const auto got = static_cast<std::size_t>(in.gcount());
    text.append(buffer, got);
    want -= got;
  }
  if (in.bad()) throw LoadError(path, "", "cannot read file");
  checkTextSize(path, text.size(), limits);
  return text;
}

// Comments (the loaders accept // and /* */) are skipped like strings: a quote or a bracket in
// one must neither hide nesting nor invent it.
ECE_INLINE void checkJsonDepth(const std::string& file, std::string_view text, int max_depth) {
  int depth = 0;
  std::size_t line = 1;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '"') {
      for (++i; i < n && text[i] != '"'; ++i) {
        if (text[i] == '\\')
          ++i;
        else if (text[i] == '\n')
          ++line;
      }
    } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      while (i + 1 < n && text[i + 1] != '\n') ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      for (i += 2; i + 1 < n && !(text[i] == '*' && text[i + 1] == '/'); ++i)
        if (text[i] == '\n') ++line;
      ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth)
        throw LoadError(
            file, "",
            "JSON nested deeper than " + std::to_string(max_depth) + " levels at line " +
                std::to_string(line) +
                " (arrays and objects; the limit keeps the parser's recursion bounded)");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace ece::io

// ece/io/atomic_write.hpp — write a result file so that no reader ever sees half of it.
//
// Usage:
//   ece::io::writeFileAtomic("plan.json", json.dump(2));   // std::runtime_error on failure
//
// The text goes to "<file>.tmp-<pid>" in the target's directory, is flushed and closed, and is
// then renamed over the target. A rename within one directory is atomic on POSIX, so a run that
// is interrupted or killed leaves the old file or the new one, never a truncated one where a good
// one was. (Surviving a power cut as well would take an fsync before the rename.)
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace ece::io {

/// Replaces `path` by `text`; throws std::runtime_error naming the path and what failed. On
/// failure the target is untouched and the temporary file is removed.
inline void writeFileAtomic(const std::string& path, std::string_view text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (!target.has_filename()) throw std::runtime_error(path + ": cannot write: not a file name");
  const fs::path tmp =
      target.parent_path() / (target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  const auto fail = [&](const std::string& why) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    return std::runtime_error(path + ": cannot write: " + why);
  };
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw fail("cannot create " + tmp.string());
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.close();
    if (!f) throw fail("writing " + tmp.string() + " failed (disk full?)");
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) throw fail(ec.message());
}

}  // namespace ece::io

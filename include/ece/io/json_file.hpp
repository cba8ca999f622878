// ece/io/json_file.hpp — read any JSON file (a plan, a policy) through the loaders' bounds.
//
// Usage:
//   nlohmann::ordered_json plan = ece::io::readJsonFile("plan.json");   // LoadError on failure
//
// The same checks as the problem and scene loaders (ece/io/bounded_read.hpp: regular files
// only, a size cap, a nesting cap before parsing) and the same messages (file, line, column).
// The key order is kept as written, so a plan read and written again is unchanged.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "ece/io/bounded_read.hpp"
#include "ece/io/detail/json_reader.hpp"

namespace ece::io {

inline nlohmann::ordered_json readJsonFile(const std::string& path, const ReadLimits& limits = {}) {
  return detail::parseDocument<nlohmann::ordered_json>(path, readFileBounded(path, limits), limits);
}

}  // namespace ece::io

// examples/cli/pile_fields.hpp — the checked field readers of pile, order and strategy files:
// every refusal is an io::LoadError naming the file, the JSON pointer and the value.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "ece/io/json_file.hpp"
#include "ece/io/load_error.hpp"

namespace ece::cli {

namespace detail {

class PileFields {
 public:
  explicit PileFields(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
    throw io::LoadError(file_, ptr, what);
  }
  const nlohmann::ordered_json& object(const nlohmann::ordered_json& v, const std::string& ptr,
                                       std::initializer_list<const char*> keys) const {
    if (!v.is_object()) fail(ptr, "expected an object, got " + v.dump());
    for (const auto& [k, _] : v.items()) {
      bool known = false;
      std::string list;
      for (const char* key : keys) {
        known = known || k == key;
        list += std::string(list.empty() ? "" : ", ") + key;
      }
      if (!known) fail(ptr + "/" + k, "unknown field (expected one of: " + list + ")");
    }
    return v;
  }
  /// Reads v[key] into x when present; NaN cannot occur (not JSON), inf overflows the parser.
  void number(const nlohmann::ordered_json& v, const std::string& ptr, const char* key, double lo,
              double hi, double& x) const {
    const auto it = v.find(key);
    if (it == v.end()) return;
    const std::string p = ptr + "/" + key;
    if (!it->is_number()) fail(p, "expected a number, got " + it->dump());
    const double y = it->get<double>();
    if (!std::isfinite(y) || y < lo || y > hi)
      fail(p, "expected a number in [" + nlohmann::json(lo).dump() + ", " +
                  nlohmann::json(hi).dump() + "], got " + it->dump());
    x = y;
  }
  std::int64_t integer(const nlohmann::ordered_json& v, const std::string& p, std::int64_t lo,
                       std::int64_t hi) const {
    const bool ok =
        v.is_number_integer() &&
        !(v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) &&
        v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
    if (!ok)
      fail(p, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "], got " + v.dump());
    return v.get<std::int64_t>();
  }
  std::string choice(const nlohmann::ordered_json& v, const std::string& p,
                     std::initializer_list<const char*> allowed) const {
    std::string list;
    for (const char* a : allowed) {
      if (v.is_string() && v.get<std::string>() == a) return a;
      list += std::string(list.empty() ? "" : ", ") + a;
    }
    fail(p, "expected one of " + list + ", got " + v.dump());
  }

 private:
  std::string file_;
};

}  // namespace detail

}  // namespace ece::cli

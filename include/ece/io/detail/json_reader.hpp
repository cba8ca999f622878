// ece/io/detail/json_reader.hpp — checked access to a parsed JSON document.
//
// Usage:
//   ece::io::detail::Doc doc = ece::io::detail::readDocument(path, limits);  // LoadError
//   ece::io::detail::Node root{doc.file, doc.root, ""};
//   double s = root.child("planner").optional("step").value_or(0.01) ...
//
// Every accessor knows its JSON pointer, so each failure becomes a LoadError that names the
// file, the pointer and the offending value.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "ece/io/bounded_read.hpp"
#include "ece/io/load_error.hpp"

namespace ece::io::detail {

using json = nlohmann::json;

/// The value as the user wrote it, shortened for messages.
inline std::string shown(const json& v) {
  std::string s = v.dump();
  if (s.size() > 48) s = s.substr(0, 45) + "...";
  return s;
}

inline std::string typeName(const json& v) {
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

/// RFC 6901 escaping of one reference token.
inline std::string escapeToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

struct Node {
  const std::string* file;
  const json* value;
  std::string pointer;

  [[noreturn]] void fail(const std::string& message) const {
    throw LoadError(*file, pointer, message);
  }
  [[noreturn]] void failValue(const std::string& expected) const {
    fail(expected + ", got " + shown(*value));
  }

  void requireObject() const {
    if (!value->is_object()) failValue("expected an object");
  }
  bool has(const std::string& key) const { return value->is_object() && value->contains(key); }
  std::optional<Node> optional(const std::string& key) const {
    requireObject();
    auto it = value->find(key);
    if (it == value->end()) return std::nullopt;
    return Node{file, &*it, pointer + "/" + escapeToken(key)};
  }
  Node child(const std::string& key) const {
    auto n = optional(key);
    if (!n) fail("missing required field \"" + key + "\"");
    return *n;
  }
  Node at(std::size_t i) const {
    return Node{file, &(*value)[i], pointer + "/" + std::to_string(i)};
  }
  std::size_t size() const { return value->size(); }

  /// Rejects keys outside `allowed`, so a typo ("particels") is an error, not a silent default.
  /// "comment", "description", "original" and keys starting with '_' are free-form notes.
  void allowOnly(std::initializer_list<const char*> allowed) const {
    requireObject();
    for (auto it = value->begin(); it != value->end(); ++it) {
      const std::string& k = it.key();
      if (k == "comment" || k == "description" || k == "original" || (!k.empty() && k[0] == '_'))
        continue;
      bool ok = false;
      for (const char* a : allowed) ok = ok || k == a;
      if (!ok)
        throw LoadError(*file, pointer + "/" + escapeToken(k),
                        "unknown field \"" + k + "\" (value " + shown(*it) + ")");
    }
  }

  std::string string() const {
    if (!value->is_string()) failValue("expected a string");
    return value->get<std::string>();
  }
  bool boolean() const {
    if (!value->is_boolean()) failValue("expected true or false");
    return value->get<bool>();
  }
  /// A finite number (1e400 parses as inf and is rejected here).
  double number() const {
    if (!value->is_number()) failValue("expected a number");
    const double x = value->get<double>();
    if (!std::isfinite(x)) failValue("expected a finite number");
    return x;
  }
  double positive() const {
    const double x = number();
    if (!(x > 0)) failValue("expected a number > 0");
    return x;
  }
  double nonNegative() const {
    const double x = number();
    if (x < 0) failValue("expected a number >= 0");
    return x;
  }
  double inRange(double lo, double hi) const {
    const double x = number();
    if (x < lo || x > hi) {
      std::ostringstream range;
      range << "expected a number in [" << lo << ", " << hi << "]";
      failValue(range.str());
    }
    return x;
  }
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    if (!value->is_number_integer()) failValue("expected an integer");
    if (value->is_number_unsigned() && value->get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      failValue("expected an integer <= " + std::to_string(hi));
    const std::int64_t x = value->get<std::int64_t>();
    if (x < lo || x > hi)
      failValue("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  std::uint64_t unsignedInteger() const {
    if (!value->is_number_integer()) failValue("expected an integer");
    if (!value->is_number_unsigned() && value->get<std::int64_t>() < 0)
      failValue("expected an integer >= 0");
    return value->get<std::uint64_t>();
  }

  /// An array of exactly n finite numbers; with `broadcast`, a single number means n copies.
  Eigen::VectorXd vector(int n, bool broadcast = false) const {
    if (broadcast && value->is_number()) return Eigen::VectorXd::Constant(n, number());
    if (!value->is_array())
      failValue(broadcast ? "expected a number or an array of " + std::to_string(n) + " numbers"
                          : "expected an array of " + std::to_string(n) + " numbers");
    if (static_cast<int>(value->size()) != n)
      fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(value->size()));
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = at(i).number();
    return v;
  }
  Eigen::VectorXd nonNegativeVector(int n, bool broadcast = false) const {
    Eigen::VectorXd v = vector(n, broadcast);
    for (int i = 0; i < n; ++i)
      if (v[i] < 0) {
        if (value->is_array()) at(i).failValue("expected a number >= 0");
        failValue("expected a number >= 0");
      }
    return v;
  }
};

struct Doc {
  std::string file;
  json root;
};

/// Parses JSON text (comments allowed) read from `file`, after checking its nesting depth.
/// Malformed JSON becomes a LoadError carrying the line and column of the offending byte.
template <class Json = json>
Json parseDocument(const std::string& file, const std::string& text, const ReadLimits& limits) {
  checkJsonDepth(file, text, limits.max_depth);
  try {
    return Json::parse(text, nullptr, true, true);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based and points at the last byte read.
    std::size_t line = 1, column = 1;
    const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string why = e.what();
    const auto colon = why.rfind(": ");
    if (colon != std::string::npos) why = why.substr(colon + 2);
    throw LoadError(file, "",
                    "malformed JSON at line " + std::to_string(line) + ", column " +
                        std::to_string(column) + ": " + why);
  } catch (const json::exception& e) {
    // A number too large for a double (1e400) is out_of_range.406, without a position.
    std::string why = e.what();
    const auto bracket = why.find("] ");
    if (bracket != std::string::npos) why = why.substr(bracket + 2);
    throw LoadError(file, "", "malformed JSON: " + why + " (numbers must be finite doubles)");
  }
}

/// Reads a JSON file through the bounds of ece/io/bounded_read.hpp and parses it.
inline Doc readDocument(const std::string& path, const ReadLimits& limits) {
  return Doc{path, parseDocument(path, readFileBounded(path, limits), limits)};
}

}  // namespace ece::io::detail

// ece/io/load_error.hpp — the error every loader throws for bad input.
//
// Usage:
//   try { auto p = ece::io::loadProblem(path); }
//   catch (const ece::io::LoadError& e) { std::cerr << e.what() << '\n'; }  // names file, path,
//   value
//
// The message reads "<file>: <json pointer>: <what is wrong>", e.g.
//   gripper_maze.json: /start/mean: expected 2 numbers, got 3
// so a user can find the offending value without a debugger. Errors about the whole document
// (missing file, malformed JSON with its line and column) have an empty pointer.
#pragma once

#include <stdexcept>
#include <string>

namespace ece::io {

class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, std::string pointer, const std::string& message)
      : std::runtime_error(file + ": " + (pointer.empty() ? std::string() : pointer + ": ") +
                           message),
        file_(std::move(file)),
        pointer_(std::move(pointer)) {}

  const std::string& file() const { return file_; }
  /// RFC 6901 JSON pointer of the offending value ("" for the document itself).
  const std::string& pointer() const { return pointer_; }

 private:
  std::string file_;
  std::string pointer_;
};

}  // namespace ece::io

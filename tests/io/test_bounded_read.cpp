// The bounds every loader reads through (ece/io/bounded_read.hpp): only regular files, a size
// cap, a nesting cap checked before the parser recurses; each refusal names the file and limit.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "ece/io/bounded_read.hpp"
#include "ece/io/json_file.hpp"
#include "ece/io/problem_io.hpp"

using namespace ece;
namespace fs = std::filesystem;

namespace {

struct Scratch {
  fs::path dir = fs::temp_directory_path() / "ece_bounded_read_test";
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
  }
};

std::string nested(int depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

}  // namespace

TEST_CASE("only regular files are read: a directory or a device is refused unread", "[io]") {
  const Scratch s;
  const io::ReadLimits limits;
  CHECK_THROWS_WITH(io::readFileBounded(s.dir.string(), limits),
                    Catch::Contains(s.dir.string()) && Catch::Contains("is a directory"));
  // An endless device: reading it would never end (the bug this guards against).
  if (fs::exists("/dev/zero")) {
    CHECK_THROWS_WITH(io::loadProblem("/dev/zero"),
                      Catch::Contains("/dev/zero") && Catch::Contains("not a regular file"));
  }
  CHECK_THROWS_WITH(io::readFileBounded((s.dir / "none.json").string(), limits),
                    Catch::Contains("none.json") && Catch::Contains("cannot open"));
}

TEST_CASE("a file over the size cap is refused with its size and the limit", "[io]") {
  const Scratch s;
  std::string text = R"({"name": ")";  // appended: GCC 12 warns falsely on literal + string&&
  text.append(200, 'x').append(R"("})");
  const std::string path = s.write("big.json", text);
  io::ReadLimits limits;
  limits.max_bytes = 100;
  CHECK_THROWS_AS(io::loadScene(path, limits), io::LoadError);
  CHECK_THROWS_WITH(io::readFileBounded(path, limits),
                    Catch::Contains("big.json") &&
                        Catch::Contains(std::to_string(text.size()) + " bytes") &&
                        Catch::Contains("limit of 100 bytes"));
  limits.max_bytes = text.size();  // exactly at the cap: read whole
  CHECK(io::readFileBounded(path, limits) == text);
}

TEST_CASE("nesting deeper than the cap is refused before parsing, without a crash", "[io]") {
  const Scratch s;
  // 100 000 levels overflowed the stack of the recursive parser (SIGSEGV) before the cap.
  const std::string deep = s.write("deep.json", nested(100000));
  CHECK_THROWS_WITH(io::loadProblem(deep), Catch::Contains("deep.json") &&
                                               Catch::Contains("nested deeper than 128") &&
                                               Catch::Contains("line 1"));
  CHECK_THROWS_AS(io::readJsonFile(deep), io::LoadError);
  CHECK_THROWS_AS(io::parseProblemText(nested(129), "inline.json"), io::LoadError);
  // At the cap the text reaches the parser (and fails as a problem, not as too deep).
  CHECK_THROWS_WITH(io::parseProblemText(nested(128), "inline.json"),
                    !Catch::Contains("nested deeper"));
  io::ReadLimits limits;
  limits.max_depth = 3;
  CHECK_NOTHROW(io::checkJsonDepth("f", R"({"a": [[1], {"b": 2}]})", 3));
  CHECK_THROWS_WITH(io::checkJsonDepth("f", "{\n\"a\": [[[1]]]}", 3), Catch::Contains("line 2"));
  CHECK_THROWS_AS(io::readJsonFile(s.write("d4.json", nested(4)), limits), io::LoadError);
}

TEST_CASE("brackets in strings and comments neither add nor hide nesting", "[io]") {
  // 200 brackets inside a string, an escaped quote, and a comment with a quote and brackets.
  std::string in_string = R"({"a": ")";
  in_string.append(200, '[').append(R"(\" [[[ "})");
  CHECK_NOTHROW(io::checkJsonDepth("f", in_string, 2));
  CHECK_NOTHROW(io::checkJsonDepth("f", "// it's 5\" [[[[\n{\"a\": 1} /* [[[ \" */", 1));
  // A quote in a comment must not swallow the real nesting that follows it.
  CHECK_THROWS_AS(io::checkJsonDepth("f", "// a \" quote\n[[[1]]]", 2), io::LoadError);
  CHECK_THROWS_AS(io::checkJsonDepth("f", "/* \" */ [[[1]]]", 2), io::LoadError);
}

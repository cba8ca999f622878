// writeFileAtomic (ece/io/atomic_write.hpp): the target holds the old text or the new, never
// part of either, and no temporary file is left behind.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ece/io/atomic_write.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("writeFileAtomic replaces a file whole and leaves nothing else", "[io]") {
  const fs::path dir = fs::temp_directory_path() / "ece_atomic_write_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "plan.json").string();
  ece::io::writeFileAtomic(target, std::string(100000, 'a'));
  CHECK(slurp(target) == std::string(100000, 'a'));
  ece::io::writeFileAtomic(target, "short");  // a shorter text leaves no tail of the longer one
  CHECK(slurp(target) == "short");
  CHECK(entries(dir) == 1);  // no .tmp-<pid> left

  // A directory that does not exist: an error naming the target, and the old file untouched.
  const std::string bad = (dir / "missing" / "plan.json").string();
  CHECK_THROWS_WITH(ece::io::writeFileAtomic(bad, "x"),
                    Catch::Contains(bad) && Catch::Contains("cannot write"));
  // A target that is a directory cannot be replaced by a file.
  fs::create_directories(dir / "sub");
  CHECK_THROWS_WITH(ece::io::writeFileAtomic((dir / "sub").string(), "x"),
                    Catch::Contains("cannot write"));
  CHECK(slurp(target) == "short");
  CHECK(entries(dir) == 2);  // plan.json and sub/, no temporary
  fs::remove_all(dir);
}

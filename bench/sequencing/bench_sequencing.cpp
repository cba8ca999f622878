// Graph build + search time of `ece sequence` per bundled problem (issue 16 target: <= 10 ms
// each). Each problem is sequenced --repeats times (default 21); the median and the largest
// time of graph construction, of the searches with Π's nominal simulation, and of their sum are
// printed with the graph's size.
//   bench_sequencing [--repeats N] [--problems a,b,...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "ece/app/sequence_problem.hpp"
#include "ece/io/problem_io.hpp"

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  int repeats = 21;
  std::vector<std::string> names = {"gripper_pomdp", "gripper_maze",  "gripper_large_maze",
                                    "wam_wall",      "wam_wall_urdf", "panda_peg"};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--problems") && i + 1 < argc) {
      names.clear();
      std::stringstream ss(argv[++i]);
      for (std::string n; std::getline(ss, n, ',');) names.push_back(n);
    } else {
      std::fprintf(stderr, "usage: bench_sequencing [--repeats N] [--problems a,b,...]\n");
      return 2;
    }
  }
  std::printf("%-20s %6s %6s %8s  %9s %9s %9s %9s  %s\n", "problem", "nodes", "edges", "regions",
              "build_ms", "search_ms", "total_ms", "max_ms", "sequence");
  for (const auto& name : names) {
    const auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
    std::vector<double> build, search, total;
    ece::app::SequenceReport r;
    for (int k = 0; k < repeats; ++k) {
      r = ece::app::sequenceProblem(p, {});
      build.push_back(1e3 * r.build_seconds);
      search.push_back(1e3 * r.search_seconds);
      total.push_back(build.back() + search.back());
    }
    std::printf("%-20s %6zu %6zu %8zu  %9.2f %9.2f %9.2f %9.2f  %s\n", name.c_str(),
                r.graph.nodes.size(), r.graph.edges.size(), r.graph.regions.size(), median(build),
                median(search), median(total), *std::max_element(total.begin(), total.end()),
                r.pi.found ? (std::to_string(r.pi.nodes.size()) + " nodes").c_str() : "none");
  }
  return 0;
}

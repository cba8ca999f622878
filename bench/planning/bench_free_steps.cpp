// Certified free steps (sensing::ContactDetector::probeStep) against the full probe on every
// step: the same planners, seeds and iteration budgets run both ways in turn; prints iterations
// per CPU-second of each, their ratio, and whether the two plans are the same bytes.
//
// Usage: bench_planning_free_steps [--seeds 5] [--rounds 2]
//          [--cases wam_wall:cerrt:4000,wam_wall:concerrt:1500,gripper_pomdp:cerrt:20000]
// A case is problem:planner:iterations (iteration-capped, so both runs do the same work).
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace {

struct Case {
  std::string problem, planner;
  long long iterations = 0;
};

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5, rounds = 2;
  std::string cases_text =
      "wam_wall:cerrt:4000,wam_wall:concerrt:1500,panda_peg:cerrt:4000,"
      "gripper_pomdp:cerrt:20000,gripper_maze:cerrt:20000";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--seeds") {
      seeds = std::stoi(v);
    } else if (k == "--rounds") {
      rounds = std::stoi(v);
    } else if (k == "--cases") {
      cases_text = v;
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::vector<Case> cases;
  std::stringstream list(cases_text);
  for (std::string item; std::getline(list, item, ',');) {
    Case c;
    std::stringstream parts(item);
    std::string its;
    if (!std::getline(parts, c.problem, ':') || !std::getline(parts, c.planner, ':') ||
        !std::getline(parts, its) || (c.iterations = std::atoll(its.c_str())) <= 0) {
      std::fprintf(stderr, "--cases: expected problem:planner:iterations, got \"%s\"\n",
                   item.c_str());
      return 2;
    }
    cases.push_back(c);
  }
  std::printf("%-14s %-9s %6s %7s %12s %12s %7s %10s\n", "problem", "planner", "seeds", "iters",
              "full it/s", "cert it/s", "ratio", "same plan");
  for (const Case& c : cases) {
    const auto p =
        ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + c.problem + ".json");
    double cpu[2] = {0, 0}, iters[2] = {0, 0};
    int same = 0;
    for (int s = 1; s <= seeds; ++s) {
      std::string plan[2];
      for (int round = 0; round < rounds; ++round) {
        for (int mode = 0; mode < 2; ++mode) {  // alternate, so drifting load hits both
          ece::app::SolveOptions o;
          o.planner = c.planner;
          o.seed = static_cast<std::uint64_t>(s);
          o.time_limit = 1e6;
          o.max_iterations = c.iterations;
          o.certified_steps = mode == 1;
          const double t0 = cpuSeconds();
          const auto r = ece::app::solveProblem(p, o);
          cpu[mode] += cpuSeconds() - t0;
          iters[mode] += static_cast<double>(r.iterations);
          plan[mode] = r.plan.dump();
        }
      }
      same += plan[0] == plan[1];
      std::fprintf(stderr, "  %s %s seed %d done\n", c.problem.c_str(), c.planner.c_str(), s);
    }
    const double full = iters[0] / cpu[0], cert = iters[1] / cpu[1];
    std::printf("%-14s %-9s %6d %7lld %12.0f %12.0f %7.2f %7d/%-2d\n", c.problem.c_str(),
                c.planner.c_str(), seeds, c.iterations, full, cert, cert / full, same, seeds);
    std::fflush(stdout);
  }
  return 0;
}

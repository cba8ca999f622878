// Time limits that hold: every planner on every bundled problem at several limits and seeds;
// how far past its limit each run returned (wall clock around solveProblem: preprocessing such
// as CET's and CEET's wavefront, the search, ConCERRT's final verification and building the
// plan document are all inside it).
//
// Usage: bench_planning_overshoot [--limits 0.1,1,5] [--seeds 3] [--planners cerrt,cet,...]
//                                 [--problems gripper_pomdp,...]
// A run that solves early overshoots by nothing; a cell passes when every run returned within
// max(5 % of the limit, 50 ms) of it. Prints one line per run, then the overshoot distribution
// per planner and limit, and exits 1 if any cell failed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/comma_list.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace {

struct Cell {
  std::vector<double> over;  ///< seconds past the limit (0 when it returned in time)
  int solved = 0;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> planners{"cerrt", "cet", "ceet", "concerrt", "concet", "conceet"};
  std::vector<std::string> problems{"gripper_pomdp", "gripper_maze", "gripper_large_maze",
                                    "wam_wall"};
  std::vector<double> limits{0.1, 1.0, 5.0};
  int seeds = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--limits") {
      limits.clear();
      for (const auto& x : ece::bench::commaList(v)) limits.push_back(std::stod(x));
    } else if (k == "--seeds") {
      seeds = std::stoi(v);
    } else if (k == "--planners") {
      planners = ece::bench::commaList(v);
    } else if (k == "--problems") {
      problems = ece::bench::commaList(v);
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::map<std::pair<std::string, double>, Cell> cells;
  std::printf("%-10s %-20s %6s %4s %9s %9s %8s  %s\n", "planner", "problem", "limit", "seed",
              "wall_s", "over_s", "planner_s", "status / stopped by");
  for (const auto& name : problems) {
    const auto problem =
        ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
    for (const auto& planner : planners)
      for (double limit : limits)
        for (int seed = 1; seed <= seeds; ++seed) {
          ece::app::SolveOptions o;
          o.planner = planner;
          o.seed = static_cast<std::uint64_t>(seed);
          o.time_limit = limit;
          const auto t0 = std::chrono::steady_clock::now();
          const auto r = ece::app::solveProblem(problem, o);
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double over = std::max(0.0, wall - limit);
          Cell& c = cells[{planner, limit}];
          c.over.push_back(over);
          c.solved += r.status == ece::planning::PlannerStatus::EXACT_SOLUTION;
          std::printf("%-10s %-20s %6.2f %4d %9.3f %9.3f %8.3f  %s / %s\n", planner.c_str(),
                      name.c_str(), limit, seed, wall, over, r.time,
                      std::string(ece::planning::statusName(r.status)).c_str(),
                      std::string(ece::planning::stopReasonName(r.stop_reason)).c_str());
          std::fflush(stdout);
        }
  }
  std::printf(
      "\novershoot past the limit (seconds) per planner and limit, over %zu problems x %d "
      "seeds\n%-10s %6s %5s %7s %9s %9s %9s %9s  %s\n",
      problems.size(), seeds, "planner", "limit", "runs", "solved", "median", "p90", "max",
      "allowed", "verdict");
  bool all_ok = true;
  for (const auto& planner : planners)
    for (double limit : limits) {
      const Cell& c = cells[{planner, limit}];
      const double allowed = std::max(0.05 * limit, 0.05);
      const double worst = *std::max_element(c.over.begin(), c.over.end());
      const bool ok = worst <= allowed;
      all_ok = all_ok && ok;
      std::printf("%-10s %6.2f %5zu %7d %9.4f %9.4f %9.4f %9.4f  %s\n", planner.c_str(), limit,
                  c.over.size(), c.solved, quantile(c.over, 0.5), quantile(c.over, 0.9), worst,
                  allowed, ok ? "ok" : "OVER");
    }
  std::printf("\n%s\n", all_ok ? "every cell within max(5 %, 50 ms)" : "some cells overshoot");
  return all_ok ? 0 : 1;
}

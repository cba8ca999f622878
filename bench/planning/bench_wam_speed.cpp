// WAM planning speed (issue 14, "wam_wall iterations per second >= 2x"): iterations per
// CPU-second of fixed-seed, iteration-capped solves, this build against records of other builds
// (the commit 6f70af4, or this tree before a change) taken with the same seeds and caps.
//
// Usage: bench_planning_wam_speed [--seeds 5] [--rounds 1]
//          [--cases wam_wall:cerrt:4000,wam_wall:concerrt:1500,panda_peg:cerrt:4000]
//          [--record runs.txt] [--against LABEL=runs.txt]... [--certified-steps 0|1]
//          [--runs runs.txt]
// A record line is "problem planner seed iterations cpu_seconds plan_hash", one per run (the
// hash covers the plan's status, steps, policy and P(π)). Each --against file gives a column
// of its iterations per CPU-second over the same runs, the ratio of this build to it, and how
// many seeds planned the same bytes. Records of an older commit come from a driver compiled
// against that commit's headers that prints the same lines (docs/planning.md, "WAM speed").
// --runs takes this build's column from a record file instead of solving (several interleaved
// rounds of each build, appended to one file per build, then compared in one table).
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace {

struct Case {
  std::string problem, planner;
  long long iterations = 0;
};

struct Run {
  long long iterations = 0;
  double cpu = 0.0;
  std::string hash;
};

using Key = std::tuple<std::string, std::string, int>;  // problem, planner, seed
using Records = std::map<Key, Run>;                     // rounds summed

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The search's outcome only: other fields (schema, execution model) differ between commits.
std::string planHash(const nlohmann::ordered_json& plan) {
  nlohmann::ordered_json key;
  for (const char* k : {"status", "steps", "policy", "p_pi"})
    if (plan.contains(k)) key[k] = plan[k];
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(key.dump())));
  return buf;
}

void add(Records& r, const Key& k, const Run& run) {
  Run& a = r[k];
  a.iterations += run.iterations;
  a.cpu += run.cpu;
  a.hash = run.hash;
}

bool readRecords(const std::string& path, Records& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string problem, planner, hash;
  int seed = 0;
  Run run;
  while (in >> problem >> planner >> seed >> run.iterations >> run.cpu >> hash) {
    run.hash = hash;
    add(out, {problem, planner, seed}, run);
  }
  return true;
}

std::vector<Case> parseCases(const std::string& text) {
  std::vector<Case> cases;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    Case c;
    std::stringstream parts(item);
    std::string its;
    if (!std::getline(parts, c.problem, ':') || !std::getline(parts, c.planner, ':') ||
        !std::getline(parts, its) || (c.iterations = std::atoll(its.c_str())) <= 0)
      throw std::invalid_argument("--cases: expected problem:planner:iterations, got \"" + item +
                                  "\"");
    cases.push_back(c);
  }
  return cases;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5, rounds = 1;
  bool certified = true;
  std::string cases_text = "wam_wall:cerrt:4000,wam_wall:concerrt:1500,panda_peg:cerrt:4000";
  std::string record, runs;
  std::vector<std::pair<std::string, Records>> against;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--seeds") {
      seeds = std::stoi(v);
    } else if (k == "--rounds") {
      rounds = std::stoi(v);
    } else if (k == "--cases") {
      cases_text = v;
    } else if (k == "--record") {
      record = v;
    } else if (k == "--runs") {
      runs = v;
    } else if (k == "--certified-steps") {
      certified = v != "0";
    } else if (k == "--against") {
      const auto eq = v.find('=');
      Records r;
      if (eq == std::string::npos || !readRecords(v.substr(eq + 1), r)) {
        std::fprintf(stderr, "--against: expected LABEL=FILE with records, got \"%s\"\n",
                     v.c_str());
        return 2;
      }
      against.emplace_back(v.substr(0, eq), std::move(r));
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::vector<Case> cases;
  try {
    cases = parseCases(cases_text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::FILE* rec = record.empty() ? nullptr : std::fopen(record.c_str(), "w");
  if (!record.empty() && rec == nullptr) {
    std::fprintf(stderr, "--record: cannot write %s\n", record.c_str());
    return 2;
  }
  std::printf("%-12s %-9s %5s %6s %10s", "problem", "planner", "seeds", "iters", "it/s");
  for (const auto& [label, r] : against)
    std::printf(" %12s %7s %5s", (label + " it/s").c_str(), "ratio", "same");
  std::printf("\n");
  for (const Case& c : cases) {
    const auto p =
        ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + c.problem + ".json");
    Records mine;
    if (!runs.empty()) {
      Records all;
      if (!readRecords(runs, all)) {
        std::fprintf(stderr, "--runs: cannot read %s\n", runs.c_str());
        return 2;
      }
      for (int s = 1; s <= seeds; ++s)
        if (const auto it = all.find({c.problem, c.planner, s}); it != all.end())
          mine[it->first] = it->second;
    }
    for (int s = 1; runs.empty() && s <= seeds; ++s) {
      for (int round = 0; round < rounds; ++round) {
        ece::app::SolveOptions o;
        o.planner = c.planner;
        o.seed = static_cast<std::uint64_t>(s);
        o.time_limit = 1e6;
        o.max_iterations = c.iterations;
        o.certified_steps = certified;
        const double t0 = cpuSeconds();
        const auto r = ece::app::solveProblem(p, o);
        const Run run{r.iterations, cpuSeconds() - t0, planHash(r.plan)};
        add(mine, {c.problem, c.planner, s}, run);
        if (rec)
          std::fprintf(rec, "%s %s %d %lld %.6f %s\n", c.problem.c_str(), c.planner.c_str(), s,
                       run.iterations, run.cpu, run.hash.c_str());
      }
      std::fprintf(stderr, "  %s %s seed %d done\n", c.problem.c_str(), c.planner.c_str(), s);
    }
    double it = 0.0, cpu = 0.0;
    for (const auto& [k, run] : mine) it += static_cast<double>(run.iterations), cpu += run.cpu;
    std::printf("%-12s %-9s %5d %6lld %10.0f", c.problem.c_str(), c.planner.c_str(), seeds,
                c.iterations, it / cpu);
    for (const auto& [label, theirs] : against) {
      double oit = 0.0, ocpu = 0.0, mit = 0.0, mcpu = 0.0;  // over the runs both have
      int same = 0, found = 0;
      for (const auto& [k, run] : mine) {
        const auto o = theirs.find(k);
        if (o == theirs.end()) continue;
        ++found;
        mit += static_cast<double>(run.iterations);
        mcpu += run.cpu;
        oit += static_cast<double>(o->second.iterations);
        ocpu += o->second.cpu;
        same += o->second.hash == run.hash;
      }
      if (found == 0) {
        std::printf(" %12s %7s %5s", "-", "-", "-");
        continue;
      }
      std::printf(" %12.0f %7.2f %2d/%-2d", oit / ocpu, (mit / mcpu) / (oit / ocpu), same, found);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  if (rec) std::fclose(rec);
  return 0;
}

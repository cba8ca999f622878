// Tactile box localisation (the paper's real-robot ConCERRT experiment, after Koval et al.):
// plan data/problems/wam_box_localisation.json with each planner over seeds, then execute every
// policy (or plan) M times per box shift with the robot's start exact, under the problem's motion
// noise, in two models of the shift:
//   box: the box truly moved by d along y in the scene, the goal moved with it;
//   yaw: the box nominal and the start's J1 off by −d/r (the uncertainty model the planners use:
//        an uncertain rotation of the world about the base axis, r the box face's distance).
//
// Usage: bench_planning_box_localisation [--seeds 20] [--first-seed 1] [--time-limit 60]
//          [--planners concerrt,concet,conceet,cerrt] [--trials 200] [--radius 0.80]
//          [--shifts -0.06,-0.04,-0.02,0,0.02,0.04,0.06] [--problem PATH]
// Prints the command, then one line per run (status, seconds, P(π)) and, for every run that
// returned a policy (EXACT, or APPROXIMATE with P(π) > 0: what a robot would be given when the
// time is up), one line per shift; then per planner: solved (EXACT) within the limit, median
// seconds, and the executed success per shift in both models with Wilson 95 % intervals, pooled
// over the EXACT policies and over all policies. Trials of plan seed s use execution seed 1000 + s
// (the same trial streams at every shift and in both models: common random numbers).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "common/comma_list.hpp"
#include "ece/app/execute_problem.hpp"
#include "ece/app/shifted_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/stats/wilson.hpp"

namespace {

struct Options {
  int seeds = 20;
  int first_seed = 1;
  double time_limit = 60.0;
  int trials = 200;
  double radius = 0.80;
  std::vector<std::string> planners{"concerrt", "concet", "conceet", "cerrt"};
  std::vector<double> shifts{-0.06, -0.04, -0.02, 0.0, 0.02, 0.04, 0.06};
  std::string problem = std::string(ECE_DATA_DIR) + "/problems/wam_box_localisation.json";
};

/// Reads "--key value" pairs; a missing or malformed value, an unknown key: a message, false.
bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "option %s needs a value\n", k.c_str());
      return false;
    }
    const std::string v = argv[i + 1];
    try {
      if (k == "--seeds") {
        o.seeds = std::stoi(v);
      } else if (k == "--first-seed") {
        o.first_seed = std::stoi(v);
      } else if (k == "--time-limit") {
        o.time_limit = std::stod(v);
      } else if (k == "--trials") {
        o.trials = std::stoi(v);
      } else if (k == "--radius") {
        o.radius = std::stod(v);
      } else if (k == "--planners") {
        o.planners = ece::bench::commaList(v);
      } else if (k == "--shifts") {
        o.shifts.clear();
        for (const auto& x : ece::bench::commaList(v)) o.shifts.push_back(std::stod(x));
      } else if (k == "--problem") {
        o.problem = v;
      } else {
        std::fprintf(stderr, "unknown option %s\n", k.c_str());
        return false;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "option %s: bad value \"%s\"\n", k.c_str(), v.c_str());
      return false;
    }
  }
  if (o.seeds < 1 || o.trials < 1 || !(o.time_limit > 0.0) || !(o.radius > 0.0) ||
      o.planners.empty() || o.shifts.empty()) {
    std::fprintf(stderr,
                 "need --seeds >= 1, --trials >= 1, --time-limit > 0, --radius > 0, a planner "
                 "and a shift\n");
    return false;
  }
  return true;
}

/// Successes and trials pooled over policies, per (shift, model (0 box, 1 yaw), class (0 EXACT
/// policies, 1 all policies)).
struct Tally {
  int runs = 0, solved = 0, policies = 0;
  std::vector<double> seconds;
  std::map<std::tuple<int, int, int>, std::pair<int, int>> by_shift;
};

ece::app::ExecutionReport execute(const ece::scene::Problem& p, const ece::app::Json& plan,
                                  int trials, std::uint64_t seed) {
  ece::app::ExecuteOptions eo;
  eo.trials = trials;
  eo.seed = seed;
  if (ece::app::isPolicyPlan(plan)) return ece::app::executePolicyJson(p, plan, eo);
  // A conformant plan names its goal, which the moved box has moved (the same goal relative to
  // the box): executePlan checks the plan's goal against the problem's.
  ece::app::Json moved = plan;
  moved["goal"]["configuration"] = std::vector<double>(
      p.goal.configuration.data(), p.goal.configuration.data() + p.goal.configuration.size());
  return ece::app::executePlan(p, moved, eo);
}

/// Executes one solved plan at every shift in both models; prints a line per shift.
void evaluate(const Options& o, const ece::scene::Problem& problem, const ece::app::Json& plan,
              const std::string& planner, int seed, bool exact, Tally& t) {
  for (std::size_t s = 0; s < o.shifts.size(); ++s) {
    const double d = o.shifts[s];
    const auto boxed = ece::app::withObstacleMoved(problem, "box", {0.0, d, 0.0});
    const auto yawed = ece::app::withStartOffset(problem, 0, -d / o.radius);
    const auto exec_seed = static_cast<std::uint64_t>(1000 + seed);
    const auto rb = execute(boxed, plan, o.trials, exec_seed);
    const auto ry = execute(yawed, plan, o.trials, exec_seed);
    for (int m = 0; m < 2; ++m) {
      const auto& r = m == 0 ? rb : ry;
      for (int c = exact ? 0 : 1; c < 2; ++c) {
        auto& cell = t.by_shift[{static_cast<int>(s), m, c}];
        cell.first += r.successes;
        cell.second += r.trials;
      }
    }
    std::printf("  %-9s seed %3d shift %+5.1f cm: box %6.3f  yaw %6.3f%s\n", planner.c_str(), seed,
                100.0 * d, rb.rate(), ry.rate(), exact ? "" : "  (approximate)");
  }
  std::fflush(stdout);
}

/// One pooled line per shift: box moved and J1 offset, for policies of class `c`.
void printPooled(const Options& o, const Tally& t, int c) {
  for (std::size_t s = 0; s < o.shifts.size(); ++s) {
    std::printf("    shift %+5.1f cm", 100.0 * o.shifts[s]);
    for (int m = 0; m < 2; ++m) {
      const auto it = t.by_shift.find({static_cast<int>(s), m, c});
      if (it == t.by_shift.end() || it->second.second == 0) {
        std::printf("   %s –", m == 0 ? "box" : "yaw");
        continue;
      }
      const auto [k, n] = it->second;
      const auto w = ece::stats::wilsonInterval(k, n);
      std::printf("   %s %5.3f [%5.3f, %5.3f] (%d)", m == 0 ? "box" : "yaw",
                  static_cast<double>(k) / n, w.low, w.high, n);
    }
    std::printf("\n");
  }
}

void summary(const Options& o, const std::map<std::string, Tally>& tallies) {
  std::printf("\n%-9s %9s %9s   executed success per shift, pooled (box moved | J1 offset)\n",
              "planner", "solved", "median_s");
  for (const auto& name : o.planners) {
    const Tally& t = tallies.at(name);
    std::vector<double> sec = t.seconds;
    std::sort(sec.begin(), sec.end());
    const double median = sec.empty() ? 0.0 : sec[sec.size() / 2];
    std::printf("%-9s %4d/%-4d %9.2f\n", name.c_str(), t.solved, t.runs, median);
    std::printf("  EXACT policies (%d):\n", t.solved);
    printPooled(o, t, 0);
    std::printf("  all policies, EXACT and APPROXIMATE (%d):\n", t.policies);
    printPooled(o, t, 1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return 2;
  std::printf("command:");
  for (int i = 0; i < argc; ++i) std::printf(" %s", argv[i]);
  std::printf(
      "\nproblem %s; M = %d per shift and model, execution seed 1000 + plan seed; r %.3f\n\n",
      o.problem.c_str(), o.trials, o.radius);
  try {
    const auto problem = ece::io::loadProblem(o.problem);
    std::map<std::string, Tally> tallies;
    std::printf("%-9s %4s %-22s %8s %7s\n", "planner", "seed", "status", "seconds", "P(pi)");
    for (const auto& name : o.planners) {
      Tally& t = tallies[name];
      for (int seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) {
        ece::app::SolveOptions so;
        so.planner = name;
        so.seed = static_cast<std::uint64_t>(seed);
        so.time_limit = o.time_limit;
        const auto r = ece::app::solveProblem(problem, so);
        const bool solved = r.status == ece::planning::PlannerStatus::EXACT_SOLUTION;
        const bool policy =
            solved || (r.status == ece::planning::PlannerStatus::APPROXIMATE_SOLUTION &&
                       r.p_pi > 0.0 && ece::app::isPolicyPlan(r.plan));
        ++t.runs;
        t.solved += solved;
        t.policies += policy;
        t.seconds.push_back(r.time);
        std::printf("%-9s %4d %-22s %8.2f %7.3f\n", name.c_str(), seed,
                    std::string(ece::planning::statusName(r.status)).c_str(), r.time, r.p_pi);
        std::fflush(stdout);
        if (policy) evaluate(o, problem, r.plan, name, seed, solved, t);
      }
    }
    summary(o, tallies);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}

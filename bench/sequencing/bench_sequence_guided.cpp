// CET vs CEET vs the Π-guided CESRT, and their contingent forms ConCET, ConCEET, ConCESRT (issue
// 16, docs/guided.md): solved counts, median planning times and iterations over seeds 1..N, each
// planner's median against its kind's CEET and CET, and, with trials > 0, P(π) and the executed
// success of every seed's plan or policy (M executions, as `ece execute`).
//
// Usage: bench_sequence_guided [seeds=20] [time_limit=30] [problems=gripper_large_maze,wam_wall]
//                              [planners=cet,ceet,cesrt] [trials=0]
//   problems: names of data/problems/*.json, each optionally NAME@SIGMA: σ_motion = SIGMA on the
//   joints the file gives a σ > 0 (wam_wall: J1–J6, J7 stays 0), e.g. wam_wall@0.05.
// Seeds are interleaved (seed s runs every planner before seed s+1), so load drift on a shared
// machine hits the planners alike. The gripper problems run under the original's gain-error
// noise (σ = 0.1 unless @SIGMA) as bench_planning_guided does (the bundled paper noise has no
// conformant solution, docs/planning.md); the WAM keeps its file's noise model. An unsolved run
// (not EXACT_SOLUTION) counts at the time limit. Contingent planners run to coverage 1 or the
// limit; their `policy` count is the runs with P(π) > 0. `exec` is the mean executed success over
// all seeds (a run without a plan or policy counts 0), each run executed with its own seed.
// "guidance": what the plan JSON says guided the solve ("sequence": Π; "workspace_fallback": no Π
// reaches the goal, CEET's spheres did); "repaired": runs whose Π was repaired in the planner.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ece/app/execute_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

struct Runs {
  int solved = 0, with_plan = 0, repaired = 0;
  std::vector<double> times, iterations, p_pi, exec;
  std::map<std::string, int> guidance;
};

std::string guidanceOf(const ece::app::SolveResult& r) {
  if (!r.plan.contains("guidance")) return "-";
  return r.plan["guidance"].value("kind", "-");
}

int repairsOf(const ece::app::SolveResult& r) {
  if (!r.plan.contains("guidance") || !r.plan["guidance"].contains("repairs")) return 0;
  return static_cast<int>(r.plan["guidance"]["repairs"].size());
}

bool contingent(const std::string& planner) {
  return planner.rfind("con", 0) == 0;
}

/// The problem NAME or NAME@SIGMA, with the bench's noise (header comment).
ece::scene::Problem loadSpec(const std::string& spec) {
  const auto at = spec.find('@');
  const std::string name = spec.substr(0, at);
  double sigma = -1.0;
  if (at != std::string::npos) {
    char* end = nullptr;
    sigma = std::strtod(spec.c_str() + at + 1, &end);
    if (end == spec.c_str() + at + 1 || *end != '\0' || sigma < 0.0) {
      std::fprintf(stderr, "problems: \"%s\": expected NAME or NAME@SIGMA with SIGMA >= 0\n",
                   spec.c_str());
      std::exit(2);
    }
  }
  auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
  if (p.robot.type == "planar_gripper") {
    p.noise = ece::scene::NoiseKind::GainError;
    if (sigma < 0.0) sigma = 0.1;
  }
  if (sigma >= 0.0)
    for (int i = 0; i < p.sigma_motion.size(); ++i)
      if (p.sigma_motion[i] > 0) p.sigma_motion[i] = sigma;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const double limit = argc > 2 ? std::atof(argv[2]) : 30.0;
  const auto problems = split(argc > 3 ? argv[3] : "gripper_large_maze,wam_wall");
  const auto planners = split(argc > 4 ? argv[4] : "cet,ceet,cesrt");
  const int trials = argc > 5 ? std::atoi(argv[5]) : 0;
  std::printf("%-20s %-9s %7s %7s %9s %9s %9s %8s %7s %7s %7s  %s\n", "problem", "planner",
              "solved", "policy", "median_s", "mean_s", "iter_med", "p_pi_med", "exec", "x_ceet",
              "x_cet", "guidance");
  for (const auto& spec : problems) {
    const auto p = loadSpec(spec);
    std::map<std::string, Runs> runs;
    for (int s = 1; s <= seeds; ++s)
      for (const auto& planner : planners) {
        ece::app::SolveOptions o;
        o.planner = planner;
        o.seed = static_cast<std::uint64_t>(s);
        o.time_limit = limit;
        const auto r = ece::app::solveProblem(p, o);
        const bool ok = r.status == ece::planning::PlannerStatus::EXACT_SOLUTION;
        const bool plan =
            ok || (contingent(planner) &&
                   r.status == ece::planning::PlannerStatus::APPROXIMATE_SOLUTION && r.p_pi > 0);
        Runs& x = runs[planner];
        x.solved += ok;
        x.with_plan += plan;
        x.times.push_back(ok ? r.time : limit);
        x.iterations.push_back(static_cast<double>(r.iterations));
        x.p_pi.push_back(plan ? r.p_pi : 0.0);
        x.repaired += repairsOf(r) > 0;
        ++x.guidance[guidanceOf(r)];
        double rate = -1.0;
        if (trials > 0) {
          rate = 0.0;
          if (plan) {
            ece::app::ExecuteOptions eo;
            eo.trials = trials;
            eo.seed = static_cast<std::uint64_t>(s);
            rate = ece::app::executePlanOrPolicy(p, r.plan, eo).rate();
          }
          x.exec.push_back(rate);
        }
        std::fprintf(stderr,
                     "%s %s seed %d: %s %.3f s, %lld it, P(pi) %.3f, exec %.3f, guidance %s, "
                     "repairs %d\n",
                     spec.c_str(), planner.c_str(), s,
                     ok     ? "solved"
                     : plan ? "policy"
                            : "unsolved",
                     r.time, static_cast<long long>(r.iterations), r.p_pi, rate,
                     guidanceOf(r).c_str(), repairsOf(r));
      }
    for (const auto& planner : planners) {
      const std::string kind = contingent(planner) ? "con" : "";
      const double m_ceet = runs.count(kind + "ceet") ? median(runs[kind + "ceet"].times) : 0.0;
      const double m_cet = runs.count(kind + "cet") ? median(runs[kind + "cet"].times) : 0.0;
      const Runs& x = runs[planner];
      const double m = median(x.times);
      std::string g;
      for (const auto& [k, n] : x.guidance)
        g += (g.empty() ? "" : ",") + k + ":" + std::to_string(n);
      if (x.repaired > 0) g += " repaired:" + std::to_string(x.repaired);
      char exec[16] = "-";
      if (trials > 0) std::snprintf(exec, sizeof exec, "%.3f", mean(x.exec));
      std::printf("%-20s %-9s %4d/%-2d %4d/%-2d %9.3f %9.3f %9.0f %8.3f %7s %7.2f %7.2f  %s\n",
                  spec.c_str(), planner.c_str(), x.solved, seeds, x.with_plan, seeds, m,
                  mean(x.times), median(x.iterations), median(x.p_pi), exec,
                  m_ceet > 0 ? m / m_ceet : 0.0, m_cet > 0 ? m / m_cet : 0.0, g.c_str());
    }
    std::fflush(stdout);
  }
  return 0;
}

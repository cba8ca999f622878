// CET vs CEET vs the Π-guided CESRT (issue 16, docs/guided.md): solved counts, median planning
// times and iterations over seeds 1..N, and each planner's median against CEET's and CET's.
//
// Usage: bench_sequence_guided [seeds=20] [time_limit=30] [problems=gripper_large_maze,wam_wall]
//                              [planners=cet,ceet,cesrt]
// Seeds are interleaved (seed s runs every planner before seed s+1), so load drift on a shared
// machine hits the planners alike. The gripper problems run under the original's gain-error
// noise σ = 0.1 as bench_planning_guided does (the bundled paper noise has no conformant
// solution, docs/planning.md); the WAM keeps its file's noise (gain error 0.02). An unsolved run
// counts at the time limit. The "guidance" column is what the plan JSON says guided the solve
// ("sequence": Π; "workspace_fallback": no Π reaches the goal, CEET's spheres did).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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

struct Runs {
  int solved = 0;
  std::vector<double> times, iterations;
  std::map<std::string, int> guidance;
};

std::string guidanceOf(const ece::app::SolveResult& r) {
  if (!r.plan.contains("guidance")) return "-";
  return r.plan["guidance"].value("kind", "-");
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const double limit = argc > 2 ? std::atof(argv[2]) : 30.0;
  const auto problems = split(argc > 3 ? argv[3] : "gripper_large_maze,wam_wall");
  const auto planners = split(argc > 4 ? argv[4] : "cet,ceet,cesrt");
  std::printf("%-20s %-8s %7s %9s %9s %10s %9s %9s  %s\n", "problem", "planner", "solved",
              "median_s", "mean_s", "iter_med", "x_ceet", "x_cet", "guidance");
  for (const auto& name : problems) {
    auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
    if (p.robot.type == "planar_gripper") {
      p.noise = ece::scene::NoiseKind::GainError;
      for (int i = 0; i < p.sigma_motion.size(); ++i)
        if (p.sigma_motion[i] > 0) p.sigma_motion[i] = 0.1;
    }
    std::map<std::string, Runs> runs;
    for (int s = 1; s <= seeds; ++s)
      for (const auto& planner : planners) {
        ece::app::SolveOptions o;
        o.planner = planner;
        o.seed = static_cast<std::uint64_t>(s);
        o.time_limit = limit;
        const auto r = ece::app::solveProblem(p, o);
        const bool ok = r.status == ece::planning::PlannerStatus::EXACT_SOLUTION;
        Runs& x = runs[planner];
        x.solved += ok;
        x.times.push_back(ok ? r.time : limit);
        x.iterations.push_back(static_cast<double>(r.iterations));
        ++x.guidance[guidanceOf(r)];
        std::fprintf(stderr, "%s %s seed %d: %s %.3f s, %lld it, guidance %s\n", name.c_str(),
                     planner.c_str(), s, ok ? "solved" : "unsolved", r.time,
                     static_cast<long long>(r.iterations), guidanceOf(r).c_str());
      }
    const double m_ceet = runs.count("ceet") ? median(runs["ceet"].times) : 0.0;
    const double m_cet = runs.count("cet") ? median(runs["cet"].times) : 0.0;
    for (const auto& planner : planners) {
      const Runs& x = runs[planner];
      double sum = 0.0;
      for (double t : x.times) sum += t;
      const double m = median(x.times);
      std::string g;
      for (const auto& [k, n] : x.guidance)
        g += (g.empty() ? "" : ",") + k + ":" + std::to_string(n);
      std::printf("%-20s %-8s %4d/%-2d %9.3f %9.3f %10.0f %9.2f %9.2f  %s\n", name.c_str(),
                  planner.c_str(), x.solved, seeds, m, sum / seeds, median(x.iterations),
                  m_ceet > 0 ? m / m_ceet : 0.0, m_cet > 0 ? m / m_cet : 0.0, g.c_str());
    }
    std::fflush(stdout);
  }
  return 0;
}

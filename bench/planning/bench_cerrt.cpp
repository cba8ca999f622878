// CERRT over N seeds per problem (the targets): success count, median/max planning time,
// iterations/s, median tree size; for wam_wall also how many solutions end with every particle
// in contact inside the recess ("deepening").
//
// Usage: bench_planning_cerrt [--seeds 20] [--problems gripper_pomdp,gripper_maze,wam_wall]
//          [--planner cerrt|rrt] [--noise file|paper|gain_error] [--sigma-motion S]
//          [--sigma-init S] [--gamma G] [--time-limit T] [--max-iterations M] [--per-seed]
// Overrides apply to every listed problem; σ overrides replace the non-zero entries only.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace {

struct Args {
  int seeds = 20;
  std::vector<std::string> problems{"gripper_pomdp", "gripper_maze", "wam_wall"};
  std::string planner = "cerrt", noise = "file";
  double sigma_motion = -1, sigma_init = -1, gamma = -1, time_limit = -1;
  long long max_iterations = -1;
  bool per_seed = false;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: missing value\n", k.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (k == "--seeds") {
      a.seeds = std::stoi(val());
    } else if (k == "--problems") {
      a.problems.clear();
      std::stringstream ss(val());
      for (std::string s; std::getline(ss, s, ',');) a.problems.push_back(s);
    } else if (k == "--planner") {
      a.planner = val();
    } else if (k == "--noise") {
      a.noise = val();
    } else if (k == "--sigma-motion") {
      a.sigma_motion = std::stod(val());
    } else if (k == "--sigma-init") {
      a.sigma_init = std::stod(val());
    } else if (k == "--gamma") {
      a.gamma = std::stod(val());
    } else if (k == "--time-limit") {
      a.time_limit = std::stod(val());
    } else if (k == "--max-iterations") {
      a.max_iterations = std::stoll(val());
    } else if (k == "--per-seed") {
      a.per_seed = true;
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return a;
}

void replaceNonZero(Eigen::VectorXd& v, double s) {
  for (int i = 0; i < v.size(); ++i)
    if (v[i] > 0) v[i] = s;
}

// The simulated wall's recess (data/scenes/wam_wall.json): window y ±0.1, z 0.3–0.5, front
// face x 0.825, floor x 0.875. A tool centre past the front face and inside the window is in it.
bool inRecess(const ece::geometry::Vec3& t) {
  return t.x() > 0.825 && std::abs(t.y()) < 0.1 && t.z() > 0.3 && t.z() < 0.5;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  std::printf("%-14s %-6s %-10s %6s %6s %5s %8s %8s %8s %10s %8s %8s\n", "problem", "plan", "noise",
              "sig_m", "sig_i", "gamma", "solved", "med_s", "max_s", "iter/s", "tree_med",
              "recess");
  for (const auto& name : a.problems) {
    auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
    if (a.noise == "paper") p.noise = ece::scene::NoiseKind::Paper;
    if (a.noise == "gain_error") p.noise = ece::scene::NoiseKind::GainError;
    if (a.sigma_motion >= 0) replaceNonZero(p.sigma_motion, a.sigma_motion);
    if (a.sigma_init >= 0) replaceNonZero(p.start.sigma_init, a.sigma_init);
    if (a.gamma >= 0) p.params.gamma = a.gamma;
    std::vector<double> times, trees;
    double iters = 0, total = 0;
    int solved = 0, recess = 0;
    for (int s = 1; s <= a.seeds; ++s) {
      ece::app::SolveOptions o;
      o.planner = a.planner;
      o.seed = static_cast<std::uint64_t>(s);
      if (a.time_limit >= 0) o.time_limit = a.time_limit;
      if (a.max_iterations > 0) o.max_iterations = a.max_iterations;
      const auto r = ece::app::solveProblem(p, o);
      const bool ok = r.status == ece::planning::PlannerStatus::EXACT_SOLUTION;
      bool all_in = ok && !r.final_tools.empty() && r.final_in_contact;
      for (const auto& t : r.final_tools) all_in = all_in && inRecess(t);
      solved += ok;
      recess += all_in;
      times.push_back(r.time);
      trees.push_back(static_cast<double>(r.tree_size));
      iters += static_cast<double>(r.iterations);
      total += r.time;
      if (a.per_seed)
        std::printf(
            "  %s seed %2d %-14s %8.3f s %8lld it %6zu tree err %.4f contact %d recess %d\n",
            name.c_str(), s, ece::planning::statusName(r.status).data(), r.time,
            static_cast<long long>(r.iterations), r.tree_size, r.final_max_tool_error,
            r.final_in_contact ? 1 : 0, all_in ? 1 : 0);
    }
    std::sort(times.begin(), times.end());
    std::sort(trees.begin(), trees.end());
    const double sm = p.sigma_motion.size() ? p.sigma_motion.maxCoeff() : 0.0;
    const double si = p.start.sigma_init.size() ? p.start.sigma_init.maxCoeff() : 0.0;
    std::printf("%-14s %-6s %-10s %6.3f %6.3f %5.2f %5d/%-2d %8.3f %8.3f %10.0f %8.0f %5d/%-2d\n",
                name.c_str(), a.planner.c_str(),
                p.noise == ece::scene::NoiseKind::Paper ? "paper" : "gain_error", sm, si,
                p.params.gamma, solved, a.seeds, times[times.size() / 2], times.back(),
                iters / std::max(total, 1e-9), trees[trees.size() / 2], recess, a.seeds);
    std::fflush(stdout);
  }
  return 0;
}

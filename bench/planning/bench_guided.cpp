// CERRT vs CET vs CEET (paper §8, Figure bottom row): planning time over seeds per problem,
// mean with a 95 % t interval, median, solved count; writes an SVG with one panel per problem.
//
// Usage: bench_planning_guided [seeds=20] [time_limit=problem's]
// [svg=docs/guided_planning_times.svg]
//                              [problems=gripper_pomdp,gripper_maze,gripper_large_maze]
//                              [planners=cerrt,cet,ceet] [noise=gain_error|file] [sigma=0.1]
// An unsolved run counts at the time limit (the mean is then a lower bound). The gripper
// problems default to the original's gain-error noise σ = 0.1: the bundled paper noise σ = 0.2
// has no conformant solution (docs/planning.md). "file" keeps the problem file's noise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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

/// Two-sided 97.5 % Student t quantile for df degrees of freedom.
double tQuantile(int df) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return 0.0;
  return df <= 30 ? t[df - 1] : 1.96;
}

struct Row {
  std::string problem, planner;
  int solved = 0, runs = 0;
  double mean = 0, half = 0, median = 0, limit = 0, iters_median = 0;
};

/// One panel per problem: a point per planner at the mean with the 95 % whiskers, log time axis.
void writeSvg(const std::string& path, const std::vector<Row>& rows,
              const std::vector<std::string>& problems, const std::vector<std::string>& planners) {
  const double W = 260, H = 260, left = 55, top = 30, pw = 180, ph = 180;
  const char* colors[] = {"#4a90d9", "#f5a623", "#d0021b", "#7ed321", "#9013fe", "#50e3c2"};
  double lo = 1e9, hi = 0;
  for (const auto& r : rows) {
    lo = std::min(lo, std::max(1e-3, std::min(r.mean - r.half, r.median)));
    hi = std::max(hi, std::max(r.mean + r.half, r.limit));
  }
  lo = std::pow(10.0, std::floor(std::log10(lo)));
  hi = std::pow(10.0, std::ceil(std::log10(hi)));
  auto y = [&](double t) {
    t = std::clamp(t, lo, hi);
    return top + ph * (1.0 - (std::log10(t) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)));
  };
  std::ofstream o(path);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W * problems.size() << "\" height=\""
    << H + 20 << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const double x0 = W * k + left;
    o << "<text x=\"" << x0 + pw / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">"
      << problems[k] << "</text>\n";
    o << "<rect x=\"" << x0 << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
    for (double d = lo; d <= hi * 1.0001; d *= 10) {
      o << "<line x1=\"" << x0 << "\" x2=\"" << x0 + pw << "\" y1=\"" << y(d) << "\" y2=\"" << y(d)
        << "\" stroke=\"#ddd\"/>\n";
      o << "<text x=\"" << x0 - 4 << "\" y=\"" << y(d) + 4 << "\" text-anchor=\"end\">" << d
        << "</text>\n";
    }
    if (k == 0)
      o << "<text transform=\"translate(14," << top + ph / 2
        << ") rotate(-90)\" text-anchor=\"middle\">planning time [s], mean ± 95 % CI</text>\n";
    for (std::size_t j = 0; j < planners.size(); ++j) {
      const double x = x0 + pw * (j + 0.5) / planners.size();
      o << "<text x=\"" << x << "\" y=\"" << top + ph + 14 << "\" text-anchor=\"middle\">"
        << planners[j] << "</text>\n";
      for (const auto& r : rows) {
        if (r.problem != problems[k] || r.planner != planners[j]) continue;
        const char* c = colors[j % 6];
        o << "<line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << y(r.mean - r.half) << "\" y2=\""
          << y(r.mean + r.half) << "\" stroke=\"" << c << "\" stroke-width=\"2\"/>\n";
        for (double t : {r.mean - r.half, r.mean + r.half})
          o << "<line x1=\"" << x - 6 << "\" x2=\"" << x + 6 << "\" y1=\"" << y(t) << "\" y2=\""
            << y(t) << "\" stroke=\"" << c << "\" stroke-width=\"2\"/>\n";
        o << "<circle cx=\"" << x << "\" cy=\"" << y(r.mean) << "\" r=\"4\" fill=\"" << c
          << "\"/>\n";
        o << "<text x=\"" << x << "\" y=\"" << top + ph + 27 << "\" text-anchor=\"middle\" "
          << "font-size=\"9\">" << r.solved << "/" << r.runs << "</text>\n";
      }
    }
  }
  o << "</svg>\n";
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const double limit_arg = argc > 2 ? std::atof(argv[2]) : 0.0;
  const std::string svg =
      argc > 3 ? argv[3] : std::string(ECE_DATA_DIR) + "/../docs/guided_planning_times.svg";
  const auto problems = split(argc > 4 ? argv[4] : "gripper_pomdp,gripper_maze,gripper_large_maze");
  const auto planners = split(argc > 5 ? argv[5] : "cerrt,cet,ceet");
  const std::string noise = argc > 6 ? argv[6] : "gain_error";
  const double sigma = argc > 7 ? std::atof(argv[7]) : 0.1;
  std::vector<Row> rows;
  std::printf("%-20s %-8s %7s %9s %9s %9s %9s %10s\n", "problem", "planner", "solved", "mean_s",
              "ci95_s", "median_s", "limit_s", "iter_med");
  for (const auto& name : problems) {
    auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
    if (noise == "gain_error" && p.robot.type == "planar_gripper") {
      p.noise = ece::scene::NoiseKind::GainError;
      for (int i = 0; i < p.sigma_motion.size(); ++i)
        if (p.sigma_motion[i] > 0) p.sigma_motion[i] = sigma;
    }
    for (const auto& planner : planners) {
      Row row{name, planner};
      row.limit = limit_arg > 0 ? limit_arg : p.params.time_limit;
      std::vector<double> times, iters;
      for (int s = 1; s <= seeds; ++s) {
        ece::app::SolveOptions o;
        o.planner = planner;
        o.seed = static_cast<std::uint64_t>(s);
        o.time_limit = row.limit;
        const auto r = ece::app::solveProblem(p, o);
        const bool ok = r.status == ece::planning::PlannerStatus::EXACT_SOLUTION;
        row.solved += ok;
        times.push_back(ok ? r.time : row.limit);
        iters.push_back(static_cast<double>(r.iterations));
        std::fprintf(stderr, "%s %s seed %d: %s %.3f s, %lld it\n", name.c_str(), planner.c_str(),
                     s, ok ? "solved" : "unsolved", r.time, static_cast<long long>(r.iterations));
      }
      row.runs = seeds;
      double sum = 0, sq = 0;
      for (double t : times) sum += t;
      row.mean = sum / seeds;
      for (double t : times) sq += (t - row.mean) * (t - row.mean);
      const double sd = seeds > 1 ? std::sqrt(sq / (seeds - 1)) : 0.0;
      row.half = tQuantile(seeds - 1) * sd / std::sqrt(static_cast<double>(seeds));
      std::sort(times.begin(), times.end());
      std::sort(iters.begin(), iters.end());
      row.median = seeds % 2 ? times[seeds / 2] : 0.5 * (times[seeds / 2 - 1] + times[seeds / 2]);
      row.iters_median = iters[seeds / 2];
      std::printf("%-20s %-8s %4d/%-2d %9.3f %9.3f %9.3f %9.1f %10.0f\n", name.c_str(),
                  planner.c_str(), row.solved, seeds, row.mean, row.half, row.median, row.limit,
                  row.iters_median);
      std::fflush(stdout);
      rows.push_back(row);
    }
  }
  if (svg != "-") {
    writeSvg(svg, rows, problems, planners);
    std::printf("wrote %s\n", svg.c_str());
  }
  return 0;
}

// bench_scene_load [--sizes 100,1000,10000,100000] [--checks 10000] [--iterations 3000]
//                  [--skip-plan]
// How loading and checking a scene scales with its number of obstacles, and what a large scene
// costs a planner (issue 13: 10⁴ boxes load and check in <= 1 s, 10⁵ in <= 10 s).
//
// Per size N: writes a planar scene of N boxes 0.1 x 0.1 x 1 m (seeded, constant density of
// about 4 per m²: the floor grows with N, as shelves or a perception pipeline's clutter would)
// and times, best of a few runs,
//   load      ece::io::loadScene, all of it (what a user waits for), and its CPU time (on a
//             shared machine the wall time also counts the other processes);
//   surfaces  scene::autoSurfaces on the built scene (exposure samples and rays);
//   bvh       the Scene constructor on the parsed obstacles (broad phase);
//   parse     load - surfaces - bvh (reading, JSON, obstacles);
//   check     --checks collision checks of the 2-DOF gripper at seeded random positions.
// Then the growth exponent between successive sizes and the least-squares fit over all sizes
// (1 is linear, 2 quadratic). Last, CERRT on gripper_pomdp for --iterations iterations (no time
// limit), once in its bundled scene and once with 10⁴ such boxes around the maze (none inside
// it, so start and goal stay free and the problem is the same).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/scene_io.hpp"
#include "ece/robot/planar_gripper.hpp"
#include "ece/scene/scene.hpp"
#include "ece/scene/surfaces.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Args {
  std::vector<int> sizes{100, 1000, 10000, 100000};
  int checks = 10000;
  long long iterations = 3000;
  bool plan = true;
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
    if (k == "--sizes") {
      a.sizes.clear();
      std::stringstream ss(val());
      for (std::string s; std::getline(ss, s, ',');) a.sizes.push_back(std::stoi(s));
    } else if (k == "--checks") {
      a.checks = std::stoi(val());
    } else if (k == "--iterations") {
      a.iterations = std::stoll(val());
    } else if (k == "--skip-plan") {
      a.plan = false;
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return a;
}

/// Seconds of the fastest of `runs` calls of f.
double best(int runs, const std::function<void()>& f) {
  double t = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    f();
    t = std::min(t, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return t;
}

/// N box centres, uniform over a square of side sqrt(N)/2 m, skipping the rectangle `keep_out`
/// (x0, y0, x1, y1) when it is non-empty.
std::vector<std::pair<double, double>> clutter(int n, std::uint64_t seed, double side, double x0,
                                               double y0, const double keep_out[4]) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x0 + side), uy(y0, y0 + side);
  std::vector<std::pair<double, double>> c;
  while (static_cast<int>(c.size()) < n) {
    const double x = ux(rng), y = uy(rng);
    if (x > keep_out[0] && x < keep_out[2] && y > keep_out[1] && y < keep_out[3]) continue;
    c.emplace_back(x, y);
  }
  return c;
}

std::string sceneText(const std::vector<std::pair<double, double>>& centres) {
  std::string s = R"({"name": "clutter", "planar": true, "surfaces": "auto", "obstacles": [)";
  for (std::size_t i = 0; i < centres.size(); ++i) {
    char box[160];
    std::snprintf(
        box, sizeof box,
        R"(%s{"name": "b%zu", "type": "box", "center": [%.4f, %.4f, 0.5], "size": [0.1, 0.1, 1]})",
        i ? ", " : "", i, centres[i].first, centres[i].second);
    s += box;
  }
  return s + "]}";
}

struct Row {
  int n = 0;
  std::size_t surfaces = 0;
  double load = 0, load_cpu = 0, parse = 0, surf = 0, bvh = 0, check = 0;
};

/// Collision checks of the gripper at seeded positions over the scene's floor.
int checkScene(const ece::scene::Scene& scene, double side, int count) {
  const ece::robot::PlanarGripper g;
  std::vector<ece::geometry::Pose> X(g.bodies().size());
  std::vector<ece::scene::BodyContact> contacts;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, side);
  int hits = 0;
  for (int k = 0; k < count; ++k) {
    g.bodyPoses(ece::robot::PlanarGripper::Configuration(u(rng), u(rng)), X);
    contacts.clear();
    hits += ece::scene::collideBodies(scene, g.bodies(), X, {false, 0.0, true}, contacts);
  }
  return hits;
}

Row measure(int n, int checks, const std::filesystem::path& path) {
  const double side = std::sqrt(static_cast<double>(n)) * 0.5;
  const double none[4] = {0, 0, 0, 0};
  std::ofstream(path) << sceneText(clutter(n, 1, side, 0.0, 0.0, none));
  const int runs = n <= 10000 ? 3 : 1;
  Row r;
  r.n = n;
  ece::scene::Scene loaded, bare;
  r.load = r.bvh = r.load_cpu = 1e300;
  for (int k = 0; k < runs; ++k) {  // the clock stops before the old scene is freed
    auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    ece::scene::Scene s = ece::io::loadScene(path.string());
    r.load = std::min(r.load, std::chrono::duration<double>(Clock::now() - t0).count());
    r.load_cpu = std::min(r.load_cpu, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    std::vector<ece::scene::Obstacle> copy(s.obstacles().begin(), s.obstacles().end());
    t0 = Clock::now();
    ece::scene::Scene b("clutter", std::move(copy), {});
    r.bvh = std::min(r.bvh, std::chrono::duration<double>(Clock::now() - t0).count());
    loaded = std::move(s);
    bare = std::move(b);
  }
  r.surfaces = loaded.surfaces().size();
  std::size_t found = 0;
  r.surf = best(runs, [&] { found = ece::scene::autoSurfaces(bare, true).size(); });
  if (found != r.surfaces)
    std::printf("surfaces differ: %zu loaded, %zu direct\n", r.surfaces, found);
  r.parse = r.load - r.surf - r.bvh;
  int hits = 0;
  r.check = best(runs, [&] { hits = checkScene(loaded, side, checks); });
  std::printf("%8d %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9zu %7d\n", r.n, r.load, r.load_cpu,
              r.parse, r.surf, r.bvh, r.check, r.surfaces, hits);
  std::fflush(stdout);
  return r;
}

/// Least-squares slope of log t against log n.
double fit(const std::vector<Row>& rows, double Row::*field) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(rows.size());
  for (const Row& r : rows) {
    const double x = std::log(r.n), y = std::log(std::max(r.*field, 1e-9));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

void printExponents(const std::vector<Row>& rows) {
  if (rows.size() < 2) return;
  const std::pair<const char*, double Row::*> fields[] = {{"load", &Row::load},
                                                          {"parse", &Row::parse},
                                                          {"surfaces", &Row::surf},
                                                          {"bvh", &Row::bvh},
                                                          {"check", &Row::check}};
  std::printf("\ngrowth exponent  %9s %9s %9s %9s %9s\n", "load", "parse", "surfaces", "bvh",
              "check");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::printf("%7d->%-8d", rows[k - 1].n, rows[k].n);
    for (const auto& f : fields)
      std::printf(" %9.2f", std::log(rows[k].*f.second / rows[k - 1].*f.second) /
                                std::log(static_cast<double>(rows[k].n) / rows[k - 1].n));
    std::printf("\n");
  }
  std::printf("%-16s", "fit (all sizes)");
  for (const auto& f : fields) std::printf(" %9.2f", fit(rows, f.second));
  std::printf("\n");
}

void planInClutter(long long iterations) {
  auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
  ece::app::SolveOptions o;
  o.planner = "cerrt";
  o.seed = 1;
  o.time_limit = 1e6;
  o.max_iterations = iterations;
  std::printf("\nCERRT, gripper_pomdp, seed 1, %lld iterations, no time limit\n", iterations);
  std::printf("%-22s %9s %9s %10s %8s %8s %-14s\n", "scene", "obstacles", "surfaces", "load s",
              "plan s", "tree", "status");
  for (const bool cluttered : {false, true}) {
    double load = 0;
    if (cluttered) {
      // 10⁴ boxes over 50 x 50 m around the maze, none inside its walls (x -1.5..1.65,
      // y -2.6..0.45), with the maze's own obstacles first so their indices stay.
      const double keep_out[4] = {-1.6, -2.7, 1.75, 0.55};
      const auto centres = clutter(10000, 3, 50.0, 0.08 - 25.0, -1.08 - 25.0, keep_out);
      std::vector<ece::scene::Obstacle> obs(p.scene.obstacles().begin(), p.scene.obstacles().end());
      for (std::size_t i = 0; i < centres.size(); ++i) {
        ece::geometry::Pose X = ece::geometry::Pose::Identity();
        X.translation() = ece::geometry::Vec3(centres[i].first, centres[i].second, 0.5);
        obs.push_back({std::string("b").append(std::to_string(i)),
                       ece::geometry::Box{ece::geometry::Vec3(0.05, 0.05, 0.5)}, X});
      }
      const auto t0 = Clock::now();
      p.scene =
          ece::scene::withAutoSurfaces(ece::scene::Scene("clutter", std::move(obs), {}), true);
      load = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    const auto r = ece::app::solveProblem(p, o);
    std::printf("%-22s %9zu %9zu %10.3f %8.3f %8zu %-14s\n",
                cluttered ? "maze + 10^4 boxes" : "maze (bundled)", p.scene.obstacles().size(),
                p.scene.surfaces().size(), load, r.time, r.tree_size,
                ece::planning::statusName(r.status).data());
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  const auto path = std::filesystem::temp_directory_path() / "ece_bench_scene_load.json";
  std::printf(
      "planar scenes of N boxes 0.1 x 0.1 x 1 m, ~4 per m², seed 1; seconds, best of 3 "
      "(1 run at N > 10^4); check = %d gripper collision checks\n",
      a.checks);
  std::printf("%8s %9s %9s %9s %9s %9s %9s %9s %7s\n", "boxes", "load", "load cpu", "parse",
              "surfaces", "bvh", "check", "#surf", "#hits");
  std::vector<Row> rows;
  for (const int n : a.sizes) rows.push_back(measure(n, a.checks, path));
  std::filesystem::remove(path);
  printExponents(rows);
  if (a.plan) planInClutter(a.iterations);
}

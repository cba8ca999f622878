// Throughput of the DEM with rigid clumps against spheres only, in sphere-steps per second.
//
//   build/bench/granular/bench_granular_clump [objects_scale=1] [threads=2]
//
// Scene per object kind: about 400 member spheres dropped from a seeded grid into a 30 x 30 cm
// box with walls, 1 s of falling and heaping, then a kinematic 20 cm paddle sweeps through the
// heap at 0.2 m/s for 1 s (2 s simulated). One world per thread, different seeds; the 2-thread
// figure is the sum over both (the study runs independent trials per thread the same way).
// Physical rule, E = 5 MPa, e 0.5, mu 0.5, automatic dt. `contacts`: sphere contacts at the end
// (a clump's members never touch each other, so clumps have fewer per sphere than balls).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "ece/granular/clump_presets.hpp"
#include "ece/granular/world.hpp"

using namespace ece::granular;

namespace {

struct Outcome {
  double wall = 0;
  long sphere_steps = 0, steps = 0, contacts = 0;
  int spheres = 0;
  double dt = 0;
};

Outcome run(const ObjectPreset& o, int objects, std::uint64_t seed) {
  World w({.rule = CombineRule::Physical});
  Material m;
  m.name = o.name;
  m.restitution = 0.5;
  m.friction = 0.5;
  m.rolling_friction = 0.02;
  const int mat = w.addMaterial(m);
  Material s = rigidSurface("box");
  s.rolling_friction = 0.02;
  const int surf = w.addMaterial(s);
  const double L = 0.15, T = 0.01, H = 0.15;
  const Mat3 I = Mat3::Identity();
  w.addHalfSpace(Vec3::Zero(), Vec3::UnitZ(), surf, "floor");
  w.addBox({-L - T, 0, H}, I, {T, L + 2 * T, H}, surf);
  w.addBox({L + T, 0, H}, I, {T, L + 2 * T, H}, surf);
  w.addBox({0, -L - T, H}, I, {L, T, H}, surf);
  w.addBox({0, L + T, H}, I, {L, T, H}, surf);
  const int paddle = w.addBox({-L + 0.01, 0, 0.05}, I, {0.005, 0.1, 0.05}, surf, true, "paddle");
  const bool sphere = o.shape.radii.size() == 1;
  const ClumpModel model = sphere ? ClumpModel{} : makeClump(o.shape, o.mass, o.name);
  double extent = 0;
  for (std::size_t k = 0; k < o.shape.radii.size(); ++k)
    extent = std::max(extent, o.shape.centers[k].norm() + o.shape.radii[k]);
  const double pitch = 2 * extent + 0.004;
  const int per_row = std::max(1, static_cast<int>((2 * L - 0.01) / pitch));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001), angle(0, 6.283185307179586);
  for (int i = 0; i < objects; ++i) {
    const int layer = i / (per_row * per_row), cell = i % (per_row * per_row);
    const Vec3 x(-L + pitch * (0.5 + cell % per_row) + jitter(rng),
                 -L + pitch * (0.5 + cell / per_row) + jitter(rng), extent + 0.01 + pitch * layer);
    if (sphere) {
      w.addGrain(x, o.shape.radii[0], mat);
    } else {
      const Vec3 axis = Vec3(jitter(rng), jitter(rng), jitter(rng)).normalized();
      w.addClump(model, mat, x, Eigen::Quaterniond(Eigen::AngleAxisd(angle(rng), axis)));
    }
  }
  w.finalize();
  Outcome out;
  out.spheres = static_cast<int>(w.grains().size());
  out.dt = w.dt();
  const auto t0 = std::chrono::steady_clock::now();
  w.advance(1.0);
  w.setKinematicState(paddle, w.body(paddle).center, I, Vec3(0.2, 0, 0), Vec3::Zero());
  const long k = std::lround(1.0 / w.dt());
  for (long s = 0; s < k; ++s) {
    w.step();
    Body& p = w.body(paddle);
    if (p.center.x() > L - 0.01) p.velocity.setZero();
  }
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.steps = w.steps();
  out.sphere_steps = out.steps * out.spheres;
  out.contacts = static_cast<long>(w.contactCount());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  if (!(scale > 0 && scale < 100) || threads < 1 || threads > 64) {
    std::fprintf(stderr, "usage: bench_granular_clump [objects_scale in (0, 100)] [threads]\n");
    return 2;
  }
  std::printf("%-12s %7s %7s %8s %9s %8s %8s %14s %14s\n", "object", "objects", "spheres", "dt_us",
              "steps", "contacts", "wall_s", "1 thread [M/s]", "all threads");
  for (const char* name : {"tennis_ball", "lime", "apple", "cylinder"}) {
    const ObjectPreset o = objectPreset(name);
    const int objects =
        std::max(1, static_cast<int>(400 * scale / static_cast<double>(o.shape.radii.size())));
    std::fprintf(stderr, "bench_granular_clump: %s x %d ...\n", name, objects);
    const Outcome one = run(o, objects, 1);
    std::vector<Outcome> par(static_cast<std::size_t>(threads));
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] { par[static_cast<std::size_t>(t)] = run(o, objects, 2 + t); });
    for (std::thread& t : pool) t.join();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    long total = 0;
    for (const Outcome& p : par) total += p.sphere_steps;
    std::printf("%-12s %7d %7d %8.1f %9ld %8ld %8.2f %14.2f %14.2f\n", name, objects, one.spheres,
                one.dt * 1e6, one.steps, one.contacts, one.wall, one.sphere_steps / one.wall / 1e6,
                static_cast<double>(total) / wall / 1e6);
  }
  return 0;
}

// bench_scene_load [N...] — how loading a scene scales with its number of obstacles.
// Writes a planar scene of N small boxes (constant density: the floor grows with N, as shelves or a
// perception pipeline's clutter would) and times ece::io::loadScene on it: parsing, the "auto"
// surfaces (exposure and ray tests against every other obstacle) and the broad phase. Prints the
// time per N and the growth exponent between successive sizes (1 is linear, 2 quadratic).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "ece/io/scene_io.hpp"

namespace {

std::string sceneText(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double side = std::sqrt(static_cast<double>(n)) * 0.5;  // about 4 boxes per m²
  std::uniform_real_distribution<double> u(0.0, side);
  std::string s = R"({"name": "clutter", "planar": true, "surfaces": "auto", "obstacles": [)";
  for (int i = 0; i < n; ++i) {
    char box[160];
    std::snprintf(
        box, sizeof box,
        R"(%s{"name": "b%d", "type": "box", "center": [%.4f, %.4f, 0.5], "size": [0.1, 0.1, 1]})",
        i ? ", " : "", i, u(rng), u(rng));
    s += box;
  }
  return s + "]}";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {500, 1000, 2000, 4000, 8000};
  const auto path = std::filesystem::temp_directory_path() / "ece_bench_scene_load.json";
  std::printf("%8s %10s %10s %9s\n", "boxes", "load s", "surfaces", "exponent");
  double last_t = 0.0;
  int last_n = 0;
  for (const int n : sizes) {
    std::ofstream(path) << sceneText(n, 1);
    const auto t0 = std::chrono::steady_clock::now();
    const ece::scene::Scene scene = ece::io::loadScene(path.string());
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (last_n > 0)
      std::printf("%8d %10.3f %10zu %9.2f\n", n, t, scene.surfaces().size(),
                  std::log(t / last_t) / std::log(static_cast<double>(n) / last_n));
    else
      std::printf("%8d %10.3f %10zu %9s\n", n, t, scene.surfaces().size(), "-");
    last_t = t;
    last_n = n;
  }
  std::filesystem::remove(path);
}

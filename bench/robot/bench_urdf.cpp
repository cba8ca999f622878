// URDF robots: how long the 7-DOF arm takes to load (data/robots/barrett_wam.urdf through
// io::loadUrdfChain, and the whole wam_wall_urdf problem against wam_wall), and CERRT's
// iterations per second with the URDF WAM against the built-in one in the same run, seeds
// interleaved so both see the same machine load.
//
// Usage: bench_robot_urdf [--loads 200] [--seeds 5] [--max-iterations 3000] [--time-limit 60]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/urdf_robot.hpp"

namespace {

using Clock = std::chrono::steady_clock;
const std::string kData = ECE_DATA_DIR;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// The WAM's spec as data/problems/wam_wall_urdf.json gives it (capsules as overrides).
ece::io::UrdfRobotSpec wamSpec() {
  using namespace ece;
  constexpr double h = 1.5707963267948966;
  constexpr double kHand = 0.5 * (0.135 - 0.07 - 0.043);  // as makeBarrettWam
  auto at = [](double x, double y, double z, double roll) {
    geometry::Pose p = geometry::Pose::Identity();
    p.translation() = geometry::Vec3(x, y, z);
    p.linear() = Eigen::AngleAxisd(roll, geometry::Vec3::UnitX()).toRotationMatrix();
    return p;
  };
  io::UrdfRobotSpec s;
  s.file = kData + "/robots/barrett_wam.urdf";
  s.root = "wam_base";
  s.tool = "wam_flange";
  s.tool_offset.translation() = geometry::Vec3(0, 0, 0.135);
  s.sensors = {"ball_sensor"};
  s.overrides = {
      {"wam_link2", {{"upper_arm", geometry::Capsule{0.06, 0.275}, at(0, -0.275, 0, h)}}},
      {"wam_link4", {{"forearm", geometry::Capsule{0.05, 0.15}, at(-0.045, -0.15, 0, h)}}},
      {"wam_link6", {{"wrist", geometry::Capsule{0.045, 0.03}, at(0, -0.03, 0, h)}}},
      {"wam_flange",
       {{"hand", geometry::Capsule{0.043, kHand}, at(0, 0, kHand, 0)},
        {"ball_sensor", geometry::Sphere{0.025}, at(0, 0, 0.135, 0)}}}};
  s.allowed = {
      {"base", "upper_arm"}, {"upper_arm", "forearm"}, {"forearm", "wrist"}, {"forearm", "hand"}};
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int loads = 200, seeds = 5;
  long long max_iterations = 3000;
  double time_limit = 60;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--loads")
      loads = std::stoi(v);
    else if (k == "--seeds")
      seeds = std::stoi(v);
    else if (k == "--max-iterations")
      max_iterations = std::stoll(v);
    else if (k == "--time-limit")
      time_limit = std::stod(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const auto spec = wamSpec();
  std::vector<double> chain_ms, urdf_problem_ms, dh_problem_ms;
  for (int i = 0; i < loads; ++i) {
    auto t0 = Clock::now();
    const auto chain = ece::io::loadUrdfChain(spec);
    chain_ms.push_back(msSince(t0));
    t0 = Clock::now();
    const auto pu = ece::io::loadProblem(kData + "/problems/wam_wall_urdf.json");
    urdf_problem_ms.push_back(msSince(t0));
    t0 = Clock::now();
    const auto pd = ece::io::loadProblem(kData + "/problems/wam_wall.json");
    dh_problem_ms.push_back(msSince(t0));
  }
  std::printf("URDF load (barrett_wam.urdf -> SerialChain<7>), median of %d: %.3f ms (max %.3f)\n",
              loads, median(chain_ms), *std::max_element(chain_ms.begin(), chain_ms.end()));
  std::printf("problem load: wam_wall_urdf %.3f ms, wam_wall %.3f ms (medians)\n",
              median(urdf_problem_ms), median(dh_problem_ms));

  const auto pu = ece::io::loadProblem(kData + "/problems/wam_wall_urdf.json");
  const auto pd = ece::io::loadProblem(kData + "/problems/wam_wall.json");
  double it_u = 0, t_u = 0, it_d = 0, t_d = 0;
  int same = 0;
  for (int s = 1; s <= seeds; ++s) {
    ece::app::SolveOptions o;
    o.planner = "cerrt";
    o.seed = static_cast<std::uint64_t>(s);
    o.max_iterations = max_iterations;
    o.time_limit = time_limit;
    // Both orders per seed (built-in, URDF, URDF, built-in): a drift of the shared machine's load
    // weighs on both alike.
    ece::app::SolveResult rd, ru;
    for (int k = 0; k < 4; ++k) {
      const bool urdf = k == 1 || k == 2;
      auto r = ece::app::solveProblem(urdf ? pu : pd, o);
      (urdf ? it_u : it_d) += static_cast<double>(r.iterations);
      (urdf ? t_u : t_d) += r.time;
      (urdf ? ru : rd) = std::move(r);
    }
    // The plans differ in "robot" ("urdf" / "wam") by construction; everything else must agree.
    ru.plan.erase("robot");
    rd.plan.erase("robot");
    same += ru.plan.dump() == rd.plan.dump();
    std::printf("seed %d: built-in %lld it %.2f s %s | urdf %lld it %.2f s %s\n", s,
                static_cast<long long>(rd.iterations), rd.time,
                ece::planning::statusName(rd.status).data(), static_cast<long long>(ru.iterations),
                ru.time, ece::planning::statusName(ru.status).data());
  }
  const double ips_d = it_d / t_d, ips_u = it_u / t_u;
  std::printf(
      "CERRT on wam_wall, %d seeds: built-in WAM %.1f iterations/s, URDF WAM %.1f "
      "iterations/s, ratio urdf/built-in %.3f; plans equal but for \"robot\": %d of %d\n",
      seeds, ips_d, ips_u, ips_u / ips_d, same, seeds);
  return 0;
}

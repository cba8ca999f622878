// CET and CEET (paper §6.3): CET's samples lie in S, CEET's β / k_s / backtracking rules
// (Algorithm 3) under scripted feedback, both solve gripper_maze, and are deterministic.
#include <catch2/catch.hpp>
#include <cstdio>
#include <set>

#include "ece/app/problem_setup.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/planning/guided.hpp"

namespace {
using ece::planning::CeetBalance;
using ece::planning::PlannerStatus;

ece::scene::Problem load(const char* name) {
  // Appended, not chained with +: GCC 12 warns falsely (-Warray-bounds) on string&& + literal.
  std::string path = ECE_DATA_DIR;
  path.append("/problems/").append(name).append(".json");
  auto p = ece::io::loadProblem(path);
  // As test_cerrt: the bundled paper noise σ = 0.2 has no conformant solution (docs/planning.md).
  if (p.robot.type == "planar_gripper") {
    p.noise = ece::scene::NoiseKind::GainError;
    p.sigma_motion.setConstant(0.1);
  }
  return p;
}

ece::app::SolveOptions opts(const char* planner, std::uint64_t seed) {
  ece::app::SolveOptions o;
  o.planner = planner;
  o.seed = seed;
  o.time_limit = 1e9;  // not timed: bounded by iterations
  o.max_iterations = 20000;
  return o;
}

/// Draw `n` CET samples with goal bias 0 and count those whose tool lies in S.
template <class R>
void cetSamples(const ece::scene::Problem& pr, const R& robot, int n, int& in_s,
                std::set<int>& spheres, bool& in_limits) {
  using T =
      ece::planning::PlannerTraits<R, ece::sensing::AnySensor, ece::policy::AnyNoise<R::kDof>>;
  typename T::Context ctx(robot, pr.scene, ece::app::makeNoise<R::kDof>(pr),
                          ece::policy::SimulationSettings{});
  ece::planning::PlanningProblem<typename R::Configuration> pp;
  pp.start = ece::io::toConfiguration<R>(pr.start.mean, "start");
  pp.goal = ece::io::toConfiguration<R>(pr.goal.configuration, "goal");
  pp.goal_tolerance = pr.goal.tolerance;
  pp.seed = pr.params.seed;
  auto s = ece::app::plannerConfiguration(pr.params).planner;
  s.goal_bias = 0.0;
  ece::planning::CetExpand<T> cet(ctx, pp, s);
  REQUIRE(cet.guidance().solved());
  const auto& S = cet.guidance().sequence();
  ece::belief::Rng rng(3);
  in_s = 0;
  in_limits = true;
  for (int i = 0; i < n; ++i) {
    const auto q = cet.sampleConfiguration(rng);
    in_limits = in_limits && (q.array() >= robot.lowerLimits().array()).all() &&
                (q.array() <= robot.upperLimits().array()).all();
    const int k = ece::workspace::sphereContaining(S, robot.toolPose(q).translation());
    if (k >= 0) {
      ++in_s;
      spheres.insert(k);
    }
  }
}
}  // namespace

TEST_CASE("CET: gripper samples lie in S and cover it - WAM samples mostly in S") {
  for (const char* name : {"gripper_maze", "gripper_large_maze", "wam_wall"}) {
    const auto pr = load(name);
    INFO(name);
    ece::io::visitRobot(pr.robot, [&](const auto& robot) {
      constexpr bool planar = std::decay_t<decltype(robot)>::kDof == 2;
      const int n = planar ? 3000 : 300;
      int in_s = 0;
      bool in_limits = false;
      std::set<int> spheres;
      cetSamples(pr, robot, n, in_s, spheres, in_limits);
      CHECK(in_limits);
      CHECK(spheres.size() >= 3);
      if (planar)
        CHECK(in_s == n);  // drawn inside the discs directly
      else
        CHECK(in_s >= n * 9 / 10);  // rejection, then a bounded Jacobian pull
    });
  }
}

TEST_CASE("CEET balance: β grows by (1+α) or (1+α)², resets on a new sphere") {
  CeetBalance b({0.5, 0.5, 0.5, 0.2}, 0.1, 0.1);
  CHECK(b.current() == 0);
  CHECK(b.next() == 1);
  CHECK_FALSE(b.exploring());
  b.update(true, -1);  // added, no new sphere
  CHECK(b.beta() == Approx(0.11));
  b.update(false, -1);  // failed
  CHECK(b.beta() == Approx(0.11 * 1.21));
  b.update(true, 0);  // still the visited first sphere
  CHECK(b.beta() == Approx(0.11 * 1.21 * 1.1));
  b.update(true, 2);  // jumped to sphere 2
  CHECK(b.current() == 2);
  CHECK(b.frontier() == 2);
  CHECK(b.next() == 3);
  CHECK(b.beta() == Approx(0.1));
  CHECK(b.stuck() == 0);
  b.update(true, 1);  // behind the frontier: no progress
  CHECK(b.current() == 2);
  CHECK(b.beta() == Approx(0.11));
}

TEST_CASE("CEET balance: β > 1 counts k_s and backtracks by r_next + r_s ≥ r_next(1+α)^k") {
  CeetBalance b({0.5, 0.5, 0.5, 0.2}, 0.1, 0.1);
  b.update(true, 2);
  // 0.1·1.21^12 < 1 < 0.1·1.21^13: the 13th failure overflows.
  for (int i = 0; i < 12; ++i) b.update(false, -1);
  CHECK(b.current() == 2);
  CHECK(b.beta() > 0.9);
  b.update(false, -1);
  // k_s = 1: 0.2 + 0.5 ≥ 0.2·1.1, so back to the parent sphere with k_s reset.
  CHECK(b.beta() == Approx(0.1));
  CHECK(b.current() == 1);
  CHECK(b.stuck() == 0);
  CHECK(b.backtracks() == 1);
  CHECK(b.next() == 2);
  CHECK_FALSE(b.exploring());
  CHECK(b.frontier() == 1);  // the sphere left behind is unvisited again
  b.update(true, 1);         // the parent itself is not new
  CHECK(b.current() == 1);
  CHECK(b.beta() == Approx(0.11));
  b.update(true, 3);  // past the frontier: progress
  CHECK(b.current() == 3);
  CHECK(b.next() == 3);  // the last sphere targets itself
}

TEST_CASE("CEET balance: past the adaptive threshold, or at the first sphere, explore at random") {
  // r_s = 0.01, r_next = 1: 1.01 < 1·1.1 at k_s = 1 → no backtracking, random exploration.
  CeetBalance b({0.3, 0.01, 1.0, 1.0}, 0.5, 0.5);
  b.update(true, 1);
  REQUIRE(b.current() == 1);
  b.update(false, -1);  // 0.5·2.25 > 1
  CHECK(b.stuck() == 1);
  CHECK(b.current() == 1);
  CHECK(b.exploring());
  CHECK(b.randomPhases() == 1);
  const double beta = b.beta();
  b.update(false, -1);  // frozen while exploring
  b.update(true, 1);
  CHECK(b.beta() == beta);
  CHECK(b.exploring());
  b.update(true, 2);  // an unvisited sphere ends random exploration
  CHECK_FALSE(b.exploring());
  CHECK(b.current() == 2);
  CHECK(b.stuck() == 0);

  CeetBalance first({0.5, 0.5}, 0.5, 0.5);  // no parent to backtrack to
  first.update(false, -1);
  CHECK(first.exploring());
  CHECK(first.current() == 0);

  CHECK_THROWS_AS(CeetBalance({1.0}, 0.0, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(CeetBalance({1.0}, 0.1, -1.0), std::invalid_argument);
  CHECK(CeetBalance({}, 0.1, 0.1).exploring());  // no S: CERRT
}

TEST_CASE("CET and CEET solve gripper_maze within bounded iterations") {
  // Seeds 1–3: at least two solve within 20000 iterations (single seeds have long tails: CET's
  // seed 1 needs ~80k iterations since failing vertices leave NN), and every solution is sound.
  const auto p = load("gripper_maze");
  for (const char* planner : {"cet", "ceet"}) {
    INFO(planner);
    int solved = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      auto r = ece::app::solveProblem(p, opts(planner, seed));
      if (r.status != PlannerStatus::EXACT_SOLUTION) continue;
      ++solved;
      CHECK(r.iterations <= 20000);
      CHECK(r.final_max_tool_error <= p.goal.tolerance);
      CHECK(r.plan["planner"] == planner);
    }
    CHECK(solved >= 2);
  }
}

TEST_CASE("CEET on gripper_maze advances along S through feedback") {
  // Over several seeds, most CEET runs must have pushed the sphere frontier at least halfway
  // along S: guidance, not the random-exploration fallback, does most of the work. (A single
  // seed may legitimately finish through the fallback of Alg. 3, so one run proves nothing.)
  const auto pr = load("gripper_maze");
  using R = ece::robot::PlanarGripper;
  using T = ece::planning::PlannerTraits<R, ece::sensing::AnySensor, ece::policy::AnyNoise<2>>;
  const R robot(pr.robot.base_offset);
  int advanced = 0, solved = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    ece::planning::PlanningProblem<R::Configuration> pp;
    pp.start = pr.start.mean;
    pp.sigma_init = pr.start.sigma_init;
    pp.goal = pr.goal.configuration;
    pp.goal_tolerance = pr.goal.tolerance;
    pp.seed = seed;
    ece::planning::Ceet<T> planner(robot, pr.scene, ece::app::makeSensor(pr.sensor),
                                   ece::app::makeNoise<2>(pr), pp,
                                   ece::app::plannerConfiguration(pr.params).planner);
    if (planner.solve(ece::planning::PlannerTerminationCondition(1e9, 20000)) !=
        PlannerStatus::EXACT_SOLUTION)
      continue;
    ++solved;
    const auto& e = planner.expansion();
    const int last = static_cast<int>(e.guidance().sequence().size()) - 1;
    std::printf("seed %d: frontier %d of %d\n", static_cast<int>(seed), e.balance().frontier(),
                last);
    if (e.balance().frontier() >= last / 2) ++advanced;
  }
  CHECK(solved >= 4);
  CHECK(advanced * 2 > solved);
}

TEST_CASE("CET and CEET: the same seed gives the same plan") {
  const auto p = load("gripper_maze");
  for (const char* planner : {"cet", "ceet"}) {
    auto a = ece::app::solveProblem(p, opts(planner, 4));
    auto b = ece::app::solveProblem(p, opts(planner, 4));
    INFO(planner);
    CHECK(a.plan.dump() == b.plan.dump());
    CHECK(a.iterations == b.iterations);
    CHECK(a.tree_size == b.tree_size);
  }
}

TEST_CASE("guided NN: vertices with more than 50 failures leave the candidates unless all did") {
  using T = ece::planning::PlannerTraits<ece::robot::PlanarGripper, ece::sensing::AnySensor,
                                         ece::policy::AnyNoise<2>>;
  ece::planning::Tree<T> tree;
  for (int f : {0, 51, 50, 100}) {
    ece::planning::Vertex<T> v;
    v.failures = f;
    tree.add(std::move(v));
  }
  STATIC_REQUIRE(ece::planning::CetExpand<T>::kDefaultMaxFailures == 50);
  STATIC_REQUIRE(ece::planning::CeetExpand<T>::kDefaultMaxFailures == 50);
  std::vector<std::uint32_t> ids{0, 1, 2, 3};
  ece::planning::RandomExpand<T>::excludeFailed(tree, 50, ids);
  CHECK(ids == std::vector<std::uint32_t>{0, 2});
  std::vector<std::uint32_t> all_failed{1, 3};
  ece::planning::RandomExpand<T>::excludeFailed(tree, 50, all_failed);
  CHECK(all_failed == std::vector<std::uint32_t>{1, 3});  // nothing left otherwise: keep them
}

TEST_CASE("CEET leaves a start belief wedged in a corridor (gripper_large_maze seed 20)") {
  // σ_init puts this seed's lowest fingertips 3 mm above inner_1 and the highest fingers 2 cm
  // below core_n: only near-horizontal short moves are valid from b_0. Guided samples pull down
  // into the wall, so CEET falls back to random exploration at the first sphere; with uniform
  // draws only (CERRT's, which also fails this seed) it needed > 85 k iterations.
  const auto p = load("gripper_large_maze");
  auto o = opts("ceet", 20);
  o.max_iterations = 50000;
  const auto r = ece::app::solveProblem(p, o);
  REQUIRE(r.status == PlannerStatus::EXACT_SOLUTION);
  CHECK(r.final_max_tool_error <= p.goal.tolerance);
}

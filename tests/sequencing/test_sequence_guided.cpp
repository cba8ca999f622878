// The planner guided by the ECE sequence Π (CESRT, ConCESRT; docs/guided.md): its samples lie in
// C_task, it solves wam_wall through Π's ECEs within a small iteration budget, the same seed gives
// the same plan bytes, and a problem without Π says it fell back to CEET and plans as CEET does.
#include <catch2/catch.hpp>

#include <string>

#include "ece/app/problem_setup.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/robot/wam.hpp"
#include "ece/sequencing/sequence_guided.hpp"
#include "ece/sequencing/sequence_repair.hpp"

namespace {
using ece::planning::PlannerStatus;

ece::scene::Problem load(const char* name) {
  std::string path = ECE_DATA_DIR;
  path.append("/problems/").append(name).append(".json");
  auto p = ece::io::loadProblem(path);
  // As test_guided: the bundled paper noise σ = 0.2 has no conformant solution on the gripper.
  if (p.robot.type == "planar_gripper") {
    p.noise = ece::scene::NoiseKind::GainError;
    p.sigma_motion.setConstant(0.1);
  }
  return p;
}

ece::app::SolveOptions opts(const char* planner, std::uint64_t seed, std::int64_t iterations) {
  ece::app::SolveOptions o;
  o.planner = planner;
  o.seed = seed;
  o.time_limit = 1e9;  // not timed: bounded by iterations
  o.max_iterations = iterations;
  return o;
}
}  // namespace

TEST_CASE("CESRT on wam_wall: Π guides, and every C_task draw lies in the tube around Π",
          "[sequencing][data]") {
  const auto pr = load("wam_wall");
  using R = ece::robot::BarrettWam;
  using T = ece::app::ProblemTraits<R>;
  const auto robot = ece::robot::makeBarrettWam(pr.robot.base_offset);
  auto pp = ece::app::planningProblem<R>(pr, 2);  // seed 2: solved before any repair
  const auto c = ece::app::plannerConfiguration(pr.params);
  ece::sequencing::Cesrt<T> planner(robot, pr.scene, ece::app::makeSensor(pr.sensor),
                                    ece::app::makeNoise<R::kDof>(pr), pp, c.planner);
  ece::app::configure(planner, c);
  REQUIRE(planner.solve(ece::planning::PlannerTerminationCondition(1e9, 400)) ==
          PlannerStatus::EXACT_SOLUTION);
  const auto& e = planner.expansion();
  REQUIRE(e.guided());
  REQUIRE(e.repairs().empty());  // the initial Π still guides (the repair tests are below)
  const auto& ts = e.taskSpace();
  // Π = guarded move onto the recess floor, slide to the goal: connect to the approach, guarded
  // move, slide; the polyline start → approach → floor → goal.
  REQUIRE(ts.steps.size() == 3);
  CHECK(ts.steps[0].kind == ece::sequencing::StepKind::ConnectApproach);
  CHECK(ts.steps[1].kind == ece::sequencing::StepKind::GuardedOnto);
  CHECK(ts.steps[2].kind == ece::sequencing::StepKind::SlideToGoal);
  CHECK(ts.waypoints.size() == 4);
  CHECK(ts.radius == Approx(0.15));
  ece::belief::Rng rng(7);
  int at_goal = 0, off_polyline = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto q = e.sampleConfiguration(rng);
    CHECK(ts.distance(q) <= ts.radius + 1e-12);
    CHECK((q.array() >= robot.lowerLimits().array()).all());
    CHECK((q.array() <= robot.upperLimits().array()).all());
    at_goal += q == pp.goal;
    off_polyline += ts.distance(q) > 0.5 * ts.radius;
  }
  CHECK(at_goal > 0);          // the goal bias is kept
  CHECK(off_polyline > 1000);  // a tube, not the polyline: in 7-D most of the ball is near its rim
  // A uniform draw of the joint box is almost never in C_task: the restriction is real.
  int uniform_in = 0;
  const auto lo = robot.lowerLimits(), hi = robot.upperLimits();
  for (int i = 0; i < 2000; ++i) {
    R::Configuration q;
    for (int k = 0; k < R::kDof; ++k) q[k] = lo[k] + (hi[k] - lo[k]) * ece::belief::uniform01(rng);
    uniform_in += ts.distance(q) <= ts.radius;
  }
  CHECK(uniform_in < 20);
  // Π's first two steps were taken: some vertex touches the recess floor with every particle
  // (the precondition of step 2, the slide to the goal).
  bool on_floor = false;
  for (std::size_t v = 0; v < planner.tree().size(); ++v)
    on_floor = on_floor || e.progress(static_cast<int>(v)) == 2;
  CHECK(on_floor);
}

TEST_CASE("CESRT solves wam_wall at seed 2 within 200 iterations through Π", "[sequencing][data]") {
  const auto p = load("wam_wall");
  const auto r = ece::app::solveProblem(p, opts("cesrt", 2, 200));
  REQUIRE(r.status == PlannerStatus::EXACT_SOLUTION);
  CHECK(r.final_max_tool_error <= p.goal.tolerance);
  CHECK(r.plan["planner"] == "cesrt");
  const auto& g = r.plan["guidance"];
  CHECK(g["kind"] == "sequence");
  CHECK(g["sequence"]["nodes"].size() == 3);
  // Connect to the approach and guarded move onto the recess floor were taken. The slide to
  // the goal never is a valid conformant step here (docs/guided.md): some particles meet the
  // recess's top, mixed contacts; the goal connect of Alg. 1 finishes instead.
  REQUIRE(g["steps"].size() == 3);
  CHECK(g["steps"][0]["added"].get<int>() >= 1);
  CHECK(g["steps"][1]["added"].get<int>() >= 1);
  bool guarded = false, slide = false;
  for (const auto& s : r.plan["steps"]) {
    guarded = guarded || s["action"] == "guarded_move";
    slide = slide || s["action"] == "slide";
  }
  CHECK(guarded);
  CHECK(slide);
}

TEST_CASE("CESRT: the same seed gives the same plan bytes", "[sequencing][data]") {
  const auto p = load("wam_wall");
  const auto a = ece::app::solveProblem(p, opts("cesrt", 2, 400));
  const auto b = ece::app::solveProblem(p, opts("cesrt", 2, 400));
  REQUIRE(a.status == PlannerStatus::EXACT_SOLUTION);
  CHECK(a.plan.dump() == b.plan.dump());
  CHECK(a.iterations == b.iterations);
  CHECK(a.tree_size == b.tree_size);
}

TEST_CASE("CESRT without Π (gripper_maze): reported as CEET's workspace fallback, CEET's plan",
          "[sequencing][data]") {
  const auto p = load("gripper_maze");
  const auto r = ece::app::solveProblem(p, opts("cesrt", 2, 20000));
  const auto& g = r.plan["guidance"];
  CHECK(g["kind"] == "workspace_fallback");
  CHECK(g["fallback"] == "ceet");
  CHECK_FALSE(g.contains("sequence"));
  // The graph builds draw nothing from the generator: the proposals are CEET's draw for draw.
  const auto ceet = ece::app::solveProblem(p, opts("ceet", 2, 20000));
  CHECK(r.status == ceet.status);
  CHECK(r.iterations == ceet.iterations);
  CHECK(r.plan["steps"].dump() == ceet.plan["steps"].dump());
  CHECK_FALSE(ceet.plan.contains("guidance"));
}

TEST_CASE("ConCESRT reports the root tree's guidance (gripper_pomdp has a Π)",
          "[sequencing][data]") {
  const auto p = load("gripper_pomdp");
  const auto r = ece::app::solveProblem(p, opts("concesrt", 1, 300));
  const auto& g = r.plan["guidance"];
  CHECK(g["kind"] == "sequence");
  CHECK(g["scope"] == "root");
  REQUIRE(g["sequence"]["nodes"].size() >= 2);
  CHECK(g["sequence"]["nodes"].front() == "start");
  CHECK(g["sequence"]["nodes"].back() == "goal");
}

TEST_CASE(
    "CESRT on wam_wall: the lazy repair gives up the slide to the goal, not the steps that work",
    "[sequencing][data]") {
  // wam_wall's slide to the goal never yields a valid conformant belief (5 of 20 particles also
  // touch the recess top); the connect to the approach and the guarded move onto the floor do.
  const auto p = load("wam_wall");
  for (std::uint64_t seed : {1, 3}) {
    CAPTURE(seed);
    const auto r = ece::app::solveProblem(p, opts("cesrt", seed, 400));
    REQUIRE(r.status == PlannerStatus::EXACT_SOLUTION);
    const auto& g = r.plan["guidance"];
    REQUIRE(g["repairs"].size() >= 1);
    const auto& first = g["repairs"][0];
    CHECK(first["step"] == 2);
    CHECK(first["policy"] == "slide");
    CHECK(first["edge"]["to"] == "goal");
    CHECK(first["failed_in_a_row"].get<int>() >= ece::sequencing::kRepairFailures);
    // The graph has another Π without that edge: onto the same floor, then a connect.
    REQUIRE(first.contains("switched_to"));
    const auto& nodes = first["switched_to"]["nodes"];
    CHECK(nodes.front() == "start");
    CHECK(nodes.back() == "goal");
    CHECK(first["switched_to"]["cost"].get<double>() >=
          g["initial_sequence"]["cost"].get<double>());
    // Steps that reach their manifold are never given up: no repair names the initial Π's
    // connect to the approach or guarded move.
    for (const auto& rep : g["repairs"]) {
      CHECK(rep["policy"] != "connect_approach");
      CHECK(rep["policy"] != "guarded_move");
    }
  }
}

TEST_CASE("CESRT: a solve that ends before a step fails 12 times repairs nothing",
          "[sequencing][data]") {
  // Seed 2 solves wam_wall in 32 iterations with 7 slide proposals, all from one floor vertex.
  const auto p = load("wam_wall");
  const auto r = ece::app::solveProblem(p, opts("cesrt", 2, 400));
  REQUIRE(r.status == PlannerStatus::EXACT_SOLUTION);
  const auto& g = r.plan["guidance"];
  CHECK(g["repairs"].empty());
  CHECK_FALSE(g.contains("initial_sequence"));
  for (const auto& s : g["steps"]) CHECK(s["dropped"] == false);
  CHECK(g["steps"][1]["reached"].get<int>() >= 1);  // the guarded move reached the floor
}

TEST_CASE("CESRT: a repaired solve gives the same plan bytes twice", "[sequencing][data]") {
  const auto p = load("wam_wall");
  const auto a = ece::app::solveProblem(p, opts("cesrt", 1, 400));
  const auto b = ece::app::solveProblem(p, opts("cesrt", 1, 400));
  REQUIRE(a.status == PlannerStatus::EXACT_SOLUTION);
  CHECK(a.plan["guidance"]["repairs"].size() >= 1);
  CHECK(a.plan.dump() == b.plan.dump());
  CHECK(a.iterations == b.iterations);
}

TEST_CASE("The repair rule gives a step up after 12 failures from 3 vertices, or 50 from any",
          "[sequencing]") {
  using ece::sequencing::StepLedger;
  StepLedger one, three, reset;
  one.reset(2);
  three.reset(2);
  reset.reset(2);
  // One vertex failing says little about the step: only the long run gives it up.
  for (int i = 1; i < ece::sequencing::kRepairRun; ++i)
    CHECK_FALSE(one.record(1, 7, true, false, 2));
  CHECK(one.record(1, 7, false, false, 2));
  // Failures from three beliefs at the manifold give it up after 12.
  for (int i = 1; i < ece::sequencing::kRepairFailures; ++i)
    CHECK_FALSE(three.record(0, i % 3, false, false, 9));
  CHECK(three.record(0, 5, false, false, 9));
  CHECK(three[0].run_vertices.size() == 4);
  CHECK(three[1].run == 0);  // the other step is untouched
  // When the failing vertex is the only one that can take the step, 12 failures give it up.
  StepLedger alone;
  alone.reset(1);
  for (int i = 1; i < ece::sequencing::kRepairFailures; ++i)
    CHECK_FALSE(alone.record(0, 4, false, false, 1));
  CHECK(alone.record(0, 4, false, false, 1));
  // A proposal that reaches the next manifold starts the count again.
  for (int i = 0; i < 11; ++i) CHECK_FALSE(reset.record(0, i, false, false, 9));
  CHECK_FALSE(reset.record(0, 1, true, true, 9));
  CHECK(reset[0].run == 0);
  CHECK(reset[0].reached == 1);
  CHECK(reset[0].added == 1);
  for (int i = 1; i < ece::sequencing::kRepairFailures; ++i)
    CHECK_FALSE(reset.record(0, i, false, false, 9));
  CHECK(reset.record(0, 20, false, false, 9));
  // A dropped step is not given up twice.
  reset.drop(0);
  CHECK_FALSE(reset.record(0, 21, false, false, 9));
}

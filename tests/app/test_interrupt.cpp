// An interrupt (core/interrupt.hpp's flag, raised by SIGINT in the CLI) stops a solve, an
// execution check and a pile study at their next check, and each keeps what it finished.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "ece/app/execute_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/granular/study.hpp"
#include "ece/granular/study_report.hpp"
#include "ece/io/problem_io.hpp"

namespace {
std::string problemPath(const char* name) {
  // Appended, not chained with +: GCC 12 warns falsely (-Warray-bounds) on string&& + literal.
  std::string path = ECE_DATA_DIR;
  return path.append("/problems/").append(name).append(".json");
}
}  // namespace

TEST_CASE("interrupt: ConCERRT stops mid-search with its partial policy") {
  const auto problem = ece::io::loadProblem(problemPath("gripper_maze"));
  std::atomic<bool> flag{false};
  ece::app::SolveOptions o;
  o.planner = "concerrt";
  o.seed = 1;
  o.time_limit = 600;  // the flag, not the limit, must end it
  o.interrupt = &flag;
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    flag = true;
  });
  const auto r = ece::app::solveProblem(problem, o);
  raiser.join();
  CHECK(r.stop_reason == ece::planning::StopReason::Interrupted);
  CHECK(r.time < 600);
  CHECK(r.plan.contains("policy"));
  CHECK(r.plan["p_pi"].get<double>() == r.p_pi);
}

TEST_CASE("interrupt: an execution check raised before it starts runs no trial") {
  const auto problem = ece::io::loadProblem(problemPath("gripper_pomdp"));
  ece::app::SolveOptions so;
  so.seed = 1;
  so.time_limit = 60;
  auto r = ece::app::solveProblem(problem, so);
  REQUIRE(r.status == ece::planning::PlannerStatus::EXACT_SOLUTION);
  r.plan["execution_model"] = ece::app::executionModelJson(problem);
  std::atomic<bool> flag{true};
  ece::app::ExecuteOptions eo;
  eo.trials = 100;
  eo.interrupt = &flag;
  const auto rep = ece::app::executePlan(problem, r.plan, eo);
  CHECK(rep.interrupted);
  CHECK(rep.trials == 0);
  CHECK(rep.trials_requested == 100);
  CHECK(rep.interval.low == 0.0);
  CHECK(rep.interval.high == 1.0);
  flag = false;
  const auto full = ece::app::executePlan(problem, r.plan, eo);
  CHECK_FALSE(full.interrupted);
  CHECK(full.trials == 100);
  CHECK(full.toJson()["trials_requested"] == 100);
}

TEST_CASE("interrupt: a pile study keeps the trials that finished, in order") {
  using namespace ece::granular;
  Study st = makeStudy("h1", TrialConfig{}, {1, 3});
  std::atomic<bool> flag{false};
  // One thread: the flag goes up when the first trial ends, so exactly one ran.
  const StudyOutput out = runStudy(
      st, 2, 7, 1, [&](int done, int) { flag = flag || done == 1; }, &flag);
  CHECK(out.interrupted);
  REQUIRE(out.results.size() == 1);  // the second condition never started
  CHECK(out.results[0].size() == 1);
  const auto doc = studyReport(st, out);
  CHECK(doc["interrupted"] == true);
  REQUIRE(doc["conditions"].size() == 1);
  CHECK(doc["conditions"][0]["n"] == 1);
  CHECK(doc["trials"] == 2);
  // The trial an uninterrupted run would have made: seeds come from (seed, condition, trial).
  st.conditions.resize(1);
  const StudyOutput whole = runStudy(st, 1, 7, 1);
  CHECK_FALSE(whole.interrupted);
  CHECK(out.results[0][0].seed == mixSeed(7, 0, 0));
  CHECK(whole.results[0][0].peak_force == out.results[0][0].peak_force);
  CHECK_FALSE(studyReport(st, whole).contains("interrupted"));
}

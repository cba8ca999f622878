// ContingentSettings::expand_by_mass (issue option 2): the open tree to expand is drawn by the
// reach mass of its belief instead of every open tree in turn. Off, the paper's order stands
// (the golden plans cover it); on, the run is recorded, reproducible and really reorders growth.
#include <catch2/catch.hpp>
#include <string>

#include "ece/app/execute_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

using namespace ece;

namespace {

app::SolveResult run(const scene::Problem& p, bool by_mass, std::uint64_t seed) {
  app::SolveOptions o;
  o.planner = "concerrt";
  o.seed = seed;
  o.time_limit = 600;  // the iteration cap binds: byte-reproducible
  o.max_iterations = 1500;
  o.want_tree = true;
  o.expand_by_mass = by_mass;
  return app::solveProblem(p, o);
}

}  // namespace

TEST_CASE("expand_by_mass: recorded in the plan, reproducible, and it reorders the search") {
  const scene::Problem p =
      io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
  const auto turn = run(p, false, 4);
  const auto mass = run(p, true, 4);
  CHECK_FALSE(turn.plan["partition"].contains("open_selection"));
  CHECK(mass.plan["partition"]["open_selection"] == "by reach mass");
  CHECK(run(p, true, 4).plan.dump() == mass.plan.dump());  // same seed, same bytes
  // The same seed grows a different forest: the order of expansions is the option's effect.
  CHECK(mass.tree.dump() != turn.tree.dump());
  // The policy it returns is a real one: its P(π) agrees with executions on fresh streams.
  REQUIRE(mass.p_pi > 0.0);
  app::ExecuteOptions eo;
  eo.trials = 400;
  eo.seed = 99;
  const auto rep = app::executePolicyJson(p, mass.plan, eo);
  CHECK(rep.interval.low <= mass.p_pi + 0.05);
  CHECK(rep.interval.high >= mass.p_pi - 0.05);
}

// Every field of a problem file's "planner" object reaches the solver that reads it: changing
// the field in the file changes what the solver sees (app::plannerConfiguration is the table;
// docs/problem-format.md lists it). A field parsed and then dropped fails its row here.
#include <catch2/catch.hpp>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "ece/app/problem_setup.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"

namespace ep = ece::planning;
namespace ea = ece::app;
using Gripper = ece::robot::PlanarGripper;

namespace {

const std::string kFile = std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json";

/// The bundled problem with planner/<field> set to `value`.
ece::scene::Problem withField(const std::string& field, const nlohmann::json& value) {
  std::ifstream in(kFile);
  std::stringstream text;
  text << in.rdbuf();
  auto doc = nlohmann::json::parse(text.str(), nullptr, true, /*ignore_comments=*/true);
  doc["planner"][field] = value;
  return ece::io::parseProblemText(doc.dump(), kFile);
}

Gripper gripper(const ece::scene::Problem& p) {
  return Gripper(p.robot.base_offset);
}

/// What a contingent planner built from the problem sees (it reads every solver setting).
template <class F>
auto seen(const ece::scene::Problem& p, F&& read) {
  const auto robot = gripper(p);
  const auto planner_owner = ea::makePlanner<ep::ConCerrtVariant>(robot, p, 1);
  auto& planner = *planner_owner;
  return read(planner);
}

struct Row {
  const char* field;
  nlohmann::json value;
  std::function<double(const ece::scene::Problem&)> observe;
};

double setting(const ece::scene::Problem& p, double ep::PlannerSettings::*m) {
  return seen(p, [&](auto& pl) { return pl.settings().*m; });
}

ea::SolveResult solveCerrt(const ece::scene::Problem& p) {
  ea::SolveOptions o;
  o.planner = "cerrt";
  return ea::solveProblem(p, o);
}

}  // namespace

TEST_CASE("every planner field of a problem file reaches the solver") {
  const std::vector<Row> rows{
      {"particles", 7,
       [](const auto& p) { return seen(p, [](auto& pl) { return pl.settings().particles; }); }},
      {"step", 0.02, [](const auto& p) { return setting(p, &ep::PlannerSettings::step); }},
      {"gamma", 0.7, [](const auto& p) { return setting(p, &ep::PlannerSettings::gamma_nn); }},
      {"gamma", 0.7, [](const auto& p) { return setting(p, &ep::PlannerSettings::gamma_action); }},
      {"beta_init", 0.4, [](const auto& p) { return setting(p, &ep::PlannerSettings::beta_init); }},
      {"alpha", 0.3, [](const auto& p) { return setting(p, &ep::PlannerSettings::alpha); }},
      {"goal_bias", 0.5, [](const auto& p) { return setting(p, &ep::PlannerSettings::goal_bias); }},
      {"epsilon", 0.2, [](const auto& p) { return setting(p, &ep::PlannerSettings::epsilon); }},
      {"guarded_max_length", 1.5,
       [](const auto& p) { return setting(p, &ep::PlannerSettings::guarded_max_length); }},
      {"branching_limit", 2,
       [](const auto& p) {
         return seen(p, [](auto& pl) { return pl.partition().settings.branching_limit; });
       }},
      {"min_branch_probability", 0.25,
       [](const auto& p) {
         return seen(p, [](auto& pl) { return pl.partition().settings.probability_floor; });
       }},
      {"slides", false,
       [](const auto& p) {
         return seen(p, [](auto& pl) { return pl.settings().slides ? 1.0 : 0.0; });
       }},
      // Read by the run, not the solver's settings: the task's seed and the termination.
      {"seed", 42, [](const auto& p) { return static_cast<double>(solveCerrt(p).seed); }},
      {"max_iterations", 7,
       [](const auto& p) { return static_cast<double>(solveCerrt(p).iterations); }},
      {"time_limit", 1e-9,
       [](const auto& p) { return static_cast<double>(solveCerrt(p).iterations); }},
  };
  std::ifstream in(kFile);
  std::stringstream text;
  text << in.rdbuf();
  const auto doc = nlohmann::json::parse(text.str(), nullptr, true, true);
  for (const auto& row : rows) {
    INFO("planner/" << row.field << " = " << row.value.dump());
    const bool already =
        doc["planner"].contains(row.field) && doc["planner"][row.field] == row.value;
    REQUIRE_FALSE(already);  // the row must change the file
    auto base = ece::io::loadProblem(kFile);
    auto changed = withField(row.field, row.value);
    base.params.max_iterations = 50;  // the rows that solve stay short
    if (std::string(row.field) != "max_iterations") changed.params.max_iterations = 50;
    CHECK(row.observe(changed) != row.observe(base));
    if (row.value.is_number() && std::string(row.field) != "time_limit")
      CHECK(row.observe(changed) == Approx(row.value.get<double>()));
  }
}

TEST_CASE("plannerConfiguration maps every parsed field") {
  ece::scene::PlannerParams p;
  p.branching_limit = 3;
  p.min_branch_probability = 0.3;
  p.gamma = 0.55;
  const auto c = ea::plannerConfiguration(p);
  CHECK(c.partition.branching_limit == 3);
  CHECK(c.partition.probability_floor == Approx(0.3));
  CHECK(c.planner.gamma_nn == Approx(0.55));
  CHECK(c.planner.gamma_action == Approx(0.55));
}

namespace {

/// Tree edges of a solve whose action is a slide or a guarded slide (every tree of a forest).
int slideEdges(const ece::scene::Problem& p, const std::string& planner) {
  ea::SolveOptions o;
  o.planner = planner;
  o.want_tree = true;
  o.max_iterations = 1500;
  const auto r = ea::solveProblem(p, o);
  int n = 0;
  const auto count = [&](const nlohmann::ordered_json& vertices) {
    for (const auto& v : vertices)
      if (v.contains("edge")) {
        const std::string a = v["edge"]["action"].get<std::string>();
        n += a == "slide" || a == "guarded_slide";
      }
  };
  count(r.tree["vertices"]);
  if (r.tree.contains("trees"))
    for (const auto& t : r.tree["trees"]) count(t);
  return n;
}

}  // namespace

TEST_CASE("planner.slides false: no tree of any expansion holds a slide") {
  for (const char* planner : {"cerrt", "concerrt", "ceet"}) {
    INFO(planner);
    auto with = ece::io::loadProblem(kFile);
    with.params.time_limit = 1e6;
    REQUIRE(slideEdges(with, planner) > 0);  // the default slides on this problem
    auto without = withField("slides", false);
    without.params.time_limit = 1e6;
    CHECK(slideEdges(without, planner) == 0);
  }
}

TEST_CASE("planner.slides: a value that is not a boolean names the file, field and value") {
  for (const auto& bad : {nlohmann::json("no"), nlohmann::json(0)}) {
    INFO(bad.dump());
    try {
      withField("slides", bad);
      FAIL("loaded");
    } catch (const ece::io::LoadError& e) {
      const std::string m = e.what();
      CHECK_THAT(m, Catch::Contains("gripper_pomdp.json") && Catch::Contains("/planner/slides") &&
                        Catch::Contains("expected true or false") && Catch::Contains(bad.dump()));
    }
  }
}

// `ece execute PROBLEM plan.json --trials M --seed S [--json] [--open-loop]`
// The execution check: runs the plan M times under fresh noise draws (and fresh starts from
// N(q0, σ_init)), reports the success rate and its Wilson 95 % interval.
// The noise model is the problem file's, replaced by the plan's "execution_model" (written by
// `ece plan`), replaced by --noise / --sigma-motion / --sigma-init. Exit codes: 0 done, 2 invalid
// input, 130 interrupted (SIGINT/SIGTERM: no further trial starts; the report covers the trials
// finished, with "interrupted": true).
#include <iostream>
#include <memory>

#include "command.hpp"
#include "ece/app/execute_problem.hpp"
#include "ece/app/execution.hpp"
#include "ece/io/json_file.hpp"
#include "ece/io/problem_io.hpp"
#include "noise_overrides.hpp"

namespace {

struct ExecuteCliOptions {
  std::string problem, plan;
  int trials = 1000;
  std::uint64_t seed = 1;
  ece::cli::NoiseOverrides model;
  bool json = false, open_loop = false;
};

void runExecute(const ExecuteCliOptions& o) {
  if (o.trials <= 0)
    throw std::invalid_argument("--trials: expected a positive number, got " +
                                std::to_string(o.trials));
  ece::scene::Problem p = ece::io::loadProblem(o.problem, ece::cli::readLimits());
  const auto plan = ece::io::readJsonFile(o.plan, ece::cli::readLimits());
  ece::app::ExecutionReport r;
  try {
    ece::app::checkPlanMatches(p, plan);  // robot and problem first, then the model
    ece::app::applyExecutionModel(plan, p);
    o.model.applyTo(p);
    ece::app::ExecuteOptions eo;
    eo.trials = o.trials;
    eo.seed = o.seed;
    eo.check_observations = !o.open_loop;
    eo.interrupt = ece::cli::watchInterrupts();
    if (ece::app::isPolicyPlan(plan)) {  // ConCERRT: a graph keyed by observations
      if (o.open_loop) throw std::invalid_argument("--open-loop: only for action sequences");
      r = ece::app::executePolicyJson(p, plan, eo);
    } else {
      r = ece::app::executePlan(p, plan, eo);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(o.plan + ": " + e.what());
  }
  const auto model = ece::app::executionModelJson(p);
  const std::string planner = plan.value("planner", std::string("unknown"));
  const std::string size =
      ece::app::isPolicyPlan(plan)
          ? std::to_string(plan["policy"].value("nodes", nlohmann::ordered_json::array()).size()) +
                " policy nodes"
          : std::to_string(plan["steps"].size()) + " steps";
  if (o.json) {
    nlohmann::ordered_json doc;
    doc["schema_version"] = 1;
    doc["problem"] = p.name;
    doc["plan"] = o.plan;
    doc["planner"] = planner;
    doc["plan_size"] = size;
    if (plan.contains("p_pi")) doc["p_pi"] = plan["p_pi"];
    doc["execution_model"] = model;
    doc["result"] = r.toJson();
    std::cout << doc.dump(2) << "\n";
    if (r.interrupted) ece::cli::exitIfInterrupted(o.plan);
    return;
  }
  std::cout << "problem       " << p.name << "\nplan          " << o.plan << " (" << planner << ", "
            << size << ")\nnoise         " << model.dump() << "\ntrials        " << r.trials
            << "\nseed          " << r.seed << "\nobservations  "
            << (r.check_observations ? "checked" : "ignored (open loop)") << "\nsuccesses     "
            << r.successes << "\nsuccess rate  " << r.rate() << "\nwilson 95%    ["
            << r.interval.low << ", " << r.interval.high << "]"
            << "\noutcomes      " << nlohmann::ordered_json(r.outcomes).dump() << "\n";
  if (r.interrupted) {
    std::cout << "interrupted   after " << r.trials << " of " << r.trials_requested << " trials\n";
    ece::cli::exitIfInterrupted(o.plan);
  }
}

const ece::cli::Register reg{
    "execute", [](CLI::App& app) {
      auto o = std::make_shared<ExecuteCliOptions>();
      auto* sub = app.add_subcommand(
          "execute", "Run a plan M times under fresh noise; success rate with Wilson 95% CI");
      sub->add_option("problem", o->problem, "Problem JSON file")->required();
      sub->add_option("plan", o->plan, "Plan JSON file (from ece plan -o)")->required();
      sub->add_option("--trials", o->trials, "Number of trials M (default 1000)");
      sub->add_option("--seed", o->seed, "Seed of the trials' noise streams (default 1)");
      sub->add_flag("--json", o->json, "Print the result as JSON on stdout");
      sub->add_flag("--open-loop", o->open_loop,
                    "Ignore observations: run every action in order, judge by the goal only");
      o->model.addTo(sub);
      // Errors propagate as std::invalid_argument: main prints them and exits 2.
      sub->callback([o] { runExecute(*o); });
    }};

}  // namespace

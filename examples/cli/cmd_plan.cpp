// `ece plan PROBLEM --planner cerrt --seed S --time-limit T -o plan.json [--tree tree.json]
//  [--svg tree.svg] [--plan-svg plan.svg]`
// Plans with one of the named planners (conformant CERRT/CET/CEET, contingent ConCERRT/ConCET/
// ConCEET, or the uncertainty-unaware "rrt" baseline) and writes the plan or policy as JSON; it
// records the noise model it is to be executed under (`ece execute`).
// Exit codes: 0 solved, 3 no exact solution (timeout), 2 invalid input, start or goal, 130
// interrupted (SIGINT/SIGTERM: the search stops at its next check and the outputs are written
// from what it has, marked "interrupted": true).
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <type_traits>

#include "command.hpp"
#include "ece/app/contingent_fallback.hpp"
#include "ece/app/execute_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/app/verified_solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/planning/settings.hpp"
#include "ece/viz/draw_policy.hpp"
#include "ece/viz/draw_tree.hpp"
#include "noise_overrides.hpp"
#include "problem_report.hpp"

namespace {

struct PlanOptions {
  std::string problem, planner = "cerrt", output, tree, space = "tool", svg, plan_svg;
  std::uint64_t seed = 0;
  double time_limit = -1, gamma = -1;
  ece::cli::NoiseOverrides model;
  std::int64_t max_iterations = -1;
  int particles = -1;
  int verify = 0;                ///< M fresh executions of a conformant plan (0: none)
  double success_target = 0;     ///< with verify: restart until the verified rate reaches it
  double conformant_share = -1;  ///< contingent: the conformant counterpart first (< 0: off)
  bool json = false, verbose = false;
  bool expand_by_mass = false;  ///< contingent: open beliefs by reach mass, not in turn
};

/// Apply the command-line overrides to the loaded problem.
void applyOverrides(const PlanOptions& o, ece::scene::Problem& p) {
  o.model.applyTo(p);
  if (o.gamma >= 0) p.params.gamma = o.gamma;
  if (o.particles > 0) p.params.particles = o.particles;
}

void writeJson(const std::string& path, const nlohmann::ordered_json& j) {
  ece::cli::writeOutput(path, j.dump(2) + "\n");
}

/// The tree (with particle clouds and the solution) and/or the plan alone, as SVG.
void writeSvgs(const PlanOptions& o, const ece::scene::Problem& p,
               const nlohmann::ordered_json& tree) {
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    const auto verts = ece::viz::treeDrawingFromJson(robot, tree);
    auto write = [&](const std::string& path, bool plan_only) {
      if (path.empty()) return;
      ece::viz::TreeDrawingStyle st;
      st.plan_only = plan_only;
      ece::cli::writeOutput(path, ece::viz::drawTree(robot, p, verts, st));
    };
    write(o.svg, false);
    write(o.plan_svg, true);
  });
}

/// Why the planner refused the start or the goal, in the problem's words: the mean itself (in
/// collision, outside the limits) or, for a free start mean, a σ_init so wide that rejection
/// sampling found no admissible particle.
std::string refusal(const ece::scene::Problem& p, bool start) {
  return ece::io::visitRobot(p.robot, [&](const auto& robot) -> std::string {
    using Cfg = typename std::decay_t<decltype(robot)>::Configuration;
    const Cfg q = start ? Cfg(p.start.mean) : Cfg(p.goal.configuration);
    const auto rep = ece::cli::describeConfiguration(robot, p.scene, q);
    if (!rep.valid) return (start ? "/start/mean: " : "/goal/configuration: ") + rep.summary;
    if (!start) return "/goal/configuration: refused by the planner";
    std::ostringstream o;
    o << "/start/sigma_init: no admissible start particle: the mean is " << rep.summary
      << ", but a particle found no draw of N(mean, sigma_init) within the joint limits and "
         "out of collision in "
      << ece::planning::PlannerSettings{}.start_attempts << " attempts (sigma_init";
    for (int i = 0; i < p.start.sigma_init.size(); ++i)
      o << (i ? ", " : " [") << p.start.sigma_init[i];
    o << "]); is sigma_init meant to be this wide?";
    return o.str();
  });
}

/// Which candidate was delivered, both selection rates, and the fresh executions' rate.
void printFallback(const ece::app::FallbackResult& f) {
  auto rate = [](double x) { return x < 0 ? std::string("-") : std::to_string(x); };
  const auto& rep = f.report;
  std::cout << "delivered   " << (f.conformant_delivered ? "conformant plan" : "policy")
            << " (selection: conformant " << rate(f.conformant_rate) << ", policy "
            << rate(f.contingent_rate) << ")\nexecuted    " << rep.rate() << " ["
            << rep.interval.low << ", " << rep.interval.high << "] (" << rep.successes << "/"
            << rep.trials << " fresh executions)\n";
}

void runPlan(const PlanOptions& o, bool seed_given) {
  ece::scene::Problem p;
  try {
    p = ece::io::loadProblem(o.problem, ece::cli::readLimits());
    applyOverrides(o, p);
  } catch (const std::exception& e) {
    throw CLI::RuntimeError(e.what(), 2);
  }
  for (const auto* out : {&o.output, &o.tree, &o.svg, &o.plan_svg}) ece::cli::checkOutputPath(*out);
  if (o.time_limit == 0.0)  // a zero budget can only time out: say so instead of planning
    throw CLI::RuntimeError("--time-limit: expected a positive number of seconds, got 0", 2);
  ece::app::SolveOptions so;
  so.planner = o.planner;
  if (seed_given) so.seed = o.seed;
  if (o.time_limit >= 0) so.time_limit = o.time_limit;
  if (o.max_iterations >= 0) so.max_iterations = o.max_iterations;
  so.verbose = o.verbose;
  so.expand_by_mass = o.expand_by_mass;
  so.interrupt = ece::cli::watchInterrupts();
  so.want_tree = !o.tree.empty() || !o.svg.empty() || !o.plan_svg.empty();
  so.uncertainty_space = o.space == "joint" ? ece::belief::UncertaintySpace::Joint
                                            : ece::belief::UncertaintySpace::Tool;
  ece::app::SolveResult r;
  std::optional<ece::app::VerifiedSolveResult> verified;
  std::optional<ece::app::FallbackResult> fallback;
  const ece::app::VerifyOptions vo{o.verify, o.success_target};
  const ece::app::FallbackOptions fo{o.conformant_share, o.verify > 0 ? o.verify : 1000};
  try {
    if (o.conformant_share >= 0) {  // 0 and 1 are refused by name
      fallback = ece::app::solveWithFallback(p, so, fo);
      r = fallback->delivered;
      r.plan["fallback"] = ece::app::fallbackJson(*fallback, fo);
    } else if (o.verify > 0) {
      verified = ece::app::solveVerified(p, so, vo);
      r = verified->best ? *verified->best : verified->last;
      r.time = verified->time;
    } else {
      r = ece::app::solveProblem(p, so);
    }
  } catch (const std::exception& e) {
    throw CLI::RuntimeError(e.what(), 2);
  }
  r.plan["execution_model"] = ece::app::executionModelJson(p);
  const bool interrupted = r.stop_reason == ece::planning::StopReason::Interrupted;
  if (interrupted) r.plan["interrupted"] = true;
  if (!o.output.empty()) writeJson(o.output, r.plan);
  if (r.plan.contains("policy") && !o.svg.empty()) {  // contingent: the policy graph
    ece::cli::writeOutput(o.svg, ece::viz::drawPolicy(r.plan));
  } else if (!o.svg.empty() || !o.plan_svg.empty()) {
    writeSvgs(o, p, r.tree);
  }
  if (!o.tree.empty()) writeJson(o.tree, r.tree);
  const auto status = std::string(ece::planning::statusName(r.status));
  if (o.json) {
    nlohmann::ordered_json doc;
    doc["schema_version"] = 1;
    doc["problem"] = p.name;
    doc["planner"] = o.planner;
    doc["seed"] = r.seed;
    doc["status"] = status;
    doc["stop_reason"] = std::string(ece::planning::stopReasonName(r.stop_reason));
    doc["time"] = r.time;
    doc["iterations"] = r.iterations;
    doc["tree_size"] = r.tree_size;
    if (verified) doc["verification"] = ece::app::verificationJson(*verified, vo);
    if (fallback) doc["fallback"] = r.plan["fallback"];
    doc["plan"] = r.plan;
    std::cout << doc.dump(2) << "\n";
  } else {
    std::cout << "problem     " << p.name << "\nplanner     " << o.planner << "\nseed        "
              << r.seed << "\nstatus      " << status << "\nstopped by  "
              << ece::planning::stopReasonName(r.stop_reason) << "\ntime        " << r.time
              << " s\niterations  " << r.iterations << "\ntree size   " << r.tree_size
              << "\nplan steps  " << r.plan["steps"].size() << "\nP(pi)       " << r.p_pi << "\n";
    if (r.plan.contains("guidance"))  // cesrt, concesrt: Π, or CEET's spheres without one
      std::cout << "guidance    " << r.plan["guidance"]["kind"].get<std::string>() << "\n";
    if (fallback) printFallback(*fallback);
    if (verified) {
      const auto& rep = verified->best_report;
      std::cout << "attempts    " << verified->attempts.size() << "\nverified    ";
      if (verified->best)
        std::cout << rep.rate() << " [" << rep.interval.low << ", " << rep.interval.high << "] ("
                  << rep.successes << "/" << rep.trials << " fresh executions, seed "
                  << verified->best->seed << (verified->reverified ? ", executed again" : "")
                  << ")\n";
      if (verified->reverified)
        std::cout << "selected at " << verified->selection_rate << " (the best of "
                  << verified->attempts.size() << " attempts, optimistic)\n";
      else
        std::cout << "no plan\n";
    }
  }
  if (interrupted) ece::cli::exitIfInterrupted(p.file);
  using S = ece::planning::PlannerStatus;
  if (r.status == S::EXACT_SOLUTION) return;
  if (r.status == S::INVALID_START || r.status == S::INVALID_GOAL)
    throw CLI::RuntimeError(
        p.file + ": " + status + ": " + refusal(p, r.status == S::INVALID_START), 2);
  throw CLI::RuntimeError(p.file + ": no exact solution (" + status + ")", 3);
}

const ece::cli::Register reg{
    "plan", [](CLI::App& app) {
      auto o = std::make_shared<PlanOptions>();
      auto* sub =
          app.add_subcommand("plan", "Plan under motion uncertainty and write the plan or policy");
      sub->add_option("problem", o->problem, "Problem JSON file")->required();
      sub->add_option("--planner", o->planner,
                      "Planner: cerrt, cet, ceet (conformant; paper 4, 6), concerrt, concet, "
                      "conceet (contingent policy; --svg draws it), concerrt_strict (no part "
                      "dropped), cesrt / concesrt (guided by the ECE sequence; CEET's spheres "
                      "when no sequence exists, said in the plan's \"guidance\"), or rrt (N=1, "
                      "sigma=0, gamma=0)")
          ->check(CLI::IsMember(ece::app::plannerNames()));
      auto* seed = sub->add_option("--seed", o->seed, "Random seed (default: the problem's)");
      sub->add_option("--time-limit", o->time_limit, "Seconds (default: the problem's)")
          ->check(CLI::NonNegativeNumber);
      sub->add_option("--max-iterations", o->max_iterations, "Iteration limit")
          ->check(CLI::NonNegativeNumber);
      sub->add_option("-o,--output", o->output, "Plan JSON file to write");
      sub->add_option("--tree", o->tree, "Write the whole tree as JSON to this file");
      sub->add_option("--svg", o->svg, "Draw the tree, particle clouds and the plan (SVG)");
      sub->add_option("--plan-svg", o->plan_svg, "Draw the plan alone with its particles (SVG)");
      sub->add_flag("--json", o->json, "Print a result document (JSON) on stdout");
      sub->add_flag("-v,--verbose", o->verbose, "Progress on stderr");
      sub->add_flag("--expand-by-mass", o->expand_by_mass,
                    "Contingent planners: expand the open belief drawn by the mass of fresh "
                    "draws reaching it, not every open belief in turn (docs/contingent.md)");
      o->model.addTo(sub);
      sub->add_option("--gamma", o->gamma, "Override gamma")->check(CLI::Range(0.0, 1.0));
      sub->add_option("--particles", o->particles, "Override N")->check(CLI::PositiveNumber);
      sub->add_option("--uncertainty-space", o->space, "d_Sigma in tool (default) or joint space")
          ->check(CLI::IsMember({"tool", "joint"}));
      auto* verify = sub->add_option("--verify", o->verify,
                                     "Execute a conformant plan M times from fresh draws of b_0 "
                                     "and report that success rate")
                         ->check(CLI::PositiveNumber);
      auto* target =
          sub->add_option("--success-target", o->success_target,
                          "With --verify: plan again with the next seed until a plan's verified "
                          "rate reaches this (or the time limit); the best plan is written")
              ->check(CLI::Range(0.0, 1.0))
              ->needs(verify);
      sub->add_option("--conformant-share", o->conformant_share,
                      "Contingent planners: search the conformant counterpart's plan first on "
                      "this share of the budget, the policy on the rest, and deliver the one "
                      "that executes better (--verify M executions each, default 1000); "
                      "0 < S < 1")
          ->check(CLI::Range(0.0, 1.0))
          ->excludes(target);
      sub->callback([o, seed] { runPlan(*o, seed->count() > 0); });
    }};

}  // namespace

// `ece pile`: the pile-grasping study of §7 (H1/H2/H3) with our DEM integrator.
//
//   ece pile --hypothesis h1 --trials 50 --seed 1 --threads 2 --json --svg pile.svg --plot h1.svg
//   ece pile data/piles/h2.json --trials 8        # a pile file (pile_file.hpp); flags override it
//   ece pile data/piles/h3.json --strategy data/piles/strategy_low_force.json   # another sequence
//   ece pile --order data/orders/lime.json --orders 50 --threads 2   # bin picking (order.hpp)
//   ece pile --order data/orders/lime.json --orders 1 --svg-dir pics  # order 1's attempts drawn
//   ece pile --order-report ball.json lime.json --plot R.svg  # R per object from --json results
//   ece pile --force-field all --sims 100 --threads 2 --svg fields.svg  # force patterns in piles
//
// Progress goes to stderr, results to stdout (JSON with --json, a table otherwise). Each trial's
// seed is mixSeed(seed, condition, trial) and is recorded; results do not depend on --threads.
// Ctrl-C (SIGINT/SIGTERM): no new trial starts, the finished ones are reported, exit code 130.
#include <algorithm>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "ece/granular/study.hpp"
#include "ece/granular/study_report.hpp"
#include "ece/viz/draw_pile.hpp"
#include "order_report.hpp"
#include "pile_file.hpp"
#include "pile_force_field.hpp"
#include "pile_orders.hpp"

namespace {

struct PileArgs : ece::cli::PileSettings {
  std::string file, order, svg_dir, strategy;
  std::vector<std::string> order_report;
  int orders = 50;
  int threads = 0;
  bool json = false;
  std::string svg, plot;
  int only = -1;
  std::string force_field;
  ece::cli::ForceFieldArgs ff;
};

/// `--force-field`: refuses the options of the other modes, then runs the fields.
void runForceField(const PileArgs& a, const CLI::App& sub) {
  for (const char* opt : {"--hypothesis", "--order", "--order-report", "--only", "--plot",
                          "--trials", "--balls", "file"})
    if (sub.count(opt) > 0)
      throw std::invalid_argument(std::string("--force-field ") + a.force_field + ": " + opt +
                                  " belongs to another mode of ece pile");
  ece::granular::TrialConfig base = a.base;
  if (!a.strategy.empty()) base.sequence = ece::cli::loadStrategyFile(a.strategy);
  base.rule = a.rule == "physical" ? ece::granular::CombineRule::Physical
                                   : ece::granular::CombineRule::PyBullet;
  base.kappa = a.kappa;
  base.dt_scale = a.dt_scale;
  ece::cli::ForceFieldArgs ff = a.ff;
  ff.which = a.force_field;
  ff.seed = a.seed;
  ff.svg = a.svg;
  ff.json = a.json;
  ff.threads = a.threads > 0 ? a.threads
                             : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  ece::cli::runForceFieldCommand(ff, base, std::cout);
}

/// Settings from the pile file where the command line did not give them.
void mergeFile(PileArgs& a, const CLI::App& sub) {
  if (a.file.empty()) return;
  const ece::cli::PileSettings f = ece::cli::loadPileFile(a.file);
  auto unset = [&](const char* opt) { return sub.count(opt) == 0; };
  if (unset("--hypothesis")) a.hypothesis = f.hypothesis;
  if (unset("--trials")) a.trials = f.trials;
  if (unset("--seed")) a.seed = f.seed;
  if (unset("--rule")) a.rule = f.rule;
  if (unset("--kappa")) a.kappa = f.kappa;
  if (unset("--dt-scale")) a.dt_scale = f.dt_scale;
  if (unset("--balls")) a.balls = f.balls;
  a.base = f.base;
}

void run(const PileArgs& a) {
  using namespace ece::granular;
  if (!a.order_report.empty()) {
    ece::cli::orderReport(a.order_report, a.plot, std::cout);
    return;
  }
  if (!a.svg_dir.empty() && a.order.empty())
    throw std::invalid_argument("--svg-dir " + a.svg_dir + ": needs --order FILE");
  if (!a.order.empty()) {
    const int threads = a.threads > 0
                            ? a.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    ece::cli::runOrders(a.order, a.orders, a.seed, threads, a.json, std::cout, a.svg_dir,
                        a.strategy);
    return;
  }
  if (a.hypothesis.empty())
    throw std::invalid_argument(
        "give --hypothesis h1|h2|h2_cylinders|h3 or a pile FILE (data/piles/)");
  TrialConfig base = a.base;
  if (!a.strategy.empty()) base.sequence = ece::cli::loadStrategyFile(a.strategy);
  base.rule = a.rule == "physical" ? CombineRule::Physical : CombineRule::PyBullet;
  base.kappa = a.kappa;
  ece::cli::checkOutputPath(a.plot);
  ece::cli::checkOutputPath(a.svg);
  base.dt_scale = a.dt_scale;
  Study st = makeStudy(a.hypothesis, base, a.balls);
  if (a.only >= 0) {
    if (a.only >= static_cast<int>(st.conditions.size()))
      throw std::invalid_argument("--only " + std::to_string(a.only) + ": " + a.hypothesis +
                                  " has " + std::to_string(st.conditions.size()) + " conditions");
    st.conditions = {st.conditions[static_cast<std::size_t>(a.only)]};  // keeps its seed_index
  }
  const int threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  int last = -1;
  const StudyOutput out = runStudy(
      st, a.trials, a.seed, threads,
      [&](int done, int total) {
        const int pct = 100 * done / total;
        if (pct / 5 != last / 5 || done == total) {
          std::cerr << "\rece pile " << a.hypothesis << ": " << done << "/" << total << " trials"
                    << std::flush;
          last = pct;
        }
      },
      ece::cli::watchInterrupts());
  std::cerr << "\n";
  const nlohmann::ordered_json doc = studyReport(st, out);
  const bool any = !out.results.empty();  // an interrupt before the first trial ended: no plot
  if (any && !a.plot.empty()) ece::cli::writeOutput(a.plot, ece::viz::studyRatePlot(st, out));
  if (any && !a.svg.empty()) ece::cli::writeOutput(a.svg, ece::viz::studyTopViews(st, out));
  if (a.json)
    std::cout << doc.dump(2) << "\n";
  else
    printStudySummary(std::cout, st, out, doc);
  if (out.interrupted) ece::cli::exitIfInterrupted("ece pile " + a.hypothesis);
}

const ece::cli::Register reg{
    "pile", [](CLI::App& app) {
      auto a = std::make_shared<PileArgs>();
      auto* sub =
          app.add_subcommand("pile", "Pile-grasping study of paper §7 (granular DEM): H1, H2, H3");
      sub->add_option("file", a->file,
                      "pile file (JSON: study, ball, strategy, shovel; data/piles/h1.json)");
      sub->add_option("--hypothesis", a->hypothesis,
                      "h1, h2, h2_cylinders or h3 (required without a file)")
          ->check(CLI::IsMember({"h1", "h2", "h2_cylinders", "h3"}));
      sub->add_option("--order", a->order,
                      "bin-picking order file (data/orders/*.json): R = attempts per order");
      sub->add_option("--orders", a->orders, "orders to simulate with --order")
          ->check(CLI::Range(1, 100000));
      sub->add_option("--svg-dir", a->svg_dir,
                      "with --order: draw order 1's attempts to DIR/order1_attempt<i>.svg");
      sub->add_option("--order-report", a->order_report,
                      "R table of `--order --json` result files; with --plot, the R chart (SVG)");
      sub->add_option("--strategy", a->strategy,
                      "strategy file (JSON ECE sequence, data/piles/strategy_paper.json): replaces "
                      "the pile or order file's strategy");
      sub->add_option("--trials", a->trials, "trials per condition")->check(CLI::Range(1, 100000));
      sub->add_option("--seed", a->seed, "study seed (trial seeds derive from it)");
      sub->add_option("--threads", a->threads, "worker threads (0: all cores)")
          ->check(CLI::Range(0, 1024));
      sub->add_flag("--json", a->json, "JSON results on stdout");
      sub->add_option("--svg", a->svg,
                      "write top views (trial 0 of each condition) before/after the push");
      sub->add_option("--plot", a->plot, "write the success-rate plot (SVG)");
      sub->add_option("--rule", a->rule, "pair combining rule")
          ->check(CLI::IsMember({"pybullet", "physical"}));
      sub->add_option("--balls", a->balls, "h1 only: pile cardinalities (default 1 5 10 14 15)")
          ->check(CLI::Range(1, 400));
      sub->add_option("--only", a->only,
                      "run only condition INDEX (0-based; same seeds as in the full run)")
          ->check(CLI::Range(0, 100));
      sub->add_option("--kappa", a->kappa, "ball inertia factor I/(m r^2)")
          ->check(CLI::Range(0.05, 0.6667));
      sub->add_option("--dt-scale", a->dt_scale, "multiply the automatic time step")
          ->check(CLI::Range(0.01, 5.0));
      sub->add_option("--force-field", a->force_field,
                      "force patterns in pushed piles: free_small, free_large, wall, corner or all")
          ->check(CLI::IsMember({"free_small", "free_large", "wall", "corner", "all"}));
      sub->add_option("--sims", a->ff.sims, "with --force-field: simulations per case")
          ->check(CLI::Range(1, 100000));
      sub->add_option("--cell", a->ff.cell, "with --force-field: grid cell side [m]")
          ->check(CLI::Range(0.005, 0.1));
      sub->add_option("--every", a->ff.every, "with --force-field: sample every K-th push step")
          ->check(CLI::Range(1, 10000));
      sub->callback([a, sub] {
        try {
          if (a->force_field.empty()) {
            for (const char* opt : {"--sims", "--cell", "--every"})
              if (sub->count(opt) > 0)
                throw std::invalid_argument(std::string(opt) + ": needs --force-field CASE|all");
          } else {
            runForceField(*a, *sub);
            return;
          }
          mergeFile(*a, *sub);
          run(*a);
        } catch (const CLI::Error&) {
          throw;
        } catch (const std::exception& e) {
          throw CLI::RuntimeError(std::string("pile: ") + e.what(), 2);
        }
      });
    }};

}  // namespace

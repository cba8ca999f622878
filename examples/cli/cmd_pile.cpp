// `ece pile`: the pile-grasping study of §7 (H1/H2/H3) with our DEM integrator.
//
//   ece pile --hypothesis h1 --trials 50 --seed 1 --threads 2 --json --svg pile.svg --plot h1.svg
//
// Progress goes to stderr, results to stdout (JSON with --json, a table otherwise). Each trial's
// seed is mix_seed(seed, condition, trial) and is recorded; results do not depend on --threads.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include <ece/granular/study.hpp>
#include <ece/granular/svg.hpp>
#include <ece/stats/fisher.hpp>
#include <ece/stats/logistic.hpp>
#include <ece/stats/spearman.hpp>
#include <ece/stats/wilson.hpp>

#include "command.hpp"

namespace {

struct PileArgs {
  std::string hypothesis;
  int trials = 50;
  std::uint64_t seed = 1;
  int threads = 0;
  bool json = false;
  std::string svg, plot, rule = "pybullet";
  double kappa = 0.4, dt_scale = 1.0;
  std::vector<int> balls{1, 5, 10, 14, 15};
  int only = -1;
};

nlohmann::json trial_json(const ece::granular::TrialResult& r) {
  return {{"seed", r.seed},
          {"roll_success", r.roll_success},
          {"on_hand", r.on_hand},
          {"grasped", r.grasped},
          {"stop", r.stop_reason},
          {"slide_m", r.slide_distance},
          {"peak_force_N", r.peak_force},
          {"dt_s", r.dt},
          {"sim_s", r.sim_time},
          {"settle_s", {r.settle_1, r.settle_2}}};
}

void run(const PileArgs& a) {
  using namespace ece::granular;
  TrialConfig base;
  base.rule = a.rule == "physical" ? CombineRule::physical : CombineRule::pybullet;
  base.kappa = a.kappa;
  base.dt_scale = a.dt_scale;
  Study st = make_study(a.hypothesis, base, a.balls);
  if (a.only >= 0) {
    if (a.only >= static_cast<int>(st.conditions.size()))
      throw std::invalid_argument("--only " + std::to_string(a.only) + ": " + a.hypothesis +
                                  " has " + std::to_string(st.conditions.size()) + " conditions");
    st.conditions = {st.conditions[static_cast<std::size_t>(a.only)]};  // keeps its seed_index
  }
  const int threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  int last = -1;
  auto out = run_study(st, a.trials, a.seed, threads, [&](int done, int total) {
    const int pct = 100 * done / total;
    if (pct / 5 != last / 5 || done == total) {
      std::cerr << "\rece pile " << a.hypothesis << ": " << done << "/" << total << " trials"
                << std::flush;
      last = pct;
    }
  });
  std::cerr << "\n";

  nlohmann::json j;
  j["hypothesis"] = a.hypothesis;
  j["metric"] = to_string(st.metric);
  j["trials"] = a.trials;
  j["seed"] = a.seed;
  j["rule"] = a.rule;
  j["kappa"] = a.kappa;
  j["dt_scale"] = a.dt_scale;
  j["wall_seconds"] = out.wall_seconds;
  j["threads"] = threads;
  std::vector<double> xs, rates, tx, ty;
  std::vector<int> ks, ns;
  std::vector<std::string> labels;
  for (std::size_t c = 0; c < st.conditions.size(); ++c) {
    const auto& cond = st.conditions[c];
    int k = 0;
    nlohmann::json tr = nlohmann::json::array();
    double sim = 0;
    long ss = 0;
    for (const auto& r : out.results[c]) {
      const bool ok = success(r, st.metric);
      k += ok;
      tx.push_back(cond.x);
      ty.push_back(ok ? 1.0 : 0.0);
      tr.push_back(trial_json(r));
      sim += r.sim_time;
      ss += r.sphere_steps;
    }
    const auto ci = ece::stats::wilson_interval(k, a.trials);
    const auto& r0 = out.results[c][0];
    j["conditions"].push_back({{"label", cond.label},
                               {"x", cond.x},
                               {"balls", cond.config.balls},
                               {"ball_mass_kg", cond.config.ball_mass},
                               {"layout", to_string(cond.config.layout)},
                               {"object_centred", cond.config.object_centred},
                               {"successes", k},
                               {"n", a.trials},
                               {"rate", static_cast<double>(k) / a.trials},
                               {"wilson95", {ci.low, ci.high}},
                               {"dt_s", r0.dt},
                               {"sim_seconds_total", sim},
                               {"sphere_steps_total", ss},
                               {"per_trial", tr}});
    xs.push_back(cond.x);
    rates.push_back(static_cast<double>(k) / a.trials);
    ks.push_back(k);
    ns.push_back(a.trials);
    labels.push_back(cond.label);
  }
  std::function<double(double)> curve;
  if (st.conditions.size() < 2) {
    // a single condition (--only): no between-condition statistics
  } else if (a.hypothesis == "h1") {
    j["spearman_rate_vs_N"] = ece::stats::spearman(xs, rates);
    auto f = ece::stats::fit_logistic(tx, ty);
    j["logistic"] = {{"intercept", f.intercept},
                     {"slope", f.slope},
                     {"se_slope", f.se_slope},
                     {"converged", f.converged},
                     {"separated", f.separated}};
    if (f.converged) curve = [f](double x) { return f.predict(x); };
  } else if (a.hypothesis == "h2" && st.conditions.size() == 4) {
    for (int m = 0; m < 2; ++m) {
      const int kp = ks[static_cast<std::size_t>(2 * m)],
                ko = ks[static_cast<std::size_t>(2 * m + 1)], n = a.trials;
      j["fisher"].push_back(
          {{"mass", m == 0 ? "light" : "heavy"},
           {"p_pile_better", ece::stats::fisher_exact_greater(kp, n - kp, ko, n - ko)},
           {"p_object_better", ece::stats::fisher_exact_greater(ko, n - ko, kp, n - kp)}});
    }
  } else if (a.hypothesis == "h3") {
    j["spearman_rate_vs_constraint"] = ece::stats::spearman(xs, rates);
  }
  if (!a.plot.empty()) {
    const std::string title =
        a.hypothesis == "h1"   ? "H1: roll success vs pile cardinality (180 g, free pile)"
        : a.hypothesis == "h2" ? "H2: grasp success (exactly one), 18 balls beside a wall"
                               : "H3: grasp success, 18 light balls, walls/corners";
    std::ofstream(a.plot) << ece::granular::svg::rate_plot(
        title, a.hypothesis == "h1" ? "balls in pile" : "condition", labels, xs, ks, ns, curve,
        a.hypothesis != "h1");
  }
  if (!a.svg.empty()) {
    const double panel = 300;
    ece::granular::svg::Doc d(2 * panel + 30,
                              static_cast<double>(st.conditions.size()) * (panel + 10) + 10);
    for (std::size_t c = 0; c < st.conditions.size(); ++c) {
      const auto& r = out.results[c][0];
      const double y = 10 + static_cast<double>(c) * (panel + 10);
      const auto layout = st.conditions[c].config.layout;
      ece::granular::svg::pile_top_view(d, 10, y, panel, r, layout,
                                        st.conditions[c].label + ": before", false);
      ece::granular::svg::pile_top_view(
          d, 20 + panel, y, panel, r, layout,
          st.conditions[c].label + ": after slide (" + r.stop_reason + ")", true);
    }
    std::ofstream(a.svg) << d.str();
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "hypothesis " << a.hypothesis << " (" << to_string(st.metric) << "), trials "
            << a.trials << ", seed " << a.seed << ", " << std::fixed << std::setprecision(1)
            << out.wall_seconds << " s\n";
  for (const auto& c : j["conditions"])
    std::cout << "  " << std::left << std::setw(24) << c["label"].get<std::string>() << std::right
              << std::setw(4) << c["successes"].get<int>() << "/" << a.trials << "  rate "
              << std::setprecision(2) << c["rate"].get<double>() << "  95% ["
              << c["wilson95"][0].get<double>() << ", " << c["wilson95"][1].get<double>() << "]\n";
  for (const char* key :
       {"spearman_rate_vs_N", "logistic", "fisher", "spearman_rate_vs_constraint"})
    if (j.contains(key)) std::cout << "  " << key << ": " << j[key].dump() << "\n";
}

const ece::cli::Register reg{
    "pile", [](CLI::App& app) {
      auto a = std::make_shared<PileArgs>();
      auto* sub =
          app.add_subcommand("pile", "Pile-grasping study of paper §7 (granular DEM): H1, H2, H3");
      sub->add_option("--hypothesis", a->hypothesis, "h1, h2 or h3")
          ->required()
          ->check(CLI::IsMember({"h1", "h2", "h3"}));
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
      sub->callback([a] {
        try {
          run(*a);
        } catch (const CLI::Error&) {
          throw;
        } catch (const std::exception& e) {
          throw CLI::RuntimeError(std::string("pile: ") + e.what(), 2);
        }
      });
    }};

}  // namespace

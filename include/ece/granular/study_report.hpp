// ece/granular/study_report.hpp — the statistics of §7's hypotheses and the study's result
// document (JSON) and text summary.
//
// Usage:
//   auto out = ece::granular::runStudy(study, 50, seed, threads);
//   nlohmann::ordered_json doc = ece::granular::studyReport(study, out);
//   ece::granular::printStudySummary(std::cout, study, out, doc);
//
// Statistics per hypothesis, as the paper tests them (§7), only with two or more conditions:
//  H1: Spearman's rank correlation of the roll-success rate with N, and a logistic regression
//      of the trials' successes on N.
//  H2: Fisher's exact test, one-sided both ways, pile- against object-centred, per ball mass.
//  H3: Spearman's rank correlation of the grasp-success rate with the constraint order.
// Every condition carries its Wilson 95 % interval.
#pragma once

#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ece/granular/study.hpp"
#include "ece/stats/fisher.hpp"
#include "ece/stats/logistic.hpp"
#include "ece/stats/spearman.hpp"
#include "ece/stats/wilson.hpp"

namespace ece::granular {

/// Successes per condition and per trial, the input of every statistic.
struct StudyTally {
  std::vector<std::string> labels;       ///< per condition
  std::vector<double> xs, rates;         ///< predictor and success rate per condition
  std::vector<int> successes, n;         ///< per condition
  std::vector<double> trial_x, trial_y;  ///< predictor and 0/1 outcome per trial
};

inline StudyTally tallyStudy(const Study& s, const StudyOutput& out) {
  StudyTally t;
  for (std::size_t c = 0; c < out.results.size(); ++c) {  // fewer than s's when interrupted
    const Condition& cond = s.conditions[c];
    int k = 0;
    for (const TrialResult& r : out.results[c]) {
      const bool ok = success(r, s.metric);
      k += ok;
      t.trial_x.push_back(cond.x);
      t.trial_y.push_back(ok ? 1.0 : 0.0);
    }
    t.labels.push_back(cond.label);
    t.xs.push_back(cond.x);
    const int n = static_cast<int>(out.results[c].size());  // < out.trials when interrupted
    t.rates.push_back(static_cast<double>(k) / n);
    t.successes.push_back(k);
    t.n.push_back(n);
  }
  return t;
}

/// H1's logistic regression of success on N (none for other hypotheses or a single condition).
inline std::optional<stats::LogisticFit> studyLogistic(const Study& s, const StudyTally& t) {
  if (s.name != "h1" || t.xs.size() < 2) return std::nullopt;
  return stats::fitLogistic(t.trial_x, t.trial_y);
}

/// The success probability the H1 fit predicts, for plotting (empty when there is no
/// converged fit).
inline std::function<double(double)> studyCurve(const Study& s, const StudyTally& t) {
  const auto f = studyLogistic(s, t);
  if (!f || !f->converged) return {};
  return [fit = *f](double x) { return fit.predict(x); };
}

namespace detail {

// Keys are inserted in alphabetical order throughout: the document was a sorted nlohmann::json
// before, so earlier result files and this one compare byte for byte.

inline nlohmann::ordered_json trialJson(const TrialResult& r) {
  return {{"dt_s", r.dt},
          {"grasped", r.grasped},
          {"on_hand", r.on_hand},
          {"peak_force_N", r.peak_force},
          {"roll_success", r.roll_success},
          {"seed", r.seed},
          {"settle_s", {r.settle_1, r.settle_2}},
          {"sim_s", r.sim_time},
          {"slide_m", r.slide_distance},
          {"stop", r.stop_reason}};
}

inline nlohmann::ordered_json conditionJson(const Condition& cond,
                                            const std::vector<TrialResult>& results, int k,
                                            int trials) {
  nlohmann::ordered_json tr = nlohmann::ordered_json::array();
  double sim = 0;
  long ss = 0;
  for (const TrialResult& r : results) {
    tr.push_back(trialJson(r));
    sim += r.sim_time;
    ss += r.sphere_steps;
  }
  const auto ci = stats::wilsonInterval(k, trials);
  nlohmann::ordered_json j = {{"ball_mass_kg", cond.config.ball_mass},
                              {"balls", cond.config.balls},
                              {"dt_s", results[0].dt},
                              {"label", cond.label},
                              {"layout", toString(cond.config.layout)},
                              {"n", trials},
                              {"object_centred", cond.config.object_centred},
                              {"per_trial", tr},
                              {"rate", static_cast<double>(k) / trials},
                              {"sim_seconds_total", sim},
                              {"sphere_steps_total", ss},
                              {"successes", k},
                              {"wilson95", {ci.low, ci.high}},
                              {"x", cond.x}};
  if (!cond.config.object.empty()) {  // clumps: the preset decides mass and shape
    j.erase("ball_mass_kg");
    j["item_mass_kg"] = objectPreset(cond.config.object).mass;
    j["object"] = cond.config.object;
  }
  return j;
}

/// One-sided Fisher tests, pile- against object-centred, of each pair of conditions (makeStudy
/// orders them pile, object per pair), labelled by `key`: `labels[m]` (H2: the ball mass, light
/// then heavy; H2 with cylinders: the object).
inline nlohmann::ordered_json fisherJson(const StudyTally& t, const char* key,
                                         const std::vector<const char*>& labels) {
  nlohmann::ordered_json f = nlohmann::ordered_json::array();
  for (int m = 0; m < static_cast<int>(labels.size()); ++m) {
    const int kp = t.successes[static_cast<std::size_t>(2 * m)],
              ko = t.successes[static_cast<std::size_t>(2 * m + 1)],
              np = t.n[static_cast<std::size_t>(2 * m)],
              no = t.n[static_cast<std::size_t>(2 * m + 1)];
    f.push_back({{key, labels[static_cast<std::size_t>(m)]},
                 {"p_object_better", stats::fisherExactGreater(ko, no - ko, kp, np - kp)},
                 {"p_pile_better", stats::fisherExactGreater(kp, np - kp, ko, no - ko)}});
  }
  return f;
}

}  // namespace detail

/// The result document: study settings, every condition with its trials and Wilson interval,
/// and the hypothesis's statistics. `wall_seconds` is the only field that varies between runs.
inline nlohmann::ordered_json studyReport(const Study& s, const StudyOutput& out) {
  const StudyTally t = tallyStudy(s, out);
  const std::size_t kept = out.results.size();  // s.conditions' first `kept` (interrupted: fewer)
  const bool several = kept >= 2;               // a single condition (--only): no tests
  nlohmann::ordered_json j;
  j["conditions"] = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < kept; ++c)
    j["conditions"].push_back(
        detail::conditionJson(s.conditions[c], out.results[c], t.successes[c], t.n[c]));
  j["dt_scale"] = s.base.dt_scale;
  if (several && s.name == "h2" && kept == 4)
    j["fisher"] = detail::fisherJson(t, "mass", {"light", "heavy"});
  if (several && s.name == "h2_cylinders" && kept == 2)
    j["fisher"] = detail::fisherJson(t, "object", {"cylinder"});
  j["hypothesis"] = s.name;
  if (out.interrupted) j["interrupted"] = true;  // conditions and trials: those that finished
  j["kappa"] = s.base.kappa;
  if (const auto f = studyLogistic(s, t))
    j["logistic"] = {{"converged", f->converged},
                     {"intercept", f->intercept},
                     {"se_slope", f->se_slope},
                     {"separated", f->separated},
                     {"slope", f->slope}};
  j["metric"] = toString(s.metric);
  j["rule"] = toString(s.base.rule);
  j["seed"] = out.seed;
  if (several && s.name == "h1") j["spearman_rate_vs_N"] = stats::spearman(t.xs, t.rates);
  if (several && s.name == "h3") j["spearman_rate_vs_constraint"] = stats::spearman(t.xs, t.rates);
  j["threads"] = out.threads;
  j["trials"] = out.trials;
  j["wall_seconds"] = out.wall_seconds;
  return j;
}

/// Text summary: one line per condition (successes, rate, Wilson interval), then the tests.
inline void printStudySummary(std::ostream& os, const Study& s, const StudyOutput& out,
                              const nlohmann::ordered_json& doc) {
  os << "hypothesis " << s.name << " (" << toString(s.metric) << "), trials " << out.trials
     << ", seed " << out.seed << ", " << std::fixed << std::setprecision(1) << out.wall_seconds
     << " s\n";
  for (const auto& c : doc["conditions"])
    os << "  " << std::left << std::setw(24) << c["label"].get<std::string>() << std::right
       << std::setw(4) << c["successes"].get<int>() << "/" << c["n"].get<int>() << "  rate "
       << std::setprecision(2) << c["rate"].get<double>() << "  95% ["
       << c["wilson95"][0].get<double>() << ", " << c["wilson95"][1].get<double>() << "]\n";
  for (const char* key :
       {"spearman_rate_vs_N", "logistic", "fisher", "spearman_rate_vs_constraint"})
    if (doc.contains(key)) os << "  " << key << ": " << doc[key].dump() << "\n";
  if (out.interrupted) os << "  interrupted: the conditions and trials above are those finished\n";
}

}  // namespace ece::granular

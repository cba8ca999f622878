// ece/granular/study.hpp — the three hypotheses of §7 as sets of trial conditions, run in parallel.
//
// Usage:
//   auto study = ece::granular::makeStudy("h1");                 // conditions of Hypothesis 1
//   auto out = ece::granular::runStudy(study, 50, seed, threads, progress);
//   // out.results[condition][trial]; statistics and the result document: study_report.hpp
//
// H1: roll success of free piles of N in {1, 5, 10, 14, 15} 180 g balls (Spearman, logistic fit).
// H2: grasp success (exactly one ball) of 18 light / heavy balls beside a wall, pile- versus
//     object-centred approach (Fisher's exact test, one-sided).
// H3: grasp success (at least one ball) of 18 light balls with no wall, 270, 180, 90 deg corners
//     (Spearman against the constraint order).
// Trial seeds come from mixSeed(seed, condition, trial) only, so results do not depend on the
// number of threads.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/trial.hpp"

namespace ece::granular {

struct Condition {
  std::string label;
  double x = 0.0;  ///< numeric predictor (cardinality, constraint level, ...)
  TrialConfig config;
  int seed_index = -1;  ///< condition index used for trial seeds (-1: its position in the study)
};

enum class Metric { Roll, GraspAny, GraspSingle };

inline const char* toString(Metric m) {
  return m == Metric::Roll       ? "roll_success"
         : m == Metric::GraspAny ? "grasp_success_any"
                                 : "grasp_success_single";
}

struct Study {
  std::string name;
  Metric metric = Metric::Roll;
  std::vector<Condition> conditions;
  TrialConfig base;  ///< the configuration every condition starts from
};

inline bool success(const TrialResult& r, Metric m) {
  switch (m) {
    case Metric::Roll:
      return r.roll_success;
    case Metric::GraspAny:
      return r.grasped >= 1;
    case Metric::GraspSingle:
      return r.grasped == 1;
  }
  return false;
}

inline Study makeStudy(const std::string& name, const TrialConfig& base = {},
                       const std::vector<int>& h1_balls = {1, 5, 10, 14, 15}) {
  Study s;
  s.name = name;
  s.base = base;
  if (name == "h1") {
    s.metric = Metric::Roll;
    for (int n : h1_balls) {
      Condition c{"N=" + std::to_string(n), static_cast<double>(n), base};
      c.config.balls = n;
      c.config.ball_mass = 0.18;
      c.config.layout = Layout::Free;
      s.conditions.push_back(c);
    }
  } else if (name == "h2") {
    s.metric = Metric::GraspSingle;
    for (double mass : {0.06, 0.18})
      for (bool obj : {false, true}) {
        Condition c{std::string(mass < 0.1 ? "light" : "heavy") +
                        (obj ? " object-centred" : " pile-centred"),
                    obj ? 1.0 : 0.0, base};
        c.config.balls = 18;
        c.config.ball_mass = mass;
        c.config.layout = Layout::Wall;
        c.config.object_centred = obj;
        s.conditions.push_back(c);
      }
  } else if (name == "h2_cylinders") {
    // the paper's third H2 object: 14 cylinders (45 g, r 20 mm, h 50 mm) beside a wall
    s.metric = Metric::GraspSingle;
    for (bool obj : {false, true}) {
      Condition c{std::string("cylinders") + (obj ? " object-centred" : " pile-centred"),
                  obj ? 1.0 : 0.0, base};
      c.config.balls = 14;
      c.config.object = "cylinder";
      c.config.layout = Layout::Wall;
      c.config.object_centred = obj;
      s.conditions.push_back(c);
    }
  } else if (name == "h3") {
    s.metric = Metric::GraspAny;
    const Layout ls[] = {Layout::Free, Layout::Corner270, Layout::Wall, Layout::Corner90};
    for (int k = 0; k < 4; ++k) {
      Condition c{toString(ls[k]), static_cast<double>(k), base};
      c.config.balls = 18;
      c.config.ball_mass = 0.06;
      c.config.layout = ls[k];
      c.config.diagonal_approach = (ls[k] == Layout::Free);  // along the bisector like the corners
      s.conditions.push_back(c);
    }
  } else {
    throw std::invalid_argument("granular study: hypothesis '" + name +
                                "' is not h1, h2, h2_cylinders or h3");
  }
  for (std::size_t k = 0; k < s.conditions.size(); ++k)
    s.conditions[k].seed_index = static_cast<int>(k);
  return s;
}

struct StudyOutput {
  std::vector<std::vector<TrialResult>> results;  ///< [condition][trial]
  double wall_seconds = 0.0;
  std::uint64_t seed = 0;  ///< study seed the trial seeds came from
  int trials = 0;          ///< per condition, as asked
  int threads = 0;
  /// Stopped by the interrupt flag: results holds the trials that finished, a prefix of the
  /// (condition, trial) order, so later conditions may have fewer trials or be missing.
  bool interrupted = false;
};

/// Runs every (condition, trial) job on `threads` std::threads; `progress(done, total)` is called
/// from worker threads under a mutex. Positions are kept for trial 0 of each condition. Once
/// `*interrupt` is true no job starts; the ones running finish and are kept.
ECE_INLINE StudyOutput runStudy(const Study& s, int trials, std::uint64_t seed, int threads,
                                const std::function<void(int, int)>& progress = {},
                                const std::atomic<bool>* interrupt = nullptr);

}  // namespace ece::granular

#ifndef ECE_COMPILED_LIBRARY
#include "ece/granular/detail/study_impl.hpp"
#endif

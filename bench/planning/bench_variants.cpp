// Planner variants side by side on the same problems and σ_motion values (paper §8 tables).
// Usage: bench_planning_variants [seeds=20] [time_s=30] [problem=gripper_pomdp]
// [noise=file|paper|gain_error]
//                                [trials=200] [sigma ...]
// Per variant and σ: runs reaching P(π) = 1, mean P(π), P_success = P(π)·N_succ/N (paper §8: the
// mean of P(π) over the N runs, failures counting 0), median planning time, and the execution
// check — M noisy executions per solved run, pooled, with a Wilson 95 % interval — beside the
// mean P(π) of those runs. Adding a variant to the table is one word in `Variants`.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ece/io/problem_io.hpp"
#include "ece/planning/execute_policy.hpp"
#include "ece/planning/variants.hpp"

namespace ep = ece::planning;

using Variants = ep::VariantList<ep::CerrtVariant, ep::ConCerrtVariant, ep::ConCerrtStrictVariant>;

namespace {

struct Row {
  int runs = 0, exact = 0, positive = 0, exec_trials = 0, exec_successes = 0;
  double p_sum = 0.0, p_solved_sum = 0.0;
  std::vector<double> times;
};

template <class V>
Row runVariant(const ece::scene::Problem& p, int seeds, double time_s, int trials) {
  Row row;
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    for (int s = 1; s <= seeds; ++s) {
      auto planner = ep::makePlanner<V>(robot, p, static_cast<std::uint64_t>(s));
      ep::PlannerTerminationCondition ptc(time_s);
      const auto status = planner.solve(ptc);
      const double pp = ep::successProbability(planner);
      ++row.runs;
      row.exact += status == ep::PlannerStatus::EXACT_SOLUTION;
      row.p_sum += pp;
      row.times.push_back(planner.planningTime());
      if (pp <= 0.0 || trials <= 0) continue;
      ++row.positive;
      row.p_solved_sum += pp;
      ep::ExecuteOptions eo;
      eo.trials = trials;
      eo.seed = 1000 + static_cast<std::uint64_t>(s);
      ep::ExecutionReport rep;
      if constexpr (ep::kIsContingent<decltype(planner)>)
        rep = ep::executeContingent(planner, eo);
      else
        rep = ep::executePlan(p, ep::planJson(planner), eo);
      row.exec_trials += rep.trials;
      row.exec_successes += rep.successes;
    }
  });
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const double time_s = argc > 2 ? std::atof(argv[2]) : 30.0;
  const std::string name = argc > 3 ? argv[3] : "gripper_pomdp";
  const std::string noise = argc > 4 ? argv[4] : "file";
  const int trials = argc > 5 ? std::atoi(argv[5]) : 200;
  std::vector<double> sigmas;
  for (int i = 6; i < argc; ++i) sigmas.push_back(std::atof(argv[i]));
  if (sigmas.empty()) sigmas.push_back(-1.0);
  auto base = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
  if (noise == "paper") base.noise = ece::scene::NoiseKind::Paper;
  if (noise == "gain_error") base.noise = ece::scene::NoiseKind::GainError;
  std::printf("%s, %d seeds, %.0f s, noise %s, %d executions per solved run\n", name.c_str(), seeds,
              time_s, base.noise == ece::scene::NoiseKind::Paper ? "paper" : "gain_error", trials);
  std::printf("%-16s %7s %9s %9s %10s %9s %23s\n", "planner", "sigma", "P(pi)=1", "P_succ",
              "median_s", "P|P>0", "executed [Wilson95]");
  for (double sigma : sigmas) {
    auto p = base;
    if (sigma >= 0)
      for (int i = 0; i < p.sigma_motion.size(); ++i)
        if (p.sigma_motion[i] > 0) p.sigma_motion[i] = sigma;
    ep::forEachVariant(Variants{}, [&]<class V>() {
      const Row r = runVariant<V>(p, seeds, time_s, trials);
      auto t = r.times;
      std::sort(t.begin(), t.end());
      char exec[64] = "-";
      if (r.exec_trials > 0) {
        const auto ci = ece::stats::wilson_interval(r.exec_successes, r.exec_trials);
        std::snprintf(exec, sizeof exec, "%.3f [%.3f, %.3f]",
                      static_cast<double>(r.exec_successes) / r.exec_trials, ci.low, ci.high);
      }
      std::printf("%-16s %7.3f %6d/%-2d %9.3f %10.2f %9.3f %23s\n", V::kName,
                  p.sigma_motion.maxCoeff(), r.exact, r.runs, r.p_sum / std::max(1, r.runs),
                  t.empty() ? 0.0 : t[t.size() / 2],
                  r.positive > 0 ? r.p_solved_sum / r.positive : 0.0, exec);
      std::fflush(stdout);
    });
  }
  return 0;
}

// Planner variants side by side on the same problems and σ_motion values (paper §8 tables).
// Usage: bench_planning_variants [seeds=20] [time_s=30] [problem=gripper_pomdp]
//                                [noise=file|paper|gain_error] [trials=200] [sigma ...]
//        bench_planning_variants diag [seeds=3] [iters=20000] [sigma=0.2] [trials=1000] [M=1000]
//          (ConCERRT on gripper_pomdp, bounded by iterations: executed failures by cause beside
//           the planner's own accounting; ECE_DIAG_SVG=file draws seed 1's policy,
//           ECE_DIAG_REPEAT=1 re-estimates P(π) and re-executes with other seeds)
// ECE_BENCH_VARIANTS="cerrt,concerrt" restricts the variants run (CPU budget of long sweeps).
// ECE_CONTINGENT="lambda=0.05,k=10,eps_m=2,floor=0.1,failures=50,targets=0" overrides contingent
// settings (regularisation λ, branching limit K, ε_M, probability floor, NN failure cap, connect
// targets) to sweep them without recompiling; the values used are printed in the header.
// Per variant and σ: runs with every branch solved ("solved": coverage 1; CERRT: solved), mean
// P(π), P_success = P(π)·N_succ/N (paper §8: the mean of P(π) over the N runs, failures 0),
// median planning time, and the execution check — M noisy executions per run with P(π) > 0,
// pooled, Wilson 95 % — beside the mean P(π) of those runs. Adding a variant is one word.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ece/app/execute_problem.hpp"
#include "ece/app/execution.hpp"
#include "ece/app/plan_json.hpp"
#include "ece/app/problem_setup.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/planning/variants.hpp"
#include "ece/viz/draw_policy.hpp"

namespace ep = ece::planning;
namespace ea = ece::app;

using Variants = ep::VariantList<ep::CerrtVariant, ep::ConCerrtVariant, ep::ConCerrtStrictVariant>;

namespace {

struct Row {
  int runs = 0, exact = 0, positive = 0, exec_trials = 0, exec_successes = 0;
  double p_sum = 0.0, p_solved_sum = 0.0, coverage_sum = 0.0;
  std::vector<double> times;
};

// Apply ECE_CONTINGENT's key=value list to a contingent planner (no-op for conformant ones).
template <class Pl>
void applyContingentOverrides(Pl& planner) {
  if constexpr (Pl::kContingent) {
    const char* env = std::getenv("ECE_CONTINGENT");
    if (!env) return;
    auto& cs = planner.contingentSettings();
    auto& ps = planner.partition().settings;
    std::string all(env);
    std::size_t pos = 0;
    while (pos < all.size()) {
      const std::size_t end = std::min(all.find(',', pos), all.size());
      const std::string kv = all.substr(pos, end - pos);
      pos = end + 1;
      const std::size_t eq = kv.find('=');
      const std::string k = kv.substr(0, eq);
      const char* text = eq == std::string::npos ? "" : kv.c_str() + eq + 1;
      char* rest = nullptr;
      const double v = std::strtod(text, &rest);
      if (*text == '\0' || *rest != '\0' || !std::isfinite(v) || v < 0.0) {
        std::fprintf(stderr, "ECE_CONTINGENT: %s: expected a non-negative number, got \"%s\"\n",
                     k.c_str(), text);
        std::exit(2);
      }
      if (k == "lambda")
        cs.regularization = v;
      else if (k == "k")
        ps.branching_limit = static_cast<int>(v);
      else if (k == "eps_m")
        cs.mahalanobis_epsilon = v;
      else if (k == "floor")
        ps.probability_floor = v;
      else if (k == "failures")
        cs.max_failures = static_cast<int>(v);
      else if (k == "targets")
        cs.max_connect_targets = static_cast<int>(v);
      else {
        std::fprintf(stderr, "ECE_CONTINGENT: unknown key \"%s\"\n", k.c_str());
        std::exit(2);
      }
    }
  }
}

template <class V>
Row runVariant(const ece::scene::Problem& p, int seeds, double time_s, int trials) {
  Row row;
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    for (int s = 1; s <= seeds; ++s) {
      const auto planner_owner = ea::makePlanner<V>(robot, p, static_cast<std::uint64_t>(s));
      auto& planner = *planner_owner;
      applyContingentOverrides(planner);
      ep::PlannerTerminationCondition ptc(time_s);
      const auto status = planner.solve(ptc);
      const double pp = planner.probability();
      ++row.runs;
      row.exact += status == ep::PlannerStatus::EXACT_SOLUTION;
      row.p_sum += pp;
      if constexpr (std::remove_reference_t<decltype(planner)>::kContingent)
        row.coverage_sum += planner.policy().coverage();
      else
        row.coverage_sum += pp;
      row.times.push_back(planner.planningTime());
      if (pp <= 0.0 || trials <= 0) continue;
      ++row.positive;
      row.p_solved_sum += pp;
      ea::ExecuteOptions eo;
      eo.trials = trials;
      eo.seed = 1000 + static_cast<std::uint64_t>(s);
      ea::ExecutionReport rep;
      if constexpr (std::remove_reference_t<decltype(planner)>::kContingent)
        rep = ea::executeContingent(planner, eo);
      else
        rep = ea::executePlan(p, ea::planJson(planner), eo);
      row.exec_trials += rep.trials;
      row.exec_successes += rep.successes;
    }
  });
  return row;
}

struct Mass {
  double goal = 0.0, open = 0.0, lost = 0.0;
};

// Where the root's particle mass goes according to the planner: into goal nodes, into open
// contingencies, or nowhere (draws that were invalid or ended outside ε_goal when verified).
template <class G>
void account(const G& g, int n, double w, bool shares, Mass& m) {
  const auto& x = g.node(n);
  if (x.kind == ep::PolicyNodeKind::Goal) {
    m.goal += w;
    return;
  }
  if (x.kind == ep::PolicyNodeKind::Open) {
    m.open += w;
    return;
  }
  double out = 0.0;
  for (const auto& o : x.outcomes) {
    const double p = shares ? o.share : o.probability;
    out += p;
    account(g, o.target, w * p, shares, m);
  }
  m.lost += w * std::max(0.0, 1.0 - out);
}

// Executed trials by cause, as execute.hpp's loop runs them, plus how many took a branch only
// by the closest-observation rule.
template <class Pl>
void diagnose(const Pl& pl, int trials) {
  using Ctx = typename Pl::Context;
  const Ctx ctx(pl.context().robot(), pl.context().scene(), pl.context().noise(),
                ea::executionSettings(pl.settings()));
  const auto& g = pl.policy();
  const auto& robot = ctx.robot();
  const ece::geometry::Vec3 goal_tool = robot.toolPose(pl.problem().goal).translation();
  int success = 0, missed = 0, open = 0, invalid = 0, closest = 0, closest_ok = 0, other = 0;
  for (int i = 0; i < trials; ++i) {
    auto rng = ea::trialRng(77, i);
    auto b0 =
        ece::belief::sampleInitialBelief(robot, pl.problem().start, pl.problem().sigma_init, 1, rng,
                                         [&](auto& p) { return ctx.detector().admit(p); });
    if (!b0) {
      ++other;
      continue;
    }
    auto q = b0->particles.front();
    int node = g.start();
    bool used_closest = false, failed = false;
    while (node >= 0) {
      auto sim = ece::policy::simulateParticle(ctx, q, g.action(node), rng);
      if (!sim.particle.valid) {
        ++invalid;
        failed = true;
        break;
      }
      q = sim.particle;
      const auto o = pl.sensor().observe(q.contacts);
      const int k = g.branch(node, o);
      if (k >= 0 &&
          !pl.sensor().same(g.node(node).outcomes[static_cast<std::size_t>(k)].observation, o))
        used_closest = true;
      const int next = g.next(node, o);
      if (next == ea::kNoBranch) {
        ++open;
        failed = true;
        break;
      }
      node = next;
    }
    closest += used_closest;
    if (failed) continue;
    const bool ok =
        (robot.toolPose(q.q).translation() - goal_tool).norm() <= pl.problem().goal_tolerance;
    success += ok;
    missed += !ok;
    closest_ok += ok && used_closest;
  }
  Mass v, s;
  account(g, g.root(), 1.0, false, v);
  account(g, g.root(), 1.0, true, s);
  const auto ci = ece::stats::wilsonInterval(success, trials);
  std::printf(
      "  planner: P(pi) %.3f (open %.3f, lost %.3f)   N-shares: goal %.3f open %.3f\n"
      "  executed %d: success %.3f [%.3f, %.3f] %s; missed_goal %.3f open_branch %.3f invalid %.3f"
      " other %.3f; closest-match used %.3f (of them success %d)\n",
      v.goal, v.open, v.lost, s.goal, s.open, trials, success / double(trials), ci.low, ci.high,
      v.goal < ci.low    ? "BELOW"
      : v.goal > ci.high ? "ABOVE"
                         : "inside",
      missed / double(trials), open / double(trials), invalid / double(trials),
      other / double(trials), closest / double(trials), closest_ok);
}

int diagMain(int argc, char** argv) {
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 3;
  const long long iters = argc > 3 ? std::atoll(argv[3]) : 20000;
  const double sigma = argc > 4 ? std::atof(argv[4]) : 0.2;
  const int trials = argc > 5 ? std::atoi(argv[5]) : 1000;
  const int m = argc > 6 ? std::atoi(argv[6]) : 1000;
  auto p = ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
  p.sigma_motion.setConstant(sigma);
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    for (int s = 1; s <= seeds; ++s) {
      const auto pl_owner =
          ea::makePlanner<ep::ConCerrtVariant>(robot, p, static_cast<std::uint64_t>(s));
      auto& pl = *pl_owner;
      applyContingentOverrides(pl);
      pl.contingentSettings().verification_particles = m;
      pl.solve(ep::PlannerTerminationCondition(1e9, iters));
      std::printf("seed %d: %s, P(pi) %.3f, coverage %.3f, %zu trees\n", s,
                  ep::statusName(pl.status()).data(), pl.probability(), pl.policy().coverage(),
                  pl.treeCount());
      diagnose(pl, trials);
      if (const char* svg = std::getenv("ECE_DIAG_SVG"); svg && s == 1)  // seed 1's policy
        if (FILE* f = std::fopen(svg, "w")) {
          std::fputs(ece::viz::drawPolicy(ea::planJson(pl)).c_str(), f);
          std::fclose(f);
        }
      if (std::getenv("ECE_DIAG_REPEAT")) {
        std::printf("  re-estimated:");
        for (int r = 0; r < 4; ++r) std::printf(" %.3f", pl.reestimate());
        for (std::uint64_t es : {78u, 79u, 80u}) {
          ea::ExecuteOptions eo;
          eo.trials = trials;
          eo.seed = es;
          std::printf("  exec(seed %d) %.3f", static_cast<int>(es),
                      ea::executeContingent(pl, eo).rate());
        }
        std::printf("\n");
      }
    }
  });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "diag") return diagMain(argc, argv);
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
  std::printf("%s, %d seeds, %.0f s, noise %s, %d executions per solved run, ECE_CONTINGENT %s\n",
              name.c_str(), seeds, time_s,
              base.noise == ece::scene::NoiseKind::Paper ? "paper" : "gain_error", trials,
              std::getenv("ECE_CONTINGENT") ? std::getenv("ECE_CONTINGENT") : "(defaults)");
  std::printf("%-16s %7s %9s %9s %9s %10s %9s %23s\n", "planner", "sigma", "solved", "coverage",
              "P_succ", "median_s", "P|P>0", "executed [Wilson95]");
  for (double sigma : sigmas) {
    auto p = base;
    if (sigma >= 0)
      for (int i = 0; i < p.sigma_motion.size(); ++i)
        if (p.sigma_motion[i] > 0) p.sigma_motion[i] = sigma;
    ep::forEachVariant(Variants{}, [&]<class V>() {
      // ECE_BENCH_VARIANTS="cerrt,concerrt": only those (CPU budget of long sweeps).
      if (const char* only = std::getenv("ECE_BENCH_VARIANTS");
          only && ("," + std::string(only) + ",").find("," + std::string(V::kName) + ",") ==
                      std::string::npos)
        return;
      const Row r = runVariant<V>(p, seeds, time_s, trials);
      auto t = r.times;
      std::sort(t.begin(), t.end());
      char exec[64] = "-";
      if (r.exec_trials > 0) {
        const auto ci = ece::stats::wilsonInterval(r.exec_successes, r.exec_trials);
        std::snprintf(exec, sizeof exec, "%.3f [%.3f, %.3f]",
                      static_cast<double>(r.exec_successes) / r.exec_trials, ci.low, ci.high);
      }
      std::printf("%-16s %7.3f %6d/%-2d %9.3f %9.3f %10.2f %9.3f %23s\n", V::kName,
                  p.sigma_motion.maxCoeff(), r.exact, r.runs, r.coverage_sum / std::max(1, r.runs),
                  r.p_sum / std::max(1, r.runs), t.empty() ? 0.0 : t[t.size() / 2],
                  r.positive > 0 ? r.p_solved_sum / r.positive : 0.0, exec);
      std::fflush(stdout);
    });
  }
  return 0;
}

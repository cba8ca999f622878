// bench_vs_ompl — planner overhead of ece's plain RRT (CERRT with N = 1, σ = 0, γ = 0) against
// OMPL 1.5.2's geometric RRT on the same scene, with our ContactDetector behind OMPL's state
// validity checker and motion validator at the same step δ.
//
// Usage:
//   bench_vs_ompl [--seeds 10] [--planar-time 10] [--wam-time 30] [--max-iterations N]
//                 [--problems gripper_pomdp,gripper_maze,wam_wall] [--ompl-log FILE]
//
// ompl::RNG::setSeed is process-global and works only before OMPL's first RNG exists, so every
// run (ours too, for symmetry) is one child process: the parent re-executes itself through
// popen("<self> --child PROBLEM PLANNER SEED TIME MAXIT") and reads one RESULT line back.
// Planners: ece_rrt; ompl_rrt_full (range = the space's maximum extent, so both planners drive
// toward q_rand as far as the sample, our Connect being unbounded); ompl_rrt (OMPL's default
// range, 0.2 × extent). Iterations of OMPL's RRT are the planner-termination-condition
// evaluations that returned false: RRT::solve evaluates it once per loop.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/comma_list.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/planning/settings.hpp"
#include "ece/sensing/contact_detector.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

struct RunResult {
  int status = 0;  // PlannerStatus number (ece and OMPL share the order up to ABORT)
  bool solved = false;
  double time = 0.0;
  long long iterations = 0;
  long long tree = 0;
  long long probes = -1;  // collision probes (OMPL side only; ours has no hook)
  double range = 0.0;
};

std::string problemPath(const std::string& name) {
  return std::string(ECE_DATA_DIR) + "/problems/" + name + ".json";
}

// ---------------------------------------------------------------------------------------------
// OMPL side: our detector behind OMPL's checkers.

template <class R>
typename R::Configuration toQ(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  typename R::Configuration q;
  for (int i = 0; i < R::kDof; ++i) q[i] = v[i];
  return q;
}

/// Valid = within limits, no self-collision, no contact at all (plain RRT avoids contact).
template <class R>
class EceStateValidity : public ob::StateValidityChecker {
 public:
  EceStateValidity(const ob::SpaceInformationPtr& si, const ece::sensing::ContactDetector<R>& det,
                   long long& probes)
      : ob::StateValidityChecker(si), det_(det), probes_(probes) {}
  bool isValid(const ob::State* s) const override {
    ++probes_;
    return det_.probe(toQ<R>(s)) == ece::sensing::Probe::Free;
  }

 private:
  const ece::sensing::ContactDetector<R>& det_;
  long long& probes_;
};

/// Steps the straight joint segment exactly as our Connect does: ceil(|d|/δ) equal steps of
/// d/steps, accumulated, each one probe.
template <class R>
class EceMotionValidator : public ob::MotionValidator {
 public:
  EceMotionValidator(const ob::SpaceInformationPtr& si, const ece::sensing::ContactDetector<R>& det,
                     double step, long long& probes)
      : ob::MotionValidator(si), det_(det), step_(step), probes_(probes) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    double t;
    return walk(s1, s2, t, nullptr);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last) const override {
    typename R::Configuration q_last;
    const bool ok = walk(s1, s2, last.second, &q_last);
    if (!ok && last.first) {
      auto* v = last.first->as<ob::RealVectorStateSpace::StateType>()->values;
      for (int i = 0; i < R::kDof; ++i) v[i] = q_last[i];
    }
    return ok;
  }

 private:
  bool walk(const ob::State* s1, const ob::State* s2, double& t_last,
            typename R::Configuration* q_last) const {
    const auto q1 = toQ<R>(s1);
    const typename R::Configuration d = toQ<R>(s2) - q1;
    const int n = static_cast<int>(std::ceil(d.norm() / step_));
    typename R::Configuration q = q1;
    const typename R::Configuration dq = n > 0 ? (d / n).eval() : d;
    for (int k = 1; k <= n; ++k) {
      const typename R::Configuration next = q + dq;
      ++probes_;
      if (det_.probe(next) != ece::sensing::Probe::Free) {
        t_last = static_cast<double>(k - 1) / n;
        if (q_last) *q_last = q;
        ++invalid_;
        return false;
      }
      q = next;
    }
    ++valid_;
    return true;
  }

  const ece::sensing::ContactDetector<R>& det_;
  double step_;
  long long& probes_;
};

/// q_goal as the sampled goal state, satisfied when the tool is within ε_goal (as ours).
template <class R>
class ToolGoal : public ob::GoalState {
 public:
  ToolGoal(const ob::SpaceInformationPtr& si, const R& robot, const typename R::Configuration& goal)
      : ob::GoalState(si), robot_(robot), goal_tool_(robot.toolPose(goal).translation()) {}
  double distanceGoal(const ob::State* s) const override {
    return (robot_.toolPose(toQ<R>(s)).translation() - goal_tool_).norm();
  }

 private:
  const R& robot_;
  ece::geometry::Vec3 goal_tool_;
};

template <class R>
RunResult runOmpl(const R& robot, const ece::scene::Problem& p, bool full_range, double time_limit,
                  long long max_iterations) {
  const double step = p.params.step;
  const double margin = ece::planning::PlannerSettings{}.margin;  // what "rrt" uses
  ece::sensing::ContactDetector<R> det(robot, p.scene, margin);
  long long probes = 0;

  auto space = std::make_shared<ob::RealVectorStateSpace>(R::kDof);
  ob::RealVectorBounds bounds(R::kDof);
  for (int i = 0; i < R::kDof; ++i) {
    bounds.setLow(i, robot.lowerLimits()[i]);
    bounds.setHigh(i, robot.upperLimits()[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<EceStateValidity<R>>(si, det, probes));
  si->setMotionValidator(std::make_shared<EceMotionValidator<R>>(si, det, step, probes));
  si->setup();

  const auto q0 = ece::io::toConfiguration<R>(p.start.mean, "/start/mean");
  const auto qg = ece::io::toConfiguration<R>(p.goal.configuration, "/goal/configuration");
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal_state(space);
  for (int i = 0; i < R::kDof; ++i) {
    start[i] = q0[i];
    goal_state[i] = qg[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  auto goal = std::make_shared<ToolGoal<R>>(si, robot, qg);
  goal->setState(goal_state);
  goal->setThreshold(p.goal.tolerance);
  pdef->setGoal(goal);

  auto rrt = std::make_shared<og::RRT>(si);
  rrt->setGoalBias(p.params.goal_bias);
  if (full_range) rrt->setRange(si->getMaximumExtent());
  rrt->setProblemDefinition(pdef);
  rrt->setup();  // SelfConfig picks 0.2 × extent when no range is set

  RunResult r;
  r.range = rrt->getRange();
  probes = 0;
  long long iterations = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  ob::PlannerTerminationCondition ptc([&] {
    if (iterations >= max_iterations || elapsed() >= time_limit) return true;
    ++iterations;
    return false;
  });
  const ob::PlannerStatus st = rrt->solve(ptc);
  r.time = elapsed();
  r.status = static_cast<int>(ob::PlannerStatus::StatusType(st));
  r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  r.iterations = iterations;
  ob::PlannerData data(si);
  rrt->getPlannerData(data);
  r.tree = static_cast<long long>(data.numVertices());
  r.probes = probes;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Child and parent.

/// Whether start and goal are free: OMPL's checker rejects any contact, ours may end in one.
void describeProblem(const ece::scene::Problem& p) {
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    const ece::sensing::ContactDetector<R> det(robot, p.scene,
                                               ece::planning::PlannerSettings{}.margin);
    auto name = [&](const Eigen::VectorXd& v, const char* what) {
      switch (det.probe(ece::io::toConfiguration<R>(v, what))) {
        case ece::sensing::Probe::Free:
          return "free";
        case ece::sensing::Probe::Touch:
          return "touch";
        default:
          return "infeasible";
      }
    };
    std::printf("# %s: %s, %d dof, step %g, goal tolerance %g, start %s, goal %s\n", p.name.c_str(),
                p.robot.type.c_str(), R::kDof, p.params.step, p.goal.tolerance,
                name(p.start.mean, "/start/mean"),
                name(p.goal.configuration, "/goal/configuration"));
  });
}

RunResult runChild(const std::string& problem, const std::string& planner, unsigned seed,
                   double time_limit, long long max_iterations, bool unreachable) {
  auto p = ece::io::loadProblem(problemPath(problem));
  if (unreachable) p.goal.tolerance = -1.0;  // no tool error is <= -1: run every iteration
  if (planner == "ece_rrt") {
    ece::app::SolveOptions o;
    o.planner = "rrt";
    o.seed = seed;
    o.time_limit = time_limit;
    o.max_iterations = max_iterations;
    const auto s = ece::app::solveProblem(p, o);
    RunResult r;
    r.status = static_cast<int>(s.status);
    r.solved = s.status == ece::planning::PlannerStatus::EXACT_SOLUTION;
    r.time = s.time;
    r.iterations = s.iterations;
    r.tree = static_cast<long long>(s.tree_size);
    return r;
  }
  if (planner != "ompl_rrt_full" && planner != "ompl_rrt")
    throw std::invalid_argument("--child: unknown planner \"" + planner + "\"");
  return ece::io::visitRobot(p.robot, [&](const auto& robot) {
    return runOmpl(robot, p, planner == "ompl_rrt_full", time_limit, max_iterations);
  });
}

RunResult runInChild(const std::string& self, const std::string& problem,
                     const std::string& planner, unsigned seed, double time_limit,
                     long long max_iterations, bool unreachable) {
  const std::string cmd = "'" + self + "' --child " + problem + " " + planner + " " +
                          std::to_string(seed) + " " + std::to_string(time_limit) + " " +
                          std::to_string(max_iterations) + (unreachable ? " 1" : " 0");
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) throw std::runtime_error("popen failed: " + cmd);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  const int rc = pclose(f);
  RunResult r;
  r.status = static_cast<int>(ece::planning::PlannerStatus::CRASH);
  const auto at = out.find("RESULT ");
  if (rc != 0 || at == std::string::npos) {
    std::fprintf(stderr, "child failed (rc %d): %s\n%s", rc, cmd.c_str(), out.c_str());
    return r;
  }
  int solved = 0;
  std::istringstream in(out.substr(at + 7));
  in >> r.status >> solved >> r.time >> r.iterations >> r.tree >> r.probes >> r.range;
  r.solved = solved != 0;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Summary {
  int solved = 0, runs = 0;
  double time = 0, iterations = 0, tree = 0, us_per_it = 0, probes_per_it = -1, range = 0;
};

Summary summarize(const std::vector<RunResult>& rs) {
  Summary s;
  std::vector<double> t, it, tree, us, pr;
  for (const auto& r : rs) {
    ++s.runs;
    s.solved += r.solved;
    t.push_back(r.time);
    it.push_back(static_cast<double>(r.iterations));
    tree.push_back(static_cast<double>(r.tree));
    if (r.iterations > 0) us.push_back(1e6 * r.time / static_cast<double>(r.iterations));
    if (r.probes >= 0 && r.iterations > 0)
      pr.push_back(static_cast<double>(r.probes) / static_cast<double>(r.iterations));
    s.range = r.range;
  }
  s.time = median(t);
  s.iterations = median(it);
  s.tree = median(tree);
  s.us_per_it = median(us);
  if (!pr.empty()) s.probes_per_it = median(pr);
  return s;
}

/// OMPL benchmark log (docs: conventions.md §1.5), all planners of one problem in one log.
void writeOmplLog(const std::string& file, const std::string& problem,
                  const std::vector<std::string>& planners,
                  const std::map<std::string, std::vector<RunResult>>& runs,
                  const std::vector<unsigned>& seeds, double time_limit, double total_seconds,
                  double step) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("--ompl-log: cannot write \"" + file + "\"");
  char host[256] = "localhost";
  if (const char* h = std::getenv("HOSTNAME")) std::snprintf(host, sizeof host, "%s", h);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%F %T", std::localtime(&now));
  out << "ece+OMPL version 1.5.2\n";
  out << "Experiment ece_vs_ompl_" << problem << "\n";
  out << "Running on " << host << "\n";
  out << "Starting at " << date << "\n";
  out << "<<<|\nproblem " << problem << ", step " << step
      << "; ece_rrt = CERRT N=1 sigma=0 gamma=0; OMPL RRT with ece ContactDetector checkers; "
         "one process per run (RNG::setSeed)\n|>>>\n";
  out << seeds.front() << " is the random seed\n";
  out << time_limit << " seconds per run\n";
  out << "4096 MB per run\n";
  out << seeds.size() << " runs per planner\n";
  out << total_seconds << " seconds spent to collect the data\n";
  // OMPL 1.5.2's PlannerStatus::asString() has no ABORT case, so the names are spelled out.
  out << "1 enum type\nstatus|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|"
         "Timeout|Approximate solution|Exact solution|Crash|Abort";
  out << "\n" << planners.size() << " planners\n";
  for (const auto& name : planners) {
    const auto& rs = runs.at(name);
    out << name << "\n1 common properties\nrange REAL = " << (rs.empty() ? 0.0 : rs[0].range)
        << "\n";
    out << "7 properties for each run\ntime REAL\nsolved BOOLEAN\nstatus ENUM\n"
           "iterations INTEGER\ngraph states INTEGER\ntime per iteration REAL\n"
           "collision checks INTEGER\n";
    out << rs.size() << " runs\n";
    for (const auto& r : rs) {
      out << r.time << "; " << (r.solved ? 1 : 0) << "; " << r.status << "; " << r.iterations
          << "; " << r.tree << "; "
          << (r.iterations > 0 ? r.time / static_cast<double>(r.iterations) : 0.0) << "; ";
      if (r.probes >= 0) out << r.probes;
      out << "; \n";
    }
    out << ".\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "--child") {
      if (args.size() != 7)
        throw std::invalid_argument("--child PROBLEM PLANNER SEED TIME MAXIT UNREACHABLE");
      const unsigned seed = static_cast<unsigned>(std::stoul(args[3]));
      ompl::RNG::setSeed(seed);  // before any OMPL object exists: one seed per process
      ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
      const auto r =
          runChild(args[1], args[2], seed, std::stod(args[4]), std::stoll(args[5]), args[6] == "1");
      std::printf("RESULT %d %d %.9g %lld %lld %lld %.9g\n", r.status, r.solved ? 1 : 0, r.time,
                  r.iterations, r.tree, r.probes, r.range);
      return 0;
    }
    int n_seeds = 10;
    double planar_time = 10.0, wam_time = 30.0;
    long long max_iterations = 1'000'000;
    std::vector<std::string> problems{"gripper_pomdp", "gripper_maze", "wam_wall"};
    std::vector<std::string> planners{"ece_rrt", "ompl_rrt_full", "ompl_rrt"};
    std::string log_file;
    long long fixed_iterations = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
      auto value = [&]() -> const std::string& {
        if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + ": missing value");
        return args[++i];
      };
      if (args[i] == "--seeds")
        n_seeds = std::stoi(value());
      else if (args[i] == "--planar-time")
        planar_time = std::stod(value());
      else if (args[i] == "--wam-time")
        wam_time = std::stod(value());
      else if (args[i] == "--max-iterations")
        max_iterations = std::stoll(value());
      else if (args[i] == "--problems")
        problems = ece::bench::commaList(value());
      else if (args[i] == "--planners")
        planners = ece::bench::commaList(value());
      else if (args[i] == "--ompl-log")
        log_file = value();
      else if (args[i] == "--fixed-iterations")
        fixed_iterations = std::stoll(value());
      else
        throw std::invalid_argument("unknown argument \"" + args[i] + "\"");
    }
    if (n_seeds < 1) throw std::invalid_argument("--seeds: must be >= 1");
    if (fixed_iterations > 0) {
      // Overhead mode: unreachable goal, exactly N iterations each, generous time limit.
      max_iterations = fixed_iterations;
      planar_time = wam_time = 600.0;
    }
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::vector<unsigned> seeds;
    for (int s = 1; s <= n_seeds; ++s) seeds.push_back(static_cast<unsigned>(s));

    std::printf("%-14s %-14s %7s %9s %10s %9s %10s %9s %9s %8s %8s\n", "problem", "planner",
                "solved", "med t[ms]", "med iters", "med tree", "us/iter", "probes/it", "range",
                "ratio/it", "ratio/t");
    for (const auto& problem : problems) {
      const auto p = ece::io::loadProblem(problemPath(problem));
      const double limit = p.robot.type == "wam" ? wam_time : planar_time;
      describeProblem(p);
      std::map<std::string, std::vector<RunResult>> runs;
      const auto t0 = std::chrono::steady_clock::now();
      for (const auto& planner : planners)
        for (unsigned seed : seeds) {
          runs[planner].push_back(runInChild(self, problem, planner, seed, limit, max_iterations,
                                             fixed_iterations > 0));
          const auto& r = runs[planner].back();
          std::fprintf(stderr, "  %s %s seed %u: status %d time %.3f it %lld tree %lld\n",
                       problem.c_str(), planner.c_str(), seed, r.status, r.time, r.iterations,
                       r.tree);
        }
      const double total =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::map<std::string, Summary> sums;
      for (const auto& planner : planners) sums[planner] = summarize(runs[planner]);
      const bool have_ours = sums.count("ece_rrt") > 0;
      for (const auto& planner : planners) {
        const auto& s = sums[planner];
        char ratio_it[32] = "-", ratio_t[32] = "-", probes[32] = "-";
        if (have_ours && planner != "ece_rrt") {
          std::snprintf(ratio_it, sizeof ratio_it, "%.2f", sums["ece_rrt"].us_per_it / s.us_per_it);
          // The peer's median time is censored at the limit when half its runs failed.
          std::snprintf(ratio_t, sizeof ratio_t, "%s%.3g",
                        fixed_iterations == 0 && 2 * s.solved <= s.runs ? "<" : "",
                        sums["ece_rrt"].time / s.time);
        }
        if (s.probes_per_it >= 0) std::snprintf(probes, sizeof probes, "%.1f", s.probes_per_it);
        std::printf("%-14s %-14s %3d/%-3d %9.3f %10.0f %9.0f %10.2f %9s %9.3f %8s %8s\n",
                    problem.c_str(), planner.c_str(), s.solved, s.runs, 1e3 * s.time, s.iterations,
                    s.tree, s.us_per_it, probes, s.range, ratio_it, ratio_t);
      }
      std::fflush(stdout);
      if (!log_file.empty()) {
        std::string file = log_file;
        if (problems.size() > 1) {
          const std::filesystem::path fp(log_file);
          file = (fp.parent_path() / (fp.stem().string() + "_" + problem + fp.extension().string()))
                     .string();
        }
        writeOmplLog(file, problem, planners, runs, seeds, limit, total, p.params.step);
        std::fprintf(stderr, "wrote %s\n", file.c_str());
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_vs_ompl: %s\n", e.what());
    return 2;
  }
}

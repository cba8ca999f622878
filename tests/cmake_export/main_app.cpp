// Uses the installed ece::app: solve a problem file with CERRT, as `ece plan` does.
//   ece_consumer_app <problem.json>
#include <cstdio>
#include <ece/app/solve.hpp>
#include <ece/io/problem_io.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: ece_consumer_app <problem.json>\n");
    return 2;
  }
  const auto problem = ece::io::loadProblem(argv[1]);
  ece::app::SolveOptions o;
  o.planner = "cerrt";
  o.seed = 1;
  o.max_iterations = 20000;
  const auto r = ece::app::solveProblem(problem, o);
  std::printf("app: %s in %lld iterations, P(pi) %.1f\n",
              std::string(ece::planning::statusName(r.status)).c_str(),
              static_cast<long long>(r.iterations), r.p_pi);
  return r.status == ece::planning::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}

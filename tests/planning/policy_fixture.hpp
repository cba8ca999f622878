// tests/planning/policy_fixture.hpp — shared by the contingent-planner tests: run a variant for a
// bounded number of iterations (not timed: the same result on any machine) and check a policy
// graph for cycles.
#pragma once

#include <cstdint>
#include <vector>

#include "ece/app/problem_setup.hpp"
#include "ece/io/robot_factory.hpp"
#include "ece/planning/variants.hpp"
#include "ece/scene/problem.hpp"

namespace ece::test {

/// Builds variant V on the problem's robot, solves for at most `iterations`, calls f(pl, p).
template <class V, class F>
void withPlanner(const scene::Problem& p, std::uint64_t seed, std::int64_t iterations, F&& f) {
  io::visitRobot(p.robot, [&](const auto& robot) {
    const auto pl_owner = app::makePlanner<V>(robot, p, seed);
    auto& pl = *pl_owner;
    pl.solve(planning::PlannerTerminationCondition(1e9, iterations));
    f(pl, p);
  });
}

/// True when no cycle is reachable from node n (state: 0 unseen, 1 on the stack, 2 done).
template <class G>
bool acyclicFrom(const G& g, int n, std::vector<int>& state) {
  if (state[static_cast<std::size_t>(n)] == 1) return false;
  if (state[static_cast<std::size_t>(n)] == 2) return true;
  state[static_cast<std::size_t>(n)] = 1;
  for (const auto& o : g.node(n).outcomes)
    if (!acyclicFrom(g, o.target, state)) return false;
  state[static_cast<std::size_t>(n)] = 2;
  return true;
}

}  // namespace ece::test

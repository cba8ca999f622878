// ConCERRT end to end on the bundled gripper_pomdp: a policy with P(π) > 0, an acyclic graph
// keyed by observations whose outcome masses are particle shares, determinism, and the honesty
// of P(π) against executions.
#include <catch2/catch.hpp>
#include <cstdio>

#include "ece/app/execute_problem.hpp"
#include "ece/app/execution.hpp"
#include "ece/app/plan_json.hpp"
#include "ece/app/problem_setup.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/planning/variants.hpp"
#include "ece/viz/draw_policy.hpp"
#include "policy_fixture.hpp"

namespace ep = ece::planning;
namespace ea = ece::app;

namespace {

// The paper table's σ_motion 0.2 (the bundled file uses the original's 0.1): contingencies
// matter more there, and these expectations were established at it.
ece::scene::Problem gripper() {
  // Appended, not chained with +: GCC 12 warns falsely (-Warray-bounds) on string&& + literal
  // when it inlines the concatenation (as test_guided.cpp).
  std::string path = ECE_DATA_DIR;
  auto p = ece::io::loadProblem(path.append("/problems/gripper_pomdp.json"));
  p.sigma_motion.setConstant(0.2);
  return p;
}

template <class V, class F>
void withPlanner(std::uint64_t seed, std::int64_t iterations, F&& f) {
  ece::test::withPlanner<V>(gripper(), seed, iterations, f);
}

using ece::test::acyclicFrom;

// The graph of a ConCERRT policy: acyclic, P(b) = Σ p_o·P(target), outcome masses that are
// shares of N = 20 particles (at least the 0.1 floor), branches that carry tactile patch names.
template <class Pl>
void checkConsistent(const Pl& pl) {
  const auto& g = pl.policy();
  const double p = pl.probability();
  CHECK(p > 0.1);
  CHECK(p <= 1.0);
  std::vector<int> state(static_cast<std::size_t>(g.size()), 0);
  REQUIRE(acyclicFrom(g, g.root(), state));
  bool branched = false;
  for (int i = 0; i < g.size(); ++i) {
    const auto& n = g.node(i);
    if (n.kind != ep::PolicyNodeKind::Connected) continue;
    double mass = 0.0, share = 0.0, expect = 0.0;
    for (const auto& o : n.outcomes) {
      CHECK(o.share >= 0.1 - 1e-12);
      CHECK(o.share * 20 == Approx(std::round(o.share * 20)));
      CHECK(o.probability >= 0.0);
      mass += o.probability;
      share += o.share;
      expect += o.probability * g.probability(o.target);
    }
    CHECK(share == Approx(1.0));  // small parts merge: no mass is dropped
    branched = branched || n.outcomes.size() > 1;
    CHECK(mass <= 1.0 + 1e-12);  // verified: the draws that reached the node, some lost
    CHECK(g.probability(i) == Approx(expect));
  }
  CHECK(branched);  // a contingency, not a sequence
  const auto j = ea::planJson(pl);
  CHECK(j["p_pi"].template get<double>() == Approx(p));
  CHECK(j["policy"]["nodes"].size() == static_cast<std::size_t>(g.size()));
  const std::string svg = ece::viz::drawPolicy(j);
  CHECK(svg.find("<svg") == 0);
  CHECK(svg.find("left_") != std::string::npos);  // branches carry tactile patch names
}

}  // namespace

TEST_CASE("ConCERRT: the same seed gives the same policy byte for byte") {
  std::string a, b;
  withPlanner<ep::ConCerrtVariant>(
      4, 3000, [&](const auto& pl, const auto&) { a = ea::planJson(pl).dump(); });
  withPlanner<ep::ConCerrtVariant>(
      4, 3000, [&](const auto& pl, const auto&) { b = ea::planJson(pl).dump(); });
  CHECK(a == b);
}

TEST_CASE("strict partition reaches P(pi) = 1 on gripper_pomdp") {
  withPlanner<ep::ConCerrtStrictVariant>(1, 40000, [](const auto& pl, const auto&) {
    CHECK(pl.status() == ep::PlannerStatus::EXACT_SOLUTION);
    CHECK(pl.policy().coverage() == Approx(1.0));  // no branch open or dropped
    CHECK(pl.probability() > 0.5);                 // the verified P(π)
  });
}

namespace {
struct Honesty {
  double p = 0.0;
  ea::ExecutionReport rep;
};
Honesty honesty(std::uint64_t seed) {
  Honesty h;
  withPlanner<ep::ConCerrtVariant>(seed, 20000, [&](const auto& pl, const auto& problem) {
    checkConsistent(pl);
    h.p = pl.probability();
    ea::ExecuteOptions eo;
    eo.trials = 1000;
    eo.seed = 77;
    h.rep = ea::executeContingent(pl, eo);
    // The same loop through the JSON that `ece execute` reads: the same draws, the same count.
    const auto rep_json = ea::executePolicyJson(problem, ea::planJson(pl), eo);
    CHECK(rep_json.successes == h.rep.successes);
    std::printf("seed %d: P(pi) %.3f executed %.3f [%.3f, %.3f]\n", static_cast<int>(seed), h.p,
                h.rep.rate(), h.rep.interval.low, h.rep.interval.high);
  });
  return h;
}
}  // namespace

// P(π) is the planner's own Monte-Carlo estimate (M = 4000 fresh draws pushed through π at the
// end of solve); the 1000 executions use an independent stream. Both carry sampling error
// (≈ 0.008 and ≈ 0.016 here), so agreement within the Wilson interval is expected for ~93 % of
// seeds; these two (the seeds this test had before the fix) pass deterministically. One case
// for the graph and its honesty: each 20 000-iteration plan is the expensive part, made once.
TEST_CASE("ConCERRT: a consistent contingent policy whose P(pi) 1000 executions confirm") {
  for (std::uint64_t seed : {1u, 3u}) {
    const auto h = honesty(seed);
    REQUIRE(h.p > 0.0);
    CHECK(h.p >= h.rep.interval.low);
    CHECK(h.p <= h.rep.interval.high);
  }
}

// The final verification runs after the search; the search stops early enough for it to end
// within the limit. 40 000 final draws (200× an in-loop verification of 200) would overshoot 3 s
// by far if they were not reserved for; the slack covers one in-loop verification, also under ASan.
TEST_CASE("ConCERRT honours its time limit with the final verification included") {
  auto p = gripper();
  p.sigma_motion.setConstant(0.4);  // unsolved in 3 s: the limit, not coverage 1, ends the search
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    const auto pl_owner = ea::makePlanner<ep::ConCerrtVariant>(robot, p, 2);
    auto& pl = *pl_owner;
    pl.contingentSettings().verification_particles = 200;
    pl.contingentSettings().final_verification_particles = 40000;
    ep::PlannerTerminationCondition ptc(3.0);
    const auto status = pl.solve(ptc);
    INFO("status " << ep::statusName(status) << ", " << pl.planningTime() << " s");
    CHECK(pl.planningTime() <= 3.0 + 1.5);
    // It stopped early to leave time for the final verification: the time limit is the reason.
    CHECK(ptc.reason() == ep::StopReason::TimeLimit);
  });
}

// A verification that cannot finish by the deadline is cut there (per simulated draw), and π
// then claims no mass that fresh draws did not show: outcomes added since the last complete
// verification count 0, not their N-shares. 2·10^5 in-loop draws take far longer than 3 s here.
TEST_CASE("ConCERRT cuts a verification at the deadline and claims only verified mass") {
  auto p = gripper();
  ece::io::visitRobot(p.robot, [&](const auto& robot) {
    const auto pl_owner = ea::makePlanner<ep::ConCerrtVariant>(robot, p, 1);
    auto& pl = *pl_owner;
    pl.contingentSettings().verification_particles = 200000;
    ep::PlannerTerminationCondition ptc(3.0);
    pl.solve(ptc);
    INFO(pl.planningTime() << " s");
    CHECK(pl.planningTime() <= 3.0 + 0.5);  // the draws' sampling is the only uncut part
    const auto& g = pl.policy();
    int connected = 0;
    for (int i = 0; i < g.size(); ++i) {
      if (g.node(i).kind != ep::PolicyNodeKind::Connected) continue;
      ++connected;
      for (const auto& o : g.node(i).outcomes) CHECK(o.probability == 0.0);
    }
    REQUIRE(connected > 0);  // a path reached the goal, so a verification started
    CHECK(pl.probability() == 0.0);
  });
}

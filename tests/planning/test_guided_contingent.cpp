// ConCET and ConCEET (paper §6.3 + §5): the guided Expand policies composed with ConCERRT's
// ContactPartition from the one Planner template. On gripper_pomdp both must return a policy
// with 0 < P(π) ≤ 1 whose graph is acyclic and whose node probabilities are the outcome-weighted
// sums of their children (Alg. 2), and the same seed must give the same policy byte for byte.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "ece/app/plan_json.hpp"
#include "ece/app/problem_setup.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/planning/guided.hpp"
#include "ece/planning/variants.hpp"
#include "policy_fixture.hpp"

namespace ep = ece::planning;
namespace ea = ece::app;

namespace {

using TG = ea::ProblemTraits<ece::robot::PlanarGripper>;
static_assert(std::is_same_v<ep::ConCet<TG>, ep::Planner<TG, ep::CetExpand, ep::ContactPartition>>);
static_assert(
    std::is_same_v<ep::ConCeet<TG>, ep::Planner<TG, ep::CeetExpand, ep::ContactPartition>>);
static_assert(ep::ConCet<TG>::kContingent && ep::ConCeet<TG>::kContingent);
static_assert(!ep::Cet<TG>::kContingent && !ep::Ceet<TG>::kContingent);

ece::scene::Problem gripper() {
  return ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
}

template <class V, class F>
void withPlanner(std::uint64_t seed, std::int64_t iterations, F&& f) {
  ece::test::withPlanner<V>(gripper(), seed, iterations,
                            [&](const auto& pl, const auto&) { f(pl); });
}

using ece::test::acyclicFrom;

template <class Pl>
void checkPolicy(const Pl& pl) {
  const auto& g = pl.policy();
  const double p = pl.probability();
  CHECK(p > 0.0);
  CHECK(p <= 1.0 + 1e-12);
  REQUIRE(g.size() > 0);
  REQUIRE(g.root() >= 0);
  std::vector<int> state(static_cast<std::size_t>(g.size()), 0);
  REQUIRE(acyclicFrom(g, g.root(), state));
  int goals = 0;
  for (int i = 0; i < g.size(); ++i) {
    const auto& n = g.node(i);
    if (n.kind == ep::PolicyNodeKind::Goal) ++goals;
    if (n.kind != ep::PolicyNodeKind::Connected) continue;
    double mass = 0.0, share = 0.0, expect = 0.0;
    for (const auto& o : n.outcomes) {
      CHECK(o.target >= 0);
      CHECK(o.target < g.size());
      CHECK(o.probability >= 0.0);
      mass += o.probability;
      share += o.share;
      expect += o.probability * g.probability(o.target);
    }
    CHECK(mass <= 1.0 + 1e-12);
    CHECK(share <= 1.0 + 1e-12);
    CHECK(g.probability(i) == Approx(expect));
  }
  CHECK(goals >= 1);
  CHECK(g.probability() == Approx(p));
  const auto j = ea::planJson(pl);
  CHECK(j["p_pi"].template get<double>() == Approx(p));
  CHECK(j["policy"]["nodes"].size() == static_cast<std::size_t>(g.size()));
}

}  // namespace

TEST_CASE("ConCET and ConCEET solve gripper_pomdp with a consistent policy") {
  SECTION("ConCET") {
    withPlanner<ep::ConCetVariant>(1, 10000, [](const auto& pl) { checkPolicy(pl); });
  }
  SECTION("ConCEET") {
    withPlanner<ep::ConCeetVariant>(1, 10000, [](const auto& pl) { checkPolicy(pl); });
  }
}

TEST_CASE("ConCET and ConCEET: the same seed gives the same policy byte for byte") {
  auto twice = [](auto tag) {
    using V = decltype(tag);
    std::string a, b;
    withPlanner<V>(3, 2000, [&](const auto& pl) { a = ea::planJson(pl).dump(); });
    withPlanner<V>(3, 2000, [&](const auto& pl) { b = ea::planJson(pl).dump(); });
    INFO(V::kName);
    CHECK(!a.empty());
    CHECK(a == b);
  };
  twice(ep::ConCetVariant{});
  twice(ep::ConCeetVariant{});
}

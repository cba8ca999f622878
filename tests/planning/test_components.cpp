// Planner building blocks: kd-tree neighbours, termination, the NN score, action choice.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <numeric>

#include "../policy/table_scene.hpp"
#include "ece/core/termination.hpp"
#include "ece/planning/expand.hpp"
#include "ece/planning/nearest_neighbors.hpp"
#include "ece/planning/status.hpp"
#include "ece/sensing/contact_sensors.hpp"

using ece::robot::PlanarGripper;
using T = ece::planning::PlannerTraits<PlanarGripper, ece::sensing::TactileSensor,
                                       ece::policy::PaperNoise<2>>;

TEST_CASE("kd-tree k nearest agree with brute force while points are added") {
  ece::planning::NearestNeighbors<7> nn;
  ece::belief::Rng rng(9);
  std::vector<Eigen::Matrix<double, 7, 1>> pts;
  std::vector<std::uint32_t> ids;
  for (int n = 1; n <= 600; ++n) {
    Eigen::Matrix<double, 7, 1> p;
    for (int i = 0; i < 7; ++i) p[i] = ece::belief::uniform01(rng);
    pts.push_back(p);
    nn.add(p);
    if (n % 37 != 0) continue;
    Eigen::Matrix<double, 7, 1> q;
    for (int i = 0; i < 7; ++i) q[i] = ece::belief::uniform01(rng);
    nn.nearestK(q, 10, ids);
    std::vector<int> order(pts.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return (pts[a] - q).norm() < (pts[b] - q).norm(); });
    REQUIRE(ids.size() == std::min<std::size_t>(10, pts.size()));
    for (std::size_t i = 0; i < ids.size(); ++i)
      CHECK(ids[i] == static_cast<std::uint32_t>(order[i]));
  }
}

TEST_CASE("termination condition: zero time, iteration limit, and the reason it stopped") {
  using ece::planning::StopReason;
  ece::planning::PlannerTerminationCondition zero(0.0);
  CHECK(zero.reason() == StopReason::None);
  CHECK(zero());
  CHECK(zero.reason() == StopReason::TimeLimit);
  ece::planning::PlannerTerminationCondition it(100.0, 3);
  CHECK_FALSE(it());
  it.countIteration();
  it.countIteration();
  it.countIteration();
  CHECK(it());
  CHECK(it.reason() == StopReason::IterationLimit);
  it.terminate();  // the first reason stands
  CHECK(it.reason() == StopReason::IterationLimit);
  ece::planning::PlannerTerminationCondition user;
  user.terminate();
  CHECK(user());
  CHECK(ece::planning::stopReasonName(user.reason()) == "terminated");
  CHECK(ece::planning::statusName(ece::planning::PlannerStatus::EXACT_SOLUTION) ==
        "EXACT_SOLUTION");
}

TEST_CASE("termination condition: a watched flag stops it as interrupted") {
  using ece::planning::StopReason;
  std::atomic<bool> flag{false};
  ece::planning::PlannerTerminationCondition ptc(100.0);
  ptc.watch(&flag);
  CHECK_FALSE(ptc());
  flag = true;
  CHECK(ptc());
  CHECK(ptc.reason() == StopReason::Interrupted);
  CHECK(ece::planning::stopReasonName(ptc.reason()) == "interrupted");
  flag = false;  // once stopped it stays stopped, for the first reason
  CHECK(ptc());
  CHECK(ptc.reason() == StopReason::Interrupted);
  ece::planning::PlannerTerminationCondition unwatched(100.0);
  unwatched.watch(&flag);
  unwatched.watch(nullptr);
  flag = true;
  CHECK_FALSE(unwatched());
}

namespace {
ece::planning::Vertex<T> vertexAt(Eigen::Vector2d q, double d_sigma, bool contact) {
  ece::planning::Vertex<T> v;
  v.belief.particles.resize(1);
  v.belief.particles[0].q = q;
  if (contact) {
    ece::belief::ContactPoint c;
    c.body = 1;
    c.obstacle = 0;
    c.surface = 0;
    c.normal = ece::geometry::Vec3::UnitY();
    c.point = ece::geometry::Vec3(q.x(), q.y() - 0.75, 0.5);
    v.belief.particles[0].contacts.push_back(c);
  }
  v.belief.mean = q;
  v.d_sigma = d_sigma;
  return v;
}
}  // namespace

TEST_CASE("nearest neighbour trades uncertainty against distance with gamma") {
  PlanarGripper g;
  auto scene = ece::test::tableScene();
  T::Context ctx(g, scene, {}, {});
  ece::planning::PlanningProblem<Eigen::Vector2d> prob;
  ece::planning::Tree<T> tree;
  tree.add(vertexAt({0.0, 0.0}, 1.0, false));  // close but uncertain
  tree.add(vertexAt({0.5, 0.0}, 0.0, false));  // further but certain
  auto pick = [&](double gamma) {
    ece::planning::PlannerSettings s;
    s.gamma_nn = gamma;
    ece::planning::RandomExpand<T> e(ctx, prob, s);
    e.added(tree, 0);
    e.added(tree, 1);
    return e.nearestNeighbour(tree, Eigen::Vector2d(-0.1, 0.0));
  };
  CHECK(pick(0.0) == 0);
  CHECK(pick(0.9) == 1);
  // All d_Σ zero (σ = 0): no 0/0, plain nearest.
  tree[0].d_sigma = 0.0;
  CHECK(pick(0.9) == 0);
}

TEST_CASE("select action: gamma biases toward contact actions") {
  PlanarGripper g;
  auto scene = ece::test::tableScene();
  T::Context ctx(g, scene, {}, {});
  ece::planning::PlanningProblem<Eigen::Vector2d> prob;
  auto count = [&](double gamma, bool contact, ece::policy::ActionType want) {
    ece::planning::PlannerSettings s;
    s.gamma_action = gamma;
    ece::planning::RandomExpand<T> e(ctx, prob, s);
    ece::belief::Rng rng(1);
    auto v = vertexAt({0.0, -1.75}, 0.0, contact);
    int n = 0;
    for (int i = 0; i < 1000; ++i) n += e.selectAction(v, {1.0, 0.0}, ctx, rng).type == want;
    return n;
  };
  using A = ece::policy::ActionType;
  CHECK(count(0.0, false, A::GuardedMove) == 0);
  CHECK(count(1.0, false, A::GuardedMove) == 1000);
  CHECK(count(0.3, false, A::GuardedMove) == Approx(300).margin(50));
  CHECK(count(0.7, true, A::Slide) == Approx(700).margin(50));
  CHECK(count(0.7, true, A::GuardedMove) == 0);
}

TEST_CASE("nearest neighbour at gamma 0 is the joint-space nearest among many vertices") {
  PlanarGripper g;
  auto scene = ece::test::tableScene();
  T::Context ctx(g, scene, {}, {});
  ece::planning::PlanningProblem<Eigen::Vector2d> prob;
  ece::planning::Tree<T> tree;
  ece::planning::PlannerSettings s;
  s.gamma_nn = 0.0;  // takes the k = 1 shortcut
  ece::planning::RandomExpand<T> e(ctx, prob, s);
  ece::belief::Rng rng(4);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d q(4.0 * ece::belief::uniform01(rng) - 2.0,
                            4.0 * ece::belief::uniform01(rng) - 2.0);
    tree.add(vertexAt(q, ece::belief::uniform01(rng), false));
    e.added(tree, i);
  }
  for (int t = 0; t < 50; ++t) {
    const Eigen::Vector2d x(4.0 * ece::belief::uniform01(rng) - 2.0,
                            4.0 * ece::belief::uniform01(rng) - 2.0);
    int best = 0;
    for (int i = 1; i < 300; ++i)
      if ((tree[i].belief.mean - x).norm() < (tree[best].belief.mean - x).norm()) best = i;
    CHECK(e.nearestNeighbour(tree, x) == best);
  }
}

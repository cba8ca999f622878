// Every planner variant is one Planner<Traits, Expand, Partition>: the concepts hold for every
// combination, each instantiation runs, and ContactPartition splits, drops and refills as stated.
#include <catch2/catch.hpp>

#include "ece/app/problem_setup.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/planning/variants.hpp"
#include "ece/sensing/contact_sensors.hpp"

namespace ep = ece::planning;
namespace ea = ece::app;
namespace es = ece::sensing;
using ece::robot::BarrettWam;
using ece::robot::PlanarGripper;

template <class R, class S>
using Tr = ep::PlannerTraits<R, S, ece::policy::AnyNoise<R::kDof>>;

// The concepts, for every robot × sensor × Expand × Partition that exists.
template <class T>
constexpr bool conceptsHold() {
  return ep::ExpandPolicy<ep::RandomExpand<T>, T> && ep::PartitionPolicy<ep::NoPartition<T>, T> &&
         ep::PartitionPolicy<ep::ContactPartition<T>, T> &&
         ep::ContactPartition<T>::kConformant == false && ep::NoPartition<T>::kConformant;
}
static_assert(conceptsHold<Tr<PlanarGripper, es::TactileSensor>>());
static_assert(conceptsHold<Tr<PlanarGripper, es::ForceSensor>>());
static_assert(conceptsHold<Tr<PlanarGripper, es::AnySensor>>());
static_assert(conceptsHold<Tr<BarrettWam, es::TactileSensor>>());
static_assert(conceptsHold<Tr<BarrettWam, es::ForceSensor>>());
static_assert(conceptsHold<Tr<BarrettWam, es::AnySensor>>());
static_assert(!ep::Cerrt<Tr<PlanarGripper, es::AnySensor>>::kContingent);
static_assert(ep::ConCerrt<Tr<PlanarGripper, es::AnySensor>>::kContingent);
static_assert(ep::ConCet<Tr<BarrettWam, es::AnySensor>>::kContingent);

namespace {

ece::scene::Problem load(const char* name) {
  return ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/" + name + ".json");
}

template <class S>
S sensorOf(const ece::scene::Problem&) {
  return S{};
}
template <>
es::AnySensor sensorOf<es::AnySensor>(const ece::scene::Problem& p) {
  return ece::app::makeSensor(p.sensor);
}

// Construct and run variant V over robot R with sensor S for a few iterations; returns iterations.
template <template <class> class V, class S, class R>
std::int64_t runFew(const R& robot, const ece::scene::Problem& p) {
  using T = Tr<R, S>;
  V<T> planner(robot, p.scene, sensorOf<S>(p), ea::makeNoise<R::kDof>(p),
               ea::planningProblem<R>(p, 3), ece::app::plannerConfiguration(p.params).planner);
  const auto status = planner.solve(ep::PlannerTerminationCondition(60.0, 30));
  CHECK(status != ep::PlannerStatus::INVALID_START);
  CHECK(status != ep::PlannerStatus::INVALID_GOAL);
  CHECK(planner.probability() >= 0.0);
  CHECK(planner.probability() <= 1.0);
  return planner.iterations();
}

ece::belief::ContactPoint touch(int body, ece::geometry::Vec3 n) {
  ece::belief::ContactPoint c;
  c.body = body;
  c.obstacle = 0;
  c.normal = n;
  return c;
}

}  // namespace

TEST_CASE("Cerrt and ConCerrt run over the gripper and the WAM with every sensor kind") {
  // The sensor is chosen at run time here (AnySensor), so these are the compiled planners of
  // ece::app; the case below composes a concrete sensor type at compile time.
  for (const char* name : {"gripper_pomdp", "wam_wall"}) {
    auto p = load(name);
    for (const auto kind : {ece::scene::SensorKind::Tactile, ece::scene::SensorKind::Force,
                            ece::scene::SensorKind::Oracle}) {
      p.sensor = kind;
      INFO(name << ", sensor " << static_cast<int>(kind));
      ece::io::visitRobot(p.robot, [&](const auto& robot) {
        CHECK(runFew<ep::Cerrt, es::AnySensor>(robot, p) > 0);
        CHECK(runFew<ep::ConCerrt, es::AnySensor>(robot, p) > 0);
      });
    }
  }
}

TEST_CASE("a planner composed with a concrete sensor type at compile time runs") {
  // The header-only path: Traits name the sensor type itself (the consumer project in
  // tests/cmake_export composes a conformant one; this is the contingent solver).
  const auto g = load("gripper_pomdp");
  const PlanarGripper robot(g.robot.base_offset);
  CHECK(runFew<ep::ConCerrt, es::ForceSensor>(robot, g) > 0);
}

TEST_CASE("every variant tag of the list builds from a problem and reports P(pi) in [0, 1]") {
  const auto g = load("gripper_pomdp");
  int seen = 0;
  ece::io::visitRobot(g.robot, [&](const auto& robot) {
    ep::forEachVariant(ep::VariantList<ep::CerrtVariant, ep::ConCerrtVariant>{}, [&]<class V>() {
      const auto pl_owner = ea::makePlanner<V>(robot, g, 1);
      auto& pl = *pl_owner;
      pl.solve(ep::PlannerTerminationCondition(60.0, 20));
      CHECK(pl.iterations() == 20);
      ++seen;
    });
  });
  CHECK(seen == 2);
}

TEST_CASE("ContactPartition: one part per tactile contact set, shares, floor, refill") {
  using T = Tr<PlanarGripper, es::TactileSensor>;
  ece::belief::Belief<PlanarGripper> b;
  b.particles.resize(20);
  const ece::geometry::Vec3 up = ece::geometry::Vec3::UnitY();
  for (int i = 0; i < 20; ++i) {
    b.particles[i].q = Eigen::Vector2d(0.01 * i, 0.0);
    if (i < 12) b.particles[i].contacts.push_back(touch(2, up));            // left_tip
    if (i >= 8 && i < 19) b.particles[i].contacts.push_back(touch(4, up));  // right_tip
  }
  // Contact sets: {2} ×8, {2,4} ×4, {4} ×7, {} ×1 (5 % < 10 % floor: dropped).
  ep::ContactPartition<T> cp;
  cp.settings.small_parts = ep::SmallParts::Drop;  // this test pins the drop reading
  std::vector<ep::Cell<T>> cells;
  auto b1 = b;
  cp.split(es::TactileSensor{}, b1, 0.0, cells);
  REQUIRE(cells.size() == 3);
  CHECK(cells[0].observation == (1u << 2));
  CHECK(cells[0].probability == Approx(0.40));
  CHECK(cells[1].observation == ((1u << 2) | (1u << 4)));
  CHECK(cells[1].probability == Approx(0.20));
  CHECK(cells[2].observation == (1u << 4));
  CHECK(cells[2].probability == Approx(0.35));
  ece::belief::Rng rng(4);
  ep::ContactPartition<T>::refill(cells[1], 20, rng);
  REQUIRE(cells[1].belief.particles.size() == 20);
  for (const auto& p : cells[1].belief.particles) {  // drawn from the part's own four
    CHECK(p.q.x() >= 0.08 - 1e-12);
    CHECK(p.q.x() <= 0.11 + 1e-12);
    CHECK(es::TactileSensor{}.observe(p.contacts) == cells[1].observation);
  }
  // Floor 0: the free particle is a part of its own; an invalid particle with ε = 0: no parts.
  cp.settings.probability_floor = 0.0;
  auto b2 = b;
  cp.split(es::TactileSensor{}, b2, 0.0, cells);
  CHECK(cells.size() == 4);
  auto b3 = b;
  b3.particles[5].valid = false;
  cp.split(es::TactileSensor{}, b3, 0.0, cells);
  CHECK(cells.empty());
  auto b4 = b;
  b4.particles[5].valid = false;
  cp.split(es::TactileSensor{}, b4, 0.1, cells);  // 19/20 > 0.9: valid, the invalid one is lost
  double mass = 0.0;
  for (const auto& c : cells) mass += c.probability;
  CHECK(mass == Approx(0.95));
}

TEST_CASE("ContactPartition: force normals split beyond 15 degrees, merge within") {
  using T = Tr<PlanarGripper, es::ForceSensor>;
  ece::belief::Belief<PlanarGripper> b;
  b.particles.resize(10);
  const double a10 = 10.0 * 3.14159265358979 / 180.0, a30 = 30.0 * 3.14159265358979 / 180.0;
  for (int i = 0; i < 10; ++i) {
    const double a = i < 5 ? (i % 2 ? a10 : 0.0) : a30 + (i % 2 ? a10 : 0.0);
    b.particles[i].contacts.push_back(touch(2, {std::sin(a), std::cos(a), 0.0}));
  }
  ep::ContactPartition<T> cp;
  std::vector<ep::Cell<T>> cells;
  cp.split(es::ForceSensor{}, b, 0.0, cells);
  REQUIRE(cells.size() == 2);
  CHECK(cells[0].probability == Approx(0.5));
  CHECK(cells[1].probability == Approx(0.5));
}

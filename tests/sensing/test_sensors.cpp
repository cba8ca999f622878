// Contact sensor models (tactile, force with 15°, oracle) and belief validity (Eq. 1).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "ece/app/problem_setup.hpp"
#include "ece/robot/planar_gripper.hpp"
#include "ece/sensing/any_sensor.hpp"
#include "ece/sensing/contact_sensors.hpp"
#include "ece/sensing/sensor_model.hpp"

using ece::belief::ContactList;
using ece::belief::ContactPoint;
using ece::geometry::Vec3;

namespace {
ContactPoint contact(int body, int obstacle, int surface, double angle_deg) {
  ContactPoint c;
  c.body = body;
  c.obstacle = obstacle;
  c.surface = surface;
  const double a = angle_deg * std::numbers::pi / 180.0;
  c.normal = Vec3(std::sin(a), std::cos(a), 0.0);
  return c;
}
ContactList list(std::initializer_list<ContactPoint> cs) {
  ContactList l;
  for (const auto& c : cs) l.push_back(c);
  return l;
}
}  // namespace

TEST_CASE("tactile sensor observes which sensor bodies touch, nothing else") {
  ece::sensing::TactileSensor s;
  const auto a = s.observe(list({contact(1, 0, 0, 0)}));
  const auto b = s.observe(list({contact(1, 4, 7, 60)}));  // other obstacle and normal
  const auto c = s.observe(list({contact(1, 0, 0, 0), contact(3, 0, 0, 0)}));
  CHECK(s.same(a, b));
  CHECK_FALSE(s.same(a, c));
  CHECK_FALSE(s.same(a, s.observe(ContactList{})));
  CHECK(s.toJson(c)["bodies"] == nlohmann::ordered_json::array({1, 3}));
}

TEST_CASE("force sensor separates normals more than 15 degrees apart") {
  ece::sensing::ForceSensor s;
  const auto a = s.observe(list({contact(1, 0, 0, 0)}));
  CHECK(s.same(a, s.observe(list({contact(1, 2, 5, 10)}))));
  CHECK(s.same(a, s.observe(list({contact(1, 2, 5, 14.9)}))));
  CHECK_FALSE(s.same(a, s.observe(list({contact(1, 0, 0, 15.1)}))));
  CHECK_FALSE(s.same(a, s.observe(list({contact(2, 0, 0, 0)}))));
  CHECK_FALSE(s.same(a, s.observe(list({contact(1, 0, 0, 0), contact(2, 0, 0, 0)}))));
}

TEST_CASE("oracle sensor tells environment surfaces apart even with equal normals") {
  ece::sensing::OracleSensor s;
  const auto a = s.observe(list({contact(1, 0, 3, 0)}));
  CHECK(s.same(a, s.observe(list({contact(1, 0, 3, 5)}))));
  CHECK_FALSE(s.same(a, s.observe(list({contact(1, 1, 4, 0)}))));  // table vs block top
  CHECK_FALSE(s.same(a, s.observe(list({contact(2, 0, 3, 0)}))));
  // no listed surface: keyed by obstacle
  const auto o = s.observe(list({contact(1, 6, -1, 0)}));
  CHECK(s.toJson(o)["contacts"][0]["obstacle"] == 6);
}

TEST_CASE("AnySensor follows the problem's sensor kind") {
  auto force = ece::app::makeSensor(ece::scene::SensorKind::Force);
  CHECK(std::string(force.name()) == "force");
  CHECK_FALSE(force.same(force.observe(list({contact(1, 0, 0, 0)})),
                         force.observe(list({contact(1, 0, 0, 30)}))));
  auto tactile = ece::app::makeSensor(ece::scene::SensorKind::Tactile);
  CHECK(tactile.same(tactile.observe(list({contact(1, 0, 0, 0)})),
                     tactile.observe(list({contact(1, 0, 0, 30)}))));
}

TEST_CASE("validity: fraction of valid particles above 1 - eps, one observation when conformant") {
  using P = ece::belief::Particle<ece::robot::PlanarGripper>;
  std::vector<P> ps(10);
  ece::sensing::TactileSensor s;
  auto check = [&](double eps, bool conf) {
    return ece::sensing::checkValidity<ece::sensing::TactileSensor, P>(ps, s, eps, conf).valid;
  };
  CHECK(check(0.0, true));
  ps[3].valid = false;
  CHECK_FALSE(check(0.0, true));  // ε = 0: all must be valid
  CHECK(check(0.2, true));        // 9/10 > 0.8
  ps[4].valid = false;
  CHECK_FALSE(check(0.2, true));  // 8/10 is not > 0.8
  ps[3].valid = ps[4].valid = true;
  ps[5].contacts.push_back(contact(1, 0, 0, 0));
  CHECK_FALSE(check(0.0, true));  // mixed contact states: not conformant
  CHECK(check(0.0, false));
}

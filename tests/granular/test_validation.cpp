// World-level validation against closed forms (docs/granular.md, "Validation").
#include <catch2/catch.hpp>

#include <random>
#include "ece/granular/world.hpp"

using namespace ece::granular;

namespace {
Material ballMaterial(double e, double mu, double mu_r, double kappa = 0.4) {
  Material m = tennisBall(0.06, 0.027, kappa);
  m.restitution = e;
  m.friction = mu;
  m.rolling_friction = mu_r;
  m.spinning_friction = mu_r;
  return m;
}
}  // namespace

TEST_CASE("drop: first apex is e^2 h after calibration", "[granular]") {
  // Gravity keeps acting during the ~4.5 ms contact, which costs the slow rebound of e = 0.37
  // about 3 % of its height (g t_c / (e v) = 0.044 / 1.16); the fast rebounds are within 2 %.
  for (double e : {0.72, 0.576, 0.37}) {
    // Calibrated at the impact speed sqrt(2 g h); the speed dependence is tested below.
    World w({.rule = CombineRule::Physical, .max_impact_speed = 3.2, .calibration_speed = 3.13});
    const int m = w.addMaterial(ballMaterial(e, 0.5, 0.0));
    w.addHalfSpace({0, 0, 0}, {0, 0, 1}, m);
    const double r = 0.027, h = 0.5;
    w.addGrain({0, 0, r + h}, r, m);
    w.finalize();
    CHECK(w.pair(m, m).realised_e == Approx(e).epsilon(1e-4));
    bool bounced = false;
    double apex = 0;
    while (w.time() < 2.0) {
      w.step();
      const auto& s = w.grains()[0];
      if (!bounced && s.v.z() > 0) bounced = true;
      if (bounced) {
        apex = std::max(apex, s.x.z() - r);
        if (s.v.z() < 0) break;
      }
    }
    INFO("e " << e << " apex " << apex << " expected " << e * e * h);
    CHECK(apex == Approx(e * e * h).epsilon(e > 0.5 ? 0.02 : 0.04));
  }
}

TEST_CASE("Hertz impact: peak overlap and contact time within 1 %", "[granular]") {
  Material ball = ballMaterial(1.0, 0.0, 0.0), rigid = rigidSurface();
  rigid.youngs_modulus = 1e15;
  rigid.restitution = 1.0;
  const auto expect =
      hertzImpact(combine(ball, rigid, CombineRule::Physical).e_star, 0.027, 0.06, 1.0);
  World w({.rule = CombineRule::Physical, .gravity = Vec3::Zero(), .dt = expect.duration / 200});
  const int mb = w.addMaterial(ball), mr = w.addMaterial(rigid);
  w.addHalfSpace({0, 0, 0}, {0, 0, 1}, mr);
  w.addGrain({0, 0, 0.027}, 0.027, mb, {0, 0, -1});
  w.finalize();
  double peak = 0, t_on = -1, t_off = -1;
  while (w.time() < 0.02 && t_off < 0) {
    w.step();
    const double d = 0.027 - w.grains()[0].x.z();
    if (d > 0 && t_on < 0) t_on = w.time() - w.dt();
    if (d <= 0 && t_on >= 0) t_off = w.time();
    peak = std::max(peak, d);
  }
  CHECK(peak == Approx(expect.max_overlap).epsilon(0.01));
  CHECK(t_off - t_on == Approx(expect.duration).epsilon(0.01));
  CHECK(w.grains()[0].v.z() == Approx(1.0).epsilon(0.002));
}

TEST_CASE("COR in the world is the same at 0.1, 1 and 3 m/s", "[granular]") {
  for (double v : {0.1, 1.0, 3.0}) {
    World w({.rule = CombineRule::Physical, .gravity = Vec3::Zero(), .max_impact_speed = 3.0});
    const int m = w.addMaterial(ballMaterial(0.37, 0.5, 0.0));
    w.addHalfSpace({0, 0, 0}, {0, 0, 1}, m);
    w.addGrain({0, 0, 0.0271}, 0.027, m, {0, 0, -v});
    w.advance(0.05);
    CHECK(w.grains()[0].v.z() / v == Approx(0.37).epsilon(0.02));
  }
}

TEST_CASE("sliding turns into rolling at v0 / (1 + kappa)", "[granular]") {
  for (double kappa : {0.4, 0.55}) {
    World w({.rule = CombineRule::Physical, .max_impact_speed = 1.0});
    const int m = w.addMaterial(ballMaterial(0.5, 0.5, 0.0, kappa));
    w.addHalfSpace({0, 0, 0}, {0, 0, 1}, m);
    const double r = 0.027;
    w.addGrain({0, 0, r - 0.06 * 9.81 / 2e4 * 0}, r, m, {1, 0, 0});
    double t_roll = -1;
    while (w.time() < 0.4) {
      w.step();
      const auto& s = w.grains()[0];
      if (t_roll < 0 && std::abs(s.v.x() - s.w.y() * r) < 1e-3) t_roll = w.time();
    }
    const auto& s = w.grains()[0];
    CHECK(s.v.x() == Approx(1.0 / (1 + kappa)).epsilon(0.005));
    CHECK(s.w.y() * r == Approx(s.v.x()).epsilon(0.005));
    // t* = 2 v0 kappa / ((1 + kappa) mu g)... for kappa 0.4: 2 v0 / (7 mu g) = 0.0582 s
    CHECK(t_roll == Approx(kappa / (1 + kappa) * 1.0 / (0.5 * 9.81)).epsilon(0.05));
  }
}

TEST_CASE("rolling resistance decelerates at mu_r g / (1 + kappa)", "[granular]") {
  SECTION("physical, dimensionless mu_r") {
    World w({.rule = CombineRule::Physical, .max_impact_speed = 1.0});
    const int m = w.addMaterial(ballMaterial(0.5, 0.5, 0.037));
    w.addHalfSpace({0, 0, 0}, {0, 0, 1}, m);
    w.addGrain({0, 0, 0.027}, 0.027, m, {1, 0, 0}, {0, 1 / 0.027, 0});
    w.advance(0.2);
    const double v1 = w.grains()[0].v.x(), t1 = w.time();
    w.advance(1.0);
    const double a = (v1 - w.grains()[0].v.x()) / (w.time() - t1);
    CHECK(a == Approx(0.037 * 9.81 / 1.4).epsilon(0.03));
  }
  SECTION("pybullet lever arm 0.001 m on both bodies") {
    World w({.rule = CombineRule::PyBullet, .max_impact_speed = 1.0});
    const int b = w.addMaterial(tennisBall(0.06)), t = w.addMaterial(rigidSurface());
    w.addHalfSpace({0, 0, 0}, {0, 0, 1}, t);
    w.addGrain({0, 0, 0.027}, 0.027, b, {1, 0, 0}, {0, 1 / 0.027, 0});
    w.advance(0.2);
    const double v1 = w.grains()[0].v.x(), t1 = w.time();
    w.advance(1.0);
    const double a = (v1 - w.grains()[0].v.x()) / (w.time() - t1);
    CHECK(a == Approx(0.259).epsilon(0.03));  // Bullet measured 0.259 m/s^2 (docs/granular.md)
  }
}

TEST_CASE("energy is conserved with e = 1 and mu = 0 (bounded drift)", "[granular]") {
  World w({.rule = CombineRule::Physical, .gravity = Vec3::Zero(), .max_impact_speed = 2.0});
  const int m = w.addMaterial(ballMaterial(1.0, 0.0, 0.0));
  const double L = 0.3, r = 0.027;
  for (int k = 0; k < 3; ++k) {
    Vec3 nrm = Vec3::Zero();
    nrm[k] = 1;
    w.addHalfSpace(Vec3::Zero(), nrm, m);
    w.addHalfSpace(Vec3::Constant(L), -nrm, m);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(r + 0.001, L - r - 0.001), vel(-1, 1);
  while (w.grains().size() < 30) {
    Vec3 x(u(rng), u(rng), u(rng));
    bool ok = true;
    for (auto& s : w.grains()) ok &= (s.x - x).norm() > 2 * r + 0.001;
    if (ok) w.addGrain(x, r, m, Vec3(vel(rng), vel(rng), vel(rng)));
  }
  w.finalize();
  const double e0 = w.kineticEnergy();
  double worst = 0;
  while (w.time() < 3.0) {
    w.step();
    if (w.contactCount() == 0) worst = std::max(worst, std::abs(w.kineticEnergy() / e0 - 1));
  }
  INFO("contacts " << w.newContacts() << " worst drift " << worst);
  CHECK(w.newContacts() > 1000);
  CHECK(worst < 1e-3);
}

TEST_CASE("momentum is conserved in head-on and oblique collisions", "[granular]") {
  for (double b_off : {0.0, 0.02}) {
    World w({.rule = CombineRule::Physical, .gravity = Vec3::Zero(), .max_impact_speed = 2.0});
    const int m = w.addMaterial(ballMaterial(0.5, 0.5, 0.05));
    w.addGrain({0, 0, 0}, 0.027, m, {1, 0, 0}, {0, 0, 3});
    w.addGrain({0.06, b_off, 0}, 0.03, m, {-0.5, 0, 0});
    auto momenta = [&] {
      const auto& s = w.grains();
      Vec3 p = Vec3::Zero(), xc = Vec3::Zero();
      double mt = 0;
      for (auto& q : s) {
        p += q.mass * q.v;
        xc += q.mass * q.x;
        mt += q.mass;
      }
      xc /= mt;
      Vec3 l = Vec3::Zero();
      for (auto& q : s) l += q.mass * (q.x - xc).cross(q.v) + q.inertia * q.w;
      return std::pair{p, l};
    };
    auto [p0, l0] = momenta();
    w.advance(0.1);
    auto [p1, l1] = momenta();
    CHECK(w.newContacts() == 1);
    CHECK((p1 - p0).norm() < 1e-12 * p0.norm() + 1e-15);
    CHECK((l1 - l0).norm() < 1e-9 * (l0.norm() + 1e-3));
    if (b_off > 0) CHECK(std::abs(w.grains()[1].v.y()) > 1e-3);  // really oblique
  }
}

TEST_CASE("settled pile: at rest, floor carries N m g", "[granular]") {
  const int n_balls = 20;
  World w({.rule = CombineRule::Physical, .max_impact_speed = 2.0});
  const int b = w.addMaterial(ballMaterial(0.5, 0.5, 0.05));
  Material slick = rigidSurface("slick");
  slick.friction = 0.0;
  slick.rolling_friction = slick.spinning_friction = 0.0;
  const int wall = w.addMaterial(slick);
  const int table = w.addMaterial(rigidSurface("table"));
  const int floor = w.addHalfSpace({0, 0, 0}, {0, 0, 1}, table);
  const double s = 0.15;
  w.addHalfSpace({0, 0, 0}, {1, 0, 0}, wall);
  w.addHalfSpace({s, 0, 0}, {-1, 0, 0}, wall);
  w.addHalfSpace({0, 0, 0}, {0, 1, 0}, wall);
  w.addHalfSpace({0, s, 0}, {0, -1, 0}, wall);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.028, s - 0.028), z(0.03, 0.3);
  while (static_cast<int>(w.grains().size()) < n_balls) {
    Vec3 x(u(rng), u(rng), z(rng));
    bool ok = true;
    for (auto& q : w.grains()) ok &= (q.x - x).norm() > 0.056;
    if (ok) w.addGrain(x, 0.027, b);
  }
  w.advance(3.0);
  const double weight = n_balls * w.grains()[0].mass * 9.81;
  CHECK(w.kineticEnergy() < 1e-7);
  CHECK(w.body(floor).force.z() == Approx(-weight).epsilon(1e-3));
  double max_overlap = 0;
  for (auto& q : w.grains()) max_overlap = std::max(max_overlap, 0.027 - q.x.z());
  CHECK(max_overlap < 0.01 * 0.027);
  std::vector<Vec3> before;
  for (auto& q : w.grains()) before.push_back(q.x);
  w.advance(2.0);
  double creep = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
    creep = std::max(creep, (w.grains()[i].x - before[i]).norm());
  CHECK(creep < 1e-5);
}

// Rigid multi-sphere clumps: mass properties, presets' shape error, rigid-body dynamics
// (docs/granular.md, "Clumps").
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "ece/granular/clump_presets.hpp"
#include "ece/granular/world.hpp"

using namespace ece::granular;

namespace {
constexpr double kPi = std::numbers::pi;

Material objectMaterial(double e, double mu, double mu_r) {
  Material m;
  m.name = "object";
  m.youngs_modulus = 5e6;
  m.poisson_ratio = 0.45;
  m.restitution = e;
  m.friction = mu;
  m.rolling_friction = mu_r;
  m.spinning_friction = mu_r;
  return m;
}

Material floorMaterial(double mu, double mu_r = 0.0) {
  Material m = rigidSurface("floor");
  m.friction = mu;
  m.rolling_friction = mu_r;  // the physical rule combines sqrt(mu_rA mu_rB): both need it
  m.spinning_friction = mu_r;
  return m;
}

// The cylinder's axis is the principal axis of the smallest moment (column 0, ascending).
Eigen::Quaterniond axisTo(const Vec3& dir) {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), dir);
}

double totalEnergy(const World& w) {
  double e = w.kineticEnergy();
  for (const Clump& c : w.clumps()) e -= c.mass * w.options().gravity.dot(c.x);
  return e;
}
}  // namespace

TEST_CASE("union mass properties: one ball and two overlapping balls", "[granular][clump]") {
  const double r = 0.027;
  const MassProperties one = unionMassProperties({{Vec3(0.001, 0.002, 0.003)}, {r}});
  const double v = 4.0 / 3.0 * kPi * r * r * r;
  CHECK(one.volume == Approx(v).epsilon(2e-5));
  CHECK((one.center - Vec3(0.001, 0.002, 0.003)).norm() < 1e-12);
  for (int k = 0; k < 3; ++k) CHECK(one.inertia(k, k) == Approx(0.4 * v * r * r).epsilon(1e-4));
  CHECK(std::abs(one.inertia(0, 1)) < 1e-6 * one.inertia(0, 0));
  // Overlap counted once: V = 2 V_ball - lens, lens = pi (4r + d)(2r - d)^2 / 12.
  const double d = 0.03;
  const MassProperties two = unionMassProperties({{Vec3(0, 0, 0), Vec3(d, 0, 0)}, {r, r}});
  const double lens = kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  CHECK(two.volume == Approx(2 * v - lens).epsilon(2e-5));
  CHECK(two.center.x() == Approx(0.5 * d).epsilon(1e-9));
}

TEST_CASE("presets: ball counts and shape error as stated", "[granular][clump]") {
  // The figures docs/granular.md states, to the digits it states them.
  struct Row {
    const char* name;
    int spheres;
    double volume, inertia, hausdorff_mm;
  };
  for (const Row& row :
       {Row{"cylinder", 35, -0.102, 0.088, 3.07}, Row{"apple", 7, -0.035, 0.025, 1.08},
        Row{"lime", 5, -0.029, 0.020, 0.84}, Row{"tennis_ball", 1, 0.0, 0.0, 0.0}}) {
    INFO(row.name);
    const ObjectPreset o = objectPreset(row.name);
    const ShapeError e = shapeError(o.shape, o.solid);
    CHECK(e.spheres == row.spheres);
    CHECK(e.volume_error == Approx(row.volume).margin(0.0006));
    CHECK(e.inertia_error == Approx(row.inertia).margin(0.0006));
    CHECK(e.hausdorff * 1e3 == Approx(row.hausdorff_mm).margin(0.006));
    CHECK(e.protrusion < 1e-9);  // inscribed: the Hausdorff figure is exact for the samples
  }
}

TEST_CASE("cylinder clump inertia matches the solid within the shape error", "[granular][clump]") {
  const ObjectPreset o = cylinderPreset();
  const ClumpModel m = makeClump(o.shape, o.mass, o.name);
  const Vec3 solid = o.solid.inertia(o.mass);  // (I_x, I_y, I_axis)
  const ShapeError e = shapeError(o.shape, o.solid);
  // Principal moments ascending: the axis (0.0000084 vs 0.000009) first, then the two equal ones.
  CHECK(m.inertia[0] == Approx(solid[2]).epsilon(e.inertia_error + 1e-4));
  CHECK(m.inertia[1] == Approx(solid[0]).epsilon(e.inertia_error + 1e-4));
  CHECK(m.inertia[2] == Approx(m.inertia[1]).epsilon(1e-4));
  CHECK(std::abs(std::abs(m.axes.col(0).z()) - 1.0) < 1e-9);  // smallest moment about the axis
  CHECK(e.inertia_error < 0.09);
  CHECK(m.mass / m.volume == Approx(0.045 / (o.solid.volume() * (1 + e.volume_error))));
}

TEST_CASE("cylinder on a 5 degree incline: rolls on its side, stands on its end",
          "[granular][clump]") {
  // The incline is the gravity vector tilted by 5 degrees about y (downhill = +x).
  const double th = 5.0 * kPi / 180.0, g = 9.81;
  const ObjectPreset o = cylinderPreset();
  const ClumpModel m = makeClump(o.shape, o.mass, o.name);
  for (bool lying : {true, false}) {
    INFO((lying ? "lying" : "standing"));
    World w(
        {.rule = CombineRule::Physical, .gravity = Vec3(g * std::sin(th), 0, -g * std::cos(th))});
    const int mat = w.addMaterial(objectMaterial(0.5, 0.5, 0.0));
    const int fl = w.addMaterial(floorMaterial(0.5));
    w.addHalfSpace({0, 0, 0}, {0, 0, 1}, fl);
    const Vec3 x0(0, 0, lying ? 0.020 : 0.025);
    const int c = w.addClump(m, mat, x0, axisTo(lying ? Vec3::UnitY() : Vec3::UnitZ()));
    w.advance(1.0);
    const Clump& cl = w.clump(c);
    if (lying) {
      // rolling without slipping: a = g sin(th) / (1 + I_axis / (m R^2)), v = a t, w R = v
      const double a = g * std::sin(th) / (1 + m.inertia[0] / (m.mass * 0.02 * 0.02));
      CHECK(cl.v.x() == Approx(a * w.time()).epsilon(0.02));
      CHECK(cl.w.y() * 0.02 == Approx(cl.v.x()).epsilon(0.02));
      CHECK(std::abs(cl.v.y()) < 1e-3 * cl.v.x());
    } else {
      CHECK((cl.x - x0).head<2>().norm() < 2e-4);  // static friction holds it (mu 0.5 > tan 5)
      CHECK(cl.v.norm() < 1e-3);
      CHECK((cl.q * Vec3::UnitX()).z() > 0.9999);  // still upright
    }
  }
}

TEST_CASE("dropped clump comes to rest with floor force m g", "[granular][clump]") {
  for (const char* name : {"cylinder", "lime", "apple"}) {
    INFO(name);
    const ObjectPreset o = objectPreset(name);
    const ClumpModel m = makeClump(o.shape, o.mass, o.name);
    World w({.rule = CombineRule::Physical});
    const int mat = w.addMaterial(objectMaterial(0.5, 0.5, 0.05));
    const int fl = w.addMaterial(floorMaterial(0.5, 0.05));
    const int floor = w.addHalfSpace({0, 0, 0}, {0, 0, 1}, fl);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
    w.addClump(m, mat, {0, 0, 0.1}, q, Vec3(0.1, 0, 0), Vec3(2, -1, 3));
    w.advance(3.0);
    CHECK(w.kineticEnergy() < 1e-8);
    CHECK(w.body(floor).force.z() == Approx(-o.mass * 9.81).epsilon(1e-3));
    CHECK(w.body(floor).force.head<2>().norm() < 1e-3 * o.mass * 9.81);
  }
}

TEST_CASE("tumbling clump in free flight conserves energy and angular momentum",
          "[granular][clump]") {
  for (bool gravity : {true, false}) {
    INFO((gravity ? "with gravity" : "no gravity"));
    const ObjectPreset o = cylinderPreset();
    const ClumpModel m = makeClump(o.shape, o.mass, o.name);
    World w({.rule = CombineRule::Physical, .gravity = gravity ? Vec3(0, 0, -9.81) : Vec3::Zero()});
    const int mat = w.addMaterial(objectMaterial(0.5, 0.5, 0.0));
    // spin near the unstable middle axis would be the harshest; a generic axis tumbles
    const int c = w.addClump(m, mat, {0, 0, 1}, Eigen::Quaterniond::Identity(), Vec3(0.3, 0, 2),
                             Vec3(8, 3, 12));
    const double e0 = totalEnergy(w);
    const Vec3 l0 = w.clump(c).L;
    const Vec3 w0 = w.clump(c).w;
    w.advance(2.0);
    CHECK(w.contactCount() == 0);  // members of one clump never touch each other
    CHECK(std::abs(totalEnergy(w) / e0 - 1) < 1e-6);
    CHECK((w.clump(c).L - l0).norm() < 1e-12 * l0.norm());
    CHECK((w.clump(c).w - w0).norm() > 0.1 * w0.norm());  // it does tumble (omega not fixed)
    CHECK(std::abs(w.clump(c).q.norm() - 1) < 1e-12);
  }
}

TEST_CASE("colliding clumps conserve momentum and angular momentum without gravity",
          "[granular][clump]") {
  const ClumpModel cyl = makeClump(cylinderPreset().shape, 0.045, "cylinder");
  const ClumpModel lime = makeClump(limePreset().shape, 0.087, "lime");
  World w({.rule = CombineRule::Physical, .gravity = Vec3::Zero()});
  const int mat = w.addMaterial(objectMaterial(0.5, 0.5, 0.05));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Vec3(0, 1, 1).normalized()));
  w.addClump(cyl, mat, {-0.06, 0.01, 0}, q, Vec3(1, 0, 0), Vec3(0, 0, 5));
  w.addClump(lime, mat, {0.06, -0.005, 0.004}, Eigen::Quaterniond::Identity(), Vec3(-0.5, 0, 0),
             Vec3(3, 0, -2));
  auto momenta = [&] {
    Vec3 p = Vec3::Zero(), l = Vec3::Zero();
    for (const Clump& c : w.clumps()) {
      p += c.mass * c.v;
      l += c.x.cross(c.mass * c.v) + c.L;
    }
    return std::pair{p, l};
  };
  // scales: the totals nearly cancel, so compare with the sums of the magnitudes
  double p_scale = 0, l_scale = 0;
  for (const Clump& c : w.clumps()) {
    p_scale += c.mass * c.v.norm();
    l_scale += c.x.cross(c.mass * c.v).norm() + c.L.norm();
  }
  const auto [p0, l0] = momenta();
  const Vec3 v0 = w.clump(0).v;
  w.advance(0.3);
  const auto [p1, l1] = momenta();
  CHECK(w.newContacts() > 0);
  CHECK((w.clump(0).v - v0).norm() > 0.2);  // they did collide
  CHECK((p1 - p0).norm() < 1e-12 * p_scale);
  CHECK((l1 - l0).norm() < 1e-9 * l_scale);
}

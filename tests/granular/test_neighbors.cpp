// Broad phase and time-step resolution: the Verlet list must not change any trajectory, and
// 20 steps per contact must still resolve the study's contacts (docs/granular.md, "Time step").
#include <catch2/catch.hpp>
#include <random>

#include "ece/granular/world.hpp"

using namespace ece::granular;

namespace {
// 100 balls dropped with random velocities into a box with a moving kinematic paddle: many
// contacts, fast movers (frequent list rebuilds) and sphere-body contacts.
std::vector<Grain> runBox(WorldOptions o, long* rebuilds = nullptr) {
  o.rule = CombineRule::PyBullet;
  World w(o);
  const int ball = w.addMaterial(tennisBall(0.06)), surf = w.addMaterial(rigidSurface());
  const double L = 0.3, r = 0.027;
  w.addHalfSpace(Vec3::Zero(), Vec3::UnitZ(), surf);
  for (int k = 0; k < 2; ++k) {
    Vec3 nrm = Vec3::Zero();
    nrm[k] = 1;
    w.addHalfSpace(Vec3::Zero(), nrm, surf);
    w.addHalfSpace(Vec3::Constant(L), -nrm, surf);
  }
  const int paddle =
      w.addBox(Vec3(0.05, 0.15, 0.03), Mat3::Identity(), Vec3(0.01, 0.1, 0.03), surf, true);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(r + 0.001, L - r - 0.001), z(r + 0.001, 0.6), vel(-1, 1);
  while (w.grains().size() < 100) {  // 19 % of the volume: random placement terminates
    const Vec3 x(u(rng), u(rng), z(rng));
    bool ok = true;
    for (auto& s : w.grains()) ok &= (s.x - x).norm() > 2 * r + 0.001;
    if (ok) w.addGrain(x, r, ball, Vec3(vel(rng), vel(rng), vel(rng)));
  }
  w.finalize();
  for (int k = 0; k < 15000; ++k) {  // 0.9 s: the balls land and pile up
    const Vec3 c(0.05 + 0.2 * w.time(), 0.15, 0.03);
    w.setKinematicState(paddle, c, Mat3::Identity(), Vec3(0.2, 0, 0), Vec3::Zero());
    w.step();
  }
  if (rebuilds) *rebuilds = w.neighborRebuilds();
  return w.grains();
}
}  // namespace

TEST_CASE("the Verlet list and the grid give bit-identical trajectories", "[granular]") {
  WorldOptions every_step;  // skin 0: rebuilt whenever anything moves, i.e. a sweep per step
  every_step.neighbor_skin = 0.0;
  every_step.grid_threshold = 1000;
  WorldOptions grid;  // default skin, list built by the cell grid
  grid.grid_threshold = 10;
  WorldOptions pairs;  // default skin, list built by all pairs
  pairs.grid_threshold = 1000;
  long r_every = 0, r_grid = 0;
  const auto a = runBox(every_step, &r_every), b = runBox(grid, &r_grid), c = runBox(pairs);
  INFO("rebuilds: skin 0 " << r_every << ", default skin " << r_grid);
  CHECK(r_grid < r_every / 4);  // the skin saves most sweeps
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].x == b[i].x);
    CHECK(a[i].w == b[i].w);
    CHECK(b[i].x == c[i].x);
  }
}

TEST_CASE("20 steps per contact resolve the study's contacts", "[granular]") {
  // At dt = t_c(2.5 m/s)/20 the calibrated COR holds within 0.5 % from 0.1 to 2.5 m/s and the
  // peak overlap is within 3 % of the converged value (t_c/1000), for the four study pairs.
  for (double mass : {0.06, 0.18})
    for (bool surface : {false, true}) {
      const Material b = tennisBall(mass);
      const PairParams p0 = combine(b, surface ? rigidSurface() : b, CombineRule::PyBullet);
      const double m1 = b.density * 4.0 / 3.0 * std::numbers::pi * 0.027 * 0.027 * 0.027;
      const double r = surface ? 0.027 : 0.0135, m = surface ? m1 : m1 / 2;
      const double tc = hertzImpact(p0.e_star, r, m, 2.5).duration;
      auto peak = [&](const PairParams& p, double dt, double v, double* e) {
        double d = 0, dd = v, f = 0, dmax = 0;  // same update as simulateNormalCollision
        do {
          dd -= 0.5 * dt * f / m;
          d += dt * dd;
          f = hertzNormalForce(p, r, m, d, dd);
          dd -= 0.5 * dt * f / m;
          dmax = std::max(dmax, d);
        } while (d > 0);
        *e = -dd / v;
        return dmax;
      };
      PairParams coarse = p0, fine = p0;
      calibrateDamping(coarse, r, m, tc / 20);
      calibrateDamping(fine, r, m, tc / 1000);
      for (double v : {0.1, 1.0, 2.5}) {
        double e_c = 0, e_f = 0;
        const double dc = peak(coarse, tc / 20, v, &e_c), df = peak(fine, tc / 1000, v, &e_f);
        INFO("mass " << mass << " surface " << surface << " v " << v);
        CHECK(e_c == Approx(p0.restitution).epsilon(0.005));
        CHECK(dc == Approx(df).epsilon(0.03));
      }
    }
}

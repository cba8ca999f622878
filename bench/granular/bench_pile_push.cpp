// Same pile push in our DEM and in Bullet (PyBullet-like settings), side by side.
//
// Scene per N: 180 g balls (r 27 mm) dropped into the §7 frame, settle 1.5 s, frame removed,
// settle 0.5 s, then the 15 deg shovel slides 0.3 m at 0.1 m/s (3 s): 5 s simulated in all.
// Bullet: btDiscreteDynamicsWorld, 1/240 s, 50 solver iterations, restitution/friction/rolling/
// spinning as PyBullet body parameters, damping 0.04, deactivation off. Ours: automatic dt.
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "ece/granular/pile.hpp"
#include "ece/granular/shovel.hpp"

#ifdef ECE_HAVE_BULLET
#include <btBulletDynamicsCommon.h>
#endif

using namespace ece::granular;

namespace {
constexpr double kSettle1 = 1.5, kSettle2 = 0.5, kSlide = 3.0, kSpeed = 0.1;

struct Outcome {
  double wall = 0, sim = 0;
  long sphere_steps = 0;
  double mean_x = 0;  ///< mean ball x at the end (a crude "same outcome" check)
  int on_hand = 0;
};

struct Setup {
  int n;
  std::vector<Vec3> start;
};

Outcome runOurs(const Setup& s, double dt_scale) {
  WorldOptions o;
  o.rule = CombineRule::PyBullet;
  o.linear_damping = o.angular_damping = 0.04;
  o.max_impact_speed = 2.5;
  World probe(o);
  {
    const int b = probe.addMaterial(tennisBall(0.18)), t = probe.addMaterial(rigidSurface());
    probe.addHalfSpace(Vec3::Zero(), Vec3::UnitZ(), t);
    probe.addGrain(Vec3(0, 0, 1), 0.027, b);
    probe.finalize();
    o.dt = probe.dt() * dt_scale;
  }
  World w(o);
  const int ball = w.addMaterial(tennisBall(0.18)), surf = w.addMaterial(rigidSurface());
  PileSpec spec;
  spec.balls = s.n;
  PileScene scene = buildScene(w, spec, surf);
  Shovel hand(w, surf);
  for (int b : {hand.fingers(), hand.palm(), hand.back()}) w.setEnabled(b, false);
  for (const Vec3& x : s.start) w.addGrain(x, 0.027, ball);
  w.finalize();
  const Vec3 d = scene.approach;
  const Vec3 tip0 = scene.center - d * (scene.side / 2 + 0.06);
  const double yaw = std::atan2(d.y(), d.x());
  const auto t0 = std::chrono::steady_clock::now();
  w.advance(kSettle1);
  for (int f : scene.frame) w.setEnabled(f, false);
  w.advance(kSettle2);
  for (int b : {hand.fingers(), hand.palm(), hand.back()}) w.setEnabled(b, true);
  const long n = std::lround(kSlide / w.dt());
  for (long k = 0; k < n; ++k) {
    hand.update(tip0 + d * (kSpeed * k * w.dt()), yaw, 0.0, d * kSpeed);
    w.step();
  }
  Outcome out;
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.sim = w.time();
  out.sphere_steps = w.steps() * s.n;
  for (const Grain& b : w.grains()) {
    out.mean_x += b.x.x() / s.n;
    out.on_hand += hand.aboveHand(b.x) && b.x.z() > 0.029;
  }
  return out;
}

#ifdef ECE_HAVE_BULLET
Outcome runBullet(const Setup& s) {
  btDefaultCollisionConfiguration cfg;
  btCollisionDispatcher disp(&cfg);
  btDbvtBroadphase bp;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&disp, &bp, &solver, &cfg);
  world.setGravity(btVector3(0, 0, -9.81));
  world.getSolverInfo().m_numIterations = 50;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  auto add = [&](btCollisionShape* sh, double mass, const btTransform& tr, double e, double mu,
                 double roll) {
    shapes.emplace_back(sh);
    states.emplace_back(new btDefaultMotionState(tr));
    btVector3 inertia(0, 0, 0);
    if (mass > 0) sh->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo ci(mass, states.back().get(), sh, inertia);
    bodies.emplace_back(new btRigidBody(ci));
    btRigidBody* b = bodies.back().get();
    b->setRestitution(e);
    b->setFriction(mu);
    b->setRollingFriction(roll);
    b->setSpinningFriction(roll);
    b->setActivationState(DISABLE_DEACTIVATION);
    if (mass > 0) b->setDamping(0.04, 0.04);
    world.addRigidBody(b);
    return b;
  };
  btTransform id;
  id.setIdentity();
  add(new btStaticPlaneShape(btVector3(0, 0, 1), 0), 0, id, 0.8, 0.5, 0.001);
  // Mirror our scene's frame and shovel boxes exactly.
  World geo(WorldOptions{});
  const int surf = geo.addMaterial(rigidSurface());
  PileSpec spec;
  spec.balls = s.n;
  PileScene scene = buildScene(geo, spec, surf);
  Shovel hand(geo, surf);
  auto box_tr = [&](const Body& b) {
    btMatrix3x3 m(b.rotation(0, 0), b.rotation(0, 1), b.rotation(0, 2), b.rotation(1, 0),
                  b.rotation(1, 1), b.rotation(1, 2), b.rotation(2, 0), b.rotation(2, 1),
                  b.rotation(2, 2));
    return btTransform(m, btVector3(b.center.x(), b.center.y(), b.center.z()));
  };
  std::vector<btRigidBody*> frame;
  for (int f : scene.frame) {
    const Body& b = geo.body(f);
    frame.push_back(
        add(new btBoxShape(btVector3(b.half_extents.x(), b.half_extents.y(), b.half_extents.z())),
            0, box_tr(b), 0.8, 0.5, 0.001));
  }
  const double r = 0.027, m = 0.18, e = tennisBall(0.18).restitution;
  std::vector<btRigidBody*> balls;
  for (const Vec3& x : s.start) {
    btTransform tr;
    tr.setIdentity();
    tr.setOrigin(btVector3(x.x(), x.y(), x.z()));
    balls.push_back(add(new btSphereShape(r), m, tr, e, 0.5, 0.001));
  }
  const Vec3 d = scene.approach;
  const Vec3 tip0 = scene.center - d * (scene.side / 2 + 0.06);
  const double yaw = std::atan2(d.y(), d.x());
  const double dt = 1.0 / 240.0;
  const auto t0 = std::chrono::steady_clock::now();
  long steps = 0;
  double t = 0;
  auto run = [&](double T) {
    const long n = std::lround(T / dt);
    for (long k = 0; k < n; ++k, ++steps) world.stepSimulation(dt, 0, dt);
    t += n * dt;
  };
  run(kSettle1);
  for (btRigidBody* f : frame) world.removeRigidBody(f);
  run(kSettle2);
  hand.update(tip0, yaw, 0.0);
  std::vector<btRigidBody*> shovel;
  for (int b : {hand.fingers(), hand.palm(), hand.back()}) {
    const Body& bb = geo.body(b);
    btRigidBody* k = add(
        new btBoxShape(btVector3(bb.half_extents.x(), bb.half_extents.y(), bb.half_extents.z())), 0,
        box_tr(bb), 0.8, 0.5, 0.001);
    k->setCollisionFlags(k->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    shovel.push_back(k);
  }
  const long n = std::lround(kSlide / dt);
  for (long k = 0; k < n; ++k, ++steps) {
    hand.update(tip0 + d * (kSpeed * (k + 1) * dt), yaw, 0.0);
    int i = 0;
    for (int b : {hand.fingers(), hand.palm(), hand.back()})
      shovel[static_cast<std::size_t>(i++)]->getMotionState()->setWorldTransform(
          box_tr(geo.body(b)));
    world.stepSimulation(dt, 0, dt);
  }
  t += n * dt;
  Outcome out;
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.sim = t;
  out.sphere_steps = steps * s.n;
  for (btRigidBody* b : balls) {
    const btVector3 p = b->getWorldTransform().getOrigin();
    out.mean_x += p.x() / s.n;
    out.on_hand += hand.aboveHand(Vec3(p.x(), p.y(), p.z())) && p.z() > 0.029;
  }
  for (auto& b : bodies) world.removeRigidBody(b.get());
  return out;
}
#endif
}  // namespace

int main() {
  std::printf("pile push: settle %.1f s + %.1f s, slide %.1f s; 180 g balls, shovel 15 deg\n",
              kSettle1, kSettle2, kSlide);
  std::printf("%5s | %-22s | %10s %12s | %10s %12s | %s\n", "N", "engine / step", "ms/sim-s",
              "sphere-st/s", "mean x [m]", "on hand", "ratio (wall per sim-s, ours/Bullet)");
  for (int n : {15, 50, 200}) {
    std::mt19937_64 rng(42);
    PileSpec spec;
    spec.balls = n;
    Setup s{n, dropPositions(spec, frameSide(n), rng)};
    const Outcome ours = runOurs(s, 1.0);
    std::printf("%5d | %-22s | %10.1f %12.3g | %10.3f %12d |\n", n, "ours, t_c/50 (rule)",
                1e3 * ours.wall / ours.sim, ours.sphere_steps / ours.wall, ours.mean_x,
                ours.on_hand);
    // 20-30 steps per contact still resolve it (the COR is calibrated at the step actually used;
    // docs/granular.md, "Time step").
    const Outcome mid = runOurs(s, 50.0 / 30.0);
    std::printf("%5d | %-22s | %10.1f %12.3g | %10.3f %12d |\n", n, "ours, t_c/30",
                1e3 * mid.wall / mid.sim, mid.sphere_steps / mid.wall, mid.mean_x, mid.on_hand);
    const Outcome coarse = runOurs(s, 2.5);
    std::printf("%5d | %-22s | %10.1f %12.3g | %10.3f %12d |\n", n, "ours, t_c/20",
                1e3 * coarse.wall / coarse.sim, coarse.sphere_steps / coarse.wall, coarse.mean_x,
                coarse.on_hand);
#ifdef ECE_HAVE_BULLET
    const Outcome bt = runBullet(s);
    const double per_bt = bt.wall / bt.sim;
    std::printf(
        "%5d | %-22s | %10.1f %12.3g | %10.3f %12d | t_c/50 %.2f, t_c/30 %.2f, t_c/20 %.2f\n", n,
        "Bullet 1/240 s, 50 it", 1e3 * per_bt, bt.sphere_steps / bt.wall, bt.mean_x, bt.on_hand,
        (ours.wall / ours.sim) / per_bt, (mid.wall / mid.sim) / per_bt,
        (coarse.wall / coarse.sim) / per_bt);
#else
    std::printf("%5d | Bullet not built (ECE_HAVE_BULLET off)\n", n);
#endif
  }
  return 0;
}

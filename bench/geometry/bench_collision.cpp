// bench_geometry_collision — our narrow phase against FCL 0.7 on the same shapes and poses.
//
// Per shape pair: 4096 random placed pairs (about half colliding), each query timed over
// repeated passes. FCL runs on pre-built collision objects (setTransform + fcl::collide,
// num_max_contacts 1; enable_contact for the contact variant): its narrow phase only.
#include <chrono>
#include <cstdio>
#include <vector>

#include "ece/geometry/collision.hpp"
#include "random_scenes.hpp"
#ifdef ECE_HAVE_FCL
#include "fcl_shapes.hpp"
#endif

using namespace ece::geometry;
namespace tst = ece::geometry::testing;

namespace {

struct Case {
  Shape a, b;
  Pose Xa, Xb;
};

template <class F>
double nsPerQuery(std::size_t n, F&& f) {
  using clock = std::chrono::steady_clock;
  int passes = 0;
  const auto t0 = clock::now();
  double s = 0.0;
  do {
    for (std::size_t i = 0; i < n; ++i) f(i);
    ++passes;
    s = std::chrono::duration<double>(clock::now() - t0).count();
  } while (s < 0.25);
  return 1e9 * s / (double(passes) * double(n));
}

volatile long sink = 0;

void benchPair(const char* name, int ka, int kb, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Case> cases;
  cases.reserve(4096);
  for (int i = 0; i < 4096; ++i) {
    Case& c = cases.emplace_back();
    c.a = tst::randomShape(rng, ka);
    c.b = tst::randomShape(rng, kb);
    c.Xa = tst::randomPose(rng, 0.45);
    c.Xb = kb == 3 ? tst::randomRigid(rng) : tst::randomPose(rng, 0.45);
    if (kb == 3) c.Xa.translation() = c.Xb * (c.Xa.translation() * 2.0);
  }
  long hits = 0;
  for (auto& c : cases) {
    CollisionResult r;
    hits += collide(c.a, c.Xa, c.b, c.Xb, {}, r);
  }
  double ours[2], theirs[2] = {0, 0};
  for (int contact = 0; contact < 2; ++contact) {
    const CollisionRequest req{.enable_contact = contact == 1};
    ours[contact] = nsPerQuery(cases.size(), [&](std::size_t i) {
      CollisionResult r;
      sink = sink + collide(cases[i].a, cases[i].Xa, cases[i].b, cases[i].Xb, req, r);
    });
  }
#ifdef ECE_HAVE_FCL
  std::vector<fcl::CollisionObjectd> oa, ob;
  oa.reserve(cases.size());
  ob.reserve(cases.size());
  for (auto& c : cases) {
    oa.emplace_back(tst::toFcl(c.a), c.Xa);
    ob.emplace_back(tst::toFcl(c.b), c.Xb);
  }
  long fcl_hits = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    fcl::CollisionRequestd q;
    fcl::CollisionResultd r;
    fcl_hits += fcl::collide(&oa[i], &ob[i], q, r) > 0;
  }
  for (int contact = 0; contact < 2; ++contact) {
    fcl::CollisionRequestd q(1, contact == 1);
    theirs[contact] = nsPerQuery(cases.size(), [&](std::size_t i) {
      oa[i].setTransform(cases[i].Xa);
      ob[i].setTransform(cases[i].Xb);
      fcl::CollisionResultd r;
      sink = sink + (fcl::collide(&oa[i], &ob[i], q, r) > 0);
    });
  }
  std::printf("| %-18s | %5.1f%% | %5.1f%% | %8.1f | %8.1f | %6.2fx | %8.1f | %8.1f | %6.2fx |\n",
              name, 100.0 * hits / cases.size(), 100.0 * fcl_hits / cases.size(), ours[0],
              theirs[0], theirs[0] / ours[0], ours[1], theirs[1], theirs[1] / ours[1]);
#else
  std::printf("| %-18s | %5.1f%% | %8.1f | %8.1f |\n", name, 100.0 * hits / cases.size(), ours[0],
              ours[1]);
#endif
}

}  // namespace

int main() {
#ifdef ECE_HAVE_FCL
  std::printf("ns/query; ratio = throughput ours / FCL (= FCL ns / our ns)\n");
  std::printf(
      "| pair               | hit ece | hit fcl | bool ece | bool fcl |  ratio | "
      "cont ece | cont fcl |  ratio |\n");
  std::printf(
      "|--------------------|--------:|--------:|---------:|---------:|-------:|"
      "---------:|---------:|-------:|\n");
#else
  std::printf("FCL absent (ECE_HAVE_FCL off): timing ece only, ns/query\n");
  std::printf("| pair               |   hit  |  boolean |  contact |\n");
#endif
  benchPair("box-box", 1, 1, 1);
  benchPair("sphere-box", 0, 1, 2);
  benchPair("capsule-box", 2, 1, 3);
  benchPair("sphere-sphere", 0, 0, 4);
  benchPair("capsule-capsule", 2, 2, 5);
  benchPair("sphere-halfspace", 0, 3, 6);
  benchPair("box-halfspace", 1, 3, 7);
  benchPair("sphere-cylinder", 0, 4, 8);
  benchPair("cylinder-box", 4, 1, 9);
  benchPair("capsule-cylinder", 2, 4, 10);
  benchPair("cylinder-cylinder", 4, 4, 11);
  benchPair("cylinder-halfspace", 4, 3, 12);
  return sink == 42 ? 1 : 0;
}

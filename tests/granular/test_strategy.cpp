// the bits the phases gave when they were code, a variant changes what it should, and a bad
// sequence is refused with the step and field named.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>

#include "ece/granular/order.hpp"
#include "ece/granular/strategy.hpp"
#include "ece/granular/study.hpp"

using namespace ece::granular;

namespace {

// FNV-1a over every result field a trial or an order writes, timing fields excepted.
struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= b[k];
      h *= 1099511628211ull;
    }
  }
  void num(double x) { bytes(&x, sizeof x); }
  void num(long x) { bytes(&x, sizeof x); }
  void num(int x) { bytes(&x, sizeof x); }
  void str(const std::string& s) { bytes(s.data(), s.size()); }
  void vec(const Vec3& v) { bytes(v.data(), 3 * sizeof(double)); }
};

std::uint64_t trialHash(const TrialResult& r) {
  Hash h;
  h.num(static_cast<int>(r.roll_success));
  h.num(r.on_hand);
  h.num(r.grasped);
  h.str(r.stop_reason);
  for (double x : {r.slide_distance, r.peak_force, r.dt, r.sim_time, r.settle_1, r.settle_2})
    h.num(x);
  h.num(r.sphere_steps);
  for (const Vec3& x : r.before) h.vec(x);
  for (const Vec3& x : r.after) h.vec(x);
  h.vec(r.hand_tip);
  h.num(r.hand_yaw);
  return h.h;
}

std::uint64_t orderHash(const OrderResult& r) {
  Hash h;
  h.num(r.attempts);
  h.num(r.placed);
  h.num(r.remaining);
  for (const AttemptRecord& a : r.log) {
    h.num(a.held);
    h.num(static_cast<int>(a.placed));
    h.str(a.stop_reason);
    h.num(a.peak_force);
  }
  h.num(r.sim_time);
  h.num(r.sphere_steps);
  return h.h;
}

// Three trials of the studies (heavy free pile, light object-centred beside a wall, light pile
// in a 90 deg corner), positions kept.
TrialConfig studyTrial(const char* study, std::size_t condition) {
  TrialConfig c = makeStudy(study).conditions[condition].config;
  c.keep_positions = true;
  return c;
}

}  // namespace

// The hashes were taken from the phases written as code (commit fc15910), before the strategy
// became a sequence.
TEST_CASE("strategy: the paper's sequence gives the old code's bits", "[granular][strategy]") {
  struct Case {
    const char* study;
    std::size_t condition;
    std::uint64_t seed, hash;
  };
  for (const Case& k :
       {Case{"h1", 2, 1, 0x62e5168bbfebd9bfull}, Case{"h2", 1, 2, 0xdffdd6c7458bdb3full},
        Case{"h3", 3, 3, 0x97d730e3ada49538ull}}) {
    INFO(k.study << " condition " << k.condition);
    const TrialResult r = runTrial(studyTrial(k.study, k.condition), k.seed);
    CHECK(trialHash(r) == k.hash);
  }
  OrderConfig o;  // tennis balls
  o.max_attempts = 3;
  const OrderResult r = runOrder(o, 11);
  CHECK(orderHash(r) == 0x539d78f5988eccf4ull);
}

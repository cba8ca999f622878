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
// became a sequence, in the Release build (g++ 12, -O3). A pile's settling is chaotic: clang 14
// (-O1, sanitizers) settles another pile from the same seed before any step of the strategy runs,
// so the recorded bits bind the compiler they were recorded with; elsewhere the test checks that
// a trial repeats its own bits.
#if defined(__GNUC__) && !defined(__clang__)
constexpr bool kRecordingCompiler = true;
#else
constexpr bool kRecordingCompiler = false;
#endif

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
    if (kRecordingCompiler)
      CHECK(trialHash(r) == k.hash);
    else
      CHECK(trialHash(r) == trialHash(runTrial(studyTrial(k.study, k.condition), k.seed)));
  }
  OrderConfig o;  // tennis balls
  o.max_attempts = 3;
  const OrderResult r = runOrder(o, 11);
  if (kRecordingCompiler)
    CHECK(orderHash(r) == 0x539d78f5988eccf4ull);
  else
    CHECK(orderHash(r) == orderHash(runOrder(o, 11)));
}

TEST_CASE("strategy: the paper's sequence written out equals the parameter form",
          "[granular][strategy]") {
  TrialConfig c = studyTrial("h1", 2);
  const std::uint64_t parameters = trialHash(runTrial(c, 1));  // the sequence built inside
  if (kRecordingCompiler) CHECK(parameters == 0x62e5168bbfebd9bfull);
  c.sequence = paperStrategy(c.speed, c.slide, c.force_limit, c.start_gap, c.wall_stop);
  CHECK(trialHash(runTrial(c, 1)) == parameters);
  // The slide's guards are the push's, and both count one odometer: pushing straight from the
  // landing point (no separate slide) is the same motion, bit for bit.
  c.sequence.steps.erase(c.sequence.steps.begin() + 1);
  CHECK(trialHash(runTrial(c, 1)) == parameters);
}

TEST_CASE("strategy: a guarded slide with a lower force limit stops earlier",
          "[granular][strategy]") {
  // 18 light balls beside a wall, pile-centred. With g++ this seed's push meets 17 N after
  // 6.3 cm; whichever pile a compiler settles, the push's peak exceeds 1 N (1.4-3.1 N on the
  // first trials of seed 3 under g++ and clang), so a 1 N guard stops it, and earlier.
  TrialConfig c = makeStudy("h2").conditions[0].config;
  const std::uint64_t seed = mixSeed(3, 0, 1);
  const TrialResult paper = runTrial(c, seed);
  if (kRecordingCompiler) CHECK(paper.stop_reason == "force");
  const double low_force = 1.0;
  Strategy low = trialStrategy(c);
  for (StrategyStep& s : low.steps)
    if (s.policy == StepPolicy::Slide || s.policy == StepPolicy::GuardedSlide) s.force = low_force;
  c.sequence = low;
  const TrialResult r = runTrial(c, seed);
  CHECK(r.stop_reason == "force");
  CHECK(r.peak_force >= low_force);
  CHECK(r.peak_force < 17.0);
  CHECK(r.slide_distance < paper.slide_distance);
  CHECK(r.settle_2 == paper.settle_2);  // the same pile: the sequence starts after it settled
}

TEST_CASE("strategy: a shorter push ends at its travel, and orders run the sequence too",
          "[granular][strategy]") {
  TrialConfig c = studyTrial("h3", 0);
  Strategy s = trialStrategy(c);
  s.steps[1].travel = s.steps[2].travel = 0.02;  // the hand stops short of the pile
  c.sequence = s;
  const TrialResult r = runTrial(c, 3);
  CHECK(r.stop_reason == "distance");
  CHECK(r.slide_distance >= 0.02);
  CHECK(r.slide_distance < 0.02 + 2 * c.speed * r.dt);
  CHECK(r.grasped == 0);
  OrderConfig o;
  o.aim_sigma = 0.0;
  o.max_attempts = 2;
  o.strategy.sequence = s;
  const OrderResult a = runOrder(o, 5);
  CHECK(a.attempts == 2);
  for (const AttemptRecord& rec : a.log) CHECK(rec.held == 0);
}

TEST_CASE("strategy: a sequence that cannot run is refused with its step and field",
          "[granular][strategy]") {
  const Strategy paper = paperStrategy(0.1, 0.3, 17.0, 0.06, 0.003);
  CHECK_FALSE(checkStrategy(paper));
  auto refused = [](const Strategy& s, int step, const std::string& field) {
    const auto e = checkStrategy(s);
    REQUIRE(e);
    CHECK(e->step == step);
    CHECK(e->field == field);
  };
  refused(Strategy{}, -1, "");
  Strategy s = paper;
  s.steps[2].force = NAN;  // a guarded slide without its contact event
  refused(s, 2, "stop/force");
  s = paper;
  s.steps[1].speed = -0.1;
  refused(s, 1, "speed");
  s = paper;
  s.steps.erase(s.steps.begin() + 4);  // no close: no grasp
  refused(s, -1, "");
  s = paper;
  s.steps.erase(s.steps.begin() + 5);  // a close but no lift after it
  refused(s, -1, "");
  s = paper;
  s.steps.erase(s.steps.begin());  // starts by sliding, not in free space
  refused(s, 0, "policy");
  s = paper;
  s.steps[2].travel = 0.03;  // ends before the slide before it
  refused(s, 2, "stop/travel");
  s = paper;
  s.steps[2].to = Manifold::Free;
  refused(s, 2, "to");
  s = paper;
  std::swap(s.steps[2], s.steps[3]);  // a slide after a grasp action
  refused(s, 3, "policy");
  TrialConfig c;
  c.sequence.steps = {paper.steps[0]};
  CHECK_THROWS_WITH(runTrial(c, 1), Catch::Contains("strategy") && Catch::Contains("slide"));
}

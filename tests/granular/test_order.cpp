// The bin-picking order of paper §7 (granular/order.hpp): accounting and determinism.
#include <catch2/catch.hpp>

#include "ece/granular/order.hpp"
#include "ece/viz/draw_order.hpp"

using namespace ece::granular;

TEST_CASE("order: placed items, surplus dropped back, ends at N", "[granular][order]") {
  OrderConfig c;  // 10 tennis balls, order of 4, bin tilted 5 deg
  for (std::uint64_t seed : {3u, 4u}) {
    INFO("seed " << seed);
    const OrderResult r = runOrder(c, seed);
    REQUIRE(r.complete);
    CHECK(r.placed == c.order);
    CHECK(r.attempts == static_cast<int>(r.log.size()));
    CHECK(r.remaining == c.items - c.order);
    int placed = 0;
    for (const AttemptRecord& a : r.log) {
      // held items are placed exactly when they fit into what the order still needs
      CHECK(a.placed == (a.held > 0 && placed + a.held <= c.order));
      if (a.placed) placed += a.held;
    }
    CHECK(placed == c.order);
    CHECK(r.log.back().placed);  // the order ends on the attempt that completes it
  }
}

TEST_CASE("order: same seed gives the same attempts, another seed another order",
          "[granular][order]") {
  OrderConfig c;
  c.max_attempts = 6;
  const OrderResult a = runOrder(c, 11), b = runOrder(c, 11), d = runOrder(c, 12);
  REQUIRE(a.log.size() == b.log.size());
  for (std::size_t k = 0; k < a.log.size(); ++k) {
    CHECK(a.log[k].held == b.log[k].held);
    CHECK(a.log[k].peak_force == b.log[k].peak_force);
  }
  CHECK(a.sphere_steps == b.sphere_steps);
  bool differs = a.log.size() != d.log.size() || a.sphere_steps != d.sphere_steps;
  CHECK(differs);
}

TEST_CASE("order: max_attempts bounds an order that cannot be filled", "[granular][order]") {
  OrderConfig c;
  c.aim_sigma = 0.0;
  c.strategy.slide = 0.01;  // the hand never reaches the pile
  c.max_attempts = 3;
  const OrderResult r = runOrder(c, 5);
  CHECK(r.attempts == 3);
  CHECK_FALSE(r.complete);
  CHECK(r.placed == 0);
  CHECK(r.remaining == c.items);
}

TEST_CASE("order pictures: one per attempt, same attempts as without, every sphere drawn",
          "[granular][order]") {
  OrderConfig c;
  c.max_attempts = 3;
  const OrderResult plain = runOrder(c, 11), pic = runOrder(c, 11, true);
  CHECK(plain.pictures.empty());
  REQUIRE(pic.pictures.size() == pic.log.size());
  REQUIRE(pic.log.size() == plain.log.size());
  CHECK(pic.sphere_steps == plain.sphere_steps);
  for (std::size_t k = 0; k < pic.log.size(); ++k) {
    CHECK(pic.log[k].peak_force == plain.log[k].peak_force);
    const AttemptPicture& p = pic.pictures[k];
    CHECK(static_cast<int>(p.held.size()) == pic.log[k].held);
    CHECK(p.tip_path.size() == 4);  // above, floor, slide end, lifted
    const std::string svg = ece::viz::orderAttemptView(c, pic, k);
    std::size_t circles = 0;
    for (std::size_t at = svg.find("<circle"); at != std::string::npos;
         at = svg.find("<circle", at + 1))
      ++circles;
    // one circle per ball before and after, plus the path's start dot
    CHECK(circles == p.before.items.size() + p.after.items.size() + 1);
  }
}

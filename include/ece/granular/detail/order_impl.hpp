// ece/granular/detail/order_impl.hpp — runOrder: the bin's items between attempts, the drop,
// one shovel attempt. Included by order.hpp when header-only; compiled in ece::core otherwise.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/detail/strategy_run.hpp"
#include "ece/granular/detail/trial_impl.hpp"
#include "ece/granular/order.hpp"

namespace ece::granular {

namespace detail {

/// State of one object between attempts.
struct ItemState {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

struct OrderWorld {
  const OrderConfig& c;
  World w;
  int mat, surf;
  Shovel hand;
  std::vector<int> walls;
  bool clumps;

  OrderWorld(const OrderConfig& config, const ClumpModel& model, const WorldOptions& wo,
             const std::vector<ItemState>& items)
      : c(config),
        w(wo),
        mat(w.addMaterial(orderMaterial(c.object))),
        surf(w.addMaterial(rigidSurface("bin"))),
        hand(w, surf, c.strategy.shovel),
        clumps(c.object.shape.radii.size() > 1) {
    const double T = 0.05, H = c.wall_height / 2, X = c.bin_x, Y = c.bin_y;
    const Mat3 I = Mat3::Identity();
    w.addHalfSpace(Vec3::Zero(), Vec3::UnitZ(), surf, "floor");
    walls.push_back(w.addBox({-T, Y / 2, H}, I, {T, Y / 2 + 2 * T, H}, surf, false, "low_wall"));
    walls.push_back(w.addBox({X + T, Y / 2, H}, I, {T, Y / 2 + 2 * T, H}, surf, false, "high"));
    walls.push_back(w.addBox({X / 2, -T, H}, I, {X / 2, T, H}, surf, false, "side_0"));
    walls.push_back(w.addBox({X / 2, Y + T, H}, I, {X / 2, T, H}, surf, false, "side_1"));
    enableHand(false);
    for (const ItemState& s : items) {
      if (clumps) {
        const int k = w.addClump(model, mat, s.x, s.q, s.v);
        w.clump(k).L = s.w;  // the clump carries L between attempts
        w.syncClump(k);
      } else {
        w.addGrain(s.x, c.object.shape.radii[0], mat, s.v, s.w);
      }
    }
    w.finalize();
  }
  void enableHand(bool on) {
    for (int b : {hand.fingers(), hand.palm(), hand.back()}) w.setEnabled(b, on);
  }
  int count() const {
    return clumps ? static_cast<int>(w.clumps().size()) : static_cast<int>(w.grains().size());
  }
  ItemState state(int i) const {
    ItemState s;
    if (clumps) {
      const Clump& k = w.clumps()[static_cast<std::size_t>(i)];
      s.x = k.x;
      s.v = k.v;
      s.w = k.L;
      s.q = k.q;
    } else {
      const Grain& g = w.grains()[static_cast<std::size_t>(i)];
      s.x = g.x;
      s.v = g.v;
      s.w = g.w;
    }
    return s;
  }
  BinItems spheres() const {
    BinItems b;
    const auto& gs = w.grains();
    for (int i = 0; i < count(); ++i) {
      const int first = clumps ? w.clumps()[static_cast<std::size_t>(i)].first : i;
      const int n = clumps ? w.clumps()[static_cast<std::size_t>(i)].count : 1;
      b.items.emplace_back();
      for (int m = first; m < first + n; ++m) {
        const Grain& g = gs[static_cast<std::size_t>(m)];
        b.items.back().emplace_back(g.x.x(), g.x.y(), g.x.z(), g.radius);
      }
    }
    return b;
  }
  double lowest(int i) const {
    const auto& gs = w.grains();
    if (!clumps)
      return gs[static_cast<std::size_t>(i)].x.z() - gs[static_cast<std::size_t>(i)].radius;
    const Clump& k = w.clumps()[static_cast<std::size_t>(i)];
    double z = 1e300;
    for (int m = k.first; m < k.first + k.count; ++m)
      z = std::min(z,
                   gs[static_cast<std::size_t>(m)].x.z() - gs[static_cast<std::size_t>(m)].radius);
    return z;
  }
  /// Steps until every sphere is slower than 1 cm/s (after min_t) or max_t.
  void settle(double min_t, double max_t) {
    const double t0 = w.time();
    const long check = std::max(1L, std::lround(0.01 / w.dt()));
    for (long k = 0; w.time() - t0 < max_t; ++k) {
      w.step();
      if (k % check == 0 && w.time() - t0 > min_t && w.maxSpeed() < 0.01) break;
    }
  }
  void steps(double duration, const std::function<void(double)>& pose) {
    const long n = std::lround(duration / w.dt());
    for (long k = 0; k < n; ++k) {
      pose(static_cast<double>(k) / n);
      w.step();
    }
  }
};

/// Seeded drop positions (bounding balls apart) in a column near the low wall; random turns.
inline std::vector<ItemState> dropItems(const OrderConfig& c, double extent, std::mt19937_64& rng) {
  // Every centre at least the item's bounding radius (and 5 mm) inside the walls.
  const double room = 2.0 * extent + 0.01;
  if (c.bin_x < room || c.bin_y < room)
    throw std::invalid_argument("/bin: " + std::to_string(c.bin_x) + " x " +
                                std::to_string(c.bin_y) + " m cannot hold an item " +
                                std::to_string(2.0 * extent) + " m across");
  std::uniform_real_distribution<double> ux(
      extent + 0.005, std::max(extent + 0.005, std::min(c.bin_x, 0.2) - extent)),
      uy(std::max(extent + 0.005, c.bin_y / 2 - 0.1),
         std::min(c.bin_y - extent - 0.005, c.bin_y / 2 + 0.1)),
      u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<ItemState> out;
  double top = extent + 0.01;
  while (static_cast<int>(out.size()) < c.items) {
    bool placed = false;
    for (int attempt = 0; attempt < 500 && !placed; ++attempt) {
      ItemState s;
      s.x = Vec3(ux(rng), uy(rng), extent + 0.01 + u01(rng) * (top - extent - 0.01));
      const Eigen::Vector4d g(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
      s.q = Eigen::Quaterniond(g[0], g[1], g[2], g[3]).normalized();  // uniform on SO(3)
      bool ok = true;
      for (const ItemState& o : out) ok = ok && (o.x - s.x).norm() > 2 * extent + 0.002;
      if (ok) {
        out.push_back(s);
        placed = true;
      }
    }
    if (!placed) top += extent;
  }
  return out;
}

/// One attempt of the strategy's sequence on a settled bin (by default §7's: aim, lower, slide,
/// hold, close, lift, hold).
inline AttemptRecord attempt(const OrderConfig& c, const Strategy& seq, OrderWorld& ow,
                             double extent, std::mt19937_64& rng,
                             std::vector<Vec3>* path = nullptr) {
  // Pile-centred: the hand's centre line through the pile's mean y, tip `gap` in front.
  double front = 0, ymean = 0;
  for (int i = 0; i < ow.count(); ++i) {
    front = std::max(front, ow.state(i).x.x() + extent);
    ymean += ow.state(i).x.y() / ow.count();
  }
  const StrategyStep& lower = seq.steps.front();
  const double yaw = std::numbers::pi;  // fingers point to -x, toward the low wall
  const Vec3 d(-1, 0, 0);
  // (a normal distribution needs sigma > 0; sigma 0 draws nothing)
  const double error =
      c.aim_sigma > 0 ? std::normal_distribution<double>(0.0, c.aim_sigma)(rng) : 0.0;
  Vec3 tip(std::min(front + lower.gap, c.bin_x - 0.01), ymean + error, 0.0);
  if (path) *path = {tip + Vec3(0, 0, lower.height), tip};
  ow.enableHand(true);
  SequenceHooks hooks;
  // the finger tip at the low wall
  hooks.at_wall = [](const Vec3& tip_now, double wall) { return tip_now.x() < wall; };
  if (path) hooks.waypoint = [&] { path->push_back(tip); };
  hooks.fraction_ramps = true;
  const SequenceOutcome o = runSequence(seq, ow.w, ow.hand, tip, yaw, d, hooks);
  AttemptRecord rec;
  rec.stop_reason = o.stop_reason;
  rec.peak_force = o.peak_force;
  return rec;
}

}  // namespace detail

ECE_INLINE OrderResult runOrder(const OrderConfig& c, std::uint64_t seed, bool pictures) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Strategy seq = trialStrategy(c.strategy);
  detail::checkedStrategy(seq);
  OrderResult res;
  res.seed = seed;
  const bool clumps = c.object.shape.radii.size() > 1;
  const ClumpModel model =
      clumps ? makeClump(c.object.shape, c.object.mass, c.object.name) : ClumpModel{};
  double extent = 0;
  for (std::size_t k = 0; k < c.object.shape.radii.size(); ++k)
    extent = std::max(extent,
                      (c.object.shape.centers[k] - (clumps ? model.center : Vec3::Zero())).norm() +
                          c.object.shape.radii[k]);
  WorldOptions wo;
  wo.rule = c.strategy.rule;
  wo.max_impact_speed = 2.5;
  wo.dt = c.strategy.dt;  // 0: the automatic rule (convergence runs set it)
  if (wo.rule == CombineRule::PyBullet) wo.linear_damping = wo.angular_damping = 0.04;
  const double tilt = c.tilt_deg * std::numbers::pi / 180.0;
  wo.gravity = 9.81 * Vec3(-std::sin(tilt), 0, -std::cos(tilt));
  std::mt19937_64 rng(seed);
  std::vector<detail::ItemState> items = detail::dropItems(c, extent, rng);
  for (bool first = true; res.placed < c.order && res.attempts < c.max_attempts; first = false) {
    detail::OrderWorld ow(c, model, wo, items);
    res.dt = ow.w.dt();
    ow.settle(first ? 0.3 : 0.2, first ? 3.0 : 1.5);
    AttemptPicture pic;
    if (pictures) pic.before = ow.spheres();
    AttemptRecord rec =
        detail::attempt(c, seq, ow, extent, rng, pictures ? &pic.tip_path : nullptr);
    std::vector<detail::ItemState> next;
    std::vector<int> held;
    for (int i = 0; i < ow.count(); ++i)
      if (ow.lowest(i) > c.hold_height) held.push_back(i);
    rec.held = static_cast<int>(held.size());
    rec.placed = rec.held > 0 && res.placed + rec.held <= c.order;
    if (pictures) {
      pic.after = ow.spheres();
      pic.held = held;
      pic.hand_yaw = std::numbers::pi;  // as in attempt(): fingers toward the low wall
      pic.hand_width = c.strategy.shovel.width;
      res.pictures.push_back(std::move(pic));
    }
    for (int i = 0; i < ow.count(); ++i) {
      const bool is_held = std::find(held.begin(), held.end(), i) != held.end();
      if (!(rec.placed && is_held)) next.push_back(ow.state(i));
    }
    if (rec.placed) res.placed += rec.held;
    items = std::move(next);
    ++res.attempts;
    res.log.push_back(rec);
    res.sim_time += ow.w.time();
    res.sphere_steps += ow.w.steps() * static_cast<long>(ow.w.grains().size());
  }
  res.complete = res.placed >= c.order;
  res.remaining = static_cast<int>(items.size());
  res.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace ece::granular

// ece/granular/detail/force_field_impl.hpp — the force-field recorder, the arrow rule and the
// simulation runner. Included by force_field.hpp when header-only; compiled once in ece::core.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/detail/job_pool.hpp"
#include "ece/granular/force_field.hpp"

namespace ece::granular {

ECE_INLINE void ForceField::add(const ForceField& o) {
  if (o.cells.size() != cells.size())
    throw std::invalid_argument("ForceField::add: the grids differ");
  for (std::size_t k = 0; k < cells.size(); ++k) {
    ForceCell& c = cells[k];
    const ForceCell& d = o.cells[k];
    for (std::size_t s = 0; s < c.sum.size(); ++s) c.sum[s] += d.sum[s];
    c.samples += d.samples;
    c.wall_samples += d.wall_samples;
    c.sims += d.sims;
  }
  sims += o.sims;
  sampled_steps += o.sampled_steps;
}

ECE_INLINE void ForceRecorder::operator()(const SlideSample& s) {
  if (calls_++ % every_ != 0) return;
  const World& w = s.world;
  if (source_.empty()) {  // bodies are fixed once the trial runs: classify them once
    source_.assign(static_cast<std::size_t>(w.bodyCount()), -1);
    source_[static_cast<std::size_t>(s.scene.table)] = static_cast<int>(ForceSource::Table);
    for (int b : s.scene.walls)
      source_[static_cast<std::size_t>(b)] = static_cast<int>(ForceSource::Walls);
    for (int b : {s.hand.fingers(), s.hand.palm(), s.hand.back()})
      source_[static_cast<std::size_t>(b)] = static_cast<int>(ForceSource::Hand);
    touched_.assign(field_.cells.size(), 0);
  }
  // Horizontal world -> hand frame: rotate by -yaw about z, translate to the tip.
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  auto toHand = [&](const Vec3& v) {
    return Vec2(c * v.x() + sn * v.y(), -sn * v.x() + c * v.y());
  };
  const std::vector<Grain>& gs = w.grains();
  std::vector<int>& cell_of = cell_of_;  // kept between samples: no allocation per step
  cell_of.assign(gs.size(), -1);
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const Vec2 p = toHand(gs[i].x - s.tip);
    cell_of[i] = field_.grid.index(p.x(), p.y());
  }
  const std::vector<Vec3>& pair = w.grainPairForces();
  at_wall_.assign(gs.size(), 0);
  for (const GrainBodyForce& b : w.bodyContactForces()) {
    const int src = source_[static_cast<std::size_t>(b.body)];
    const int k = cell_of[static_cast<std::size_t>(b.grain)];
    if (src < 0 || k < 0) continue;
    field_.cells[static_cast<std::size_t>(k)].sum[static_cast<std::size_t>(src)] += toHand(b.force);
    if (src == static_cast<int>(ForceSource::Walls))
      at_wall_[static_cast<std::size_t>(b.grain)] = 1;
  }
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const int k = cell_of[i];
    if (k < 0) continue;
    ForceCell& cell = field_.cells[static_cast<std::size_t>(k)];
    cell.sum[static_cast<std::size_t>(ForceSource::Grains)] += toHand(pair[i]);
    ++cell.samples;
    cell.wall_samples += at_wall_[i];
    touched_[static_cast<std::size_t>(k)] = 1;
  }
  ++field_.sampled_steps;
}

ECE_INLINE void ForceRecorder::finishSimulation() {
  for (std::size_t k = 0; k < touched_.size(); ++k) field_.cells[k].sims += touched_[k];
  touched_.assign(touched_.size(), 0);
  ++field_.sims;
}

ECE_INLINE ArrowClass classifyArrow(const Vec2& p, const Vec2& f, const Vec2& f_walls,
                                    double wall_share, const ArrowRule& rule) {
  const double cone = std::cos(rule.cone_deg * std::numbers::pi / 180.0);
  // within the cone about direction u (u need not be unit); a zero vector is in no cone
  auto within = [&](const Vec2& u) {
    const double nu = u.norm(), nf = f.norm();
    return nu > 0 && nf > 0 && f.dot(u) >= cone * nu * nf;
  };
  if (f.norm() == 0.0) return ArrowClass::Other;
  if (wall_share >= rule.wall_share && within(-f_walls)) return ArrowClass::Wall;
  const bool front =
      p.x() >= rule.back && p.x() <= rule.front && std::abs(p.y()) <= rule.half_width;
  if (front && within(Vec2(-1, 0))) return ArrowClass::Stabilising;
  if (within(p - rule.origin)) return ArrowClass::Radial;
  return ArrowClass::Other;
}

ECE_INLINE std::vector<ForceCase> forceFieldCases(const TrialConfig& base) {
  auto make = [&](const char* name, const char* label, int balls, Layout layout, int index) {
    ForceCase fc{name, label, base, index};
    fc.config.balls = balls;
    fc.config.ball_mass = 0.06;
    fc.config.layout = layout;
    // the free piles are approached along the diagonal like the corner, as in H3
    fc.config.diagonal_approach = (layout == Layout::Free);
    fc.config.keep_positions = false;
    return fc;
  };
  return {make("free_small", "small free pile (18)", 18, Layout::Free, 0),
          make("free_large", "large free pile (30)", 30, Layout::Free, 1),
          make("wall", "small pile at a wall (18)", 18, Layout::Wall, 2),
          make("corner", "small pile in a corner (18)", 18, Layout::Corner90, 3)};
}

namespace detail {

/// One simulation: the trial with a recorder on its slide and push.
inline void forceFieldJob(const ForceCase& fc, std::uint64_t seed, int sim, const ForceGrid& grid,
                          int every, ForceField& field, TrialResult& result) {
  field = ForceField(grid);
  ForceRecorder rec(field, every);
  result = runTrial(fc.config,
                    mixSeed(seed, 2000 + static_cast<std::uint64_t>(fc.seed_index),
                            static_cast<std::uint64_t>(sim)),
                    rec.observer());
  rec.finishSimulation();
}

}  // namespace detail

ECE_INLINE ForceFieldOutput runForceFields(const std::vector<ForceCase>& cases, int sims,
                                           std::uint64_t seed, int threads, const ForceGrid& grid,
                                           int every, const std::function<void(int, int)>& progress,
                                           const std::atomic<bool>* interrupt) {
  if (sims < 1) throw std::invalid_argument("runForceFields: sims = " + std::to_string(sims));
  if (threads < 1)
    throw std::invalid_argument("runForceFields: threads = " + std::to_string(threads));
  if (every < 1) throw std::invalid_argument("runForceFields: every = " + std::to_string(every));
  const auto t0 = std::chrono::steady_clock::now();
  const int total = static_cast<int>(cases.size()) * sims;
  ForceFieldOutput out;
  out.seed = seed;
  out.sims = sims;
  out.threads = threads;
  out.every = every;
  for (const ForceCase& fc : cases) out.cases.push_back({fc, ForceField(grid), {}});
  // A finished simulation waits in `pending` until all earlier ones are pooled: the sums are
  // added in simulation order whatever the thread count, and only a few fields are alive.
  std::vector<std::unique_ptr<ForceField>> pending(static_cast<std::size_t>(total));
  std::vector<TrialResult> results(static_cast<std::size_t>(total));
  int done = 0, pooled = 0;
  std::mutex mu;
  detail::runJobsInOrder(total, threads, interrupt, [&](int job) {
    auto field = std::make_unique<ForceField>(grid);
    detail::forceFieldJob(cases[static_cast<std::size_t>(job / sims)], seed, job % sims, grid,
                          every, *field, results[static_cast<std::size_t>(job)]);
    std::lock_guard<std::mutex> lock(mu);
    pending[static_cast<std::size_t>(job)] = std::move(field);
    for (; pooled < total && pending[static_cast<std::size_t>(pooled)]; ++pooled) {
      out.cases[static_cast<std::size_t>(pooled / sims)].field.add(
          *pending[static_cast<std::size_t>(pooled)]);
      pending[static_cast<std::size_t>(pooled)].reset();
    }
    ++done;
    if (progress) progress(done, total);
  });
  // Jobs start in order and every started one finished, so `pooled` is that whole prefix.
  out.interrupted = pooled < total;
  for (int job = 0; job < pooled; ++job)
    out.cases[static_cast<std::size_t>(job / sims)].trials.push_back(
        std::move(results[static_cast<std::size_t>(job)]));
  out.cases.resize(static_cast<std::size_t>((pooled + sims - 1) / sims));
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ece::granular

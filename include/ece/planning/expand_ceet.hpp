// ece/planning/expand_ceet.hpp — CEET's expansion (paper §6.3, Algorithm 3): expand toward the
// next sphere of S, balancing exploitation and exploration, free space and contact, with β.
//
// Usage:
//   ece::planning::Ceet<T> planner(robot, scene, sensor, noise, problem, settings);
//   planner.solve(ptc);
//   planner.expansion().balance().frontier();   // how far along S the tree got
//
// EXPAND (Alg. 3 line 7), one proposal:
// 1. SAMPLE: p = c_next + N(0, β·r_next) per axis, variance β·r as the paper writes it (§6.3,
//    "N(p_s, β r_s) ... β r_s variance"; EET's code used the standard deviation σ·r, which made
//    the guided samples 2–4× tighter and CEET ~10× slower to leave b_0 on the large maze), in the
//    tool plane when planar; in the last sphere the goal tool with probability 1/2 (EET). With
//    probability β, p is projected onto a face drawn uniformly from the neighbouring surfaces of s
//    ∪ s_next (seek contact).
// 2. NEAREST_NEIGHBOUR: argmin γ·d_Σ/max + (1−γ)·d_T/max over the k nearest vertices in tool
//    position (kd-tree), d_T = ‖tool mean − p‖ (orientation ignored, see guidance.hpp); vertices
//    with more than 50 failed expansions are left out (the original ConCERRT's rule), as in the
//    random phase, else one low-d_Σ vertex at a wall wins every query toward s_next and fails.
// 3. STEER: q_target = steerTool(b_near's mean → p), bounded J⁺ steps. The action follows the
//    contact state of b_near: in free space connect; in contact slide on the touched face that
//    the pull presses into (most negative n·(p − tool)), or connect when the pull leaves every
//    face. The paper's switching "connect → guarded move on a new contact, slide → guarded slide
//    when the contact state changes" is decided up front on the noise-free nominal motion: when
//    the belief mean's line (or nominal slide) changes contact before the target, the action
//    becomes GuardedMove (GuardedSlide). The guarded variants hold the direction until the
//    contact event for every particle, so all particles end in the same funnel instead of some
//    stopping at the target; the local policies already stop at the event. A sample projected
//    onto a face is a contact goal, so from free space it is a guarded move directly.
// 4. SIMULATE: the planner's. β, k_s and backtracking: CeetBalance, fed by feedback() after
//    every expansion; while it says "explore at random", proposals are CERRT's (RandomExpand),
//    with half of the random configurations drawn as CET's (tool in S).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "ece/planning/ceet_balance.hpp"
#include "ece/planning/expand.hpp"
#include "ece/planning/expand_cet.hpp"
#include "ece/planning/guidance.hpp"

namespace ece::planning {

template <class T>
class CeetExpand {
 public:
  using Configuration = typename T::Configuration;
  using Robot = typename T::Robot;
  using Action = typename T::Action;
  /// Vertices that failed more expansions leave NN by default (the original ConCERRT's 50).
  static constexpr int kDefaultMaxFailures = 50;

  CeetExpand(const typename T::Context& ctx, const PlanningProblem<Configuration>& problem,
             const PlannerSettings& settings)
      : random_(ctx, problem, settings),
        guidance_(Guidance::build(ctx.robot(), ctx.scene(), problem,
                                  [&ctx] { return ctx.shouldStop(); })),
        settings_(settings),
        goal_(problem.goal) {
    std::vector<double> radii;
    for (const auto& s : guidance_.sequence()) radii.push_back(s.radius);
    if (!guidance_.solved()) radii.clear();
    balance_ = CeetBalance(std::move(radii), settings.beta_init, settings.alpha);
  }

  void added(const Tree<T>& tree, int v) {
    random_.added(tree, v);
    tool_nn_.add(tree[v].belief.tool_mean);
  }

  void excludeFailuresAbove(int n) { max_failures_ = n; }

  /// Alg. 3 lines 8–24: `count` vertices from `first` were added (0: the expansion failed).
  void feedback(const Tree<T>& tree, int /*near*/, int first, int count) {
    int reached = -1;
    for (int v = first; v < first + count; ++v)
      reached = std::max(
          reached, workspace::sphereContaining(guidance_.sequence(), tree[v].belief.tool_mean));
    balance_.update(count > 0, reached);
  }

  std::optional<Proposal<T>> propose(const Tree<T>& tree, const typename T::Context& ctx,
                                     belief::Rng& rng) {
    if (balance_.exploring()) {
      // §6.3's "randomly exploring as CERRT", half of the draws CET's (tool in S): uniform
      // draws alone in the large maze's room pull a frontier stuck in a corridor into walls
      // (seed 20: 5 of 162 k random expansions succeeded), S-restricted ones alone end random
      // phases too early on gripper_maze (more backtracking cycles, a heavier tail).
      const bool in_s = guidance_.solved() && belief::uniform01(rng) < 0.5;
      const Configuration q_rand =
          in_s ? CetExpand<T>::sampleInSequence(ctx.robot(), guidance_, goal_, settings_.goal_bias,
                                                rng)
               : random_.sampleConfiguration(rng);
      const int near = random_.nearestNeighbour(tree, q_rand, max_failures_);
      if (near < 0) return std::nullopt;
      return Proposal<T>{near, random_.selectAction(tree[near], q_rand, ctx, rng)};
    }
    const auto& S = guidance_.sequence();
    const int next = balance_.next();
    const auto& sn = S[static_cast<std::size_t>(next)];
    const double beta = balance_.beta();
    const bool to_goal = next + 1 == static_cast<int>(S.size()) && belief::uniform01(rng) < 0.5;
    geometry::Vec3 p = guidance_.goalTool();
    bool seek_contact = false;
    if (!to_goal) {
      for (int i = 0; i < 3; ++i)
        if (i < 2 || !guidance_.planar())
          p[i] = sn.center[i] + std::sqrt(beta * sn.radius) * belief::standardNormal(rng);
      if (guidance_.planar()) p.z() = sn.center.z();
      if (belief::uniform01(rng) < std::min(beta, 1.0))
        seek_contact = projectOntoNeighbour(ctx, rng, p);
    }
    last_sample_ = p;
    const int near = nearestNeighbour(tree, p);
    if (near < 0) return std::nullopt;
    const auto& v = tree[near];
    const Configuration q_target =
        to_goal ? goal_ : steerTool(ctx.robot(), v.belief.mean, p, guidance_.planar());
    return Proposal<T>{near, selectAction(v, p, q_target, seek_contact, ctx)};
  }

  const CeetBalance& balance() const { return balance_; }
  CeetBalance& balance() { return balance_; }
  const Guidance& guidance() const { return guidance_; }
  const geometry::Vec3& lastSample() const { return last_sample_; }

 private:
  /// Project p onto a face drawn uniformly from EC_s ∪ EC_next; false when there is none.
  bool projectOntoNeighbour(const typename T::Context& ctx, belief::Rng& rng, geometry::Vec3& p) {
    const auto& S = guidance_.sequence();
    faces_.clear();
    for (int i : {balance_.current(), balance_.next()})
      for (const auto& f : S[static_cast<std::size_t>(i)].surfaces)
        if (std::find(faces_.begin(), faces_.end(), f.surface) == faces_.end())
          faces_.push_back(f.surface);
    if (faces_.empty()) return false;
    const int f = faces_[static_cast<std::size_t>(
        belief::uniformIndex(rng, static_cast<int>(faces_.size())))];
    p = workspace::projectOntoSurface(ctx.scene().surfaces()[static_cast<std::size_t>(f)], p);
    return true;
  }

  /// argmin γ·d_Σ/max d_Σ + (1−γ)·d_T/max d_T over the k nearest tool positions.
  int nearestNeighbour(const Tree<T>& tree, const geometry::Vec3& p) {
    tool_nn_.nearestK(p, static_cast<std::size_t>(std::max(1, settings_.k_nearest)), ids_);
    RandomExpand<T>::excludeFailed(tree, max_failures_, ids_);
    if (ids_.empty()) return -1;
    double max_t = 0.0, max_s = 0.0;
    dt_.clear();
    for (auto id : ids_) {
      const auto& v = tree[static_cast<int>(id)];
      dt_.push_back((v.belief.tool_mean - p).norm());
      max_t = std::max(max_t, dt_.back());
      max_s = std::max(max_s, v.d_sigma);
    }
    const double g = settings_.gamma_nn;
    int best = -1;
    double best_score = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      const int id = static_cast<int>(ids_[i]);
      const double s = (max_s > 0.0 ? g * tree[id].d_sigma / max_s : 0.0) +
                       (max_t > 0.0 ? (1.0 - g) * dt_[i] / max_t : 0.0);
      if (s < best_score) {
        best_score = s;
        best = id;
      }
    }
    return best;
  }

  Action selectAction(const Vertex<T>& near, const geometry::Vec3& p, const Configuration& q_target,
                      bool seek_contact, const typename T::Context& ctx) const {
    Action u;
    u.from = near.belief.mean;
    u.target = q_target;
    if (!near.inContact()) {
      u.type = seek_contact || lineChangesContact(ctx, u, {}) ? policy::ActionType::GuardedMove
                                                              : policy::ActionType::Connect;
      return u;
    }
    const auto& ref = near.belief.particles[static_cast<std::size_t>(near.belief.reference())];
    geometry::Vec3 pull = p - near.belief.tool_mean;
    if (guidance_.planar()) pull.z() = 0.0;
    const belief::ContactPoint* press = nullptr;
    double most = 0.0;
    // Without slides no contact is pressed on: leave the surface (below).
    if (settings_.slides) {
      for (const auto& c : ref.contacts) {
        const double d = c.normal.dot(pull);
        if (d < most) {
          most = d;
          press = &c;
        }
      }
    }
    if (press != nullptr) {
      u.type = policy::ActionType::Slide;
      policy::setSlideContact(ctx, ref.q, *press, u);
      const int change = slideChangesContact(ctx, u);
      if (change >= 0) {
        if (change == 1) u.type = policy::ActionType::GuardedSlide;
        return u;
      }
      u = Action{};  // no nominal slide motion: leave the surface instead
      u.from = near.belief.mean;
      u.target = q_target;
    }
    u.type = lineChangesContact(ctx, u, ref.contacts) ? policy::ActionType::GuardedMove
                                                      : policy::ActionType::Connect;
    return u;
  }

  /// True when the noise-free joint line from u.from to u.target touches something outside
  /// `initial` before the target (Connect would stop there: make it a guarded move).
  bool lineChangesContact(const typename T::Context& ctx, const Action& u,
                          const belief::ContactList& initial) const {
    const Configuration d = u.target - u.from;
    const int n = static_cast<int>(std::ceil(d.norm() / ctx.settings().step));
    if (n <= 0) return false;
    const Configuration step = d / n;
    Configuration q = u.from;
    for (int k = 1; k <= n; ++k) {
      q += step;
      if (initial.empty() ? ctx.detector().touches(q) : policy::touchesOutside(ctx, q, initial))
        return true;
    }
    return false;
  }

  /// The nominal slide replayed: -1 no motion, 1 the contact state changes before its end
  /// (slid off the face or touched another), 0 it stays on the face throughout.
  int slideChangesContact(const typename T::Context& ctx, const Action& u) const {
    const auto cmd = policy::Slide{}.prepare(ctx, u);
    if (cmd.steps.empty()) return -1;
    Configuration q = u.from;
    if (!policy::projectToPlane(ctx, q, u.slide_body, u.plane_normal, u.plane_point,
                                0.5 * ctx.settings().margin))
      return -1;
    for (const auto& dq : cmd.steps) {
      q += dq;
      bool sliding = false;
      for (const auto& c : ctx.touchingPairs(q)) {
        if (c.body != u.slide_body || c.obstacle != u.slide_obstacle) return 1;
        sliding = true;
      }
      if (!sliding) return 1;
    }
    return 0;
  }

  RandomExpand<T> random_;
  Guidance guidance_;
  PlannerSettings settings_;
  Configuration goal_;
  CeetBalance balance_;
  NearestNeighbors<3> tool_nn_;
  std::vector<std::uint32_t> ids_;
  std::vector<double> dt_;
  std::vector<int> faces_;
  geometry::Vec3 last_sample_ = geometry::Vec3::Zero();
  int max_failures_ = kDefaultMaxFailures;
};

}  // namespace ece::planning

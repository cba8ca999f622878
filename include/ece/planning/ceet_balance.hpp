// ece/planning/ceet_balance.hpp — CEET's exploration/exploitation state (paper Alg. 3 lines 3–5,
// 11–24): the current sphere s, β, the stuck counter k_s, and when to explore at random.
//
// Usage:
//   ece::planning::CeetBalance bal(radii_of_S, /*beta_init=*/0.1, /*alpha=*/0.1);
//   int target = bal.next();                  // s_next: sample around this sphere with β·r
//   bal.update(/*added=*/true, /*reached=*/i);  // after each expansion; i = sphere of b_new or -1
//   if (bal.exploring()) ... expand as CERRT ...
//
// Rules, after one expansion:
// - b_new added and its tool in an unvisited sphere, i.e. past the frontier: s ← that sphere,
//   β ← β_init, k_s ← 0, random exploration ends (lines 11–14). Spheres jumped over count as
//   visited; backtracking un-visits the sphere left behind (frontier ← parent), so reaching it
//   again from the parent is progress, as in EET.
// - added, no new sphere: β ← β(1+α) (line 16); expansion failed: β ← β(1+α)² (line 19).
// - β > 1 (line 21): β ← β_init, k_s ← k_s + 1; then if s has a parent and
//   r_next + r_s ≥ r_next·(1+α)^{k_s} (line 23, as printed) backtrack: s ← s − 1, k_s ← 0.
//   Otherwise (the first sphere, or the adaptive threshold passed: leaving a small sphere for a
//   much larger one, r_s < ((1+α)^{k_s} − 1)·r_next) explore at random as CERRT until a new
//   sphere is reached (§6.3: "When k_s reaches this adaptive threshold, the planner starts
//   randomly exploring"). β is frozen while exploring at random.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ece::planning {

class CeetBalance {
 public:
  CeetBalance() = default;
  CeetBalance(std::vector<double> radii, double beta_init, double alpha)
      : radii_(std::move(radii)), beta_init_(beta_init), alpha_(alpha), beta_(beta_init) {
    if (!(beta_init > 0.0) || !(beta_init <= 1.0))
      throw std::invalid_argument("beta_init: expected a number in (0, 1], got " +
                                  std::to_string(beta_init));
    if (!(alpha > 0.0))
      throw std::invalid_argument("alpha: expected a positive number, got " +
                                  std::to_string(alpha));
    exploring_ = radii_.empty();
  }

  int current() const { return current_; }
  /// s_next: the sphere after s (the last sphere targets itself).
  int next() const {
    return std::min(current_ + 1, std::max(0, static_cast<int>(radii_.size()) - 1));
  }
  int frontier() const { return frontier_; }
  double beta() const { return beta_; }
  int stuck() const { return k_s_; }
  bool exploring() const { return exploring_; }
  int backtracks() const { return backtracks_; }
  int randomPhases() const { return random_phases_; }

  /// One expansion's outcome; `reached` = the latest sphere of S holding b_new's tool, or -1.
  void update(bool added, int reached) {
    if (radii_.empty()) return;
    if (added && reached > frontier_) {
      current_ = frontier_ = reached;
      beta_ = beta_init_;
      k_s_ = 0;
      exploring_ = false;
      return;
    }
    if (exploring_) return;
    beta_ *= added ? (1.0 + alpha_) : (1.0 + alpha_) * (1.0 + alpha_);
    if (beta_ <= 1.0) return;
    beta_ = beta_init_;
    ++k_s_;
    const double r_s = radii_[static_cast<std::size_t>(current_)];
    const double r_next = radii_[static_cast<std::size_t>(next())];
    if (current_ > 0 && r_next + r_s >= r_next * std::pow(1.0 + alpha_, k_s_)) {
      --current_;
      frontier_ = current_;  // the sphere left behind is unvisited again (EET's backtracking)
      k_s_ = 0;
      ++backtracks_;
      return;
    }
    exploring_ = true;
    ++random_phases_;
  }

 private:
  std::vector<double> radii_;
  double beta_init_ = 0.1, alpha_ = 0.1, beta_ = 0.1;
  int current_ = 0, frontier_ = 0, k_s_ = 0;
  bool exploring_ = true;
  int backtracks_ = 0, random_phases_ = 0;
};

}  // namespace ece::planning

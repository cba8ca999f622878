// ece/policy/noise.hpp — motion-noise models: how a commanded joint step is actually executed.
//
// Usage:
//   ece::policy::PaperNoise<2> noise{sigma_motion};
//   auto state = noise.beginAction(rng);              // once per particle per action
//   q += noise.perturb(dq_commanded, state, rng);     // once per simulation step
//
// PaperNoise (paper §3): δq̂ = δq + N(0, sqrt(|δq|)·σ_motion), applied per step and per joint,
// with |δq| the Euclidean norm of the step's joint displacement. Per-step draws add up to
// variance |Δq|·σ² over a straight motion of length |Δq|, i.e. the same as one draw for the
// whole motion, so the result does not depend on δ.
// GainErrorNoise (the original implementation): one ε ~ N(0, σ²) per particle per action; each
// joint moves (1 + ε_i) times its command (a systematic gain error).
// AnyNoise picks one of them at run time (problem files name the model).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <variant>

#include "ece/belief/random.hpp"

namespace ece::policy {

using belief::Rng;

/// What a simulation needs from a motion-noise model. State is per particle per action.
template <class N, class Vector>
concept NoiseModel = requires(const N& n, const Vector& dq, typename N::ActionState& s, Rng& rng) {
  typename N::ActionState;
  { n.beginAction(rng) } -> std::same_as<typename N::ActionState>;
  { n.perturb(dq, s, rng) } -> std::convertible_to<Vector>;
};

template <int Dof>
struct PaperNoise {
  using Vector = Eigen::Matrix<double, Dof, 1>;
  struct ActionState {};
  Vector sigma = Vector::Zero();

  ActionState beginAction(Rng&) const { return {}; }
  Vector perturb(const Vector& dq, ActionState&, Rng& rng) const {
    Vector out = dq;
    const double scale = std::sqrt(dq.norm());
    double e[2] = {0.0, 0.0};
    int left = 0;  // unused draws of the last pair
    for (int i = 0; i < Dof; ++i) {
      if (!(sigma[i] > 0.0)) continue;
      if (left == 0) {
        belief::standardNormalPair(rng, e[0], e[1]);
        left = 2;
      }
      out[i] += scale * sigma[i] * e[--left];
    }
    return out;
  }
};

template <int Dof>
struct GainErrorNoise {
  using Vector = Eigen::Matrix<double, Dof, 1>;
  struct ActionState {
    Vector gain = Vector::Ones();
  };
  Vector sigma = Vector::Zero();

  ActionState beginAction(Rng& rng) const {
    ActionState s;
    for (int i = 0; i < Dof; ++i)
      if (sigma[i] > 0.0) s.gain[i] += sigma[i] * belief::standardNormal(rng);
    return s;
  }
  Vector perturb(const Vector& dq, ActionState& s, Rng&) const { return dq.cwiseProduct(s.gain); }
};

/// No noise: the nominal (believed) motion.
template <int Dof>
struct NoNoise {
  using Vector = Eigen::Matrix<double, Dof, 1>;
  struct ActionState {};
  ActionState beginAction(Rng&) const { return {}; }
  Vector perturb(const Vector& dq, ActionState&, Rng&) const { return dq; }
};

/// Run-time choice between the paper's and the original's model.
template <int Dof>
struct AnyNoise {
  using Vector = Eigen::Matrix<double, Dof, 1>;
  using Model = std::variant<PaperNoise<Dof>, GainErrorNoise<Dof>>;
  using ActionState = std::variant<typename PaperNoise<Dof>::ActionState,
                                   typename GainErrorNoise<Dof>::ActionState>;
  Model model;

  ActionState beginAction(Rng& rng) const {
    return std::visit([&](const auto& m) -> ActionState { return m.beginAction(rng); }, model);
  }
  Vector perturb(const Vector& dq, ActionState& s, Rng& rng) const {
    if (model.index() == 0) return std::get<0>(model).perturb(dq, std::get<0>(s), rng);
    return std::get<1>(model).perturb(dq, std::get<1>(s), rng);
  }
};

static_assert(NoiseModel<PaperNoise<2>, Eigen::Vector2d>);
static_assert(NoiseModel<GainErrorNoise<2>, Eigen::Vector2d>);
static_assert(NoiseModel<NoNoise<2>, Eigen::Vector2d>);
static_assert(NoiseModel<AnyNoise<2>, Eigen::Vector2d>);

}  // namespace ece::policy

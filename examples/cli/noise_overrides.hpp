// examples/cli/noise_overrides.hpp — the --noise / --sigma-motion / --sigma-init options that
// `ece plan` and `ece execute` share, so a plan can be made and checked under the same model.
//
// Usage:
//   ece::cli::NoiseOverrides n;  n.addTo(sub);   // at set-up
//   n.applyTo(problem);                          // after loading (and any plan model)
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "ece/scene/problem.hpp"

namespace ece::cli {

struct NoiseOverrides {
  std::string noise;  ///< "", "paper" or "gain_error"
  double sigma_motion = -1, sigma_init = -1;

  void addTo(CLI::App* sub) {
    sub->add_option("--noise", noise, "Override the noise model")
        ->check(CLI::IsMember({"paper", "gain_error"}));
    sub->add_option("--sigma-motion", sigma_motion, "Override sigma_motion (all joints)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--sigma-init", sigma_init, "Override sigma_init (all joints)")
        ->check(CLI::NonNegativeNumber);
  }

  void applyTo(scene::Problem& p) const {
    if (sigma_motion >= 0) p.sigma_motion.setConstant(sigma_motion);
    if (sigma_init >= 0) p.start.sigma_init.setConstant(sigma_init);
    if (noise == "paper") p.noise = scene::NoiseKind::Paper;
    if (noise == "gain_error") p.noise = scene::NoiseKind::GainError;
  }
};

}  // namespace ece::cli

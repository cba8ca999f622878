// examples/cli/campaign_pile.hpp — the pile study of §7 as a campaign kind ("kind": "pile",
// docs/campaigns.md): a run is one trial of one condition of a pile file's study (H1–H3), or one
// bin-picking order of an order file. The campaign machinery (keys, seeds, shards, job slots,
// resume) is ece::app's; this registers what needs the granular library and the files' readers,
// which sit above ece::app. Included by cmd_campaign.cpp only.
//
// A run's seed is the campaign's (campaign seed, key), not the pile file's mixSeed(seed,
// condition, trial): the file's "trials" and "seed" are replaced by the spec's "replicates" and
// "seed", everything else of the file (ball, strategy, shovel, rule, kappa, dt_scale, balls)
// holds as in `ece pile FILE`.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "ece/app/campaign.hpp"
#include "ece/granular/order.hpp"
#include "ece/granular/study.hpp"
#include "order_file.hpp"
#include "pile_file.hpp"

namespace ece::cli {

/// The study a pile file describes, with its trial parameters (as `ece pile FILE` builds it).
inline granular::Study pileStudy(const PileSettings& s) {
  granular::TrialConfig base = s.base;
  base.rule =
      s.rule == "physical" ? granular::CombineRule::Physical : granular::CombineRule::PyBullet;
  base.kappa = s.kappa;
  base.dt_scale = s.dt_scale;
  return granular::makeStudy(s.hypothesis, base, s.balls);
}

inline std::vector<std::string> pileConditions(const std::string& file) {
  std::vector<std::string> labels;
  for (const auto& c : pileStudy(loadPileFile(file)).conditions) labels.push_back(c.label);
  return labels;
}

/// One order of an order file: R attempts until it is filled (or max_attempts).
inline app::Json orderRun(const app::CampaignRun& run) {
  const granular::OrderConfig c = loadOrderFile(run.problem);
  const granular::OrderResult r = granular::runOrder(c, run.seed);
  app::Json out;
  out["status"] = r.complete ? "COMPLETE" : "INCOMPLETE";
  out["object"] = c.object.name;
  out["attempts"] = r.attempts;
  out["placed"] = r.placed;
  out["order"] = c.order;
  out["remaining"] = r.remaining;
  out["complete"] = r.complete;
  out["sim_time"] = r.sim_time;
  return out;
}

/// One trial of one condition: the success the study measures, and the roll and grasp outcomes.
inline app::Json pileRun(const app::CampaignSpec&, const app::CampaignRun& run) {
  if (run.condition < 0) return orderRun(run);
  const granular::Study st = pileStudy(loadPileFile(run.problem));
  if (run.condition >= static_cast<int>(st.conditions.size()))
    throw std::invalid_argument(run.problem + ": has " + std::to_string(st.conditions.size()) +
                                " conditions, the campaign's run \"" + run.key +
                                "\" asks for condition " + std::to_string(run.condition) +
                                " (the file changed since the campaign began?)");
  const granular::Condition& c = st.conditions[static_cast<std::size_t>(run.condition)];
  const granular::TrialResult r = granular::runTrial(c.config, run.seed);
  app::Json out;
  const bool ok = granular::success(r, st.metric);
  out["status"] = ok ? "SUCCESS" : "FAILURE";
  out["study"] = st.name;
  out["x"] = c.x;
  out["metric"] = granular::toString(st.metric);
  out["success"] = ok;
  out["roll_success"] = r.roll_success;
  out["on_hand"] = r.on_hand;
  out["grasped"] = r.grasped;
  out["stop_reason"] = r.stop_reason;
  out["peak_force"] = r.peak_force;
  out["sim_time"] = r.sim_time;
  return out;
}

/// Registers kind "pile" before main (as commands register, command.hpp).
struct RegisterPileCampaigns {
  RegisterPileCampaigns() { app::registerCampaignKind("pile", {pileConditions, pileRun}); }
};

}  // namespace ece::cli

// examples/cli/pile_force_field.hpp — `ece pile --force-field CASE|all`: the force patterns
// inside pushed piles (§7 figure of pile behaviour, bottom row), granular/force_field.hpp.
//
// Usage (from cmd_pile.cpp):
//   ece pile --force-field all --sims 100 --threads 2 --seed 1 --svg fields.svg --json > f.json
//
// Simulation s of a case has seed mixSeed(seed, 2000 + case index, s) whatever the thread
// count or the cases asked for. Progress goes to stderr; a summary (or with --json the fields)
// to stdout. Ctrl-C: no new simulation starts, the finished ones are reported, exit code 130.
#pragma once

#include <atomic>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.hpp"
#include "ece/granular/force_field.hpp"
#include "ece/viz/draw_force_field.hpp"

namespace ece::cli {

struct ForceFieldArgs {
  std::string which = "all";
  int sims = 100, threads = 1, every = 1;
  double cell = 0.02;
  std::uint64_t seed = 1;
  std::string svg;
  bool json = false;
};

inline nlohmann::ordered_json vec2Json(const granular::Vec2& v) {
  return nlohmann::ordered_json::array({v.x(), v.y()});
}

/// One case's figures: outcomes, class counts of the drawn cells, and every cell with samples.
inline nlohmann::ordered_json forceCaseJson(const granular::ForceCaseResult& r,
                                            const viz::ForceFieldDrawing& d, bool cells) {
  using granular::ForceSource;
  const granular::ForceField& f = r.field;
  std::map<std::string, int> stops{{"distance", 0}, {"force", 0}, {"wall", 0}};
  int rolled = 0;
  double slide = 0;
  nlohmann::ordered_json seeds = nlohmann::ordered_json::array();
  for (const auto& t : r.trials) {
    ++stops[t.stop_reason];
    rolled += t.roll_success ? 1 : 0;
    slide += t.slide_distance;
    seeds.push_back(t.seed);
  }
  int classes[4] = {0, 0, 0, 0};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (int k = 0; k < f.grid.size(); ++k) {
    if (f.cell(k).samples == 0) continue;
    const bool drawn = viz::drawnCell(f, k, d);
    const granular::ArrowClass a = granular::classifyArrow(f, k, d.rule);
    if (drawn) ++classes[static_cast<int>(a)];
    if (!cells) continue;
    nlohmann::ordered_json c{{"x", f.grid.centre(k).x()},
                             {"y", f.grid.centre(k).y()},
                             {"samples", f.cell(k).samples},
                             {"sims", f.cell(k).sims},
                             {"wall_share", f.wallShare(k)}};
    for (int s = 0; s < granular::kForceSources; ++s)
      c[granular::toString(static_cast<ForceSource>(s))] =
          vec2Json(f.mean(k, static_cast<ForceSource>(s)));
    c["drawn"] = drawn;
    c["class"] = drawn ? granular::toString(a) : "none";
    list.push_back(std::move(c));
  }
  const double n = r.trials.empty() ? 1.0 : static_cast<double>(r.trials.size());
  nlohmann::ordered_json doc{{"name", r.spec.name},
                             {"label", r.spec.label},
                             {"balls", r.spec.config.balls},
                             {"ball_mass", r.spec.config.ball_mass},
                             {"layout", granular::toString(r.spec.config.layout)},
                             {"sims", f.sims},
                             {"roll_success", rolled},
                             {"stops", stops},
                             {"mean_slide_m", slide / n},
                             {"sampled_steps", f.sampled_steps},
                             {"dt_s", r.trials.empty() ? 0.0 : r.trials.front().dt}};
  doc["classes"] = {{"stabilising", classes[0]},
                    {"radial", classes[1]},
                    {"wall", classes[2]},
                    {"other", classes[3]}};
  doc["seeds"] = seeds;
  if (cells) doc["cells"] = list;
  return doc;
}

inline nlohmann::ordered_json forceFieldJson(const granular::ForceFieldOutput& out,
                                             const viz::ForceFieldDrawing& d, bool cells) {
  const granular::ForceGrid g = out.cases.empty() ? granular::ForceGrid{} : out.cases[0].field.grid;
  nlohmann::ordered_json doc{
      {"command", "pile --force-field"},
      {"seed", out.seed},
      {"sims", out.sims},
      {"threads", out.threads},
      {"every", out.every},
      {"field", "mean ball-ball contact force [N], hand frame"},
      {"grid", {{"cell", g.cell}, {"x", {g.x_min, g.x_max}}, {"y", {g.y_min, g.y_max}}}},
      {"rule",
       {{"cone_deg", d.rule.cone_deg},
        {"front", {d.rule.back, d.rule.front}},
        {"half_width", d.rule.half_width},
        {"origin", vec2Json(d.rule.origin)},
        {"wall_share", d.rule.wall_share},
        {"min_sim_share", d.min_sim_share},
        {"min_sims", d.min_sims}}},
      {"f_ref_N", viz::forceReference(out, d)},
      {"interrupted", out.interrupted},
      {"wall_seconds", out.wall_seconds}};
  nlohmann::ordered_json cs = nlohmann::ordered_json::array();
  for (const auto& c : out.cases) cs.push_back(forceCaseJson(c, d, cells));
  doc["cases"] = cs;
  return doc;
}

inline void runForceFieldCommand(const ForceFieldArgs& a, const granular::TrialConfig& base,
                                 std::ostream& os) {
  std::vector<granular::ForceCase> cases = granular::forceFieldCases(base);
  if (a.which != "all") {
    std::erase_if(cases, [&](const granular::ForceCase& c) { return c.name != a.which; });
    if (cases.empty())
      throw std::invalid_argument("--force-field " + a.which +
                                  ": expected free_small, free_large, wall, corner or all");
  }
  checkOutputPath(a.svg);
  granular::ForceGrid grid;
  grid.cell = a.cell;
  std::cerr << "ece pile --force-field " << a.which << ": seed " << a.seed << ", " << a.sims
            << " sims per case, " << a.threads << " threads\n";
  const granular::ForceFieldOutput out = granular::runForceFields(
      cases, a.sims, a.seed, a.threads, grid, a.every,
      [&, last = -1](int done, int total) mutable {
        const int pct = 100 * done / total;  // a line per 5 %, not per simulation
        if (pct / 5 == last / 5 && done != total) return;
        last = pct;
        std::cerr << "\rece pile --force-field " << a.which << ": " << done << "/" << total
                  << " simulations" << std::flush;
      },
      watchInterrupts());
  std::cerr << "\n";
  const viz::ForceFieldDrawing d;
  if (!a.svg.empty() && !out.cases.empty()) writeOutput(a.svg, viz::forceFieldDocument(out, d));
  if (a.json) {
    os << forceFieldJson(out, d, true).dump(1) << "\n";
  } else {
    const nlohmann::ordered_json doc = forceFieldJson(out, d, false);
    os << "force field, seed " << a.seed << ", reference " << doc["f_ref_N"].get<double>() << " N, "
       << out.wall_seconds << " s\n";
    for (const auto& c : doc["cases"])
      os << "  " << c["name"].get<std::string>() << ": " << c["sims"] << " sims, roll "
         << c["roll_success"] << ", stops " << c["stops"].dump() << ", classes "
         << c["classes"].dump() << "\n";
  }
  if (out.interrupted) exitIfInterrupted("ece pile --force-field");
}

}  // namespace ece::cli

// examples/cli/strategy_file.hpp — the §7 grasping strategy as data: the "strategy" object of a
// pile or order file, and strategy files (`ece pile ... --strategy FILE`, data/piles/strategy_*).
//
// Usage:
//   granular::Strategy s = ece::cli::loadStrategyFile("data/piles/strategy_paper.json");
//
// "strategy" is either today's parameters {speed, slide, force_limit, start_gap, wall_stop},
// which fill the paper's sequence (granular::paperStrategy), or {"sequence": [step, ...]}, an
// ECE sequence (granular/strategy.hpp). A step:
//   {"policy": "guarded_move", "from": "free", "to": "table", "speed": 0.1, "height": 0.03,
//    "gap": 0.06, "stop": {"contact": "table"}}
//   {"policy": "slide", "from": "table", "to": "table", "speed": 0.1,
//    "stop": {"travel": 0.06, "force": 17, "wall": 0.003}}          (force, wall: optional guards)
//   {"policy": "guarded_slide", "from": "table", "to": "pile", "speed": 0.1,
//    "stop": {"force": 17, "travel": 0.3, "wall": 0.003}}           (wall optional)
//   {"policy": "hold", "stop": {"time": 0.3}}
//   {"policy": "close", "turn_deg": 45, "stop": {"time": 0.5}}
//   {"policy": "lift", "speed": 0.2, "stop": {"height": 0.1}}
// (SI units; each step may carry a "note"). Read through the bounded reader; every refusal names
// the file, the JSON pointer and the value: an unknown policy or field, a missing stop condition,
// a negative speed, an empty sequence, a sequence without a grasp (granular::checkStrategy).
#pragma once

#include <numbers>
#include <string>

#include "ece/granular/strategy.hpp"
#include "ece/granular/trial.hpp"
#include "ece/io/json_file.hpp"
#include "pile_fields.hpp"

namespace ece::cli {

namespace detail {

inline granular::Manifold readManifold(const PileFields& f, const nlohmann::ordered_json& v,
                                       const std::string& p) {
  const std::string m = f.choice(v, p, {"free", "table", "pile", "wall"});
  using M = granular::Manifold;
  return m == "free" ? M::Free : m == "table" ? M::Table : m == "pile" ? M::Pile : M::Wall;
}

/// A required number: missing is refused with what the step needs.
inline void required(const PileFields& f, const nlohmann::ordered_json& v, const std::string& ptr,
                     const char* key, double lo, double hi, double& x, const char* why) {
  if (!v.contains(key)) f.fail(ptr + "/" + key, std::string("missing (") + why + ")");
  f.number(v, ptr, key, lo, hi, x);
}

/// One step of a sequence at pointer p.
inline granular::StrategyStep readStep(const PileFields& f, const nlohmann::ordered_json& v,
                                       const std::string& p) {
  using P = granular::StepPolicy;
  if (!v.is_object()) f.fail(p, "expected a step object, got " + v.dump());
  if (!v.contains("policy"))
    f.fail(p + "/policy", "missing (guarded_move, slide, guarded_slide, hold, close or lift)");
  const std::string name =
      f.choice(v["policy"], p + "/policy",
               {"guarded_move", "slide", "guarded_slide", "hold", "close", "lift"});
  granular::StrategyStep s;
  s.policy = name == "guarded_move"    ? P::GuardedMove
             : name == "slide"         ? P::Slide
             : name == "guarded_slide" ? P::GuardedSlide
             : name == "hold"          ? P::Hold
             : name == "close"         ? P::Close
                                       : P::Lift;
  const bool motion =
      s.policy == P::GuardedMove || s.policy == P::Slide || s.policy == P::GuardedSlide;
  if (motion)
    f.object(
        v, p,
        s.policy == P::GuardedMove
            ? std::initializer_list<const char*>{"policy", "from", "to", "speed", "height", "gap",
                                                 "stop", "note"}
            : std::initializer_list<const char*>{"policy", "from", "to", "speed", "stop", "note"});
  else if (s.policy == P::Hold)
    f.object(v, p, {"policy", "stop", "note"});
  else if (s.policy == P::Close)
    f.object(v, p, {"policy", "turn_deg", "stop", "note"});
  else
    f.object(v, p, {"policy", "speed", "stop", "note"});
  if (v.contains("note") && !v["note"].is_string())
    f.fail(p + "/note", "expected a string, got " + v["note"].dump());
  if (motion) {
    for (const char* k : {"from", "to"})
      if (!v.contains(k)) f.fail(p + "/" + k, "missing (free, table, pile or wall)");
    s.from = readManifold(f, v["from"], p + "/from");
    s.to = readManifold(f, v["to"], p + "/to");
  }
  if (s.policy != P::Hold && s.policy != P::Close)
    required(f, v, p, "speed", 0.001, 2.0, s.speed, "m/s");
  if (s.policy == P::GuardedMove) {
    required(f, v, p, "height", 0.001, 0.5, s.height, "start height above the table, m");
    required(f, v, p, "gap", 0.0, 1.0, s.gap, "where the tip lands in front of the pile, m");
  }
  if (s.policy == P::Close) {
    double deg = NAN;
    required(f, v, p, "turn_deg", 0.0, 90.0, deg, "the plate turns tip-up by theta + turn_deg");
    s.turn = deg * std::numbers::pi / 180.0;
  }
  const std::string sp = p + "/stop";
  const char* ends = s.policy == P::GuardedMove    ? "contact"
                     : s.policy == P::Slide        ? "travel; optional guards force, wall"
                     : s.policy == P::GuardedSlide ? "force and travel; optional wall"
                     : s.policy == P::Lift         ? "height"
                                                   : "time";
  if (!v.contains("stop"))
    f.fail(sp, std::string("missing stop condition (a ") + name + " ends on: " + ends + ")");
  const auto& st = v["stop"];
  switch (s.policy) {
    case P::GuardedMove:
      f.object(st, sp, {"contact"});
      if (!st.contains("contact")) f.fail(sp + "/contact", "missing (the manifold reached: table)");
      f.choice(st["contact"], sp + "/contact", {"table"});
      break;
    case P::Slide:
    case P::GuardedSlide:
      f.object(st, sp, {"travel", "force", "wall"});
      required(f, st, sp, "travel", 0.0, 2.0, s.travel, "m on the table since the first slide");
      if (s.policy == P::GuardedSlide)
        required(f, st, sp, "force", 0.01, 1000.0, s.force, "the contact-force event, N");
      else
        f.number(st, sp, "force", 0.01, 1000.0, s.force);
      f.number(st, sp, "wall", 0.0, 0.1, s.wall);
      break;
    case P::Hold:
    case P::Close:
      f.object(st, sp, {"time"});
      required(f, st, sp, "time", s.policy == P::Close ? 0.01 : 0.0, 10.0, s.time, "s");
      break;
    case P::Lift:
      f.object(st, sp, {"height"});
      required(f, st, sp, "height", 0.001, 1.0, s.height, "m above the table");
      break;
  }
  return s;
}

/// The sequence at pointer p ("/strategy/sequence" or "/sequence"), checked as a whole.
inline granular::Strategy readSequence(const PileFields& f, const nlohmann::ordered_json& doc,
                                       const nlohmann::ordered_json& v, const std::string& p) {
  if (!v.is_array()) f.fail(p, "expected an array of steps, got " + v.dump());
  if (v.size() > 64) f.fail(p, "expected at most 64 steps, got " + std::to_string(v.size()));
  granular::Strategy s;
  for (std::size_t i = 0; i < v.size(); ++i)
    s.steps.push_back(readStep(f, v[i], p + "/" + std::to_string(i)));
  if (const auto e = granular::checkStrategy(s)) {
    // a step's field is shown as written; the whole sequence by its policies
    std::string got;
    for (const granular::StrategyStep& t : s.steps)
      got += std::string(got.empty() ? "" : ", ") + granular::toString(t.policy);
    const std::string at =
        e->step < 0 ? p
                    : p + "/" + std::to_string(e->step) + (e->field.empty() ? "" : "/" + e->field);
    const nlohmann::ordered_json::json_pointer jp(at);
    if (e->step < 0)
      got = got.empty() ? "[]" : "[" + got + "]";
    else
      got = doc.contains(jp) ? doc[jp].dump() : "";
    f.fail(at, e->what + (got.empty() ? "" : ", got " + got));
  }
  return s;
}

/// The "strategy" and "shovel" objects of a pile or order file, into c.
inline void readStrategy(const PileFields& f, const nlohmann::ordered_json& doc,
                         granular::TrialConfig& c) {
  if (doc.contains("strategy")) {
    const auto& v =
        f.object(doc["strategy"], "/strategy",
                 {"speed", "slide", "force_limit", "start_gap", "wall_stop", "sequence"});
    if (v.contains("sequence")) {
      if (v.size() > 1) {
        std::string keys;
        for (const auto& [k, _] : v.items()) keys += std::string(keys.empty() ? "" : ", ") + k;
        f.fail("/strategy", "give either the parameters or a sequence, got " + keys);
      }
      c.sequence = readSequence(f, doc, v["sequence"], "/strategy/sequence");
    }
    f.number(v, "/strategy", "speed", 0.001, 2.0, c.speed);
    f.number(v, "/strategy", "slide", 0.01, 2.0, c.slide);
    f.number(v, "/strategy", "force_limit", 0.01, 1000.0, c.force_limit);
    f.number(v, "/strategy", "start_gap", 0.0, 1.0, c.start_gap);
    f.number(v, "/strategy", "wall_stop", 0.0, 0.1, c.wall_stop);
  }
  if (doc.contains("shovel")) {
    const auto& v = f.object(
        doc["shovel"], "/shovel",
        {"width", "finger_length", "palm_length", "back_height", "thickness", "theta_deg"});
    granular::ShovelGeometry& g = c.shovel;
    f.number(v, "/shovel", "width", 0.01, 1.0, g.width);
    f.number(v, "/shovel", "finger_length", 0.01, 1.0, g.finger_length);
    f.number(v, "/shovel", "palm_length", 0.005, 1.0, g.palm_length);
    f.number(v, "/shovel", "back_height", 0.005, 1.0, g.back_height);
    f.number(v, "/shovel", "thickness", 0.001, 0.1, g.thickness);
    double deg = g.theta * 180.0 / std::numbers::pi;
    f.number(v, "/shovel", "theta_deg", 1.0, 80.0, deg);
    if (v.contains("theta_deg")) g.theta = deg * std::numbers::pi / 180.0;
  }
}

}  // namespace detail

/// A strategy file: {"note": "...", "sequence": [step, ...]}, the "strategy" object of a pile
/// file in its sequence form.
inline granular::Strategy loadStrategyFile(const std::string& path,
                                           const io::ReadLimits& limits = {}) {
  const nlohmann::ordered_json doc = io::readJsonFile(path, limits);
  const detail::PileFields f(path);
  f.object(doc, "", {"sequence", "note"});
  if (doc.contains("note") && !doc["note"].is_string())
    f.fail("/note", "expected a string, got " + doc["note"].dump());
  if (!doc.contains("sequence")) f.fail("/sequence", "missing (an array of ECE steps)");
  return detail::readSequence(f, doc, doc["sequence"], "/sequence");
}

}  // namespace ece::cli

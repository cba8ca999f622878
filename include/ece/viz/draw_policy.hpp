// ece/viz/draw_policy.hpp — a contingent policy as a compact layered graph in SVG.
//
// Usage:
//   nlohmann::ordered_json plan = ece::app::planJson(concerrt_planner);   // has "policy"
//   std::ofstream("policy.svg") << ece::viz::drawPolicy(plan);
//
// Drawn from the plan JSON alone (so `ece plan --svg` and the docs draw the same), like the
// paper's real-robot policy figure: every belief is a small box labelled by the contact event it
// is entered by ("LT", "LT,RF", "free"; body names shortened to initials, the full names in the
// legend and in a <title> tooltip; a label over 12 characters is cut with "…") with P(b)
// beneath. A run of beliefs without a contingency is one horizontal strip (arrows between boxes,
// the probability shown when below 0.995), so the graph gets a layer per branching rather than
// per action; a run wider than PolicyDrawingStyle::max_strip_width (640 px) goes on in the next
// layer. The strips are laid out by detail/policy_layout.hpp (longest-path layers, barycentre
// crossing reduction, isotonic x) and their edges routed by detail/policy_edges.hpp: downward,
// the edges of one box side by side, each labelled by its transition probability where the label
// covers no box, no other label and, where there is room, no line. Open contingencies are
// dashed, goals green, and the most likely path (from b0 the outcome with the largest
// p * P(target) until the goal) red.
//
// Size: a policy whose strips fall into L layers is 42 + 74 L px tall; it is as wide as the
// widest layer packed (16 px margins, 12 px gaps, 8 px per edge passing through), the title or
// the legend. The ConCERRT policies (seed 1) of gripper_pomdp (50 beliefs), wam_wall (49) and
// gripper_large_maze (90) are 851x1004, 1318x486 and 1289x1448 px (tests/viz/data); a denser
// DAG gets more layers, never more than it has strips.
// Same input bytes, same SVG bytes. Bad input throws std::invalid_argument naming the JSON path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "ece/viz/detail/policy_style.hpp"

// Header-only (the default): drawPolicy is defined in this header. Compiled (ECE_COMPILED_VIZ,
// set by the ece::viz target for everything that links it): it is compiled once in src/viz and
// only declared here, so a unit that draws a policy does not compile the layout and SVG code at
// -O3 again (it was 40 % of test_concerrt's object code). The picture's parts
// (detail/policy_svg.hpp and what it includes) stay inline either way; a test of them includes
// them.
#ifdef ECE_COMPILED_VIZ
#define ECE_VIZ_INLINE
#else
#define ECE_VIZ_INLINE inline
#endif

namespace ece::viz {

/// The plan's "policy" as an SVG document (std::invalid_argument naming the JSON path when it
/// has none or it is malformed).
ECE_VIZ_INLINE std::string drawPolicy(const nlohmann::ordered_json& plan,
                                      const PolicyDrawingStyle& st = {});

}  // namespace ece::viz

#ifndef ECE_COMPILED_VIZ
#include "ece/viz/detail/draw_policy_impl.hpp"
#endif

// ece/viz/detail/draw_policy_impl.hpp — the body of viz/draw_policy.hpp's drawPolicy: included
// by that header (header-only) or compiled once in ece::viz (ECE_COMPILED_VIZ, src/viz).
#pragma once

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "ece/viz/detail/policy_svg.hpp"
#include "ece/viz/draw_policy.hpp"
#include "ece/viz/xml.hpp"

namespace ece::viz {

ECE_VIZ_INLINE std::string drawPolicy(const nlohmann::ordered_json& plan,
                                      const PolicyDrawingStyle& st) {
  const detail::PolicyPicture pic = detail::policyPicture(plan, st);
  const int n = static_cast<int>(pic.pv.nodes.size());
  int layers = 0, open = 0, drawn = 0;
  for (int l : pic.lay.layer) layers = std::max(layers, l + 1);
  for (int u = 0; u < n; ++u) {
    drawn += pic.run_of[static_cast<std::size_t>(u)] >= 0 ? 1 : 0;
    open += pic.pv.nodes[static_cast<std::size_t>(u)].kind == "open" ? 1 : 0;
  }
  std::ostringstream body;
  std::string title =
      (plan.contains("planner") && plan["planner"].is_string() ? plan["planner"].get<std::string>()
                                                               : std::string("contingent")) +
      " policy: P(\xCF\x80) = ";
  title += plan.contains("p_pi") && plan["p_pi"].is_number()
               ? detail::prob(plan["p_pi"].get<double>())
               : std::string("?");
  if (plan.contains("status") && plan["status"].is_string())
    title += ", " + plan["status"].get<std::string>();
  title += "; " + detail::counted(static_cast<std::size_t>(n), "belief") + " (" +
           std::to_string(open) + " open) in " +
           detail::counted(static_cast<std::size_t>(layers), "layer");
  if (drawn < n) title += ", " + std::to_string(n - drawn) + " not reachable from b0 (not drawn)";
  body << "<text x=\"16\" y=\"20\" font-size=\"14\">" << xmlEscape(title) << "</text>\n";
  const double legend_w = detail::drawLegend(body, pic);
  for (std::size_t c = 0; c < pic.lay.chains.size(); ++c) detail::drawEdge(body, pic, c, st);
  for (const auto& run : pic.runs) {
    if (pic.run_of[static_cast<std::size_t>(run.front())] < 0) continue;
    for (std::size_t k = 0; k < run.size(); ++k) {
      if (k > 0) detail::drawLink(body, pic, run[k - 1], run[k], st);
      detail::drawCell(body, pic, run[k], st);
    }
  }
  for (const auto& label : detail::edgeLabels(pic, st)) detail::drawEdgeLabel(body, pic, label);
  const double w =
      std::ceil(std::max({pic.lay.total_width, legend_w, 16 + detail::textWidth(title, 14) + 16}));
  const double h = std::ceil(st.top + layers * (st.cell_height + st.layer_gap) - st.layer_gap + 16);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << detail::px(w) << "\" height=\""
    << detail::px(h) << "\" viewBox=\"0 0 " << detail::px(w) << " " << detail::px(h)
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n<defs>";
  for (const auto& [id, colour] :
       {std::pair{"arrow", "#666"}, std::pair{"hot", detail::pathColour()}})
    s << "<marker id=\"" << id
      << "\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"6\" "
      << "markerHeight=\"6\" markerUnits=\"userSpaceOnUse\" orient=\"auto\"><path d=\"M0,0 L10,5 "
         "L0,10 z\" fill=\""
      << colour << "\"/></marker>";
  s << "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body.str() << "</svg>\n";
  return s.str();
}

}  // namespace ece::viz

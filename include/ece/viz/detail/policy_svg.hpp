// ece/viz/detail/policy_svg.hpp — the SVG elements of a policy picture (viz/draw_policy.hpp):
// its belief boxes, the links of a strip, the routed edges with their labels, and the legend.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ece/viz/detail/policy_edges.hpp"
#include "ece/viz/svg.hpp"
#include "ece/viz/xml.hpp"

namespace ece::viz::detail {

inline std::string px(double v) {
  return Canvas::num(v);
}
/// "1 belief", "3 beliefs": the count read aloud in the title and the legend.
inline std::string counted(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

/// One belief: a box (dashed when open, green for the goal, red outline on the path) with its
/// contact label and P(b) beneath; the tooltip has the full label, the node and its action.
inline void drawCell(std::ostringstream& s, const PolicyPicture& pic, int u,
                     const PolicyDrawingStyle& st) {
  const auto& node = pic.pv.nodes[static_cast<std::size_t>(u)];
  const auto [cx, cy] = cellCentre(pic, u, st);
  const double w = pic.cell_w[static_cast<std::size_t>(u)], h = st.cell_height;
  // A planner may end a branch in a goal node of its own besides plan/policy/goal_node.
  const bool goal = u == pic.pv.goal || node.kind == "goal", open = node.kind == "open";
  const std::string fill = goal ? "#c8ecc0" : open ? "#fde8dc" : "#e8eef8";
  std::string stroke = goal ? "#2e7d32" : open ? "#b0522b" : "#44546a";
  double sw = u == pic.pv.root ? 1.8 : 1.0;
  if (pic.on_path[static_cast<std::size_t>(u)]) stroke = pathColour(), sw = 2.4;
  std::string tip = (u == pic.pv.root ? "b0 (start), node " : "node ") + std::to_string(u) + ": " +
                    node.kind + ", P(b) = " + prob(node.probability) +
                    "\nentered by: " + (node.label.empty() ? "-" : node.label);
  if (!node.action.empty()) tip += "\naction: " + node.action;
  s << "<g><title>" << xmlEscape(tip) << "</title><rect x=\"" << px(cx - w / 2) << "\" y=\""
    << px(cy - h / 2) << "\" width=\"" << px(w) << "\" height=\"" << px(h) << "\" rx=\"5\" fill=\""
    << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"" << px(sw) << "\""
    << (open ? " stroke-dasharray=\"4,3\"" : "") << "/>";
  s << "<text x=\"" << px(cx) << "\" y=\"" << px(cy - 1) << "\" text-anchor=\"middle\""
    << " font-size=\"11.5\" font-weight=\"bold\">"
    << xmlEscape(pic.text[static_cast<std::size_t>(u)]) << "</text><text x=\"" << px(cx)
    << "\" y=\"" << px(cy + 11) << "\" text-anchor=\"middle\""
    << " font-size=\"9\" fill=\"#555\">" << prob(node.probability) << "</text></g>\n";
  if (u == pic.pv.root)  // left of the box: above it is the legend
    s << "<text x=\"" << px(cx - w / 2 - 2) << "\" y=\"" << px(cy + 4)
      << "\" text-anchor=\"end\" font-size=\"10\" fill=\"#333\">b0</text>\n";
}

/// The arrow between neighbouring boxes of a strip, with its probability when below 0.995.
inline void drawLink(std::ostringstream& s, const PolicyPicture& pic, int u, int v,
                     const PolicyDrawingStyle& st) {
  const Box a = cellBox(pic, u, st), b = cellBox(pic, v, st);
  const double y = (a.y0 + a.y1) / 2;
  const bool hot = pic.path_edges.count({u, v}) > 0;
  s << "<line x1=\"" << px(a.x1) << "\" y1=\"" << px(y) << "\" x2=\"" << px(b.x0) << "\" y2=\""
    << px(y) << "\" stroke=\"" << (hot ? pathColour() : "#666") << "\" stroke-width=\""
    << (hot ? "2.4" : "1.2") << "\" marker-end=\"url(#" << (hot ? "hot" : "arrow") << ")\"/>\n";
  const double p = linkProbability(pic.pv, u, v);
  const auto [lx, ly] = linkLabelAt(pic, u, v, st);
  if (p < 0.995)
    s << "<text x=\"" << px(lx) << "\" y=\"" << px(ly)
      << "\" text-anchor=\"middle\" font-size=\"8.5\" fill=\"#1a4d99\">" << prob(p) << "</text>\n";
}

inline std::string edgeTitle(const PolicyPicture& pic, int u, int v) {
  return "node " + std::to_string(u) + " -> " + std::to_string(v) +
         ": p = " + prob(linkProbability(pic.pv, u, v));
}

/// An edge between strips: a vertical-tangent curve between layers, straight through each layer
/// it passes, dashed into an open contingency; its label is drawn later, above every line.
inline void drawEdge(std::ostringstream& s, const PolicyPicture& pic, std::size_t c,
                     const PolicyDrawingStyle& st) {
  const int u = pic.runs[static_cast<std::size_t>(pic.lay.chains[c].front())].back();
  const int v = pic.runs[static_cast<std::size_t>(pic.lay.chains[c].back())].front();
  const auto pts = edgePoints(pic, c, st);
  std::ostringstream d;
  d << "M" << px(pts[0].first) << "," << px(pts[0].second);
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const auto [x0, y0] = pts[k - 1];
    const auto [x1, y1] = pts[k];
    const double ym = (y0 + y1) / 2;
    if (k % 2 == 0)  // through a layer
      d << " L" << px(x1) << "," << px(y1);
    else
      d << " C" << px(x0) << "," << px(ym) << " " << px(x1) << "," << px(ym) << " " << px(x1) << ","
        << px(y1);
  }
  const bool hot = pic.path_edges.count({u, v}) > 0;
  s << "<g><title>" << xmlEscape(edgeTitle(pic, u, v)) << "</title><path d=\"" << d.str()
    << "\" fill=\"none\" stroke=\"" << (hot ? pathColour() : "#777") << "\" stroke-width=\""
    << (hot ? "2.6" : "1.1") << "\""
    << (pic.pv.nodes[static_cast<std::size_t>(v)].kind == "open" ? " stroke-dasharray=\"4,3\"" : "")
    << " marker-end=\"url(#" << (hot ? "hot" : "arrow") << ")\"/></g>\n";
}

/// An edge's probability, white-haloed so that it stays legible over the lines it sits on.
inline void drawEdgeLabel(std::ostringstream& s, const PolicyPicture& pic, const EdgeLabel& l) {
  const bool hot = pic.path_edges.count({l.from, l.to}) > 0;
  s << "<g><title>" << xmlEscape(edgeTitle(pic, l.from, l.to)) << "</title><text x=\"" << px(l.x)
    << "\" y=\"" << px(l.y) << "\" text-anchor=\""
    << (l.anchor < 0    ? "end"
        : l.anchor == 0 ? "middle"
                        : "start")
    << "\" font-size=\"9\" fill=\"" << (hot ? "#a01010" : "#1a4d99")
    << "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">"
    << prob(linkProbability(pic.pv, l.from, l.to)) << "</text></g>\n";
}

/// The legend below the title: the box kinds and the path in a row, the short names beneath.
/// Returns its width in px.
inline double drawLegend(std::ostringstream& s, const PolicyPicture& pic) {
  double x = 16;
  auto box = [&](const char* fill, const char* stroke, const char* dash, const std::string& what) {
    s << "<rect x=\"" << px(x) << "\" y=\"31\" width=\"22\" height=\"12\" rx=\"3\" fill=\"" << fill
      << "\" stroke=\"" << stroke << "\"" << dash << "/><text x=\"" << px(x + 27) << "\" y=\"41\">"
      << xmlEscape(what) << "</text>\n";
    x += 27 + textWidth(what, 11) + 16;
  };
  box("#e8eef8", "#44546a", "", "belief: contact event, P(b)");
  box("#fde8dc", "#b0522b", " stroke-dasharray=\"4,3\"", "open contingency");
  box("#c8ecc0", "#2e7d32", "", "goal");
  const std::string path =
      "most likely path: " + counted(pic.path.size(), "belief") + ", p = " + prob(pic.path_p);
  s << "<line x1=\"" << px(x) << "\" y1=\"37\" x2=\"" << px(x + 22) << "\" y2=\"37\" stroke=\""
    << pathColour() << "\" stroke-width=\"2.6\"/><text x=\"" << px(x + 27) << "\" y=\"41\">"
    << xmlEscape(path) << "</text>\n";
  double width = x + 27 + textWidth(path, 11) + 16;
  std::string key = "numbers: transition probability (none: >= 0.995)";
  for (const auto& [name, a] : pic.abbr) key += ",  " + a + " = " + name;
  s << "<text x=\"16\" y=\"58\" fill=\"#1a4d99\">" << xmlEscape(key) << "</text>\n";
  width = std::max(width, 32 + textWidth(key, 11));
  return width;
}

}  // namespace ece::viz::detail

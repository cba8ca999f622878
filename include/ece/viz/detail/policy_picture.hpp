// ece/viz/detail/policy_picture.hpp — the geometry of a policy picture (viz/draw_policy.hpp).
//
// Usage:
//   const auto pic = ece::viz::detail::policyPicture(plan, ece::viz::PolicyDrawingStyle{});
//   const auto [x, y] = ece::viz::detail::cellCentre(pic, node, style);   // px, -1 runs skipped
//
// Nodes become boxes in strips (policy_model.hpp's runs, cut to max_strip_width), the strips a
// layered graph (policy_layout.hpp) whose ports are the first and last box, so edges leave a
// strip at its last belief and enter at its first.
#pragma once

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ece/viz/detail/policy_layout.hpp"
#include "ece/viz/detail/policy_model.hpp"
#include "ece/viz/detail/policy_style.hpp"

namespace ece::viz {

namespace detail {

/// Characters of UTF-8 text (continuation bytes do not count).
inline std::size_t textChars(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}
/// A width estimate for sans-serif text: about 0.62 em per character.
inline double textWidth(const std::string& s, double px) {
  return 0.62 * px * static_cast<double>(textChars(s));
}
inline std::string cutLabel(const std::string& s, std::size_t chars) {
  if (textChars(s) <= chars) return s;
  std::size_t kept = 0, at = 0;
  while (at < s.size() && (kept < chars - 1 || (s[at] & 0xC0) == 0x80))
    kept += (s[at++] & 0xC0) != 0x80 ? 1 : 0;
  return s.substr(0, at) + "\xE2\x80\xA6";  // …
}
inline std::string prob(double p) {
  char b[16];
  std::snprintf(b, sizeof b, "%.2f", p);
  return b;
}

/// Everything the drawing needs: the policy, its strips and their layout, the highlighted path.
struct PolicyPicture {
  PolicyView pv;
  std::map<std::string, std::string> abbr;
  std::vector<std::vector<int>> runs;
  std::vector<int> run_of;        ///< per node: its strip, -1 unreachable
  std::vector<double> cell_x;     ///< per node: centre x relative to its strip's centre
  std::vector<double> cell_w;     ///< per node
  std::vector<std::string> text;  ///< per node: the label as drawn
  LayeredLayout lay;
  std::set<std::pair<int, int>> path_edges;
  std::vector<char> on_path;  ///< per node
  double path_p = 1.0;        ///< product of the path's transition probabilities
  std::vector<int> path;
};

inline double linkProbability(const PolicyView& pv, int u, int v) {
  double p = 0.0;
  for (const auto& o : pv.nodes[static_cast<std::size_t>(u)].outcomes)
    if (o.target == v) p += o.probability;
  return p;
}
/// px between two boxes of a strip: an arrow, and room for its probability when below 0.995.
inline double linkGap(double p) {
  return p < 0.995 ? 26.0 : 12.0;
}

/// Runs cut into strips no wider than `max_width` px (a long run of actions continues one layer
/// lower, where the layout puts it under the end of the last piece): one long run must not set
/// the width of the whole picture. A single box wider than that stays whole.
inline std::vector<std::vector<int>> cutRuns(const PolicyPicture& pic, double max_width) {
  std::vector<std::vector<int>> strips;
  for (const auto& run : pic.runs) {
    strips.emplace_back();
    double x = 0.0;
    for (int u : run) {
      const double gap =
          strips.back().empty() ? 0.0 : linkGap(linkProbability(pic.pv, strips.back().back(), u));
      const double w = pic.cell_w[static_cast<std::size_t>(u)];
      if (!strips.back().empty() && x + gap + w > max_width) strips.emplace_back(), x = 0.0;
      x += (strips.back().empty() ? 0.0 : gap) + w;
      strips.back().push_back(u);
    }
  }
  return strips;
}

/// Boxes of every strip, placed left to right; the strips as layout input (ports at the ends).
inline LayoutInput stripInput(PolicyPicture& pic, const PolicyDrawingStyle& st) {
  const std::size_t n = pic.pv.nodes.size();
  pic.run_of.assign(n, -1);
  pic.cell_x.assign(n, 0.0);
  pic.cell_w.assign(n, 0.0);
  pic.text.assign(n, "");
  for (std::size_t u = 0; u < n; ++u) {
    pic.text[u] = cutLabel(shortLabel(pic.pv.nodes[u].label, pic.abbr), st.label_chars);
    pic.cell_w[u] = std::max(st.min_cell_width, textWidth(pic.text[u], 11.5) + 10);
  }
  pic.runs = cutRuns(pic, st.max_strip_width);
  LayoutInput in;
  for (std::size_t r = 0; r < pic.runs.size(); ++r) {
    double x = 0.0;
    for (std::size_t k = 0; k < pic.runs[r].size(); ++k) {
      const auto u = static_cast<std::size_t>(pic.runs[r][k]);
      pic.run_of[u] = static_cast<int>(r);
      if (k > 0) x += linkGap(linkProbability(pic.pv, pic.runs[r][k - 1], pic.runs[r][k]));
      pic.cell_x[u] = x + pic.cell_w[u] / 2;
      x += pic.cell_w[u];
    }
    for (int u : pic.runs[r]) pic.cell_x[static_cast<std::size_t>(u)] -= x / 2;
    in.width.push_back(x);
    in.in_port.push_back(pic.cell_x[static_cast<std::size_t>(pic.runs[r].front())]);
    in.out_port.push_back(pic.cell_x[static_cast<std::size_t>(pic.runs[r].back())]);
  }
  const auto out = distinctTargets(pic.pv);
  in.out.resize(pic.runs.size());
  for (std::size_t r = 0; r < pic.runs.size(); ++r)
    for (int v : out[static_cast<std::size_t>(pic.runs[r].back())])
      in.out[r].push_back(pic.run_of[static_cast<std::size_t>(v)]);
  in.root = pic.run_of[static_cast<std::size_t>(pic.pv.root)];
  in.sink = pic.run_of[static_cast<std::size_t>(pic.pv.goal)];
  return in;
}

inline PolicyPicture policyPicture(const nlohmann::ordered_json& plan,
                                   const PolicyDrawingStyle& st) {
  PolicyPicture pic;
  pic.pv = readPolicy(plan);
  pic.abbr = bodyAbbreviations(pic.pv);
  pic.runs = policyRuns(pic.pv);
  const LayoutInput in = stripInput(pic, st);
  pic.lay = layoutLayered(in);
  for (std::size_t u = 0; u < pic.run_of.size(); ++u)  // strips the root does not reach
    if (pic.lay.layer[static_cast<std::size_t>(pic.run_of[u])] < 0) pic.run_of[u] = -1;
  pic.path = mostLikelyPath(pic.pv);
  pic.on_path.assign(pic.pv.nodes.size(), 0);
  for (std::size_t k = 0; k < pic.path.size(); ++k) {
    pic.on_path[static_cast<std::size_t>(pic.path[k])] = 1;
    if (k == 0) continue;
    pic.path_edges.emplace(pic.path[k - 1], pic.path[k]);
    pic.path_p *= linkProbability(pic.pv, pic.path[k - 1], pic.path[k]);
  }
  return pic;
}

/// Centre of a node's box in px.
inline std::pair<double, double> cellCentre(const PolicyPicture& pic, int u,
                                            const PolicyDrawingStyle& st) {
  const auto r = static_cast<std::size_t>(pic.run_of[static_cast<std::size_t>(u)]);
  const double y = st.top + pic.lay.layer[r] * (st.cell_height + st.layer_gap) + st.cell_height / 2;
  return {pic.lay.x[r] + pic.cell_x[static_cast<std::size_t>(u)], y};
}

inline const char* pathColour() {
  return "#d62728";
}

}  // namespace detail
}  // namespace ece::viz

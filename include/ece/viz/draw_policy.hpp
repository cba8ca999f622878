// ece/viz/draw_policy.hpp — a contingent policy graph as SVG, branches labelled by contact events.
//
// Usage:
//   nlohmann::ordered_json plan = ece::planning::planJson(concerrt_planner);   // has "policy"
//   std::ofstream("policy.svg") << ece::viz::drawPolicy(plan);
//
// Layered drawing from the plan JSON alone (so `ece plan --svg` and the docs draw the same):
// beliefs are boxes in rows by longest distance from b_0, with their action and P(b); an edge
// per outcome carries the observed contact state ("left_tip, right_tip", like the paper's
// real-robot labels "I", "L", "I,L") and its transition probability. Open contingencies are
// dashed, the goal is green.
#pragma once

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ece::viz {

namespace detail {

inline std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

inline std::string fmt(const char* f, double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace detail

struct PolicyDrawingStyle {
  double node_width = 190.0, node_height = 58.0;  ///< px
  double column_gap = 40.0, row_gap = 120.0;      ///< px
};

namespace detail {

/// Longest-path layers from the root over reachable nodes (the graph is acyclic); the goal
/// (node 0) last; −1 for unreachable nodes.
inline std::vector<int> policyLayers(const nlohmann::ordered_json& nodes, int root) {
  const int n = static_cast<int>(nodes.size());
  std::vector<int> depth(static_cast<std::size_t>(n), -1);
  if (root >= 0 && root < n) depth[static_cast<std::size_t>(root)] = 0;
  for (int pass = 0; pass < n; ++pass) {
    bool changed = false;
    for (int u = 0; u < n; ++u) {
      if (depth[static_cast<std::size_t>(u)] < 0 ||
          !nodes[static_cast<std::size_t>(u)].contains("outcomes"))
        continue;
      for (const auto& o : nodes[static_cast<std::size_t>(u)]["outcomes"]) {
        const int t = o.value("target", -1);
        if (t < 0 || t >= n || t == 0) continue;
        if (depth[static_cast<std::size_t>(t)] < depth[static_cast<std::size_t>(u)] + 1) {
          depth[static_cast<std::size_t>(t)] = depth[static_cast<std::size_t>(u)] + 1;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  const int last = n > 0 ? *std::max_element(depth.begin(), depth.end()) : -1;
  if (n > 0) depth[0] = last + 1;
  return depth;
}

/// Node centres: one row per layer, each row centred in the width W (returned).
inline double layoutPolicy(const std::vector<int>& depth, const PolicyDrawingStyle& st,
                           std::vector<double>& cx, std::vector<double>& cy, double& H) {
  const int n = static_cast<int>(depth.size());
  std::map<int, std::vector<int>> rows;
  for (int u = 0; u < n; ++u)
    if (depth[static_cast<std::size_t>(u)] >= 0)
      rows[depth[static_cast<std::size_t>(u)]].push_back(u);
  std::size_t widest = 1;
  for (const auto& [d, r] : rows) widest = std::max(widest, r.size());
  const double W = 40.0 + static_cast<double>(widest) * (st.node_width + st.column_gap);
  H = 90.0 + static_cast<double>(rows.size()) * (st.node_height + st.row_gap);
  cx.assign(static_cast<std::size_t>(n), 0.0);
  cy.assign(static_cast<std::size_t>(n), 0.0);
  int row_index = 0;
  for (const auto& [d, r] : rows) {
    const double span = static_cast<double>(r.size()) * (st.node_width + st.column_gap);
    for (std::size_t k = 0; k < r.size(); ++k) {
      cx[static_cast<std::size_t>(r[k])] =
          (W - span) / 2 + (static_cast<double>(k) + 0.5) * (st.node_width + st.column_gap);
      cy[static_cast<std::size_t>(r[k])] = 70.0 + row_index * (st.node_height + st.row_gap);
    }
    ++row_index;
  }
  return W;
}

/// One node: a box coloured by kind, its name and P, the observation it is entered by and its
/// action.
inline void drawPolicyNode(std::ostringstream& s, const nlohmann::ordered_json& nu, int u, int root,
                           double cx, double cy, const PolicyDrawingStyle& st) {
  const std::string kind = nu.value("kind", std::string());
  const std::string fill = kind == "goal" ? "#d8f0d0" : kind == "open" ? "#fbe3d6" : "#e8eef8";
  const std::string dash = kind == "open" ? " stroke-dasharray=\"5,3\"" : "";
  const double x = cx - st.node_width / 2, y = cy - st.node_height / 2;
  s << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << st.node_width << "\" height=\""
    << st.node_height << "\" rx=\"8\" fill=\"" << fill << "\" stroke=\"#333\"" << dash << "/>\n";
  std::string title = (u == root ? "b0" : u == 0 ? "b_g" : "b" + std::to_string(u));
  title += "  " + kind + "  P=" + fmt("%.2f", nu.value("probability", 0.0));
  s << "<text x=\"" << x + 8 << "\" y=\"" << y + 16 << "\" font-weight=\"bold\">"
    << xmlEscape(title) << "</text>\n";
  s << "<text x=\"" << x + 8 << "\" y=\"" << y + 32 << "\">"
    << xmlEscape("in: " + nu.value("label", std::string())) << "</text>\n";
  if (nu.contains("action"))
    s << "<text x=\"" << x + 8 << "\" y=\"" << y + 48 << "\" fill=\"#7a3a00\">"
      << xmlEscape("do: " + nu["action"].value("action", std::string())) << "</text>\n";
}

}  // namespace detail

/// The plan's "policy" graph as an SVG document (throws std::invalid_argument without one).
inline std::string drawPolicy(const nlohmann::ordered_json& plan,
                              const PolicyDrawingStyle& st = {}) {
  using Json = nlohmann::ordered_json;
  if (!plan.is_object() || !plan.contains("policy") || !plan["policy"].contains("nodes"))
    throw std::invalid_argument("plan/policy: missing (not a contingent plan)");
  const Json& nodes = plan["policy"]["nodes"];
  const int n = static_cast<int>(nodes.size());
  const int root = plan["policy"].value("root", -1);
  const std::vector<int> depth = detail::policyLayers(nodes, root);
  std::vector<double> cx, cy;
  double H = 0.0;
  const double W = detail::layoutPolicy(depth, st, cx, cy, H);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
    << "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"7\" "
       "markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#555\"/></marker>"
       "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"20\" y=\"24\" font-size=\"14\">"
    << detail::xmlEscape(plan.value("planner", std::string("policy")))
    << " policy: P(&#960;) = " << detail::fmt("%.3f", plan.value("p_pi", 0.0)) << ", "
    << detail::xmlEscape(plan.value("status", std::string())) << "</text>\n";
  const double hh = st.node_height / 2;
  // Edges first, under the boxes.
  for (int u = 0; u < n; ++u) {
    const Json& nu = nodes[static_cast<std::size_t>(u)];
    if (depth[static_cast<std::size_t>(u)] < 0 || !nu.contains("outcomes")) continue;
    for (const auto& o : nu["outcomes"]) {
      const int t = o.value("target", -1);
      if (t < 0 || t >= n) continue;
      const double x1 = cx[static_cast<std::size_t>(u)], y1 = cy[static_cast<std::size_t>(u)] + hh;
      const double x2 = cx[static_cast<std::size_t>(t)], y2 = cy[static_cast<std::size_t>(t)] - hh;
      s << "<line x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2
        << "\" stroke=\"#555\" marker-end=\"url(#arrow)\"/>\n";
      const double lx = x1 + 0.35 * (x2 - x1), ly = y1 + 0.35 * (y2 - y1);
      s << "<text x=\"" << lx + 4 << "\" y=\"" << ly << "\" fill=\"#1a4d99\">"
        << detail::xmlEscape(o.value("label", std::string("?"))) << " ("
        << detail::fmt("%.2f", o.value("probability", 0.0)) << ")</text>\n";
    }
  }
  for (int u = 0; u < n; ++u)
    if (depth[static_cast<std::size_t>(u)] >= 0)
      detail::drawPolicyNode(s, nodes[static_cast<std::size_t>(u)], u, root,
                             cx[static_cast<std::size_t>(u)], cy[static_cast<std::size_t>(u)], st);
  s << "</svg>\n";
  return s.str();
}

}  // namespace ece::viz

// ece/viz/detail/policy_edges.hpp — where a policy picture's edges run and their labels sit.
//
// Usage:
//   const auto pts = ece::viz::detail::edgePoints(pic, c, style);  // chain c's points, px,
//   downward const auto labels = ece::viz::detail::edgeLabels(pic, style);  // one per chain, no
//   overlaps ece::viz::detail::cellBox(pic, node, style);                    // a belief's box, px
//
// An edge between strips leaves the bottom of its source's last box, runs straight through every
// layer it passes (its dummies) and enters the top of its target's first box; between layers it
// is a cubic with vertical tangents. The edges of one box leave (enter) it side by side, in the
// order of where they go (come from), so that a fan of edges does not start as one bundle.
// An edge's probability goes next to its first curve, near the source, where the reader starts
// following it. Labels are placed greedily in chain order, each at the first spot (from a
// staggered t outward along the curve, eight directions around each point) that overlaps no box,
// no strip's own probability, no label placed before and no line; failing that, one that only
// crosses lines. Labels at one fixed t ran into each other and onto the lines where the large
// policies fan several edges out of one box.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "ece/viz/detail/policy_picture.hpp"

namespace ece::viz::detail {

/// An axis-aligned rectangle in px.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
inline bool overlaps(const Box& a, const Box& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

/// A belief's box.
inline Box cellBox(const PolicyPicture& pic, int u, const PolicyDrawingStyle& st) {
  const auto [cx, cy] = cellCentre(pic, u, st);
  const double w = pic.cell_w[static_cast<std::size_t>(u)] / 2, h = st.cell_height / 2;
  return {cx - w, cy - h, cx + w, cy + h};
}

/// The extent of text of `size` px with its baseline at y, anchored at x: -1 end, 0 middle,
/// 1 start (the width estimate of textWidth, ascent 0.8 em, descent 0.25 em).
inline Box textBox(double x, double y, int anchor, const std::string& text, double size) {
  const double w = textWidth(text, size);
  const double x0 = anchor < 0 ? x - w : anchor == 0 ? x - w / 2 : x;
  return {x0, y - 0.8 * size, x0 + w, y + 0.25 * size};
}

/// Where the probability of the strip link u -> v is written (above the arrow between the boxes).
inline std::pair<double, double> linkLabelAt(const PolicyPicture& pic, int u, int v,
                                             const PolicyDrawingStyle& st) {
  const Box a = cellBox(pic, u, st), b = cellBox(pic, v, st);
  return {(a.x1 + b.x0) / 2, a.y0 + 2};
}

/// x at which an edge meets layout vertex `r`: a strip at the centre of its first box (entered)
/// or its last (left), a dummy at its own x.
inline double vertexX(const PolicyPicture& pic, int r, bool entered) {
  const auto i = static_cast<std::size_t>(r);
  if (r >= pic.lay.real) return pic.lay.x[i];
  const int u = entered ? pic.runs[i].front() : pic.runs[i].back();
  return pic.lay.x[i] + pic.cell_x[static_cast<std::size_t>(u)];
}

/// px right of its box's centre where chain `c` leaves (or enters) the box: the edges of one box
/// are spread along its border in the order of where they come from or go to, at most 8 px
/// apart, so that they do not start as one bundle whose labels could belong to any of them.
inline double portOffset(const PolicyPicture& pic, std::size_t c, bool leaving, double box_w) {
  const auto& chains = pic.lay.chains;
  auto key = [&](const std::vector<int>& ch) {  // the other end of the edge's first (last) curve
    return leaving ? vertexX(pic, ch[1], ch.size() == 2) : vertexX(pic, ch[ch.size() - 2], false);
  };
  const int mine = leaving ? chains[c].front() : chains[c].back();
  int rank = 0, count = 0;
  for (std::size_t o = 0; o < chains.size(); ++o) {
    if ((leaving ? chains[o].front() : chains[o].back()) != mine) continue;
    ++count;
    const double a = key(chains[o]), b = key(chains[c]);
    rank += a < b || (a == b && o < c) ? 1 : 0;
  }
  if (count < 2) return 0.0;
  const double gap = std::min(8.0, (box_w - 10) / (count - 1));
  return (rank - (count - 1) / 2.0) * gap;
}

/// The points edge `c` (a layout chain: strip, dummies, strip) runs through: even to odd index a
/// curve between layers, odd to even a straight run through a layer. y only grows.
inline std::vector<std::pair<double, double>> edgePoints(const PolicyPicture& pic, std::size_t c,
                                                         const PolicyDrawingStyle& st) {
  const auto& chain = pic.lay.chains[c];
  const int u = pic.runs[static_cast<std::size_t>(chain.front())].back();
  const int v = pic.runs[static_cast<std::size_t>(chain.back())].front();
  const double h = st.cell_height / 2;
  std::vector<std::pair<double, double>> pts;
  const auto [ux, uy] = cellCentre(pic, u, st);
  pts.emplace_back(ux + portOffset(pic, c, true, pic.cell_w[static_cast<std::size_t>(u)]), uy + h);
  for (std::size_t k = 1; k + 1 < chain.size(); ++k) {
    const auto d = static_cast<std::size_t>(chain[k]);
    const double y = st.top + pic.lay.layer[d] * (st.cell_height + st.layer_gap);
    pts.emplace_back(pic.lay.x[d], y);
    pts.emplace_back(pic.lay.x[d], y + st.cell_height);
  }
  const auto [vx, vy] = cellCentre(pic, v, st);
  // The arrow head ends on the box's border.
  pts.emplace_back(vx + portOffset(pic, c, false, pic.cell_w[static_cast<std::size_t>(v)]),
                   vy - h - 1);
  return pts;
}

/// The point at t of the curve from a to b with vertical tangents (controls at mid height).
inline std::pair<double, double> curveAt(std::pair<double, double> a, std::pair<double, double> b,
                                         double t) {
  const double sx = 3 * t * t - 2 * t * t * t, sy = 1.5 * t - 1.5 * t * t + t * t * t;
  return {a.first + sx * (b.first - a.first), a.second + sy * (b.second - a.second)};
}

/// A straight piece of a drawn line, px.
struct Segment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
/// Whether segment `s` touches box `b`: their bounding boxes meet and b's corners are not all on
/// one side of s's line.
inline bool crosses(const Segment& s, const Box& b) {
  if (std::max(s.x0, s.x1) < b.x0 || std::min(s.x0, s.x1) > b.x1 || std::max(s.y0, s.y1) < b.y0 ||
      std::min(s.y0, s.y1) > b.y1)
    return false;
  int pos = 0, neg = 0;
  for (const auto& [x, y] : {std::pair{b.x0, b.y0}, {b.x1, b.y0}, {b.x0, b.y1}, {b.x1, b.y1}}) {
    const double side = (s.x1 - s.x0) * (y - s.y0) - (s.y1 - s.y0) * (x - s.x0);
    pos += side > 0 ? 1 : 0, neg += side < 0 ? 1 : 0;
  }
  return pos < 4 && neg < 4;
}

/// Every edge as drawn, its curves cut into pieces of at most ~6 px, for label placement.
inline std::vector<Segment> edgeSegments(const PolicyPicture& pic, const PolicyDrawingStyle& st) {
  std::vector<Segment> segs;
  for (std::size_t c = 0; c < pic.lay.chains.size(); ++c) {
    const auto pts = edgePoints(pic, c, st);
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const double len =
          std::abs(pts[k].first - pts[k - 1].first) + pts[k].second - pts[k - 1].second;
      const int n = k % 2 == 0 ? 1 : std::max(8, static_cast<int>(len / 6));  // odd k: a curve
      auto prev = pts[k - 1];
      for (int i = 1; i <= n; ++i) {
        const auto q =
            k % 2 == 0 ? pts[k] : curveAt(pts[k - 1], pts[k], static_cast<double>(i) / n);
        segs.push_back({prev.first, prev.second, q.first, q.second});
        prev = q;
      }
    }
  }
  return segs;
}

/// An edge's probability as drawn: baseline at (x, y), text-anchor -1 end, 0 middle, 1 start.
struct EdgeLabel {
  int from = -1, to = -1;
  double x = 0, y = 0;
  int anchor = 1;
  Box box;
};

/// Where on its first curve edge `c` prefers its label, 0.25..0.75: edges leaving one strip,
/// ordered by where they go, take turns, so neighbouring labels start at different heights.
inline double labelStagger(const LayeredLayout& lay, std::size_t c) {
  const auto& me = lay.chains[c];
  int rank = 0, count = 0;
  for (std::size_t o = 0; o < lay.chains.size(); ++o) {
    const auto& other = lay.chains[o];
    if (other.front() != me.front()) continue;
    ++count;
    const double a = lay.x[static_cast<std::size_t>(other[1])],
                 b = lay.x[static_cast<std::size_t>(me[1])];
    rank += a < b || (a == b && o < c) ? 1 : 0;
  }
  return count < 2 ? 0.5 : 0.25 + 0.5 * rank / (count - 1);
}

/// Boxes and the strips' own probabilities: what no edge label may cover.
inline std::vector<Box> labelObstacles(const PolicyPicture& pic, const PolicyDrawingStyle& st) {
  std::vector<Box> taken;
  for (std::size_t u = 0; u < pic.run_of.size(); ++u)
    if (pic.run_of[u] >= 0) taken.push_back(cellBox(pic, static_cast<int>(u), st));
  for (const auto& run : pic.runs)
    for (std::size_t k = 1; k < run.size() && pic.run_of[static_cast<std::size_t>(run[0])] >= 0;
         ++k) {
      const double p = linkProbability(pic.pv, run[k - 1], run[k]);
      const auto [x, y] = linkLabelAt(pic, run[k - 1], run[k], st);
      if (p < 0.995) taken.push_back(textBox(x, y, 0, prob(p), 8.5));
    }
  return taken;
}

/// One label per layout chain (same order), placed as the header says: first where it touches
/// no line (its own included, so that it sits next to its line, not on it), else where it only
/// crosses lines, else at its staggered place. Around each point of the curve it tries eight
/// directions, the outer side of the turn first, 2 and 6 px clear of the point.
inline std::vector<EdgeLabel> edgeLabels(const PolicyPicture& pic, const PolicyDrawingStyle& st) {
  std::vector<Box> taken = labelObstacles(pic, st);  // and each label once placed
  const std::vector<Segment> lines = edgeSegments(pic, st);
  std::vector<EdgeLabel> labels;
  for (std::size_t c = 0; c < pic.lay.chains.size(); ++c) {
    const auto& chain = pic.lay.chains[c];
    EdgeLabel l;
    l.from = pic.runs[static_cast<std::size_t>(chain.front())].back();
    l.to = pic.runs[static_cast<std::size_t>(chain.back())].front();
    const std::string text = prob(linkProbability(pic.pv, l.from, l.to));
    const double w = textWidth(text, 9), h = 1.05 * 9;  // textBox's extent
    const auto pts = edgePoints(pic, c, st);
    std::vector<Segment> in_gap;  // the lines in this gap between layers
    for (const auto& sg : lines)
      if (std::max(sg.y0, sg.y1) > pts[0].second - h && std::min(sg.y0, sg.y1) < pts[1].second + h)
        in_gap.push_back(sg);
    const double side = pts[1].first < pts[0].first - 2 ? -1 : 1;  // the outer side of a turn
    auto at = [&](double t, double dx, double dy, double gap) {
      const auto [x, y] = curveAt(pts[0], pts[1], t);
      EdgeLabel r = l;
      r.anchor = 0;
      r.x = x + dx * (w / 2 + gap);
      r.y = y + dy * (h / 2 + gap) + 0.8 * 9 - h / 2;  // baseline of a box centred there
      r.box = textBox(r.x, r.y, 0, text, 9);
      return r;
    };
    const double t0 = labelStagger(pic.lay, c);
    EdgeLabel best = at(t0, side, 0, 2);
    const std::pair<double, double> dirs[] = {{side, 0}, {side, -1}, {side, 1},   {0, -1},
                                              {0, 1},    {-side, 0}, {-side, -1}, {-side, 1}};
    bool found = false;
    for (int tier = 0; tier < 2 && !found; ++tier)
      for (int k = 0; k < 30 && !found; ++k) {  // t0, t0 + 0.05, t0 - 0.05, ... on the curve
        const double t = t0 + (k % 2 == 1 ? 1 : -1) * 0.05 * ((k + 1) / 2);
        if (t < 0.1 || t > 0.85) continue;
        for (double gap : {2.0, 6.0})
          for (const auto& [dx, dy] : dirs) {
            if (found) break;
            const EdgeLabel cand = at(t, dx, dy, gap);
            bool clear = true;
            for (const auto& b : taken) clear = clear && !overlaps(cand.box, b);
            if (tier == 0)
              for (const auto& sg : in_gap) clear = clear && !crosses(sg, cand.box);
            if (clear) best = cand, found = true;
          }
      }
    taken.push_back(best.box);
    labels.push_back(best);
  }
  return labels;
}

}  // namespace ece::viz::detail

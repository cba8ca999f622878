// The layered layout of viz/detail/policy_layout.hpp and the policy reading of policy_model.hpp:
// layers below parents, the goal alone in the last layer, no overlapping boxes, fewer crossings
// after reduction, the most likely path, short body names and cut labels.
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "ece/viz/detail/policy_layout.hpp"
#include "ece/viz/detail/policy_model.hpp"
#include "ece/viz/detail/policy_picture.hpp"
#include "policy_json.hpp"

namespace ed = ece::viz::detail;
using ece_test::node;
using ece_test::plan;

namespace {

void checkLayout(const ed::LayoutInput& in, const ed::LayeredLayout& lay) {
  for (std::size_t u = 0; u < in.out.size(); ++u)
    for (int v : in.out[u])
      if (lay.layer[u] >= 0) CHECK(lay.layer[static_cast<std::size_t>(v)] > lay.layer[u]);
  for (const auto& c : lay.chains)  // dummies make every segment one layer long
    for (std::size_t k = 0; k + 1 < c.size(); ++k)
      CHECK(lay.layer[static_cast<std::size_t>(c[k + 1])] ==
            lay.layer[static_cast<std::size_t>(c[k])] + 1);
  for (const auto& row : lay.rows)
    for (std::size_t k = 0; k < row.size(); ++k) {
      const auto a = static_cast<std::size_t>(row[k]);
      CHECK(lay.x[a] - lay.width[a] / 2 >= 16.0 - 1e-9);
      CHECK(lay.x[a] + lay.width[a] / 2 <= lay.total_width - 16.0 + 1e-9);
      if (k == 0) continue;
      const auto b = static_cast<std::size_t>(row[k - 1]);
      CHECK(lay.x[b] + lay.width[b] / 2 + 12.0 <= lay.x[a] - lay.width[a] / 2 + 1e-9);
    }
}

}  // namespace

TEST_CASE("policy layout: every node in a layer below its parents, no two boxes overlap") {
  ed::LayoutInput in;  // a diamond, an edge skipping two layers, an unreachable node (5)
  in.out = {{1, 2, 4}, {3}, {3}, {4}, {}, {4}};
  in.width = {60, 40, 90, 30, 50, 40};
  in.root = 0;
  const auto lay = ed::layoutLayered(in);
  CHECK(lay.layer == std::vector<int>{0, 1, 1, 2, 3, -1, 1, 2});  // two dummies on 0 -> 4
  CHECK(lay.chains.size() == 6);
  checkLayout(in, lay);

  ed::LayoutInput big;  // a generated 80-node DAG with wide boxes
  std::uint32_t seed = 7;
  for (int u = 0; u < 80; ++u) {
    big.out.emplace_back();
    for (int k = 0; k < 3 && u + 1 < 80; ++k)
      if (k == 0 || (seed = seed * 1664525u + 1013904223u) % 3 == 0)
        big.out.back().push_back(u + 1 + static_cast<int>((seed >> 4) % 6) % (79 - u));
    big.width.push_back(30 + (u * 37) % 70);
  }
  const auto lay2 = ed::layoutLayered(big);
  checkLayout(big, lay2);
  CHECK(lay2.crossings <= lay2.crossings_initial);
  CHECK(ed::countCrossings(lay2, ed::layerLinks(lay2)) == lay2.crossings);  // the order kept
}

TEST_CASE("policy layout: the sink alone in the last layer, unreachable nodes unplaced") {
  ed::LayoutInput in;  // 0 -> 1 -> 2 -> 3 and 0 -> 4 (the sink, longest path 1)
  in.out = {{1, 4}, {2}, {3}, {}, {}, {0}};
  in.width = {40, 40, 40, 40, 40, 40};
  in.sink = 4;
  const auto lay = ed::layoutLayered(in);
  CHECK(lay.layer[4] == 4);
  CHECK(lay.rows.back() == std::vector<int>{4});
  CHECK(lay.layer[5] == -1);  // 5 -> 0: a parent of the root is not reached from it
  checkLayout(in, lay);
}

TEST_CASE("policy layout: crossing reduction untangles an order that crosses") {
  // 0 -> 1, 2; 1 -> 4, 2 -> 3: in node order the row {3, 4} crosses both edges into it.
  ed::LayoutInput in;
  in.out = {{1, 2}, {4}, {3}, {}, {}};
  in.width = {40, 40, 40, 40, 40};
  const auto lay = ed::layoutLayered(in);
  CHECK(lay.crossings_initial == 1);
  CHECK(lay.crossings == 0);
  CHECK(ed::countCrossings(lay, ed::layerLinks(lay)) == lay.crossings);
  // x follows the order: 4 left of 3, under 1 and 2.
  CHECK(lay.x[4] < lay.x[3]);
  CHECK(lay.x[1] < lay.x[2]);
  ed::LayoutInput cyclic;
  cyclic.out = {{1}, {0}};
  cyclic.width = {40, 40};
  CHECK_THROWS_AS(ed::layoutLayered(cyclic), std::invalid_argument);
}

TEST_CASE("policy model: the most likely path follows the largest p * P(target)") {
  // From 1: 2 is likelier (0.6) but worth less (P = 0.5): 0.3 < 0.4 * 1.0 through 3.
  const auto pv = ed::readPolicy(
      plan({node(0, "goal", 1.0, "goal"),
            node(1, "connected", 0.7, "free", {{2, 0.6, "left_tip"}, {3, 0.4, "right_tip"}}),
            node(2, "connected", 0.5, "left_tip", {{0, 0.5, "free"}}),
            node(3, "connected", 1.0, "right_tip", {{4, 0.7, "free"}, {5, 0.3, "free"}}),
            node(4, "connected", 1.0, "free", {{0, 1.0, "free"}}), node(5, "open", 0.0, "free")},
           1));
  CHECK(ed::mostLikelyPath(pv) == std::vector<int>{1, 3, 4, 0});
  // Outcomes worth nothing (P = 0) are still followed, to the open end.
  const auto dead = ed::readPolicy(
      plan({node(0, "goal", 1.0, "goal"), node(1, "connected", 0.0, "free", {{2, 1.0, "free"}}),
            node(2, "connected", 0.0, "free", {{3, 0.0, "x"}}), node(3, "open", 0.0, "x")},
           1));
  CHECK(ed::mostLikelyPath(dead) == std::vector<int>{1, 2, 3});
}

TEST_CASE("policy model: runs are the chains without a contingency, the goal on its own") {
  const auto pv = ed::readPolicy(
      plan({node(0, "goal", 1.0, "goal"), node(1, "connected", 1.0, "free", {{2, 1.0, "free"}}),
            node(2, "connected", 1.0, "free", {{3, 0.5, "a"}, {4, 0.5, "b"}}),
            node(3, "connected", 1.0, "a", {{5, 1.0, "c"}}),
            node(4, "connected", 1.0, "b", {{5, 1.0, "c"}}),
            node(5, "connected", 1.0, "c", {{0, 1.0, "free"}})},
           1));
  // 1 -> 2 is one strip; 3 and 4 branch; 5 has two parents; the goal stays alone.
  CHECK(ed::policyRuns(pv) == std::vector<std::vector<int>>{{0}, {1, 2}, {3}, {4}, {5}});
}

TEST_CASE("policy model: body names shortened uniquely, long labels cut") {
  const auto pv = ed::readPolicy(
      plan({node(0, "goal", 1.0, "goal"),
            node(1, "connected", 1.0, "free",
                 {{2, 0.5, "left_tip, right_finger"}, {3, 0.5, "left_thumb"}}),
            node(2, "connected", 1.0, "left_tip, right_finger", {{0, 1.0, "free"}}),
            node(3, "connected", 1.0, "left_thumb", {{4, 1.0, "ball_sensor (0,0,-1)"}}),
            node(4, "connected", 1.0, "ball_sensor (0,0,-1)", {{0, 1.0, "free"}})},
           1));
  const auto abbr = ed::bodyAbbreviations(pv);
  CHECK(abbr.at("right_finger") == "RF");
  CHECK(abbr.at("ball_sensor") == "BS");
  CHECK(abbr.at("left_tip") != abbr.at("left_thumb"));  // both "LT" at first
  CHECK(abbr.at("left_tip") == "LTi");
  CHECK(ed::shortLabel("left_tip, right_finger", abbr) == "LTi,RF");
  CHECK(ed::shortLabel("ball_sensor (0,0,-1)", abbr) == "BS(-z)");
  CHECK(ed::shortLabel("ball_sensor (-0.8,0,-0.6)", abbr) == "BS(-0.8,0,-0.6)");
  CHECK(ed::shortLabel("free", abbr) == "free");
  CHECK(ed::cutLabel("abcdefghijklmnop", 12) == "abcdefghijk\xE2\x80\xA6");
  CHECK(ed::cutLabel("abcdefghijkl", 12) == "abcdefghijkl");  // 12 fit
  // UTF-8: characters, not bytes, are counted and a character is never split.
  CHECK(ed::cutLabel("\xCF\x80\xCF\x80\xCF\x80\xCF\x80", 3) == "\xCF\x80\xCF\x80\xE2\x80\xA6");
}

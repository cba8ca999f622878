// The policy picture (viz/draw_policy.hpp, geometry in viz/detail/policy_picture.hpp and
// policy_edges.hpp), on hand-built, generated and real ConCERRT policies: boxes apart, strips no
// wider than max_strip_width, edges downward, labels clear of boxes and of each other, the most
// likely path highlighted with its probability, the size, labels cut with the full text in the
// tooltip, degenerate policies, bad input named by its JSON path, and the same bytes again.
#include <catch2/catch.hpp>
#include <cstdint>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "ece/viz/detail/policy_svg.hpp"
#include "ece/viz/draw_policy.hpp"
#include "policy_json.hpp"

namespace ed = ece::viz::detail;
using Catch::Matchers::Contains;
using ece_test::Json;
using ece_test::node;
using ece_test::plan;

namespace {

double svgSize(const std::string& svg, const char* what) {
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex(std::string(what) + "=\"([0-9.]+)\"")));
  return std::stod(m[1]);
}
std::size_t count(const std::string& s, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<std::size_t>(
      std::distance(std::sregex_iterator(s.begin(), s.end(), re), std::sregex_iterator()));
}
int layersOf(const ed::PolicyPicture& pic) {
  int layers = 0;
  for (int l : pic.lay.layer) layers = std::max(layers, l + 1);
  return layers;
}

/// Every geometric promise of the picture, checked on its geometry (which drawPolicy writes);
/// at least `clear_share` of the edge labels touch no line at all.
void checkPicture(const Json& j, const ece::viz::PolicyDrawingStyle& st, double clear_share = 1) {
  const auto pic = ed::policyPicture(j, st);
  const int n = static_cast<int>(pic.pv.nodes.size());
  std::vector<ed::Box> boxes;
  for (int u = 0; u < n; ++u)
    if (pic.run_of[static_cast<std::size_t>(u)] >= 0) boxes.push_back(ed::cellBox(pic, u, st));
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    CHECK(boxes[a].x0 >= 16 - 1e-9);  // inside the margins
    CHECK(boxes[a].x1 <= pic.lay.total_width - 16 + 1e-9);
    for (std::size_t b = a + 1; b < boxes.size(); ++b)
      CHECK_FALSE(ed::overlaps(boxes[a], boxes[b]));
  }
  for (const auto& run : pic.runs) {  // a strip: one row, left to right, within the width
    if (pic.run_of[static_cast<std::size_t>(run[0])] < 0) continue;
    for (std::size_t k = 1; k < run.size(); ++k) {
      const auto a = ed::cellBox(pic, run[k - 1], st), b = ed::cellBox(pic, run[k], st);
      CHECK(a.y0 == b.y0);
      CHECK(b.x0 - a.x1 >= 12 - 1e-9);  // room for the arrow
    }
    if (run.size() > 1)  // a single box wider than the limit cannot be cut
      CHECK(ed::cellBox(pic, run.back(), st).x1 - ed::cellBox(pic, run.front(), st).x0 <=
            st.max_strip_width + 1e-9);
  }
  for (std::size_t c = 0; c < pic.lay.chains.size(); ++c) {  // edges: box bottom to box top
    const auto& chain = pic.lay.chains[c];
    const auto pts = ed::edgePoints(pic, c, st);
    const int u = pic.runs[static_cast<std::size_t>(chain.front())].back();
    const int v = pic.runs[static_cast<std::size_t>(chain.back())].front();
    const auto bu = ed::cellBox(pic, u, st), bv = ed::cellBox(pic, v, st);
    CHECK(pts.front().second == Approx(bu.y1));
    CHECK(pts.front().first > bu.x0);
    CHECK(pts.front().first < bu.x1);
    CHECK(pts.back().second == Approx(bv.y0 - 1));
    CHECK(pts.back().first > bv.x0);
    CHECK(pts.back().first < bv.x1);
    for (std::size_t k = 1; k < pts.size(); ++k) CHECK(pts[k].second > pts[k - 1].second);
  }
  const auto labels = ed::edgeLabels(pic, st);
  REQUIRE(labels.size() == pic.lay.chains.size());
  const auto lines = ed::edgeSegments(pic, st);
  std::size_t clear = 0;  // of every line, its own included
  for (std::size_t a = 0; a < labels.size(); ++a) {
    for (const auto& b : boxes) CHECK_FALSE(ed::overlaps(labels[a].box, b));
    for (std::size_t b = a + 1; b < labels.size(); ++b)
      CHECK_FALSE(ed::overlaps(labels[a].box, labels[b].box));
    bool on_line = false;
    for (const auto& sg : lines) on_line = on_line || ed::crosses(sg, labels[a].box);
    clear += on_line ? 0 : 1;
  }
  CHECK(static_cast<double>(clear) >= clear_share * static_cast<double>(labels.size()));
}

}  // namespace

TEST_CASE("policy picture: boxes apart, strips within the width, edges down, labels clear") {
  ece::viz::PolicyDrawingStyle narrow;
  narrow.max_strip_width = 300;
  for (const auto& name : ece_test::plannerPolicies()) {
    INFO(name);
    checkPicture(ece_test::plannerPolicy(name), {});
    checkPicture(ece_test::plannerPolicy(name), narrow);
  }
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    INFO("generated, seed " << seed);
    checkPicture(ece_test::generatedPolicy(80, seed), {}, 0.95);  // denser than a planner's
  }
}

TEST_CASE("policy picture: a run wider than max_strip_width continues one layer lower") {
  ece::viz::PolicyDrawingStyle st;
  st.max_strip_width = 300;
  const Json j = ece_test::chainPolicy(30, "left_finger, right_tip");  // 29 boxes "LF,RT"
  const auto pic = ed::policyPicture(j, st);
  std::vector<std::vector<int>> strips;  // the strips of the chain, from the root down
  for (const auto& run : pic.runs)
    if (run.front() != 0) strips.push_back(run);
  REQUIRE(strips.size() >= 5);  // 29 boxes of 46 px and 12 px gaps: 5 per 300 px
  std::vector<int> order;
  for (std::size_t s = 0; s < strips.size(); ++s) {
    order.insert(order.end(), strips[s].begin(), strips[s].end());
    const auto r = static_cast<std::size_t>(pic.run_of[static_cast<std::size_t>(strips[s][0])]);
    CHECK(pic.lay.layer[r] == static_cast<int>(s));  // each piece one layer below the last
  }
  std::vector<int> want(29);
  for (int i = 0; i < 29; ++i) want[static_cast<std::size_t>(i)] = i + 1;
  CHECK(order == want);                           // nothing lost or reordered
  CHECK(pic.lay.chains.size() == strips.size());  // piece to piece, the last to the goal
  CHECK(pic.lay.total_width <= 300 + 2 * 16);
  checkPicture(j, st);
  // The default width holds more per strip: fewer layers.
  CHECK(layersOf(ed::policyPicture(j, {})) < layersOf(pic));
}

TEST_CASE("policy picture: the most likely path is highlighted with its probability") {
  // From 1: 2 is likelier (0.6) but worth less (P = 0.5): 0.3 < 0.4 * 1.0 through 3.
  const Json j =
      plan({node(0, "goal", 1.0, "goal"),
            node(1, "connected", 0.7, "free", {{2, 0.6, "left_tip"}, {3, 0.4, "right_tip"}}),
            node(2, "connected", 0.5, "left_tip", {{0, 0.5, "free"}}),
            node(3, "connected", 1.0, "right_tip", {{4, 0.7, "free"}, {5, 0.3, "free"}}),
            node(4, "connected", 1.0, "free", {{0, 1.0, "free"}}), node(5, "open", 0.0, "free")},
           1);
  const std::string svg = ece::viz::drawPolicy(j);
  const std::string hot = "stroke=\"#d62728\"";
  auto edge = [&](const std::string& from_to) {  // the edge's group: its tooltip and its path
    const auto at = svg.find("<title>node " + from_to + ": p =");
    REQUIRE(at != std::string::npos);
    return svg.substr(at, svg.find("</g>", at) - at);
  };
  CHECK_THAT(edge("1 -&gt; 3"), Contains(hot) && Contains("<path"));
  CHECK_THAT(edge("3 -&gt; 4"), Contains(hot));
  CHECK_THAT(edge("4 -&gt; 0"), Contains(hot));
  CHECK_THAT(edge("1 -&gt; 2"), !Contains(hot));
  CHECK_THAT(edge("3 -&gt; 5"), !Contains(hot) && Contains("stroke-dasharray"));  // open: dashed
  CHECK_THAT(svg, Contains("most likely path: 4 beliefs, p = 0.28"));             // 0.4 * 0.7 * 1.0
  CHECK(count(svg, "<rect[^>]*stroke=\"#d62728\"") == 4);  // its boxes, no others

  // A real policy: the path runs from b0 to the goal, every box and link of it red, and the
  // legend's probability is the product of its transitions.
  const Json real = ece_test::plannerPolicy("gripper_pomdp_concerrt_s1");
  const auto pic = ed::policyPicture(real, {});
  REQUIRE(pic.path.size() >= 2);
  CHECK(pic.path.front() == pic.pv.root);
  CHECK(pic.path.back() == pic.pv.goal);
  double p = 1.0;
  for (std::size_t k = 1; k < pic.path.size(); ++k)
    p *= ed::linkProbability(pic.pv, pic.path[k - 1], pic.path[k]);
  CHECK(pic.path_p == Approx(p));
  const std::string rs = ece::viz::drawPolicy(real);
  CHECK_THAT(rs, Contains("most likely path: " + ed::counted(pic.path.size(), "belief") +
                          ", p = " + ed::prob(p)));
  CHECK(count(rs, "<rect[^>]*stroke=\"#d62728\"") == pic.path.size());
  // links in strips and edges between them, plus the legend's sample line
  CHECK(count(rs, "<(line|path d=)[^>]*stroke=\"#d62728\"") == pic.path.size() - 1 + 1);
}

TEST_CASE("policy picture: the size follows the layers, planner policies stay compact") {
  for (const auto& name : ece_test::plannerPolicies()) {
    INFO(name);
    const Json j = ece_test::plannerPolicy(name);
    const std::string svg = ece::viz::drawPolicy(j);
    const auto pic = ed::policyPicture(j, {});
    CHECK(svgSize(svg, "height") == 42 + 74 * layersOf(pic));
    CHECK(svgSize(svg, "width") >= pic.lay.total_width);
    CHECK(svgSize(svg, "width") <= 1400);   // 851, 1318 and 1289 px when written
    CHECK(svgSize(svg, "height") <= 1500);  // 1004, 486 and 1448 px
    CHECK_THAT(svg, Contains(std::to_string(j["policy"]["nodes"].size()) + " beliefs"));
  }
  for (std::uint32_t seed : {1u, 2u, 3u}) {  // denser than a planner's: taller, same formula
    const Json j = ece_test::generatedPolicy(80, seed);
    const std::string svg = ece::viz::drawPolicy(j);
    const int layers = layersOf(ed::policyPicture(j, {}));
    CHECK(svgSize(svg, "height") == 42 + 74 * layers);
    CHECK_THAT(svg, Contains("80 beliefs") && Contains("in " + std::to_string(layers) + " layers"));
  }
  // Each planner policy's edge labels are drawn once each, above the lines.
  const Json g = ece_test::plannerPolicy("wam_wall_concerrt_s1");
  const std::string svg = ece::viz::drawPolicy(g);
  CHECK(count(svg, "paint-order=\"stroke\"") == ed::policyPicture(g, {}).lay.chains.size());
  CHECK(svg.rfind("<path d=") < svg.find("paint-order=\"stroke\""));
}

TEST_CASE("policy picture: bad input throws naming the JSON path") {
  const Json good = ece_test::generatedPolicy(12, 5);
  auto with = [&](const std::string& pointer, const Json& value) {
    Json j = good;
    j[Json::json_pointer(pointer)] = value;
    return j;
  };
  using ece::viz::drawPolicy;
  CHECK_THROWS_WITH(drawPolicy(Json{{"steps", Json::array()}}), Contains("plan/policy: missing"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes", Json::array())),
                    Contains("plan/policy/nodes: expected a non-empty array"));
  Json no_id = good;
  no_id["policy"]["nodes"][3].erase("id");
  CHECK_THROWS_WITH(drawPolicy(no_id), Contains("plan/policy/nodes/3/id: missing"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/2/outcomes/0/target", 12)),
                    Contains("plan/policy/nodes/2/outcomes/0/target: 12 is not a node"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/2/outcomes/0/target", 4294967298LL)),
                    Contains("plan/policy/nodes/2/outcomes/0/target: expected an integer"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/4/outcomes/0/target", 2)),
                    Contains("plan/policy/nodes/4/outcomes/0/target: 2 closes a cycle"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/4/outcomes/0/target", 4)),
                    Contains("plan/policy/nodes/4/outcomes/0/target: 4 closes a cycle"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/root", 40)),
                    Contains("plan/policy/root: 40 is not a node"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/1/probability", "high")),
                    Contains("plan/policy/nodes/1/probability: expected a number"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/1/probability", 1.5)),
                    Contains("plan/policy/nodes/1/probability: 1.5 is not in [0, 1]"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/1/outcomes/0/probability", -0.25)),
                    Contains("plan/policy/nodes/1/outcomes/0/probability: -0.25 is not in [0, 1]"));
  CHECK_THROWS_WITH(drawPolicy(with("/policy/nodes/1/outcomes", 3)),
                    Contains("plan/policy/nodes/1/outcomes: expected an array"));
  CHECK_NOTHROW(drawPolicy(good));
}

TEST_CASE("policy picture: degenerate policies are drawn, not refused") {
  // The root is the goal: one green box, a path of one belief.
  const std::string one = ece::viz::drawPolicy(plan({node(0, "goal", 1.0, "goal")}, 0));
  CHECK_THAT(one, Contains("1 belief (0 open) in 1 layer") &&
                      Contains("most likely path: 1 belief, p = 1.00") &&
                      Contains("fill=\"#c8ecc0\" stroke=\"#d62728\""));
  CHECK(svgSize(one, "height") == 42 + 74);
  // Planning failed at once: the root open, the goal never reached (and said so).
  const std::string open = ece::viz::drawPolicy(
      plan({node(0, "goal", 1.0, "goal"), node(1, "open", 0.0, "left_tip")}, 1));
  CHECK_THAT(open, Contains("2 beliefs (1 open) in 1 layer, 1 not reachable from b0") &&
                       Contains("<title>b0 (start), node 1: open"));
  CHECK(count(open, "fill=\"#c8ecc0\"") == 1);  // the legend's sample, no goal box
  CHECK(count(open, "fill=\"#fde8dc\" stroke=\"#d62728\"[^>]*stroke-dasharray") == 1);
  // A branch that ends in a goal node of its own (as gripper_large_maze's does) is green too.
  const std::string own = ece::viz::drawPolicy(
      plan({node(0, "goal", 1.0, "goal"), node(1, "connected", 1.0, "free", {{2, 1.0, "free"}}),
            node(2, "goal", 1.0, "free")},
           1));
  CHECK(count(own, "fill=\"#c8ecc0\"") == 2);  // the box and the legend's sample
}

TEST_CASE("policy picture: labels cut to fit, full text in the tooltip, names in the legend") {
  const Json j =
      plan({node(0, "goal", 1.0, "goal"),
            node(1, "connected", 1.0, "free",
                 {{2, 0.5, "left_tip, right_finger"}, {3, 0.5, "ball_sensor (-0.8,0,-0.6)"}}),
            node(2, "connected", 1.0, "left_tip, right_finger", {{0, 1.0, "free"}}),
            node(3, "connected", 1.0, "ball_sensor (-0.8,0,-0.6)", {{0, 1.0, "free"}})},
           1);
  const std::string svg = ece::viz::drawPolicy(j);
  CHECK_THAT(svg, Contains(">LT,RF</text>"));
  CHECK_THAT(svg, Contains(">BS(-0.8,0,-\xE2\x80\xA6</text>"));  // 15 characters cut to 12
  CHECK_THAT(svg, !Contains(">BS(-0.8,0,-0.6)</text>"));
  CHECK_THAT(svg, Contains("entered by: ball_sensor (-0.8,0,-0.6)"));  // the tooltip
  CHECK_THAT(svg, Contains("entered by: left_tip, right_finger"));
  CHECK_THAT(svg, Contains("RF = right_finger") && Contains("BS = ball_sensor"));  // the legend
  ece::viz::PolicyDrawingStyle wide;
  wide.label_chars = 20;
  CHECK_THAT(ece::viz::drawPolicy(j, wide), Contains(">BS(-0.8,0,-0.6)</text>"));
}

TEST_CASE("policy picture: the same input gives the same bytes") {
  const Json j = ece_test::generatedPolicy(60, 11);
  const std::string a = ece::viz::drawPolicy(j);
  CHECK(a == ece::viz::drawPolicy(Json::parse(j.dump())));
  CHECK(a != ece::viz::drawPolicy(ece_test::generatedPolicy(60, 12)));  // and depends on it
  const Json real = ece_test::plannerPolicy("gripper_large_maze_concerrt_s1");
  CHECK(ece::viz::drawPolicy(real) == ece::viz::drawPolicy(Json::parse(real.dump())));
}

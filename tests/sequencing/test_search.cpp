// The ECE sequence search (paper §3.1): Dijkstra's optimality on graphs with known costs, its
// tie-breaking, disabled edges and unreachable goals.
#include <catch2/catch.hpp>

#include "ece/sequencing/search.hpp"

using ece::sequencing::EceGraph;
using ece::sequencing::Edge;
using ece::sequencing::EdgePolicy;
using ece::sequencing::Node;
using ece::sequencing::NodeKind;
using ece::sequencing::shortestSequence;

namespace {

/// Nodes 0 (Start), 1 (Goal), then faces 2..n-1; edges given as (from, to, cost).
EceGraph graphOf(int nodes, std::initializer_list<std::tuple<int, int, double>> edges) {
  EceGraph g;
  for (int i = 0; i < nodes; ++i) {
    Node n;
    n.kind = i == 0 ? NodeKind::Start : i == 1 ? NodeKind::Goal : NodeKind::Face;
    g.addNode(n);
  }
  for (const auto& [a, b, c] : edges) {
    Edge e;
    e.from = a;
    e.to = b;
    e.policy = EdgePolicy::Connect;
    e.cost = c;
    g.addEdge(e);
  }
  return g;
}

}  // namespace

TEST_CASE("the cheapest sequence, not the one with the fewest edges", "[sequencing]") {
  // 0 → 1 directly costs 10; 0 → 2 → 3 → 1 costs 1 + 2 + 3 = 6; 0 → 4 → 1 costs 4 + 2.5 = 6.5.
  const EceGraph g =
      graphOf(5, {{0, 1, 10.0}, {0, 2, 1.0}, {2, 3, 2.0}, {3, 1, 3.0}, {0, 4, 4.0}, {4, 1, 2.5}});
  const auto pi = shortestSequence(g);
  REQUIRE(pi.found);
  CHECK(pi.nodes == std::vector<int>{0, 2, 3, 1});
  CHECK(pi.edges == std::vector<int>{1, 2, 3});
  CHECK(pi.cost == Approx(6.0));
}

TEST_CASE("a cheap first edge does not hide a cheaper whole path", "[sequencing]") {
  // Greedy on the first edge takes 0 → 2 (0.1) and then pays 9; Dijkstra finds 0 → 3 → 1 = 2.
  const EceGraph g = graphOf(4, {{0, 2, 0.1}, {2, 1, 9.0}, {0, 3, 1.0}, {3, 1, 1.0}});
  const auto pi = shortestSequence(g);
  REQUIRE(pi.found);
  CHECK(pi.nodes == std::vector<int>{0, 3, 1});
  CHECK(pi.cost == Approx(2.0));
}

TEST_CASE("equal costs: the same sequence every time", "[sequencing]") {
  // Two paths of cost 2 (via 2 and via 3): ties are broken by node index.
  const EceGraph g = graphOf(4, {{0, 3, 1.0}, {3, 1, 1.0}, {0, 2, 1.0}, {2, 1, 1.0}});
  const auto a = shortestSequence(g), b = shortestSequence(g);
  REQUIRE(a.found);
  CHECK(a.nodes == b.nodes);
  CHECK(a.nodes == std::vector<int>{0, 2, 1});
}

TEST_CASE("disabled edges reroute, and without a path found is false", "[sequencing]") {
  const EceGraph g = graphOf(4, {{0, 2, 1.0}, {2, 1, 1.0}, {0, 3, 2.0}, {3, 1, 2.0}});
  std::vector<char> off(g.edges.size(), 0);
  off[1] = 1;  // 2 → 1
  const auto pi = shortestSequence(g, off);
  REQUIRE(pi.found);
  CHECK(pi.nodes == std::vector<int>{0, 3, 1});
  CHECK(pi.cost == Approx(4.0));
  off[3] = 1;  // 3 → 1
  CHECK_FALSE(shortestSequence(g, off).found);
  CHECK_FALSE(shortestSequence(graphOf(3, {{0, 2, 1.0}})).found);
}

TEST_CASE("a sequence from a node to itself is that node", "[sequencing]") {
  const EceGraph g = graphOf(3, {{0, 2, 1.0}});
  const auto pi = shortestSequence(g, 2, 2);
  REQUIRE(pi.found);
  CHECK(pi.nodes == std::vector<int>{2});
  CHECK(pi.edges.empty());
  CHECK(pi.cost == 0.0);
}

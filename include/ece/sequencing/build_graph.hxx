// ece/sequencing/build_graph.hxx — definitions of build_graph.hpp (templates).
#pragma once

#include <utility>

#include "ece/sequencing/build_graph.hpp"

namespace ece::sequencing {

namespace detail {
template <class Ctx>
struct GraphBuilder;  // detail/graph_builder.hxx
}  // namespace detail

template <class Ctx>
EceGraph buildEceGraph(const Ctx& ctx, const SequencingTask<typename Ctx::Robot>& task,
                       const SequencingSettings& settings) {
  detail::GraphBuilder<Ctx> b(ctx, task, settings);
  b.addStartAndGoal();
  for (int r = 0; r < static_cast<int>(b.g.regions.size()); ++r)
    for (int s : b.sensors) b.addFaceNode(r, s);
  b.addEdgeNodes();
  b.addFreeEdges();
  b.addTransferEdges();
  return std::move(b.g);
}

}  // namespace ece::sequencing

#include "ece/sequencing/detail/graph_builder.hxx"

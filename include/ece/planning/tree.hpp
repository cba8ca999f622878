// ece/planning/tree.hpp — the belief tree T = (V, E) and the planner's compile-time traits.
//
// Usage:
//   using T = ece::planning::PlannerTraits<PlanarGripper, TactileSensor, AnyNoise<2>>;
//   ece::planning::Tree<T> tree;
//   int v = tree.add(std::move(vertex));           // edge = (vertex.parent, vertex.action)
//   for (int u : tree.pathTo(v)) ...;              // root → v
//
// A vertex holds a belief, the observation its particles share, and the action (edge) that
// produced it from its parent. Probability and sibling group are for the contingent planners
// (paper Alg. 2: a partition's share of the particles, and the partitions of one action).
#pragma once

#include <algorithm>
#include <vector>

#include "ece/belief/belief.hpp"
#include "ece/policy/action.hpp"
#include "ece/policy/context.hpp"
#include "ece/sensing/sensor_model.hpp"

namespace ece::planning {

/// The robot, sensor and noise types a planner is composed over.
template <robot::Robot R, sensing::SensorModel S, class N>
requires policy::NoiseModel<N, typename R::Configuration>
struct PlannerTraits {
  using Robot = R;
  using Sensor = S;
  using Noise = N;
  using Configuration = typename R::Configuration;
  using Belief = belief::Belief<R>;
  using Observation = typename S::Observation;
  using Action = policy::Action<R>;
  using Context = policy::SimulationContext<R, N>;
};

template <class T>
struct Vertex {
  typename T::Belief belief;
  typename T::Observation observation{};
  int parent = -1;
  typename T::Action action{};                          ///< the edge (parent, this)
  policy::StopEvent event = policy::StopEvent::Target;  ///< how most particles' motion ended
  double probability = 1.0;  ///< share of the parent's particles (partitions)
  int sibling_group = -1;    ///< vertices from one partitioned action share it
  int failures = 0;          ///< failed expansions from this vertex
  bool is_goal = false;
  double d_sigma = 0.0;          ///< d_Σ in the planner's uncertainty space
  double sibling_d_sigma = 0.0;  ///< Σ d_Σ of the other parts of its action (ConCERRT NN)
  int branching = 0;             ///< Σ(#parts − 1) from the root (ConCERRT's K limit)

  bool inContact() const {
    const int r = belief.reference();
    return r >= 0 && belief.particles[static_cast<std::size_t>(r)].inContact();
  }
};

/// The uncertainty term of NEAREST_NEIGHBOUR: d_Σ(b) + Σ_{b' ∈ Sib(b)} d_Σ(b') (paper §5.2; the
/// sibling sum is zero for CERRT's unsplit vertices, so Alg. 1 line 5 is unchanged).
template <class T>
double nnUncertainty(const Vertex<T>& v) {
  return v.d_sigma + v.sibling_d_sigma;
}

template <class T>
class Tree {
 public:
  int add(Vertex<T> v) {
    vertices_.push_back(std::move(v));
    return static_cast<int>(vertices_.size()) - 1;
  }
  std::size_t size() const { return vertices_.size(); }
  const Vertex<T>& operator[](int i) const { return vertices_[static_cast<std::size_t>(i)]; }
  Vertex<T>& operator[](int i) { return vertices_[static_cast<std::size_t>(i)]; }
  const std::vector<Vertex<T>>& vertices() const { return vertices_; }
  void clear() { vertices_.clear(); }

  /// Vertex indices from the root to v.
  std::vector<int> pathTo(int v) const {
    std::vector<int> path;
    for (int u = v; u >= 0; u = (*this)[u].parent) path.push_back(u);
    std::reverse(path.begin(), path.end());
    return path;
  }

 private:
  std::vector<Vertex<T>> vertices_;
};

}  // namespace ece::planning

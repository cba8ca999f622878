// ece/planning/conformant_solver.hpp — Algorithm 1 (CERRT, CET, CEET): one belief tree grown until
// a conformant belief reaches the goal; the result is a path of actions.
//
// Usage (through the planner template; ConformantPartition policies select this solver):
//   ece::planning::Cerrt<T> planner(robot, scene, sensor, noise, problem, settings);
//   if (planner.solve(ece::planning::PlannerTerminationCondition(10.0)) ==
//       ece::planning::PlannerStatus::EXACT_SOLUTION)
//     for (int v : planner.solutionPath()) use(planner.tree()[v]);
//
// Expand picks (b_near, u, q_rand) (Alg. 1 lines 4–6); the shared BeliefSpace simulates
// (line 7) and tests the goal; Partition is IS_VALID (line 8, Eq. 1) and keeps one cell.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ece/planning/belief_space.hpp"
#include "ece/planning/expand.hpp"
#include "ece/planning/partition.hpp"

namespace ece::planning {

template <class T, ExpandPolicy<T> E, ConformantPartition<T> P>
class ConformantSolver {
 public:
  using Robot = typename T::Robot;
  using Configuration = typename T::Configuration;
  using Belief = typename T::Belief;
  using Context = typename T::Context;
  using ExpandType = E;
  using PartitionType = P;
  static constexpr bool kContingent = false;

  ConformantSolver(const Robot& robot, const scene::Scene& scene, typename T::Sensor sensor,
                   typename T::Noise noise, PlanningProblem<Configuration> problem,
                   PlannerSettings settings)
      : space_(robot, scene, std::move(sensor), std::move(noise), std::move(problem), settings) {}

  /// Run Algorithm 1 until a solution is found or `ptc` fires.
  PlannerStatus solve(PlannerTerminationCondition& ptc);
  PlannerStatus solve(PlannerTerminationCondition&& ptc) { return solve(ptc); }

  const Tree<T>& tree() const { return tree_; }
  /// Root → goal vertex indices (empty unless solved).
  std::vector<int> solutionPath() const;
  /// P(π) of a conformant plan: 1 when solved, else 0.
  double probability() const { return goal_vertex_ >= 0 ? 1.0 : 0.0; }
  /// Vertices searched.
  std::size_t searchSize() const { return tree_.size(); }
  /// The expansion policy of the last solve (its diagnostics, e.g. CEET's sphere frontier);
  /// only after a solve whose start and goal were valid (it is built once they are checked).
  const ExpandType& expansion() const { return *expand_; }
  PartitionType& partition() { return partition_; }

  const BeliefSpace<T>& space() const { return space_; }
  const Context& context() const { return space_.context(); }
  const typename T::Sensor& sensor() const { return space_.sensor(); }
  const PlanningProblem<Configuration>& problem() const { return space_.problem(); }
  const PlannerSettings& settings() const { return space_.settings(); }
  PlannerStatus status() const { return space_.status(); }
  std::int64_t iterations() const { return space_.iterations(); }
  double planningTime() const { return space_.planningTime(); }

 private:
  /// IS_VALID (line 8, Eq. 1) through the Partition policy: b_new's cell in cells_, or none.
  bool isValid(Belief& b);
  /// Lines 9–10 for every cell of b_new, each followed by the goal test and GOAL_CONNECT
  /// (lines 11–16); the goal vertex when one is reached, else −1.
  int addCells(int near, const typename T::Action& u, policy::StopEvent event);
  /// GOAL_CONNECT from vertex v (lines 11–16): adds the goal vertex on success.
  bool goalConnect(int v);
  int addVertex(Vertex<T> v);
  PlannerStatus solved(int v);
  void progress(double& last_report) const;

  BeliefSpace<T> space_;
  std::optional<ExpandType> expand_;
  PartitionType partition_{};
  Tree<T> tree_;
  std::vector<Cell<T>> cells_;
  int goal_vertex_ = -1;
  int next_group_ = 0;
};

}  // namespace ece::planning

#include "ece/planning/conformant_solver.hxx"

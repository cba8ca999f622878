// ece/planning/contingent_solver.hpp — Algorithm 2 (ConCERRT, ConCET, ConCEET): a forest of
// belief trees, one per open contingency, merged into a policy graph π with a verified P(π).
//
// Usage (through the planner template; ContingentPartition policies select this solver):
//   ece::planning::ConCerrt<T> planner(robot, scene, sensor, noise, problem, settings);
//   planner.partition().settings.branching_limit = 5;          // K (paper §5.2)
//   planner.contingentSettings().verification_particles = 1000;
//   planner.solve(ptc);
//   double p = planner.probability();                           // P(π), from fresh draws
//   const auto& pi = planner.policy();                          // the policy graph
//
// B_open holds one tree per unsolved belief (a forest), expanded in turn; B_connected starts as
// {b_g}. Every extension is partitioned by observation (Partition::split), each part refilled to
// N particles, and each new part tries to join B_connected: it is in the goal (ε_goal tool test),
// already inside a connected belief (Mahalanobis d_M < ε_M for every particle, same observation),
// or a noisy connect toward a connected belief's mean — partitioned as well — lands a part inside
// one. Then UPDATE: the tree's path joins the policy and B_connected, its unsolved siblings join
// B_open with trees of their own, and every transition probability of π is re-estimated from M
// fresh draws (verify). Stops when no branch is open (coverage 1) or when time is up.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ece/planning/belief_space.hpp"
#include "ece/planning/expand.hpp"
#include "ece/planning/partition.hpp"
#include "ece/planning/policy_graph.hpp"
#include "ece/planning/progress.hpp"

namespace ece::planning {

struct ContingentSettings {
  double mahalanobis_epsilon = 2.0;  ///< ε_M (paper §5.2)
  double regularization = 0.0;       ///< λ added as λ²I to a connected Σ (0: the step δ)
  int max_connect_targets = 0;  ///< connected beliefs tried per new part, nearest first (0: all)
  int verification_particles = 1000;        ///< M draws of b_0 in verify (0: keep the N-shares)
  int final_verification_particles = 4000;  ///< M once more when solve ends (0: skip)
  /// Vertices with more failed expansions leave NN in every tree (the original ConCERRT's 50).
  int max_failures = 50;
  /// A re-seeded open root keeps only the draws of its own observation (see reseed; off: with
  /// max_failures it gave no gain on gripper_pomdp σ 0.4 and lost the strict seed-1 solve).
  bool reseed_own_observation = false;
  /// Issue option 2: each expansion goes to an open tree drawn with probability ∝ the mass of
  /// fresh draws reaching its belief (plus a floor), not to every open tree in turn (Alg. 2
  /// line 7, the default). Off by default: the paper's order, and the golden plans.
  bool expand_by_mass = false;
  /// Called whenever the verified P(π) changes, in order, and once when the solve ends (with
  /// its result: time, iterations, P(π)).
  /// Empty (the default) costs a pointer test per iteration. app::SolveOptions::progress
  /// reaches it for the compiled solvers.
  ProgressObserver observer;
};

template <class T, ExpandPolicy<T> E, ContingentPartition<T> P>
class ContingentSolver {
 public:
  using Robot = typename T::Robot;
  using Configuration = typename T::Configuration;
  using Belief = typename T::Belief;
  using Action = typename T::Action;
  using Context = typename T::Context;
  using Node = PolicyNode<T>;
  using ExpandType = E;
  using PartitionType = P;
  static constexpr bool kContingent = true;

  ContingentSolver(const Robot& robot, const scene::Scene& scene, typename T::Sensor sensor,
                   typename T::Noise noise, PlanningProblem<Configuration> problem,
                   PlannerSettings settings)
      : space_(robot, scene, std::move(sensor), std::move(noise), std::move(problem), settings) {}

  /// Run Algorithm 2 until no branch is open or `ptc` fires (the final verification included).
  PlannerStatus solve(PlannerTerminationCondition& ptc);
  PlannerStatus solve(PlannerTerminationCondition&& ptc) { return solve(ptc); }

  const PolicyGraph<T>& policy() const { return graph_; }
  /// P(π): the policy's verified goal mass.
  double probability() const { return graph_.probability(); }
  /// verify() once more on the final π with new draws (diagnostics: the estimate's own spread).
  double reestimate();

  std::size_t treeCount() const { return forest_.size(); }
  const Tree<T>& tree(std::size_t i) const { return forest_[i]->tree; }
  /// Vertices over all trees of the forest.
  std::size_t searchSize() const;
  std::size_t openCount() const;

  PartitionType& partition() { return partition_; }
  /// The Partition limits of the last solve.
  const PartitionSettings& partitionSettings() const { return partition_settings_; }
  ContingentSettings& contingentSettings() { return settings_; }
  const ContingentSettings& contingentSettings() const { return settings_; }

  const BeliefSpace<T>& space() const { return space_; }
  const Context& context() const { return space_.context(); }
  const typename T::Sensor& sensor() const { return space_.sensor(); }
  const PlanningProblem<Configuration>& problem() const { return space_.problem(); }
  const PlannerSettings& settings() const { return space_.settings(); }
  PlannerStatus status() const { return space_.status(); }
  std::int64_t iterations() const { return space_.iterations(); }
  double planningTime() const { return space_.planningTime(); }

 private:
  struct Entry {
    Tree<T> tree;
    std::unique_ptr<E> expand;
    int node = -1;  ///< the open policy node this tree solves
    bool solved = false;
    std::vector<char> forbidden;  ///< ancestors of `node`: other trees' UPDATEs add to them
    std::uint64_t forbidden_version = ~std::uint64_t{0};
  };

  /// How a new part joins B_connected.
  struct Connection {
    enum class Kind { InGoal, Inside, Connect } kind = Kind::InGoal;
    int target = -1;  ///< Inside: the connected node it lies in
    Action action{};  ///< Connect: the noisy connect, its parts, and where each part lies
    policy::StopEvent event = policy::StopEvent::Target;
    std::vector<Cell<T>> cells;
    std::vector<int> targets;  ///< per part: a node, or -1 (a new open contingency)
  };

  using Particles = std::vector<belief::Particle<Robot>>;
  using Forbidden = std::vector<char>;

  // Alg. 2 lines 6–11 (contingent_solver.hxx).
  PlannerStatus done(PlannerStatus s);
  void reportProgress(double seconds, bool always);
  bool timeUp(const PlannerTerminationCondition& ptc) const;
  std::unique_ptr<E> makeExpand();
  bool isValid(Belief& b, std::vector<Cell<T>>& cells) const;
  void expand(Entry& e);
  void addParts(Entry& e, int near, const Action& u, policy::StopEvent event, int branching);
  // Joining B_connected (contingent_connect.hxx).
  bool inside(const Belief& b, const typename T::Observation& o, int g) const;
  int insideAny(const Forbidden& forbidden, const Belief& b,
                const typename T::Observation& o) const;
  std::optional<Connection> tryConnect(Entry& e, int v);
  bool connectToward(const Vertex<T>& x, const Forbidden& forbidden, int g, Connection& c);
  int openNode(const Vertex<T>& x, const Forbidden& forbidden);
  void connect(int id, const Action& u);
  int resolve(const Vertex<T>& x, Connection& c, const Forbidden& forbidden);
  void linkConnect(int id, int branching, Connection& c, const Forbidden& forbidden);
  // UPDATE and verification (contingent_verify.hxx).
  void update(Entry& e, int end, int first, std::vector<std::optional<Connection>>& conn);
  bool verify(int fresh, int m);
  void keepVerified();
  std::vector<int> topologicalOrder() const;
  std::vector<double> reachMass() const;
  Entry* pickByMass();
  void reseed(int id, Particles ps);

  BeliefSpace<T> space_;
  PartitionType partition_{};
  ContingentSettings settings_{};
  std::vector<std::unique_ptr<Entry>> forest_;
  std::vector<int> connected_;  ///< B_connected without b_g (node ids)
  PolicyGraph<T> graph_;
  std::vector<Cell<T>> cells_;
  int next_group_ = 0;
  double verify_seconds_per_draw_ = 0.0;       ///< measured by the last verify (timeUp's reserve)
  std::vector<std::vector<double>> verified_;  ///< outcome probabilities the last verify set
  PartitionSettings partition_settings_{};
  const ProgressObserver* observer_ = nullptr;  ///< this solve's, or null
  double reported_p_ = 0.0;                     ///< the P(π) last reported
};

}  // namespace ece::planning

#include "ece/planning/contingent_connect.hxx"
#include "ece/planning/contingent_solver.hxx"
#include "ece/planning/contingent_verify.hxx"

// ece/planning/policy_graph.hpp — a contingent policy π: a graph of beliefs keyed by observations.
//
// Usage:
//   const auto& pi = planner.contingent().policy();       // after ConCerrt<T>::solve
//   double p = pi.probability();                          // P(π)
//   auto report = ece::planning::executePolicy(ctx, sensor, pi, task, {.trials = 1000});
//   // (planning/execute_policy.hpp: executeContingent(planner, options) does the set-up)
//   nlohmann::ordered_json j = ece::planning::policyGraphJson(pi, robot);
//
// Node 0 is the goal belief b_g; the root is b_0. A connected node holds the action to take
// there and one outcome per contact observation its action can end in (paper §5, Alg. 2); an
// outcome's probability is its share of the particles, p(b_i | b, u) ≈ |Q(b_i)|/N. An outcome's
// target is an open node (a contingency not yet solved), another connected node (the belief
// was found inside it, reusing a solved contingency), or a goal node. P(π) is the particle mass
// that reaches a goal node: P(goal) = 1, P(open) = 0, P(b) = Σ_o p_o·P(target_o) — the sum over
// solved leaves of the product of transition probabilities along each path (paper §5.2). The
// graph stays acyclic: the planner never connects a belief to one of its own ancestors.
#pragma once

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "ece/planning/observation_io.hpp"
#include "ece/planning/plan_io.hpp"
#include "ece/planning/tree.hpp"

namespace ece::planning {

/// next(): finished (test the goal) / no branch (fail) — kPlanEnd and kNoBranch of
/// planning/execute.hpp (asserted in planning/execute_policy.hpp; not included here to keep
/// planner.hpp free of the execution layer).
inline constexpr int kPolicyEnd = -1;
inline constexpr int kPolicyNoBranch = -2;

enum class PolicyNodeKind { Goal, Open, Connected };

inline const char* policyNodeKindName(PolicyNodeKind k) {
  constexpr const char* names[] = {"goal", "open", "connected"};
  return names[static_cast<int>(k)];
}

template <class T>
struct PolicyOutcome {
  typename T::Observation observation{};  ///< the contact state that selects this branch
  double probability = 0.0;  ///< p(target | node, action), from M verification draws (or = share)
  double share = 0.0;        ///< |Q(b_i)|/N of the N planning particles (the paper's estimate)
  int target = -1;
  policy::StopEvent event = policy::StopEvent::Target;  ///< how most particles' motion ended
};

template <class T>
struct PolicyNode {
  using Precision = Eigen::Matrix<double, T::Robot::kDof, T::Robot::kDof>;
  PolicyNodeKind kind = PolicyNodeKind::Open;
  bool has_belief = false;  ///< false only for b_g (zero covariance: the ε_goal test)
  typename T::Belief belief;
  typename T::Observation observation{};
  int branching = 0;            ///< accumulated along the path that created it
  typename T::Action action{};  ///< connected nodes: what to do here
  std::vector<PolicyOutcome<T>> outcomes;
  std::vector<int> parents;                 ///< nodes with an outcome into this one
  Precision precision = Precision::Zero();  ///< (Σ + λI)⁻¹ for the Mahalanobis test
};

template <class T>
class PolicyGraph {
 public:
  using Node = PolicyNode<T>;
  static constexpr int kGoalNode = 0;
  static constexpr int kEnd = kPolicyEnd;
  static constexpr int kNoBranch = kPolicyNoBranch;

  PolicyGraph() = default;
  explicit PolicyGraph(typename T::Sensor sensor) : sensor_(std::move(sensor)) { clear(sensor_); }

  void clear(const typename T::Sensor& sensor) {
    sensor_ = sensor;
    nodes_.clear();
    Node g;
    g.kind = PolicyNodeKind::Goal;
    nodes_.push_back(std::move(g));
    root_ = -1;
    ++version_;
  }

  int addNode(Node n) {
    nodes_.push_back(std::move(n));
    ++version_;
    return static_cast<int>(nodes_.size()) - 1;
  }
  void setRoot(int r) { root_ = r; }
  void addOutcome(int from, PolicyOutcome<T> o) {
    nodes_[static_cast<std::size_t>(o.target)].parents.push_back(from);
    nodes_[static_cast<std::size_t>(from)].outcomes.push_back(std::move(o));
    ++version_;
  }
  Node& node(int i) {
    ++version_;
    return nodes_[static_cast<std::size_t>(i)];
  }
  const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  int root() const { return root_; }
  const typename T::Sensor& sensor() const { return sensor_; }
  /// Changes whenever a node or an edge changes (caches key on it).
  std::uint64_t version() const { return version_; }

  /// P(b) of one node (memoised per version).
  double probability(int n) const {
    if (memo_version_ != version_) {
      memo_.assign(nodes_.size(), -1.0);
      memo_version_ = version_;
    }
    return prob(n);
  }
  /// P(π) = P(b_0).
  double probability() const { return root_ >= 0 ? probability(root_) : 0.0; }
  /// The same sum over the N-particle shares: 1 when no branch is open (Alg. 2's stop).
  double coverage() const {
    if (root_ < 0) return 0.0;
    std::vector<double> memo(nodes_.size(), -1.0);
    return prob(root_, memo, true);
  }

  /// Ancestors of n (through outcome edges) and n itself.
  std::vector<char> ancestors(int n) const {
    std::vector<char> seen(nodes_.size(), 0);
    std::vector<int> stack{n};
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      if (seen[static_cast<std::size_t>(u)]) continue;
      seen[static_cast<std::size_t>(u)] = 1;
      for (int p : nodes_[static_cast<std::size_t>(u)].parents) stack.push_back(p);
    }
    return seen;
  }

  // ExecutionPolicy (planning/execute.hpp): the same trial loop runs linear and contingent plans.
  int start() const {
    if (root_ < 0) return kNoBranch;
    return nodes_[static_cast<std::size_t>(root_)].kind == PolicyNodeKind::Connected ? root_ : kEnd;
  }
  const typename T::Action& action(int n) const {
    return nodes_[static_cast<std::size_t>(n)].action;
  }
  /// The branch whose observation matches (the first, in partition order), else the closest one
  /// (observationDistance: small parts were merged into the closest part while planning); into a
  /// goal node: kPlanEnd; into an open contingency or with no outcomes: kNoBranch.
  int next(int n, const typename T::Observation& o) const {
    const int k = branch(n, o);
    if (k < 0) return kNoBranch;
    const auto& out = nodes_[static_cast<std::size_t>(n)].outcomes[static_cast<std::size_t>(k)];
    const Node& t = nodes_[static_cast<std::size_t>(out.target)];
    if (t.kind == PolicyNodeKind::Goal) return kEnd;
    if (t.kind == PolicyNodeKind::Open) return kNoBranch;
    return out.target;
  }
  /// Index of the outcome of node n that observation o selects, or -1 without outcomes.
  int branch(int n, const typename T::Observation& o) const {
    const Node& x = nodes_[static_cast<std::size_t>(n)];
    int best = -1;
    double best_d = 1e300;
    for (std::size_t k = 0; k < x.outcomes.size(); ++k) {
      if (sensor_.same(x.outcomes[k].observation, o)) return static_cast<int>(k);
      const double d = observationDistance(sensor_, x.outcomes[k].observation, o);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

 private:
  double prob(int n) const { return prob(n, memo_, false); }
  double prob(int n, std::vector<double>& memo, bool shares) const {
    if (memo[static_cast<std::size_t>(n)] >= 0.0) return memo[static_cast<std::size_t>(n)];
    if (memo[static_cast<std::size_t>(n)] == -2.0) return 0.0;  // a cycle (malformed input)
    memo[static_cast<std::size_t>(n)] = -2.0;
    const Node& x = nodes_[static_cast<std::size_t>(n)];
    double p = 0.0;
    if (x.kind == PolicyNodeKind::Goal) {
      p = 1.0;
    } else if (x.kind == PolicyNodeKind::Connected) {
      for (const auto& o : x.outcomes)
        p += (shares ? o.share : o.probability) * prob(o.target, memo, shares);
    }
    return memo[static_cast<std::size_t>(n)] = std::min(p, 1.0);
  }

  typename T::Sensor sensor_{};
  std::vector<Node> nodes_;
  int root_ = -1;
  std::uint64_t version_ = 0;
  mutable std::vector<double> memo_;
  mutable std::uint64_t memo_version_ = ~std::uint64_t{0};
};

/// A contact observation as patch names: "left_tip, right_finger"; "free" without contact.
/// Force/oracle observations add the normal rounded to 0.1 per patch: "ball (-1,0,0)".
template <class R>
std::string contactLabel(const R& robot, const Json& obs) {
  auto bodyName = [&](int b) {
    const auto bodies = robot.bodies();
    return b >= 0 && b < static_cast<int>(bodies.size()) ? bodies[static_cast<std::size_t>(b)].name
                                                         : "body" + std::to_string(b);
  };
  auto round1 = [](double x) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f", std::abs(x) < 0.05 ? 0.0 : x);
    std::string s = buf;
    if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
    return s;
  };
  std::string out;
  auto append = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  if (obs.contains("bodies"))
    for (const auto& b : obs["bodies"]) append(bodyName(b.get<int>()));
  if (obs.contains("contacts"))
    for (const auto& c : obs["contacts"]) {
      const auto& n = c["normal"];
      append(bodyName(c["body"].get<int>()) + " (" + round1(n[0].get<double>()) + "," +
             round1(n[1].get<double>()) + "," + round1(n[2].get<double>()) + ")");
    }
  return out.empty() ? "free" : out;
}

/// The policy as JSON: nodes with their action and observation-keyed outcomes (robot for names).
template <class T>
Json policyGraphJson(const PolicyGraph<T>& g, const typename T::Robot& robot) {
  const auto& s = g.sensor();
  Json nodes = Json::array();
  for (int i = 0; i < g.size(); ++i) {
    const auto& n = g.node(i);
    Json j;
    j["id"] = i;
    j["kind"] = policyNodeKindName(n.kind);
    j["probability"] = g.probability(i);
    if (n.has_belief) {
      j["observation"] = s.toJson(n.observation);
      j["label"] = contactLabel(robot, j["observation"]);
      j["belief"] = {{"mean", vectorJson(n.belief.mean)},
                     {"tool_mean", vectorJson(n.belief.tool_mean)},
                     {"d_sigma_tool", n.belief.uncertainty(belief::UncertaintySpace::Tool)},
                     {"particles", n.belief.size()}};
    } else {
      j["label"] = "goal";
    }
    if (n.kind == PolicyNodeKind::Connected) {
      j["action"] = actionJson(n.action);
      Json outs = Json::array();
      for (const auto& o : n.outcomes) {
        Json oj;
        oj["observation"] = s.toJson(o.observation);
        oj["label"] = contactLabel(robot, oj["observation"]);
        oj["probability"] = o.probability;
        oj["share"] = o.share;
        oj["target"] = o.target;
        oj["ends_with"] = std::string(policy::stopEventName(o.event));
        outs.push_back(std::move(oj));
      }
      j["outcomes"] = std::move(outs);
    }
    nodes.push_back(std::move(j));
  }
  return {
      {"root", g.root()}, {"goal_node", PolicyGraph<T>::kGoalNode}, {"nodes", std::move(nodes)}};
}

}  // namespace ece::planning

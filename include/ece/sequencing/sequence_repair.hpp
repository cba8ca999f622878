// ece/sequencing/sequence_repair.hpp — lazy repair of Π inside the Π-guided planner: which step
// of Π keeps failing, and the record of what was repaired (the plan JSON's "guidance").
//
// Usage (SequenceExpand does this):
//   StepLedger ledger;  ledger.reset(task.steps.size());
//   if (ledger.record(k, near, added, reached, eligible)) repair(k);  // after NEXT_ECE
//   j["steps"] = ledger.json(task.steps);
//
// The rule. A step of Π is a funnel onto its next manifold Υ_{k+1}: a proposal of step k from a
// vertex meeting its precondition succeeds when it adds a vertex that meets a later step's
// precondition (or ends the solve at the goal). A step is given up when its last
// kRepairFailures proposals all failed and came from at least kRepairVertices distinct vertices
// or from every vertex that can take it now (its frontier, less the vertices the NN exclusion
// dropped), or when kRepairRun proposals failed in a row. Why: one vertex failing while others
// could take the step says little about the step (its particles may be spread badly, and the
// planner's own rule drops a vertex after 50 failed expansions); failures from several beliefs
// at the same manifold, or from all there are, say the transition does not work under this
// noise. A step that reaches its manifold with probability p ≥ 0.2 per proposal fails 12 times
// in a row with probability 0.8¹² < 0.07, and wrongly giving it up costs little (C_task sampling
// and the goal connect of Alg. 1 still run). The last bound catches a growing frontier whose
// proposals add vertices that do not progress (those never count as the tree's failures).
// The rule depends only on counts, so it draws nothing: the same seed gives the same bytes.
#pragma once

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ece/sequencing/task_space.hpp"

namespace ece::sequencing {

inline constexpr int kRepairFailures = 12;  ///< failed proposals in a row of one step …
inline constexpr int kRepairVertices = 3;   ///< … from this many distinct vertices
inline constexpr int kRepairRun = 50;       ///< or this many in a row from any vertices

/// What NEXT_ECE did with each step of the current Π, and the repair rule's state.
class StepLedger {
 public:
  struct Step {
    std::int64_t proposed = 0, added = 0, reached = 0;
    int run = 0;                    ///< failures since the last proposal that reached
    std::vector<int> run_vertices;  ///< the distinct vertices those failures came from
    bool dropped = false;           ///< given up: NEXT_ECE no longer proposes it
  };

  void reset(std::size_t steps) { steps_.assign(steps, Step{}); }
  std::size_t size() const { return steps_.size(); }
  const Step& operator[](std::size_t k) const { return steps_[k]; }
  bool dropped(int k) const { return steps_[static_cast<std::size_t>(k)].dropped; }
  void drop(int k) { steps_[static_cast<std::size_t>(k)].dropped = true; }
  void proposed(int k) { ++steps_[static_cast<std::size_t>(k)].proposed; }

  /// The outcome of one proposal of step k from vertex v, with `eligible` vertices able to take
  /// the step now; true when the rule gives the step up.
  bool record(int k, int v, bool added, bool reached, int eligible) {
    Step& s = steps_[static_cast<std::size_t>(k)];
    s.added += added;
    if (reached) {
      ++s.reached;
      s.run = 0;
      s.run_vertices.clear();
      return false;
    }
    ++s.run;
    if (std::find(s.run_vertices.begin(), s.run_vertices.end(), v) == s.run_vertices.end())
      s.run_vertices.push_back(v);
    const int distinct = static_cast<int>(s.run_vertices.size());
    return !s.dropped &&
           ((s.run >= kRepairFailures && (distinct >= kRepairVertices || distinct >= eligible)) ||
            s.run >= kRepairRun);
  }

  /// Per step of Π: its policy, NEXT_ECE proposals, how many added a vertex and how many reached
  /// the next manifold, and whether it was given up.
  template <class Cfg>
  nlohmann::ordered_json json(const std::vector<SequenceStep<Cfg>>& steps) const {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < steps.size() && k < steps_.size(); ++k)
      j.push_back({{"policy", stepKindName(steps[k].kind)},
                   {"proposed", steps_[k].proposed},
                   {"added", steps_[k].added},
                   {"reached", steps_[k].reached},
                   {"dropped", steps_[k].dropped}});
    return j;
  }

 private:
  std::vector<Step> steps_;
};

/// One repair: the step given up, the graph edge disabled, and what replaced Π.
struct RepairRecord {
  int step = -1;
  std::string policy, from, to;  ///< the step's local policy and its edge's node labels
  int edge = -1;
  std::int64_t proposed = 0;       ///< NEXT_ECE proposals of the step before it was given up
  int run = 0, vertices = 0;       ///< the failures in a row, and their distinct vertices
  std::int64_t iteration = 0;      ///< the planner's proposal count when it happened
  bool switched = false;           ///< true: a new Π; false: no alternative, C_task sampling
  std::vector<std::string> nodes;  ///< the new Π's node labels (switched)
  double cost = 0.0;               ///< the new Π's cost (switched)

  nlohmann::ordered_json json() const {
    nlohmann::ordered_json j;
    j["step"] = step;
    j["policy"] = policy;
    j["edge"] = {{"index", edge}, {"from", from}, {"to", to}};
    j["proposed"] = proposed;
    j["failed_in_a_row"] = run;
    j["distinct_vertices"] = vertices;
    j["at_proposal"] = iteration;
    if (switched)
      j["switched_to"] = {{"nodes", nodes}, {"cost", cost}};
    else
      j["fallback"] = "task_space";  // no Π without the disabled edges: C_task sampling only
    return j;
  }
};

}  // namespace ece::sequencing

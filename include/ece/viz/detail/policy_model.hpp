// ece/viz/detail/policy_model.hpp — a plan JSON's "policy" read and checked for drawing.
//
// Usage:
//   const auto pv = ece::viz::detail::readPolicy(plan);     // throws std::invalid_argument
//   const auto path = ece::viz::detail::mostLikelyPath(pv);  // node ids from the root
//   const auto runs = ece::viz::detail::policyRuns(pv);      // chains drawn as one strip
//   const auto abbr = ece::viz::detail::bodyAbbreviations(pv);  // "left_tip" -> "LT"
//
// Everything here is ordered (vectors and std::map), so the same JSON gives the same picture.
// Errors name the JSON path ("plan/policy/nodes/3/outcomes/1/target: ..."), as app/
// plan_from_json.hpp does, because the input is often a user's hand-edited file.
#pragma once

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace ece::viz::detail {

struct PolicyOutcomeView {
  int target = -1;
  double probability = 0.0;
  std::string label;  ///< the observed contact state, e.g. "left_tip, right_finger"
};

struct PolicyNodeView {
  std::string kind;  ///< "goal", "open" or "connected"
  std::string label, action;
  double probability = 0.0;  ///< P(b): the mass from here that reaches the goal
  std::vector<PolicyOutcomeView> outcomes;
};

struct PolicyView {
  std::vector<PolicyNodeView> nodes;
  int root = -1, goal = 0;
};

namespace policy_json {
using Json = nlohmann::ordered_json;

inline int intField(const Json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw std::invalid_argument(where + "/" + key + ": missing");
  // Range-checked as 64 bits first: get<int>() would wrap 2^32 + 1 into a valid node id.
  if (!j[key].is_number_integer() || j[key].get<std::int64_t>() < INT_MIN ||
      j[key].get<std::int64_t>() > INT_MAX)
    throw std::invalid_argument(where + "/" + key + ": expected an integer");
  return static_cast<int>(j[key].get<std::int64_t>());
}
inline double numberOr(const Json& j, const char* key, double fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw std::invalid_argument(where + "/" + key + ": expected a number");
  return j[key].get<double>();
}
/// A probability: a number in [0, 1] (1e-9 of slack for the planners' rounding). The most
/// likely path compares products of them, which a negative or huge value would turn around.
inline double probabilityOr(const Json& j, const char* key, const std::string& where) {
  const double p = numberOr(j, key, 0.0, where);
  if (!(p >= -1e-9 && p <= 1.0 + 1e-9))
    throw std::invalid_argument(where + "/" + key + ": " + j[key].dump() + " is not in [0, 1]");
  return p;
}
inline std::string stringOr(const Json& j, const char* key, const std::string& fallback,
                            const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_string()) throw std::invalid_argument(where + "/" + key + ": expected a string");
  return j[key].get<std::string>();
}

inline PolicyNodeView readNode(const Json& nj, int i, int n, const std::string& wi) {
  if (!nj.is_object()) throw std::invalid_argument(wi + ": expected an object");
  if (intField(nj, "id", wi) != i)
    throw std::invalid_argument(wi + "/id: expected " + std::to_string(i) + " (its index)");
  PolicyNodeView v;
  v.kind = stringOr(nj, "kind", nj.contains("outcomes") ? "connected" : "open", wi);
  v.label = stringOr(nj, "label", "", wi);
  v.probability = probabilityOr(nj, "probability", wi);
  if (nj.contains("action") && nj["action"].is_object())
    v.action = stringOr(nj["action"], "action", "", wi + "/action");
  if (!nj.contains("outcomes")) return v;
  if (!nj["outcomes"].is_array()) throw std::invalid_argument(wi + "/outcomes: expected an array");
  for (std::size_t k = 0; k < nj["outcomes"].size(); ++k) {
    const std::string wk = wi + "/outcomes/" + std::to_string(k);
    const Json& oj = nj["outcomes"][k];
    if (!oj.is_object()) throw std::invalid_argument(wk + ": expected an object");
    PolicyOutcomeView o;
    o.target = intField(oj, "target", wk);
    if (o.target < 0 || o.target >= n)
      throw std::invalid_argument(wk + "/target: " + std::to_string(o.target) +
                                  " is not a node (0.." + std::to_string(n - 1) + ")");
    o.probability = probabilityOr(oj, "probability", wk);
    o.label = stringOr(oj, "label", "", wk);
    v.outcomes.push_back(std::move(o));
  }
  return v;
}

/// Throws naming the outcome that closes a cycle (iterative DFS: no recursion on bad input).
inline void checkAcyclic(const PolicyView& pv) {
  const std::size_t n = pv.nodes.size();
  std::vector<char> state(n, 0);  // 0 new, 1 on the stack, 2 done
  for (std::size_t s = 0; s < n; ++s) {
    if (state[s]) continue;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{s, 0}};  // (node, next outcome)
    state[s] = 1;
    while (!stack.empty()) {
      auto& [u, k] = stack.back();
      if (k == pv.nodes[u].outcomes.size()) {
        state[u] = 2;
        stack.pop_back();
        continue;
      }
      const auto v = static_cast<std::size_t>(pv.nodes[u].outcomes[k].target);
      if (state[v] == 1)
        throw std::invalid_argument("plan/policy/nodes/" + std::to_string(u) + "/outcomes/" +
                                    std::to_string(k) + "/target: " + std::to_string(v) +
                                    " closes a cycle");
      ++k;
      if (state[v] == 0) state[v] = 1, stack.emplace_back(v, 0);
    }
  }
}
}  // namespace policy_json

/// The plan's policy, checked: ids equal indices, targets and root are nodes, no cycle.
inline PolicyView readPolicy(const nlohmann::ordered_json& plan) {
  using namespace policy_json;
  const std::string w = "plan/policy";
  if (!plan.is_object() || !plan.contains("policy") || !plan["policy"].is_object())
    throw std::invalid_argument(w + ": missing (not a contingent plan)");
  const Json& pj = plan["policy"];
  if (!pj.contains("nodes") || !pj["nodes"].is_array() || pj["nodes"].empty())
    throw std::invalid_argument(w + "/nodes: expected a non-empty array");
  PolicyView pv;
  const int n = static_cast<int>(pj["nodes"].size());
  for (int i = 0; i < n; ++i)
    pv.nodes.push_back(readNode(pj["nodes"][static_cast<std::size_t>(i)], i, n,
                                w + "/nodes/" + std::to_string(i)));
  pv.root = intField(pj, "root", w);
  if (pv.root < 0 || pv.root >= n)
    throw std::invalid_argument(w + "/root: " + std::to_string(pv.root) + " is not a node");
  pv.goal = pj.contains("goal_node") ? intField(pj, "goal_node", w) : 0;
  if (pv.goal < 0 || pv.goal >= n)
    throw std::invalid_argument(w + "/goal_node: " + std::to_string(pv.goal) + " is not a node");
  checkAcyclic(pv);
  return pv;
}

/// From the root, the outcome with the largest probability * P(target) at every node (the
/// first on ties) until a node without outcomes: the goal, or an open contingency.
inline std::vector<int> mostLikelyPath(const PolicyView& pv) {
  std::vector<int> path{pv.root};
  while (path.size() <= pv.nodes.size()) {  // acyclic, so this bound is never reached
    const auto& node = pv.nodes[static_cast<std::size_t>(path.back())];
    if (node.outcomes.empty() || path.back() == pv.goal) break;
    const PolicyOutcomeView* best = &node.outcomes.front();
    double best_p = -1.0;
    for (const auto& o : node.outcomes) {
      const auto& t = pv.nodes[static_cast<std::size_t>(o.target)];
      const double p = o.probability * (o.target == pv.goal ? 1.0 : t.probability);
      if (p > best_p) best_p = p, best = &o;
    }
    path.push_back(best->target);
  }
  return path;
}

/// Distinct targets of every node, in outcome order (parallel outcomes draw as one edge).
inline std::vector<std::vector<int>> distinctTargets(const PolicyView& pv) {
  std::vector<std::vector<int>> out(pv.nodes.size());
  for (std::size_t u = 0; u < pv.nodes.size(); ++u)
    for (const auto& o : pv.nodes[u].outcomes)
      if (std::find(out[u].begin(), out[u].end(), o.target) == out[u].end())
        out[u].push_back(o.target);
  return out;
}

/// Maximal chains u1 -> u2 -> ... in which every link is u's only target and v's only parent
/// (the root and the goal start their own): a run of actions without a contingency, drawn as
/// one strip of beliefs so the layered graph has a layer per branching, not per action.
inline std::vector<std::vector<int>> policyRuns(const PolicyView& pv) {
  const auto out = distinctTargets(pv);
  const std::size_t n = out.size();
  std::vector<int> parents(n, 0), next(n, -1);
  for (const auto& o : out)
    for (int v : o) ++parents[static_cast<std::size_t>(v)];
  std::vector<char> head(n, 1);
  for (std::size_t u = 0; u < n; ++u) {
    if (out[u].size() != 1 || static_cast<int>(u) == pv.goal) continue;
    const int v = out[u][0];
    if (v == pv.goal || v == pv.root || parents[static_cast<std::size_t>(v)] != 1) continue;
    next[u] = v;
    head[static_cast<std::size_t>(v)] = 0;
  }
  std::vector<std::vector<int>> runs;
  for (std::size_t u = 0; u < n; ++u) {
    if (!head[u]) continue;
    runs.push_back({static_cast<int>(u)});
    while (next[static_cast<std::size_t>(runs.back().back())] >= 0)
      runs.back().push_back(next[static_cast<std::size_t>(runs.back().back())]);
  }
  return runs;
}

/// The bodies of a contact label: "left_tip, ball (0,1,0)" -> {"left_tip", "ball"} with their
/// suffixes {"", "(0,1,0)"}; commas inside parentheses belong to the normal.
inline std::vector<std::pair<std::string, std::string>> contactParts(const std::string& label) {
  std::vector<std::pair<std::string, std::string>> parts;
  std::string cur;
  int depth = 0;
  auto flush = [&] {
    const auto b = cur.find_first_not_of(' '), e = cur.find_last_not_of(' ');
    const std::string t = b == std::string::npos ? "" : cur.substr(b, e - b + 1);
    const auto paren = t.find(" (");
    if (!t.empty())
      parts.emplace_back(t.substr(0, paren), paren == std::string::npos ? "" : t.substr(paren + 1));
    cur.clear();
  };
  for (char c : label) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    if (c == ',' && depth == 0)
      flush();
    else
      cur += c;
  }
  flush();
  return parts;
}

/// Initials of a body name, digits kept: "left_tip" -> "LT", "ball" -> "B", "link_7" -> "L7".
inline std::string bodyInitials(const std::string& name, std::size_t last_word_letters = 1) {
  std::vector<std::string> words{""};
  for (char c : name)
    if (c == '_' || c == ' ' || c == '-')
      words.emplace_back();
    else
      words.back() += c;
  std::string r;
  for (std::size_t w = 0; w < words.size(); ++w) {
    const std::string& word = words[w];
    if (word.empty()) continue;
    const std::size_t keep = w + 1 == words.size() ? last_word_letters : 1;
    for (std::size_t k = 0; k < word.size(); ++k) {
      const auto c = static_cast<unsigned char>(word[k]);
      if (k == 0)
        r += static_cast<char>(std::toupper(c));
      else if (k < keep || std::isdigit(c))
        r += word[k];
    }
  }
  return r.empty() ? "?" : r;
}

/// Body name -> a short unique name, over every label in the policy. Names whose initials
/// collide keep more letters of their last word, then a number; names are visited in sorted
/// order, so the same policy always gets the same names.
inline std::map<std::string, std::string> bodyAbbreviations(const PolicyView& pv) {
  std::map<std::string, std::string> abbr;
  auto collect = [&](const std::string& label) {
    if (label == "free" || label == "goal") return;
    for (const auto& part : contactParts(label)) abbr[part.first] = "";
  };
  for (const auto& n : pv.nodes) {
    collect(n.label);
    for (const auto& o : n.outcomes) collect(o.label);
  }
  for (std::size_t letters = 1; letters <= 4; ++letters) {
    std::map<std::string, int> uses;
    for (auto& [name, a] : abbr) uses[bodyInitials(name, letters)] += 1;
    bool clash = false;
    for (auto& [name, a] : abbr)
      if (a.empty() && (uses[bodyInitials(name, letters)] == 1 || letters == 4))
        a = bodyInitials(name, letters);
      else if (a.empty())
        clash = true;
    if (!clash) break;
  }
  std::map<std::string, int> seen;  // still equal after four letters: number them
  for (auto& [name, a] : abbr)
    if (const int k = seen[a]++; k > 0) a += std::to_string(k + 1);
  return abbr;
}

/// An axis-aligned contact normal as its axis: "(0,-1,0)" -> "(-y)"; any other text unchanged.
inline std::string shortNormal(const std::string& n) {
  static const char* const names[] = {"(+x)", "(-x)", "(+y)", "(-y)", "(+z)", "(-z)"};
  static const char* const normals[] = {"(1,0,0)",  "(-1,0,0)", "(0,1,0)",
                                        "(0,-1,0)", "(0,0,1)",  "(0,0,-1)"};
  for (int k = 0; k < 6; ++k)
    if (n == normals[k]) return names[k];
  return n;
}

/// A contact label in short names: "left_tip, ball (0,1,0)" -> "LT,B(+y)"; "free", "goal" and
/// an empty label stay as they are.
inline std::string shortLabel(const std::string& label,
                              const std::map<std::string, std::string>& abbr) {
  if (label.empty() || label == "free" || label == "goal") return label;
  std::string r;
  for (const auto& [body, suffix] : contactParts(label)) {
    const auto it = abbr.find(body);
    r += (r.empty() ? "" : ",") + (it == abbr.end() ? body : it->second) + shortNormal(suffix);
  }
  return r;
}

}  // namespace ece::viz::detail

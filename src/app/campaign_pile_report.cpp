// The report of a pile campaign (kind "pile"): the §7 study's roll and grasp success per
// condition, and R (attempts per order) per object, with 95 % intervals.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ece/app/campaign_report.hpp"
#include "ece/stats/mean_interval.hpp"
#include "ece/stats/wilson.hpp"

namespace ece::app {

namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// "k/n, rate [low, high]" with the Wilson 95 % interval.
std::string rate(int k, int n) {
  if (n <= 0) return "–";
  const auto w = stats::wilsonInterval(k, n);
  return std::to_string(k) + "/" + std::to_string(n) + ", " + fixed(double(k) / n, 2) + " [" +
         fixed(w.low, 2) + ", " + fixed(w.high, 2) + "]";
}

struct ConditionCounts {
  std::string study, label, metric;
  int trials = 0, errors = 0, roll = 0, grasp_any = 0, grasp_single = 0;
};

struct ObjectCounts {
  std::string object;
  int errors = 0, complete = 0;
  std::vector<double> attempts;
};

}  // namespace

std::string pileSummaryMarkdown(const MergedResults& m) {
  std::vector<ConditionCounts> conds;  // in run order: studies, then their conditions
  std::vector<ObjectCounts> objects;
  std::map<std::string, std::size_t> at;
  for (const auto& l : m.lines) {
    const bool order = l.value("condition", "") == "order";
    const std::string name = l.value("problem", "?");
    const std::string id = (order ? "o\n" : "p\n") + name + "\n" + l.value("condition", "");
    auto [it, fresh] = at.emplace(id, order ? objects.size() : conds.size());
    const bool error = l.value("status", "") == "ERROR";
    if (order) {
      if (fresh) objects.push_back({name, 0, 0, {}});
      ObjectCounts& o = objects[it->second];
      if (error) {
        ++o.errors;
        continue;
      }
      o.attempts.push_back(l.value("attempts", 0));
      o.complete += l.value("complete", false);
      continue;
    }
    if (fresh) conds.push_back({name, l.value("condition", ""), l.value("metric", "")});
    ConditionCounts& c = conds[it->second];
    if (error) {
      ++c.errors;
      continue;
    }
    ++c.trials;
    c.roll += l.value("roll_success", false);
    c.grasp_any += l.value("grasped", 0) >= 1;
    c.grasp_single += l.value("grasped", 0) == 1;
  }
  std::ostringstream md;
  md << "# Campaign " << m.spec.name << " (pile study, paper §7)\n\n"
     << m.lines.size() << " of " << m.expected << " runs recorded; spec fingerprint "
     << m.spec.fingerprint << "; seed " << m.spec.seed << "; " << m.spec.replicates
     << " trials per condition and orders per object.\n\n"
     << "Rates with Wilson 95 % intervals; R (attempts per order) as a mean with a Student-t "
        "95 % interval. Each study's own measure (H1 roll, H2 grasp of exactly one ball, H3 grasp "
        "of at least one) is marked *.\n";
  std::string study;
  for (const auto& c : conds) {
    if (c.study != study) {
      study = c.study;
      md << "\n## " << study << "\n\n| condition | trials | roll success"
         << (c.metric == "roll_success" ? " *" : "") << " | grasp ≥ 1"
         << (c.metric == "grasp_success_any" ? " *" : "") << " | grasp = 1"
         << (c.metric == "grasp_success_single" ? " *" : "")
         << " | errors |\n|---|---:|---:|---:|---:|---:|\n";
    }
    md << "| " << c.label << " | " << c.trials << " | " << rate(c.roll, c.trials) << " | "
       << rate(c.grasp_any, c.trials) << " | " << rate(c.grasp_single, c.trials) << " | "
       << c.errors << " |\n";
  }
  if (!objects.empty()) {
    md << "\n## Bin-picking orders: R per object\n\n| object | orders | R mean [95 %] | "
          "complete | errors |\n|---|---:|---:|---:|---:|\n";
    for (const auto& o : objects) {
      const int n = static_cast<int>(o.attempts.size());
      std::string r = "–";
      if (n > 0) {
        const auto t = stats::meanInterval(o.attempts);
        r = fixed(t.mean, 2) + " [" + fixed(std::max(0.0, t.low), 2) + ", " + fixed(t.high, 2) +
            "]";
      }
      md << "| " << o.object << " | " << n << " | " << r << " | " << rate(o.complete, n) << " | "
         << o.errors << " |\n";
    }
  }
  return md.str();
}

}  // namespace ece::app

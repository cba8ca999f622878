// Campaign reports: shards merged, cells aggregated, markdown tables and OMPL benchmark logs.
#include "ece/app/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ece/io/atomic_write.hpp"
#include "ece/io/json_file.hpp"
#include "ece/stats/mean_interval.hpp"
#include "ece/stats/wilson.hpp"

namespace ece::app {

namespace fs = std::filesystem;

MergedResults mergeResults(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("campaign report: no results directory given");
  MergedResults m;
  m.dirs = dirs;
  std::map<std::string, std::pair<Json, std::string>> by_key;  // key → (line, file)
  for (const auto& dir : dirs) {
    const std::string meta = (fs::path(dir) / "campaign.json").string();
    const Json doc = io::readJsonFile(meta);
    if (!doc.contains("spec") || !doc.contains("fingerprint"))
      throw std::invalid_argument(meta + ": not a campaign directory's campaign.json");
    const std::string file = doc.value("spec_file", meta);
    CampaignSpec spec = parseCampaign(doc["spec"], file);
    if (m.spec.fingerprint.empty())
      m.spec = std::move(spec);
    else if (spec.fingerprint != m.spec.fingerprint)
      throw std::invalid_argument(dir + ": results of another spec (fingerprint " +
                                  spec.fingerprint + ", " + dirs.front() + " has " +
                                  m.spec.fingerprint + "); report them separately");
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("results", 0) != 0 || entry.path().extension() != ".jsonl") continue;
      std::ifstream in(entry.path());
      for (std::string text; std::getline(in, text);) {
        Json j = Json::parse(text, nullptr, false);
        if (j.is_discarded() || !j.is_object() || !j.contains("key")) continue;  // torn tail
        const std::string key = j["key"].get<std::string>();
        const auto [it, fresh] = by_key.emplace(key, std::pair{j, entry.path().string()});
        if (!fresh)
          throw std::invalid_argument("run \"" + key + "\" is recorded twice: in " +
                                      it->second.second + " and " + entry.path().string());
      }
    }
  }
  m.expected = static_cast<int>(expandCampaign(m.spec).size());
  for (auto& [key, v] : by_key) m.lines.push_back(std::move(v.first));
  std::sort(m.lines.begin(), m.lines.end(),
            [](const Json& a, const Json& b) { return a["index"] < b["index"]; });
  return m;
}

namespace {

bool solvedLine(const Json& l) {
  const std::string s = l.value("status", "");
  return s == "EXACT_SOLUTION" || (s == "APPROXIMATE_SOLUTION" && l.value("p_pi", 0.0) > 0.0);
}

std::string cellLabel(const Json& overrides) {
  std::string label;
  for (const auto& [ptr, v] : overrides.items()) {
    if (!label.empty()) label += ' ';
    label.append(ptr, 1).append("=").append(v.dump());
  }
  return label;
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// A line's checkpoints into its row: P_success at each (P(π) when solved there, else 0).
void addCheckpoints(const CampaignSpec& spec, const Json& l, CellRow& row) {
  const std::size_t n = spec.checkpoints.size() + spec.checkpoint_iterations.size();
  if (n == 0) return;
  row.checkpoint_p_success.resize(n);
  row.checkpoint_solved.resize(n, 0);
  const Json cs = l.value("checkpoints", Json::array());
  for (std::size_t k = 0; k < n && k < cs.size(); ++k) {
    const bool ok = solvedLine(cs[k]);
    row.checkpoint_p_success[k].push_back(ok ? cs[k].value("p_pi", 0.0) : 0.0);
    row.checkpoint_solved[k] += ok;
  }
}

/// Per planner: solved and P_success (mean [t 95 %]) at each checkpoint.
void checkpointTable(std::ostringstream& md, const MergedResults& m, const ReportCell& c) {
  const auto labels = checkpointLabels(m.spec);
  if (labels.empty()) return;
  md << "\nAnytime checkpoints: solved, P_success = mean of P(π) when solved there (else 0) "
        "[95 % t]\n\n| planner |";
  for (const auto& l : labels) md << " " << l << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < labels.size(); ++k) md << "---:|";
  md << "\n";
  for (const auto& r : c.rows) {
    md << "| " << r.planner << " |";
    for (std::size_t k = 0; k < labels.size(); ++k) {
      if (k >= r.checkpoint_p_success.size() || r.checkpoint_p_success[k].empty()) {
        md << " – |";
        continue;
      }
      const auto& v = r.checkpoint_p_success[k];
      const auto t = stats::meanInterval(v);
      md << " " << r.checkpoint_solved[k] << "/" << v.size() << ", " << fixed(t.mean, 3) << " ["
         << fixed(std::max(0.0, t.low), 3) << ", " << fixed(std::min(1.0, t.high), 3) << "] |";
    }
    md << "\n";
  }
}

}  // namespace

std::vector<ReportCell> reportCells(const MergedResults& m) {
  std::vector<ReportCell> cells;
  std::map<std::string, std::size_t> at;  // problem + label → cell
  for (const auto& l : m.lines) {
    const std::string problem = l.value("problem", "?");
    const Json over = l.value("overrides", Json::object());
    const std::string label = cellLabel(over);
    auto [it, fresh] = at.emplace(problem + "\n" + label, cells.size());
    if (fresh) {
      ReportCell c{problem, label, over, {}};
      for (const auto& p : m.spec.planners) {
        c.rows.emplace_back();
        c.rows.back().planner = p;
      }
      cells.push_back(std::move(c));
    }
    ReportCell& c = cells[it->second];
    const std::string planner = l.value("planner", "");
    auto row = std::find_if(c.rows.begin(), c.rows.end(),
                            [&](const CellRow& r) { return r.planner == planner; });
    if (row == c.rows.end()) continue;
    ++row->runs;
    row->lines.push_back(&l);
    if (l.value("status", "") == "ERROR") {
      ++row->errors;
      continue;
    }
    row->times.push_back(l.value("time", 0.0));
    row->p_pi.push_back(l.value("p_pi", 0.0));
    row->p_success.push_back(solvedLine(l) ? l.value("p_pi", 0.0) : 0.0);
    if (solvedLine(l)) ++row->solved;
    if (l.contains("execution")) {
      row->executions += l["execution"].value("trials", 0);
      row->successes += l["execution"].value("successes", 0);
    }
    addCheckpoints(m.spec, l, *row);
  }
  return cells;
}

std::vector<std::string> checkpointLabels(const CampaignSpec& spec) {
  std::vector<std::string> out;
  char buf[64];
  for (double t : spec.checkpoints) {
    std::snprintf(buf, sizeof buf, "%g s", t);
    out.push_back(buf);
  }
  for (std::int64_t n : spec.checkpoint_iterations) out.push_back(std::to_string(n) + " it.");
  return out;
}

std::string summaryMarkdown(const MergedResults& m, const std::vector<ReportCell>& cells) {
  std::ostringstream md;
  md << "# Campaign " << m.spec.name << "\n\n"
     << m.lines.size() << " of " << m.expected << " runs recorded; spec fingerprint "
     << m.spec.fingerprint << "; seed " << m.spec.seed << "; budget "
     << (m.spec.time_limit ? fixed(*m.spec.time_limit, 1) + " s" : std::string("no time limit"))
     << (m.spec.max_iterations ? ", " + std::to_string(*m.spec.max_iterations) + " iterations"
                               : std::string())
     << "; M = " << m.spec.trials << " executions per solved run.\n\n"
     << "Intervals are 95 %: Student-t for mean times (clipped at 0), Wilson for rates. Executed "
        "success pools "
        "the executions of the solved runs.\n";
  for (const auto& c : cells) {
    md << "\n## " << c.problem << (c.label.empty() ? "" : " — ") << c.label << "\n\n"
       << "| planner | runs | solved [95 %] | planning time s [95 %] | mean P(π) | executed "
          "success "
          "[95 %] | errors |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : c.rows) {
      const int ok = r.runs - r.errors;
      std::string solved = "–", exec = "–", time = "–", ppi = "–";
      if (ok > 0) {
        const auto w = stats::wilsonInterval(r.solved, ok);
        solved = std::to_string(r.solved) + "/" + std::to_string(ok) + " [" + fixed(w.low, 2) +
                 ", " + fixed(w.high, 2) + "]";
        const auto t = stats::meanInterval(r.times);
        time = fixed(t.mean, 3) + " [" + fixed(std::max(0.0, t.low), 3) + ", " + fixed(t.high, 3) +
               "]";  // a time is positive: the t interval's lower end is clipped at 0
        ppi = fixed(stats::meanInterval(r.p_pi).mean, 3);
      }
      if (r.executions > 0) {
        const auto w = stats::wilsonInterval(r.successes, r.executions);
        exec = fixed(double(r.successes) / r.executions, 3) + " [" + fixed(w.low, 3) + ", " +
               fixed(w.high, 3) + "] of " + std::to_string(r.executions);
      }
      md << "| " << r.planner << " | " << r.runs << " | " << solved << " | " << time << " | " << ppi
         << " | " << exec << " | " << r.errors << " |\n";
    }
    checkpointTable(md, m, c);
  }
  return md.str();
}

}  // namespace ece::app

// OMPL benchmark logs of a campaign's cells, and the report files. The layout is the one
// OMPL 1.5.2's Benchmark::saveResultsToStream writes and ompl_benchmark_statistics reads into
// the SQLite database Planner Arena shows: header, enum, then per planner its common properties,
// the run property names with their SQL types, one "; "-terminated row per run, and ".".
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "ece/app/campaign_report.hpp"
#include "ece/io/atomic_write.hpp"
#include "ece/planning/status.hpp"

namespace ece::app {

namespace {

/// OMPL's PlannerStatus descriptions, in its enum order (ours has the same order).
constexpr const char* kStatusEnum =
    "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
    "Approximate solution|Exact solution|Crash|Abort|Infeasible";

int statusValue(const std::string& name) {
  for (int v = 0; v <= static_cast<int>(planning::PlannerStatus::INFEASIBLE); ++v)
    if (planning::statusName(static_cast<planning::PlannerStatus>(v)) == name) return v;
  return 0;  // ERROR (bad input) and anything unknown: "Unknown status"
}

/// A SQL column name from a JSON pointer: "/planner/particles" → "planner_particles".
std::string columnName(const std::string& pointer) {
  std::string out;
  for (char c : pointer) {
    const bool word = std::isalnum(static_cast<unsigned char>(c)) != 0;
    if (word)
      out += c;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "parameter" : out;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// The anytime checkpoints as OMPL progress data: property names with their SQL types, then per
/// run one line of samples, each value followed by "," and each sample by ";" (Planner Arena
/// plots them against time). Iteration checkpoints have no time in the line: time is nan there.
void progressBlock(std::ostream& log, const CampaignSpec& spec, const CellRow& r) {
  if (spec.checkpoints.empty() && spec.checkpoint_iterations.empty()) return;
  log << "4 progress properties for each run\n"
      << "time REAL\np pi REAL\nsolved BOOLEAN\niterations INTEGER\n"
      << r.lines.size() << " runs\n";
  for (const Json* l : r.lines) {
    for (const auto& c : l->value("checkpoints", Json::array())) {
      const std::string status = c.value("status", "UNKNOWN");
      const double p = c.value("p_pi", 0.0);
      const bool solved = status == "EXACT_SOLUTION" || (status == "APPROXIMATE_SOLUTION" && p > 0);
      const Json& it = c.contains("iterations") ? c["iterations"] : Json(nullptr);
      log << (c.contains("t") ? number(c["t"].get<double>()) : "nan") << "," << number(p) << ","
          << solved << "," << (it.is_number() ? it.dump() : "nan") << ",;";
    }
    log << "\n";
  }
}

}  // namespace

std::string omplLog(const MergedResults& m, const ReportCell& cell) {
  std::ostringstream log;
  std::set<std::string> hosts, commits;
  std::string started;
  double total = 0.0;
  int per_planner = 0;
  for (const auto& r : cell.rows) {
    per_planner = std::max(per_planner, r.runs);
    for (const Json* l : r.lines) {
      hosts.insert(l->value("host", "unknown"));
      commits.insert(l->value("commit", "unknown"));
      total += l->value("wall", 0.0);
      const std::string f = l->value("finished", "");
      if (!f.empty() && (started.empty() || f < started)) started = f;
    }
  }
  auto joined = [](const std::set<std::string>& s) {
    std::string out;
    for (const auto& x : s) {
      if (!out.empty()) out += ',';
      out += x;
    }
    return out;
  };
  log << "ece version 0.1.0\n"
      << "Experiment " << m.spec.name << "/" << cell.problem << (cell.label.empty() ? "" : "/")
      << cell.label << "\n"
      << 3 + cell.overrides.size() << " experiment properties\n"
      << "campaign STRING = " << m.spec.name << "\n"
      << "problem STRING = " << cell.problem << "\n"
      << "build_commit STRING = " << joined(commits) << "\n";
  for (const auto& [ptr, v] : cell.overrides.items())
    log << columnName(ptr) << (v.is_number() ? " REAL = " : " STRING = ") << v.dump() << "\n";
  log << "Running on " << joined(hosts) << "\n"
      << "Starting at " << (started.empty() ? "unknown" : started) << "\n"
      << "<<<|\n"
      << m.spec.source.dump(2) << "\n|>>>\n"
      << "<<<|\n"
      << "hosts: " << joined(hosts) << "\n|>>>\n"
      << m.spec.seed << " is the random seed\n"
      << (m.spec.time_limit ? number(*m.spec.time_limit) : std::string("inf"))
      << " seconds per run\n"
      << "0 MB per run\n"
      << per_planner << " runs per planner\n"
      << number(total) << " seconds spent to collect the data\n"
      << "1 enum type\n"
      << kStatusEnum << "\n"
      << cell.rows.size() << " planners\n";
  for (const auto& r : cell.rows) {
    log << "ece_" << r.planner << "\n"
        << "0 common properties\n"
        << "10 properties for each run\n"
        << "time REAL\nsolved BOOLEAN\nstatus ENUM\niterations INTEGER\ntree size INTEGER\n"
        << "p pi REAL\nexecuted trials INTEGER\nexecuted success rate REAL\nseed INTEGER\n"
        << "run key STRING\n"
        << r.lines.size() << " runs\n";
    for (const Json* l : r.lines) {
      const std::string status = l->value("status", "UNKNOWN");
      const bool solved = status == "EXACT_SOLUTION" ||
                          (status == "APPROXIMATE_SOLUTION" && l->value("p_pi", 0.0) > 0.0);
      const Json exec = l->value("execution", Json::object());
      log << (status == "ERROR" ? "nan" : number(l->value("time", 0.0))) << "; " << solved << "; "
          << statusValue(status) << "; " << l->value("iterations", 0) << "; "
          << l->value("tree_size", 0) << "; " << number(l->value("p_pi", 0.0)) << "; "
          << exec.value("trials", 0) << "; "
          << (exec.contains("success_rate") ? number(exec["success_rate"].get<double>()) : "nan")
          << "; " << l->value("seed", std::uint64_t{0}) << "; " << l->value("key", "") << "; \n";
    }
    progressBlock(log, m.spec, r);
    log << ".\n";
  }
  return log.str();
}

std::vector<std::string> writeReport(const MergedResults& m, const std::string& out) {
  namespace fs = std::filesystem;
  fs::create_directories(out);
  const bool pile = m.spec.kind == "pile";  // no planner, no OMPL log: the study's tables
  const auto cells = pile ? std::vector<ReportCell>{} : reportCells(m);
  std::vector<std::string> files;
  auto put = [&](const std::string& name, const std::string& text) {
    const std::string path = (fs::path(out) / name).string();
    io::writeFileAtomic(path, text);
    files.push_back(path);
  };
  put("summary.md", pile ? pileSummaryMarkdown(m) : summaryMarkdown(m, cells));
  Json report;
  report["campaign"] = m.spec.name;
  report["fingerprint"] = m.spec.fingerprint;
  report["runs_recorded"] = m.lines.size();
  report["runs_expected"] = m.expected;
  report["results"] = m.lines;
  put("report.json", report.dump(1) + "\n");
  std::map<std::string, int> seen;
  for (const auto& c : cells) {
    const int k = seen[c.problem]++;
    std::string name = c.problem;
    if (k > 0 || !c.label.empty()) name.append("-").append(std::to_string(k));
    put(name.append(".log"), omplLog(m, c));
  }
  return files;
}

}  // namespace ece::app

// Campaign runs: one run solved and executed, and a shard of them run in job slots with every
// finished result appended, flushed and synced, so a killed campaign resumes where it stopped.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ece/app/campaign.hpp"
#include "ece/app/execute_problem.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/atomic_write.hpp"
#include "ece/io/json_file.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/planning/contingent_solver.hpp"
#include "ece_build_info.hpp"  // generated: ECE_BUILD_COMMIT

namespace ece::app {

namespace fs = std::filesystem;

std::string buildCommit() {
  return ECE_BUILD_COMMIT;
}

namespace {

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string utcNow() {  // "2026-12-18 03:20:12": OMPL logs' "Starting at" takes this form
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

bool solved(const SolveResult& r) {
  return r.status == planning::PlannerStatus::EXACT_SOLUTION ||
         (r.status == planning::PlannerStatus::APPROXIMATE_SOLUTION && r.p_pi > 0.0);
}

Json executionOf(const scene::Problem& problem, Json plan, const CampaignSpec& spec,
                 const CampaignRun& run, const std::atomic<bool>* interrupt, bool& cut) {
  plan["execution_model"] = executionModelJson(problem);
  ExecuteOptions eo;
  eo.trials = spec.trials;
  eo.seed = run.seed;
  eo.interrupt = interrupt;
  const auto rep = executePlanOrPolicy(problem, plan, eo);
  cut = rep.interrupted;
  Json e;
  e["trials"] = rep.trials;
  e["successes"] = rep.successes;
  e["success_rate"] = rep.rate();
  e["wilson95"] = {rep.interval.low, rep.interval.high};
  return e;
}

void solveRun(const CampaignSpec& spec, const CampaignRun& run, const std::atomic<bool>* interrupt,
              Json& line, bool& cut);

}  // namespace

Json runCampaignRun(const CampaignSpec& spec, const CampaignRun& run,
                    const std::atomic<bool>* interrupt) {
  const auto t0 = std::chrono::steady_clock::now();
  Json line;
  line["key"] = run.key;
  line["index"] = run.index;
  line["problem"] = run.problem_name;
  if (spec.kind == "plan") {
    line["planner"] = run.planner;
    Json over = Json::object();
    for (const auto& [ptr, v] : run.overrides) over[ptr] = v;
    line["overrides"] = std::move(over);
  } else {
    line["condition"] = run.condition_label;
  }
  line["replicate"] = run.replicate;
  line["seed"] = run.seed;
  bool cut = false;
  try {
    if (spec.kind != "plan") {
      Json fields = campaignKind(spec).run(spec, run);  // named: items() does not own it
      for (auto& [k, v] : fields.items()) line[k] = std::move(v);
    } else {
      solveRun(spec, run, interrupt, line, cut);
    }
  } catch (const std::exception& e) {
    line["status"] = "ERROR";
    line["error"] = e.what();
  }
  line["interrupted"] = cut;  // not recorded by runCampaign: it runs again on resume
  line["wall"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  line["finished"] = utcNow();
  line["commit"] = buildCommit();
  line["host"] = hostName();
  return line;
}

namespace {

/// A planning run's fields: solved (recording the changes of P(π) for the checkpoints), then
/// executed when solved.
void solveRun(const CampaignSpec& spec, const CampaignRun& run, const std::atomic<bool>* interrupt,
              Json& line, bool& cut) {
  {
    Json doc = io::readJsonFile(run.problem);
    for (const auto& [ptr, v] : run.overrides) doc[Json::json_pointer(ptr)] = v;
    const auto problem = io::parseProblemText(doc.dump(), run.problem);
    SolveOptions so;
    so.planner = run.planner;
    so.seed = run.seed;
    so.time_limit = spec.time_limit.value_or(std::numeric_limits<double>::infinity());
    so.max_iterations = spec.max_iterations;
    so.interrupt = interrupt;
    std::vector<TracePoint> trace;
    const planning::ProgressObserver record = [&](const planning::ProgressPoint& p) {
      trace.push_back({p.seconds, p.iterations, p.p_pi});
    };
    const bool anytime = !spec.checkpoints.empty() || !spec.checkpoint_iterations.empty();
    if (anytime) so.progress = record;
    const SolveResult r = solveProblem(problem, so);
    cut = r.stop_reason == planning::StopReason::Interrupted;
    line["status"] = std::string(planning::statusName(r.status));
    line["stop_reason"] = std::string(core::stopReasonName(r.stop_reason));
    line["time"] = r.time;
    line["iterations"] = r.iterations;
    line["tree_size"] = r.tree_size;
    line["p_pi"] = r.p_pi;
    if (anytime) line["checkpoints"] = campaignCheckpoints(spec, line, std::move(trace));
    if (spec.trials > 0 && solved(r) && !cut)
      line["execution"] = executionOf(problem, r.plan, spec, run, interrupt, cut);
  }
}

}  // namespace

std::set<std::string> finishedKeys(const std::string& dir) {
  std::set<std::string> keys;
  if (!fs::is_directory(dir)) return keys;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("results", 0) != 0 || entry.path().extension() != ".jsonl") continue;
    std::ifstream in(entry.path());
    std::string text;
    for (int line_no = 1; std::getline(in, text); ++line_no) {
      const bool last = in.peek() == std::char_traits<char>::eof();
      Json j = Json::parse(text, nullptr, false);  // our own lines: flat, depth 3
      if (j.is_discarded() || !j.is_object() || !j.contains("key") || !j["key"].is_string()) {
        if (last) break;  // torn by a kill mid-write: that run runs again
        throw io::LoadError(entry.path().string(), "",
                            "line " + std::to_string(line_no) + " is not a result line");
      }
      keys.insert(j["key"].get<std::string>());
    }
  }
  return keys;
}

namespace {

/// The directory's spec: written on first use; another spec's directory is refused.
void claimDirectory(const CampaignSpec& spec, const std::string& dir) {
  fs::create_directories(dir);
  const std::string path = (fs::path(dir) / "campaign.json").string();
  if (fs::exists(path)) {
    const Json have = io::readJsonFile(path);
    if (have.value("fingerprint", std::string()) != spec.fingerprint)
      throw std::invalid_argument(dir + ": holds results of another campaign spec (fingerprint " +
                                  have.value("fingerprint", std::string("?")) + ", this spec " +
                                  spec.fingerprint + "); use another output directory");
    return;
  }
  Json j;
  j["campaign"] = spec.name;
  j["fingerprint"] = spec.fingerprint;
  j["spec_file"] = spec.file;
  j["spec"] = spec.source;
  io::writeFileAtomic(path, j.dump(2) + "\n");
}

/// Opens a shard's results for appending, first cutting a torn last line (a kill mid-write).
int openResults(const std::string& path) {
  if (fs::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!text.empty() && text.back() != '\n') fs::resize_file(path, text.rfind('\n') + 1);
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot open for appending");
  return fd;
}

void appendLine(int fd, const std::string& path, const std::string& line) {
  std::size_t off = 0;
  while (off < line.size()) {
    const ssize_t n = ::write(fd, line.data() + off, line.size() - off);
    if (n < 0) throw std::runtime_error(path + ": write failed");
    off += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
}

}  // namespace

CampaignSummary runCampaign(const CampaignSpec& spec, const std::string& dir,
                            const CampaignOptions& o) {
  if (o.shard.count < 1 || o.shard.index < 0 || o.shard.index >= o.shard.count)
    throw std::invalid_argument("--shard: expected K/N with 0 <= K < N, got " +
                                std::to_string(o.shard.index) + "/" +
                                std::to_string(o.shard.count));
  if (o.jobs < 1) throw std::invalid_argument("--jobs: expected at least 1");
  claimDirectory(spec, dir);
  const auto done = finishedKeys(dir);
  CampaignSummary s;
  s.results_file = (fs::path(dir) / ("results-" + std::to_string(o.shard.index) + "-of-" +
                                     std::to_string(o.shard.count) + ".jsonl"))
                       .string();
  std::vector<CampaignRun> todo;
  for (auto& run : expandCampaign(spec)) {
    if (run.index % o.shard.count != o.shard.index) continue;
    ++s.total;
    if (done.count(run.key))
      ++s.skipped;
    else
      todo.push_back(std::move(run));
  }
  const int fd = openResults(s.results_file);
  std::mutex m;
  std::size_t next = 0;
  double run_seconds = 0.0;
  auto stop = [&] { return o.interrupt && o.interrupt->load(std::memory_order_relaxed); };
  auto work = [&] {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard lock(m);
        if (next >= todo.size() || stop()) return;
        i = next++;
      }
      const Json line = runCampaignRun(spec, todo[i], o.interrupt);
      std::lock_guard lock(m);
      if (line["interrupted"].get<bool>()) continue;  // partial: it runs again on resume
      appendLine(fd, s.results_file, line.dump() + "\n");
      ++s.ran;
      s.failed += line["status"] == "ERROR";
      run_seconds += line["wall"].get<double>();
      const int left = static_cast<int>(todo.size()) - s.ran;
      if (o.progress)
        o.progress({s.skipped + s.ran, s.total, s.failed, run_seconds / s.ran * left / o.jobs});
    }
  };
  std::exception_ptr error;  // a results file that cannot be written stops every slot
  auto worker = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard lock(m);
      if (!error) error = std::current_exception();
      next = todo.size();
    }
  };
  std::vector<std::thread> slots;
  for (int j = 1; j < o.jobs; ++j) slots.emplace_back(worker);
  worker();
  for (auto& t : slots) t.join();
  ::close(fd);
  if (error) std::rethrow_exception(error);
  s.interrupted = s.skipped + s.ran < s.total && stop();
  return s;
}

}  // namespace ece::app

// Campaign specs: reading, checking and expanding them into the stable run list.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "ece/app/campaign.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/json_file.hpp"
#include "ece/io/load_error.hpp"

namespace ece::app {

namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// Field readers that name the spec file and the JSON pointer of what is wrong.
struct Fields {
  const Json& doc;
  const std::string& file;

  [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
    throw io::LoadError(file, ptr, what);
  }
  const Json* find(const std::string& key) const {
    const auto it = doc.find(key);
    return it == doc.end() ? nullptr : &*it;
  }
  double number(const Json& v, const std::string& ptr, double lo, double hi) const {
    if (!v.is_number()) fail(ptr, "expected a number, got " + v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(ptr, "expected a number in [" + Json(lo).dump() + ", " + Json(hi).dump() + "], got " +
                    v.dump());
    return x;
  }
  std::int64_t integer(const Json& v, const std::string& ptr, std::int64_t lo,
                       std::int64_t hi) const {
    if (!v.is_number_integer()) fail(ptr, "expected an integer, got " + v.dump());
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      fail(ptr, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                    "], got " + v.dump());
    const auto x = v.get<std::int64_t>();
    if (x < lo || x > hi)
      fail(ptr, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                    "], got " + v.dump());
    return x;
  }
  std::vector<std::string> strings(const std::string& key) const {
    const Json* v = find(key);
    if (!v) fail("/" + key, "missing (a non-empty array of strings)");
    if (!v->is_array() || v->empty()) fail("/" + key, "expected a non-empty array of strings");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_string())
        fail("/" + key + "/" + std::to_string(i), "expected a string, got " + (*v)[i].dump());
      out.push_back((*v)[i].get<std::string>());
    }
    return out;
  }
};

constexpr std::int64_t kMaxRuns = 1'000'000;  // a spec that expands further is a typo

std::vector<CampaignAxis> gridFrom(const Fields& f) {
  std::vector<CampaignAxis> grid;
  const Json* g = f.find("grid");
  if (!g) return grid;
  if (!g->is_array()) f.fail("/grid", "expected an array of {\"pointer\", \"values\"}");
  for (std::size_t i = 0; i < g->size(); ++i) {
    const std::string at = "/grid/" + std::to_string(i);
    const Json& a = (*g)[i];
    if (!a.is_object() || !a.contains("pointer") || !a.contains("values"))
      f.fail(at, "expected {\"pointer\": \"/field\", \"values\": [...]}");
    if (!a["pointer"].is_string() || a["pointer"].get<std::string>().rfind('/', 0) != 0)
      f.fail(at + "/pointer", "expected a JSON pointer into the problem, like \"/sigma_motion\"");
    if (!a["values"].is_array() || a["values"].empty())
      f.fail(at + "/values", "expected a non-empty array");
    CampaignAxis axis{a["pointer"].get<std::string>(), {}};
    try {
      (void)Json::json_pointer(axis.pointer);
    } catch (const Json::exception& e) {
      f.fail(at + "/pointer", "not a JSON pointer: " + axis.pointer);
    }
    for (const auto& v : a["values"]) axis.values.push_back(v);
    grid.push_back(std::move(axis));
  }
  return grid;
}

void budgetFrom(const Fields& f, CampaignSpec& s) {
  const Json* b = f.find("budget");
  if (!b || !b->is_object())
    f.fail("/budget", "missing: {\"time_limit\": seconds} and/or {\"max_iterations\": n}");
  if (b->contains("time_limit"))
    s.time_limit = f.number((*b)["time_limit"], "/budget/time_limit", 1e-3, 1e7);
  if (b->contains("max_iterations"))
    s.max_iterations =
        f.integer((*b)["max_iterations"], "/budget/max_iterations", 1, std::int64_t{1} << 40);
  if (!s.time_limit && !s.max_iterations)
    f.fail("/budget", "needs time_limit, max_iterations or both");
}

/// "checkpoints" (seconds) or "checkpoint_iterations": strictly increasing, each below the
/// budget it would be reached within (a checkpoint at or past it is the line itself).
void checkpointsFrom(const Fields& f, CampaignSpec& s) {
  const Json* t = f.find("checkpoints");
  const Json* n = f.find("checkpoint_iterations");
  if (t && n)
    f.fail("/checkpoint_iterations",
           "give checkpoints (seconds) or checkpoint_iterations, not both");
  const Json* v = t ? t : n;
  if (!v) return;
  const std::string at = t ? "/checkpoints" : "/checkpoint_iterations";
  if (!v->is_array() || v->empty() || v->size() > 100)
    f.fail(at, "expected 1 to 100 increasing " + std::string(t ? "times in seconds" : "counts") +
                   ", got " + v->dump());
  // Without that budget any checkpoint the reader takes is reachable.
  const bool bounded = t ? s.time_limit.has_value() : s.max_iterations.has_value();
  const double limit = !bounded ? 0.0 : t ? *s.time_limit : static_cast<double>(*s.max_iterations);
  const std::string budget =
      t ? "/budget/time_limit (" + Json(limit).dump() + ")"
        : "/budget/max_iterations (" + std::to_string(s.max_iterations.value_or(0)) + ")";
  for (std::size_t i = 0; i < v->size(); ++i) {
    const std::string ptr = at + "/" + std::to_string(i);
    const double x = t ? f.number((*v)[i], ptr, 1e-3, 1e7)
                       : static_cast<double>(f.integer((*v)[i], ptr, 1, std::int64_t{1} << 40));
    const double prev = t ? (i ? s.checkpoints.back() : 0.0)
                          : (i ? static_cast<double>(s.checkpoint_iterations.back()) : 0.0);
    if (i > 0 && x <= prev)
      f.fail(ptr, "expected more than the checkpoint before it (" + (*v)[i - 1].dump() + "), got " +
                      (*v)[i].dump());
    if (bounded && x >= limit)
      f.fail(ptr, "expected less than " + budget + ", got " + (*v)[i].dump());
    if (t)
      s.checkpoints.push_back(x);
    else
      s.checkpoint_iterations.push_back(static_cast<std::int64_t>(x));
  }
}

std::vector<std::string> files(const Fields& f, const std::string& key, bool required) {
  std::vector<std::string> out;
  if (!required && !f.find(key)) return out;
  const auto dir = std::filesystem::path(f.file).parent_path();
  for (const auto& p : f.strings(key)) out.push_back((dir / p).lexically_normal().string());
  return out;
}

/// Kind "pile": pile files (their studies' conditions) and order files, R runs each.
void pileFrom(const Fields& f, CampaignSpec& s) {
  for (const char* k :
       {"problems", "planners", "budget", "grid", "trials", "checkpoints", "checkpoint_iterations"})
    if (f.find(k))
      f.fail(std::string("/") + k,
             "not a field of a pile campaign (fields: campaign, kind, seed, piles, orders, "
             "replicates)");
  s.piles = files(f, "piles", false);
  s.orders = files(f, "orders", false);
  if (s.piles.empty() && s.orders.empty())
    f.fail("/piles", "a pile campaign needs piles (data/piles/*.json), orders or both");
  if (const Json* v = f.find("replicates"))
    s.replicates = static_cast<int>(f.integer(*v, "/replicates", 1, 100000));
}

}  // namespace

CampaignSpec parseCampaign(const Json& doc, const std::string& file) {
  const Fields f{doc, file};
  if (!doc.is_object()) f.fail("", "expected a campaign object");
  CampaignSpec s;
  s.file = file;
  s.source = doc;
  s.fingerprint = hex(fnv1a(doc.dump()));
  const Json* name = f.find("campaign");
  if (!name || !name->is_string() || name->get<std::string>().empty())
    f.fail("/campaign", "missing: the campaign's name (a non-empty string)");
  s.name = name->get<std::string>();
  if (const Json* v = f.find("seed"))
    s.seed = static_cast<std::uint64_t>(f.integer(*v, "/seed", 0, INT64_MAX));
  if (const Json* v = f.find("kind")) {
    if (!v->is_string() || (*v != "plan" && *v != "pile"))
      f.fail("/kind", "expected \"plan\" or \"pile\", got " + v->dump());
    s.kind = v->get<std::string>();
  }
  if (s.kind == "pile") {
    pileFrom(f, s);
    return s;
  }
  s.problems = files(f, "problems", true);
  s.planners = f.strings("planners");
  for (std::size_t i = 0; i < s.planners.size(); ++i)
    if (!isKnownPlanner(s.planners[i]))
      f.fail("/planners/" + std::to_string(i), "unknown planner \"" + s.planners[i] + "\"");
  if (const Json* v = f.find("replicates"))
    s.replicates = static_cast<int>(f.integer(*v, "/replicates", 1, 100000));
  if (const Json* v = f.find("trials"))
    s.trials = static_cast<int>(f.integer(*v, "/trials", 0, 10'000'000));
  budgetFrom(f, s);
  checkpointsFrom(f, s);
  s.grid = gridFrom(f);
  std::int64_t runs =
      static_cast<std::int64_t>(s.problems.size() * s.planners.size()) * s.replicates;
  for (const auto& a : s.grid) {
    runs *= static_cast<std::int64_t>(a.values.size());
    if (runs > kMaxRuns)
      f.fail("/grid", "expands to more than " + std::to_string(kMaxRuns) + " runs");
  }
  if (runs > kMaxRuns) f.fail("/replicates", "expands to more than 10^6 runs");
  return s;
}

CampaignSpec loadCampaign(const std::string& path, const io::ReadLimits& limits) {
  return parseCampaign(io::readJsonFile(path, limits), path);
}

std::uint64_t runSeed(std::uint64_t campaign_seed, const std::string& key) {
  std::uint64_t z = campaign_seed ^ fnv1a(key);  // SplitMix64's finaliser
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return (z ^ (z >> 31)) & 0x7fffffffffffffffull;  // fits the problem files' signed seeds
}

namespace {

std::map<std::string, CampaignKind>& kinds() {
  static std::map<std::string, CampaignKind> k;  // filled before main: no lock needed
  return k;
}

void addRun(std::vector<CampaignRun>& runs, std::map<std::string, int>& seen, CampaignRun run,
            const CampaignSpec& spec) {
  run.seed = runSeed(spec.seed, run.key);
  run.index = static_cast<int>(runs.size());
  if (!seen.emplace(run.key, run.index).second)
    throw std::invalid_argument(spec.file + ": two runs share the key \"" + run.key +
                                "\" (a file listed twice?)");
  runs.push_back(std::move(run));
}

/// Kind "pile": every pile file's conditions × replicates, then every order file × replicates.
std::vector<CampaignRun> expandPile(const CampaignSpec& spec) {
  const CampaignKind& kind = campaignKind(spec);
  std::vector<CampaignRun> runs;
  std::map<std::string, int> seen;
  for (const auto& file : spec.piles) {
    const auto labels = kind.conditions(file);
    for (std::size_t k = 0; k < labels.size(); ++k)
      for (int r = 1; r <= spec.replicates; ++r) {
        CampaignRun run;
        run.problem = file;
        run.problem_name = std::filesystem::path(file).stem().string();
        run.condition = static_cast<int>(k);
        run.condition_label = labels[k];
        run.replicate = r;
        run.key = run.problem_name + "/" + labels[k] + "/r" + std::to_string(r);
        addRun(runs, seen, std::move(run), spec);
      }
  }
  for (const auto& file : spec.orders)
    for (int r = 1; r <= spec.replicates; ++r) {
      CampaignRun run;
      run.problem = file;
      run.problem_name = std::filesystem::path(file).stem().string();
      run.condition_label = "order";
      run.replicate = r;
      run.key = run.problem_name + "/order/r" + std::to_string(r);
      addRun(runs, seen, std::move(run), spec);
    }
  return runs;
}

}  // namespace

void registerCampaignKind(const std::string& name, CampaignKind kind) {
  kinds()[name] = std::move(kind);
}

const CampaignKind& campaignKind(const CampaignSpec& spec) {
  const auto it = kinds().find(spec.kind);
  if (it == kinds().end())
    throw std::invalid_argument(spec.file + ": /kind: campaigns of kind \"" + spec.kind +
                                "\" are not built into this program (the ece tool runs them)");
  return it->second;
}

std::vector<CampaignRun> expandCampaign(const CampaignSpec& spec) {
  if (spec.kind == "pile") return expandPile(spec);
  std::vector<CampaignRun> runs;
  std::map<std::string, int> seen;
  std::vector<std::size_t> at(spec.grid.size(), 0);  // odometer over the grid
  for (const auto& problem : spec.problems) {
    const std::string pname = std::filesystem::path(problem).stem().string();
    for (const auto& planner : spec.planners) {
      std::fill(at.begin(), at.end(), 0);
      for (bool more = true; more;) {
        CampaignRun base;
        base.problem = problem;
        base.problem_name = pname;
        base.planner = planner;
        std::string cell = pname + "/" + planner;
        for (std::size_t a = 0; a < spec.grid.size(); ++a) {
          const Json& v = spec.grid[a].values[at[a]];
          base.overrides.emplace_back(spec.grid[a].pointer, v);
          cell += spec.grid[a].pointer + "=" + v.dump();
        }
        for (int r = 1; r <= spec.replicates; ++r) {
          CampaignRun run = base;
          run.replicate = r;
          run.key = cell + "/r" + std::to_string(r);
          run.seed = runSeed(spec.seed, run.key);
          run.index = static_cast<int>(runs.size());
          if (!seen.emplace(run.key, run.index).second)
            throw std::invalid_argument(spec.file + ": two runs share the key \"" + run.key +
                                        "\" (a problem or planner listed twice?)");
          runs.push_back(std::move(run));
        }
        more = false;  // advance the odometer, last axis fastest
        for (std::size_t a = spec.grid.size(); a-- > 0;) {
          if (++at[a] < spec.grid[a].values.size()) {
            more = true;
            break;
          }
          at[a] = 0;
        }
      }
    }
  }
  return runs;
}

}  // namespace ece::app

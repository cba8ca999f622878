// ece/app/campaign.hpp — benchmark campaigns: a spec expanded to a stable list of independent,
// deterministic runs, run in shards and job slots, each result one JSON line.
//
// Usage (link ece::app):
//   auto spec = ece::app::loadCampaign("data/campaigns/fig5_smoke.json");
//   auto runs = ece::app::expandCampaign(spec);    // problems × planners × grid × replicates
//   ece::app::CampaignOptions o;  o.shard = {0, 4};  o.jobs = 2;
//   auto s = ece::app::runCampaign(spec, "results/", o);   // appends results/results-0-of-4.jsonl
//
// A run's seed comes from the campaign seed and the run's key (runSeed), never from its position,
// shard or slot, so a run gives the same result wherever it runs. A run that finished is never run
// again (its key is in a results file of the directory); a killed campaign loses only the runs in
// flight. Anytime checkpoints ("checkpoints", "checkpoint_iterations") add a run's status and
// P(π) at given times or iterations to its line (campaignCheckpoints). Kind "pile" runs the §7
// granular study through the same machinery; its runner is registered by the program that has
// it (registerCampaignKind; the ece tool). The format is documented in docs/campaigns.md.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ece/io/bounded_read.hpp"

namespace ece::app {

using Json = nlohmann::ordered_json;

/// One grid dimension: a JSON pointer into the problem document and the values it takes.
struct CampaignAxis {
  std::string pointer;  ///< e.g. "/sigma_motion" or "/planner/particles"
  std::vector<Json> values;
};

struct CampaignSpec {
  std::string file;  ///< where it was read (messages)
  std::string name;
  std::string kind = "plan";  ///< "plan" (problems × planners) or "pile" (the §7 study)
  std::uint64_t seed = 1;
  std::vector<std::string> problems;  ///< problem files, resolved against the spec's folder
  std::vector<std::string> planners;
  std::vector<CampaignAxis> grid;  ///< in the spec's order; the last varies fastest
  int replicates = 1;              ///< seeds per cell
  std::optional<double> time_limit;
  std::optional<std::int64_t> max_iterations;
  int trials = 0;  ///< executions M of every solved run (0: none)
  /// Anytime checkpoints: seconds, or iterations (deterministic), strictly increasing, each
  /// below the budget; at most one of the two is non-empty.
  std::vector<double> checkpoints;
  std::vector<std::int64_t> checkpoint_iterations;
  std::vector<std::string> piles, orders;  ///< kind "pile": pile and order files, resolved
  std::string fingerprint;  ///< hash of the spec's canonical text: shards of one spec share it
  Json source;              ///< the spec as read
};

struct CampaignRun {
  int index = 0;        ///< position in the expanded list
  std::string key;      ///< "problem/planner/pointer=value/.../r<replicate>", unique in a campaign
  std::string problem;  ///< file (kind "pile": the pile or order file)
  std::string problem_name;
  std::string planner;
  int condition = -1;           ///< kind "pile": the condition's index in its study (-1: an order)
  std::string condition_label;  ///< kind "pile": "N=5", "wall", ...
  std::vector<std::pair<std::string, Json>> overrides;  ///< (pointer, value)
  int replicate = 1;
  std::uint64_t seed = 0;
};

/// Shard K of N takes the runs whose index ≡ K (mod N); 0 ≤ K < N (Slurm's array task id).
struct Shard {
  int index = 0;
  int count = 1;
};

struct CampaignProgress {
  int done = 0;      ///< runs of this shard finished, including those found finished
  int total = 0;     ///< runs of this shard
  int failed = 0;    ///< runs that threw (their line records the error)
  double eta = 0.0;  ///< seconds, from the mean time of the runs this process ran
};

struct CampaignOptions {
  Shard shard;
  int jobs = 1;  ///< runs at once in this process
  /// When set and true, no further run starts; the runs in flight finish and are written.
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const CampaignProgress&)> progress;
};

struct CampaignSummary {
  int total = 0;    ///< runs in this shard
  int skipped = 0;  ///< found finished in the directory
  int ran = 0;
  int failed = 0;
  bool interrupted = false;
  std::string results_file;
};

/// A campaign kind whose runs need code above ece::app (the pile study: granular and the pile
/// files' reader, examples/cli/campaign_pile.hpp): the program that has it registers it.
struct CampaignKind {
  /// The condition labels of one pile file, in its study's order (throws on a bad file).
  std::function<std::vector<std::string>(const std::string& file)> conditions;
  /// One run's result fields ("status" among them), merged into its line.
  std::function<Json(const CampaignSpec&, const CampaignRun&)> run;
};
void registerCampaignKind(const std::string& name, CampaignKind kind);
/// The registered kind, or std::invalid_argument naming the spec file.
const CampaignKind& campaignKind(const CampaignSpec& spec);

/// One recorded change of P(π) (planning/contingent_solver.hpp's ProgressPoint, as JSON-free
/// numbers): the trace runCampaignRun keeps while a run solves.
struct TracePoint {
  double seconds = 0.0;
  std::int64_t iterations = 0;
  double p_pi = 0.0;
};

/// The line's "checkpoints" from its final fields (status, time, iterations, p_pi) and the
/// trace: at each checkpoint the last trace point at or before it, or the final state once the
/// run has ended. The trace is first made non-decreasing from the end (each value the minimum
/// of it and every later one): π only grows, so a later estimate bounds an earlier policy's
/// P(π) from above and a larger earlier estimate is sampling error; it then ends at the line's
/// P(π). Iteration checkpoints carry no time, so a deterministic run's line stays the same bytes.
Json campaignCheckpoints(const CampaignSpec& spec, const Json& line, std::vector<TracePoint> trace);

/// Reads and checks a spec through the bounded reader; errors name the file and the field.
CampaignSpec loadCampaign(const std::string& path, const io::ReadLimits& limits = {});
CampaignSpec parseCampaign(const Json& doc, const std::string& file);

/// The stable run list: problems, then planners, then the grid (last axis fastest), then
/// replicates 1..R. Throws std::invalid_argument when two runs would share a key.
std::vector<CampaignRun> expandCampaign(const CampaignSpec& spec);

/// SplitMix64 of the campaign seed and FNV-1a of the key: independent of order and sharding.
std::uint64_t runSeed(std::uint64_t campaign_seed, const std::string& key);

/// Runs one: the problem with its overrides, solved, then executed `spec.trials` times when
/// solved. The result line; an input error becomes {"error": ...} with status "ERROR".
Json runCampaignRun(const CampaignSpec& spec, const CampaignRun& run,
                    const std::atomic<bool>* interrupt = nullptr);

/// Keys of the runs recorded in every results*.jsonl of `dir` (a torn last line is ignored).
std::set<std::string> finishedKeys(const std::string& dir);

/// Runs this shard's unfinished runs with `jobs` at once, appending each result line (flushed
/// and synced) to dir/results-K-of-N.jsonl; writes dir/campaign.json on first use and refuses a
/// directory holding another spec (a different fingerprint).
CampaignSummary runCampaign(const CampaignSpec& spec, const std::string& dir,
                            const CampaignOptions& o);

/// The build this binary came from ("<commit>[-dirty]" at configure time, or "unknown").
std::string buildCommit();

}  // namespace ece::app

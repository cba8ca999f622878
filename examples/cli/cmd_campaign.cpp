// `ece campaign`: benchmark campaigns from a spec (docs/campaigns.md).
//
//   ece campaign list SPEC                       # the expanded runs: index, key, seed
//   ece campaign run SPEC -o DIR [--shard K/N] [--jobs J]
//   ece campaign report DIR... -o OUT            # summary.md, report.json, OMPL logs, SVG plots
//
// `run` appends one JSON line per finished run to DIR/results-K-of-N.jsonl and skips runs any
// results file of DIR already holds, so re-running resumes. Progress (runs done, failures, ETA)
// goes to stderr. Ctrl-C (SIGINT/SIGTERM): no new run starts; the runs in flight stop at their
// next check and are not recorded (they run again on resume); exit code 130.
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "campaign_pile.hpp"
#include "command.hpp"
#include "ece/app/campaign.hpp"
#include "ece/app/campaign_report.hpp"
#include "ece/viz/campaign_plots.hpp"

namespace {

struct CampaignArgs {
  std::string spec, out, shard = "0/1";
  int jobs = 1;
  std::vector<std::string> dirs;
};

ece::app::Shard parseShard(const std::string& text) {
  ece::app::Shard s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.index, &s.count, &tail) != 2 || s.count < 1 ||
      s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard: expected K/N with 0 <= K < N (e.g. 0/4), got \"" + text +
                                "\"");
  return s;
}

void list(const CampaignArgs& a) {
  const auto spec = ece::app::loadCampaign(a.spec, ece::cli::readLimits());
  const auto runs = ece::app::expandCampaign(spec);
  std::cout << "campaign " << spec.name << ": " << runs.size() << " runs, seed " << spec.seed
            << ", fingerprint " << spec.fingerprint << "\n";
  for (const auto& r : runs) std::cout << r.index << "  " << r.key << "  seed " << r.seed << "\n";
}

void run(const CampaignArgs& a) {
  ece::app::CampaignOptions o;
  o.shard = parseShard(a.shard);  // before the spec: a typo in the command costs no loading
  const auto spec = ece::app::loadCampaign(a.spec, ece::cli::readLimits());
  o.jobs = a.jobs;
  o.interrupt = ece::cli::watchInterrupts();
  o.progress = [&](const ece::app::CampaignProgress& p) {
    std::fprintf(stderr, "\rece campaign %s [%s]: %d/%d runs, %d failed, ETA %.0f s   ",
                 spec.name.c_str(), a.shard.c_str(), p.done, p.total, p.failed, p.eta);
  };
  std::fprintf(stderr, "ece campaign %s: seed %llu, shard %s, %d job(s)\n", spec.name.c_str(),
               static_cast<unsigned long long>(spec.seed), a.shard.c_str(), a.jobs);
  const auto s = ece::app::runCampaign(spec, a.out, o);
  std::fprintf(stderr, "\n");
  std::cout << "campaign   " << spec.name << "\nshard      " << a.shard << "\nruns       "
            << s.total << "\nskipped    " << s.skipped << " (finished before)\nran        " << s.ran
            << "\nfailed     " << s.failed << "\nresults    " << s.results_file << "\n";
  if (s.interrupted) ece::cli::exitIfInterrupted("ece campaign run " + a.spec);
}

void report(const CampaignArgs& a) {
  const auto merged = ece::app::mergeResults(a.dirs);
  auto files = ece::app::writeReport(merged, a.out);
  for (auto& f : ece::viz::writeCampaignPlots(merged, ece::app::reportCells(merged), a.out))
    files.push_back(std::move(f));
  std::cout << "campaign   " << merged.spec.name << "\nruns       " << merged.lines.size() << " of "
            << merged.expected << " recorded\n";
  for (const auto& f : files) std::cout << "wrote      " << f << "\n";
}

template <class F>
void guarded(F&& f, const CampaignArgs& a) {
  try {
    f(a);
  } catch (const CLI::Error&) {
    throw;
  } catch (const std::exception& e) {
    throw CLI::RuntimeError(std::string("campaign: ") + e.what(), 2);
  }
}

const ece::cli::RegisterPileCampaigns pile_kind;

const ece::cli::Register reg{
    "campaign", [](CLI::App& app) {
      auto a = std::make_shared<CampaignArgs>();
      auto* sub = app.add_subcommand("campaign", "Benchmark campaigns: expand, run, resume");
      sub->require_subcommand(1);
      auto* ls = sub->add_subcommand("list", "Print the runs a spec expands to");
      ls->add_option("spec", a->spec, "campaign spec (JSON)")->required();
      ls->callback([a] { guarded(list, *a); });
      auto* rn = sub->add_subcommand("run", "Run a shard of a campaign; re-running resumes");
      rn->add_option("spec", a->spec, "campaign spec (JSON)")->required();
      rn->add_option("-o,--out", a->out, "results directory")->required();
      rn->add_option("--shard", a->shard, "K/N: every N-th run from run K (0 <= K < N)");
      rn->add_option("--jobs", a->jobs, "runs at once")->check(CLI::Range(1, 256));
      rn->callback([a] { guarded(run, *a); });
      auto* rp =
          sub->add_subcommand("report", "Merge shards: tables, report.json, OMPL logs, SVG plots");
      rp->add_option("dirs", a->dirs, "results directories (shards of one spec)")->required();
      rp->add_option("-o,--out", a->out, "report directory")->required();
      rp->callback([a] { guarded(report, *a); });
    }};

}  // namespace

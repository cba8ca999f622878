// ece/granular/detail/study_impl.hpp — runStudy: the (condition, trial) jobs on worker threads.
// Included by study.hpp when header-only; compiled once in ece::core otherwise.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/granular/detail/job_pool.hpp"
#include "ece/granular/study.hpp"

namespace ece::granular {

ECE_INLINE StudyOutput runStudy(const Study& s, int trials, std::uint64_t seed, int threads,
                                const std::function<void(int, int)>& progress,
                                const std::atomic<bool>* interrupt) {
  if (trials < 1) throw std::invalid_argument("runStudy: trials = " + std::to_string(trials));
  if (threads < 1) throw std::invalid_argument("runStudy: threads = " + std::to_string(threads));
  const auto t0 = std::chrono::steady_clock::now();
  StudyOutput out;
  out.seed = seed;
  out.trials = trials;
  out.threads = threads;
  const int nc = static_cast<int>(s.conditions.size());
  out.results.assign(static_cast<std::size_t>(nc),
                     std::vector<TrialResult>(static_cast<std::size_t>(trials)));
  const int total = nc * trials;
  int done = 0;
  std::mutex mu;
  const int started = detail::runJobsInOrder(total, threads, interrupt, [&](int job) {
    const int c = job / trials, t = job % trials;
    TrialConfig cfg = s.conditions[static_cast<std::size_t>(c)].config;
    cfg.keep_positions = (t == 0);
    const int si = s.conditions[static_cast<std::size_t>(c)].seed_index;
    auto r = runTrial(cfg, mixSeed(seed, static_cast<std::uint64_t>(si >= 0 ? si : c),
                                   static_cast<std::uint64_t>(t)));
    std::lock_guard<std::mutex> lock(mu);
    out.results[static_cast<std::size_t>(c)][static_cast<std::size_t>(t)] = std::move(r);
    ++done;
    if (progress) progress(done, total);
  });
  if (started < total) {
    // Jobs start in order and every started one finished: keep that prefix.
    out.interrupted = true;
    out.results.resize(static_cast<std::size_t>((started + trials - 1) / trials));
    const int last = static_cast<int>(out.results.size()) - 1;  // the condition cut short
    if (last >= 0) out.results.back().resize(static_cast<std::size_t>(started - last * trials));
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ece::granular

// ece/granular/detail/job_pool.hpp — the worker pool of the granular studies: jobs 0..total-1
// on a few std::threads, started in index order, so that an interrupted run keeps a prefix.
//
// Usage:
//   std::mutex mu;
//   const int started = detail::runJobsInOrder(total, threads, interrupt, [&](int job) {
//     auto r = simulate(job);             // in parallel
//     std::lock_guard<std::mutex> lock(mu);
//     store(job, std::move(r));           // the job's own locking
//   });
//   // started < total: interrupted; jobs [0, started) all finished
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ece::granular::detail {

/// Runs `job(k)` for k = 0, 1, ..., total - 1 on min(threads, total) threads. Once `*interrupt`
/// is true no job starts. The first exception a job throws stops new jobs and is rethrown after
/// every thread has joined. Returns how many jobs started; each started job finished.
inline int runJobsInOrder(int total, int threads, const std::atomic<bool>* interrupt,
                          const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  std::mutex error_mu;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      if (interrupt && interrupt->load(std::memory_order_relaxed)) return;
      const int k = next++;
      if (k >= total) return;
      try {
        job(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mu);
        if (!error) error = std::current_exception();
        next = total;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::min(threads, total); ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return std::min(next.load(), total);
}

}  // namespace ece::granular::detail

// examples/cli/pile_orders.hpp — `ece pile --order FILE --orders K`: K bin-picking orders
// (granular/order.hpp) on worker threads, R = attempts per order with a 95 % interval.
//
// Usage (from cmd_pile.cpp):
//   ece::cli::runOrders("data/orders/lime.json", 50, seed, threads, json, std::cout);
//
// Order k has seed mixSeed(seed, 1000, k) whatever the thread count. The interval is the
// normal approximation mean +- 1.96 s / sqrt(K) (K >= 2). An order that is not complete after
// max_attempts counts with R = max_attempts and is reported as incomplete. The paper's R
// (§7 table, real robot) is printed beside ours. With `svg_dir`, order 1 also keeps its attempts
// (the same result) and each is drawn to svg_dir/order1_attempt<i>.svg, before | after. A
// `strategy` file (strategy_file.hpp) replaces the order file's strategy.
#pragma once

#include <atomic>
#include <cmath>
#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "command.hpp"
#include "ece/granular/order.hpp"
#include "ece/viz/draw_order.hpp"
#include "order_file.hpp"

namespace ece::cli {

inline void runOrders(const std::string& file, int orders, std::uint64_t seed, int threads,
                      bool json, std::ostream& os, const std::string& svg_dir = "",
                      const std::string& strategy = "") {
  granular::OrderConfig c = loadOrderFile(file);
  if (!strategy.empty()) c.strategy.sequence = loadStrategyFile(strategy);
  if (!svg_dir.empty() && !std::filesystem::is_directory(svg_dir))
    throw std::invalid_argument("--svg-dir " + svg_dir + ": not a directory");
  std::vector<granular::OrderResult> res(static_cast<std::size_t>(orders));
  std::vector<char> done(res.size(), 0);
  std::atomic<int> next{0}, finished{0};
  std::mutex io;
  const std::atomic<bool>* stop = watchInterrupts();
  auto work = [&] {
    for (int k; (k = next++) < orders && !stop->load();) {
      res[static_cast<std::size_t>(k)] =
          granular::runOrder(c, granular::mixSeed(seed, 1000, static_cast<std::uint64_t>(k)),
                             k == 0 && !svg_dir.empty());
      done[static_cast<std::size_t>(k)] = 1;
      const std::lock_guard<std::mutex> lock(io);
      std::cerr << "\rece pile --order " << c.object.name << ": " << ++finished << "/" << orders
                << " orders" << std::flush;
    }
  };
  std::exception_ptr failure;  // a worker's exception, rethrown once every worker has joined
  auto worker = [&] {
    try {
      work();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(io);
      if (!failure) failure = std::current_exception();
      next = orders;  // the other workers stop before their next order
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, std::min(threads, orders)); ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const std::exception& e) {
      throw std::invalid_argument(file + ": " + e.what());
    }
  }
  std::cerr << "\n";
  if (!svg_dir.empty() && done[0])
    for (std::size_t i = 0; i < res[0].pictures.size(); ++i)
      writeOutput(
          (std::filesystem::path(svg_dir) / ("order1_attempt" + std::to_string(i + 1) + ".svg"))
              .string(),
          viz::orderAttemptView(c, res[0], i));
  double sum = 0, sum2 = 0, wall = 0;
  int n = 0, incomplete = 0;
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < res.size(); ++k) {
    if (!done[k]) continue;
    const granular::OrderResult& r = res[k];
    ++n;
    sum += r.attempts;
    sum2 += static_cast<double>(r.attempts) * r.attempts;
    wall += r.wall_seconds;
    incomplete += r.complete ? 0 : 1;
    nlohmann::ordered_json held = nlohmann::ordered_json::array();
    for (const auto& a : r.log) held.push_back(a.held);
    per.push_back({{"seed", r.seed},
                   {"attempts", r.attempts},
                   {"placed", r.placed},
                   {"complete", r.complete},
                   {"held_per_attempt", held},
                   {"sim_s", r.sim_time},
                   {"sphere_steps", r.sphere_steps},
                   {"wall_seconds", r.wall_seconds}});
  }
  const std::map<std::string, double> paper{
      {"tennis_ball", 4.65}, {"cylinder", 9.0}, {"apple", 5.6}, {"lime", 7.6}};
  const double mean = n ? sum / n : 0.0;
  const double sd = n > 1 ? std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1))) : 0.0;
  const double half = n > 1 ? 1.96 * sd / std::sqrt(static_cast<double>(n)) : 0.0;
  if (json) {
    nlohmann::ordered_json doc{{"object", c.object.name},
                               {"items", c.items},
                               {"order", c.order},
                               {"tilt_deg", c.tilt_deg},
                               {"orders", n},
                               {"R_mean", mean},
                               {"R_sd", sd},
                               {"R_ci95", {mean - half, mean + half}},
                               {"incomplete", incomplete},
                               {"paper_R", paper.at(c.object.name)},
                               {"dt_s", n ? res[0].dt : 0.0},
                               {"per_order", per}};
    os << doc.dump(2) << "\n";
  } else {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s: R = %.2f [%.2f, %.2f] (95 %%, %d orders, sd %.2f, %d incomplete), paper "
                  "%.2f; %.1f s per order\n",
                  c.object.name.c_str(), mean, mean - half, mean + half, n, sd, incomplete,
                  paper.at(c.object.name), n ? wall / n : 0.0);
    os << line;
  }
  exitIfInterrupted("ece pile --order");
}

}  // namespace ece::cli

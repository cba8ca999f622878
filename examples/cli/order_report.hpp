// examples/cli/order_report.hpp — `ece pile --order-report A.json B.json ... [--plot R.svg]`:
// the R table of several `ece pile --order FILE --json` results, and with --plot the chart of R
// per object (ours with its 95 % interval, the paper's beside it; viz/draw_order.hpp).
//
// Usage (from cmd_pile.cpp):
//   ece::cli::orderReport({"cyl.json", "lime.json"}, "R.svg", std::cout);
//
// Each file is read through the bounded reader; a missing or wrong field is refused naming the
// file, the JSON pointer and the value. Rows keep the order of the files on the command line.
#pragma once

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "ece/viz/draw_order.hpp"
#include "pile_file.hpp"

namespace ece::cli {

inline viz::OrderRRow readOrderResult(const std::string& path) {
  const nlohmann::ordered_json doc = io::readJsonFile(path);
  const detail::PileFields f(path);
  if (!doc.is_object()) f.fail("", "expected an `ece pile --order --json` result object");
  for (const char* key : {"object", "orders", "R_mean", "R_ci95", "paper_R", "incomplete"})
    if (!doc.contains(key))
      f.fail(std::string("/") + key, "missing (not an --order --json result)");
  viz::OrderRRow r;
  if (!doc["object"].is_string())
    f.fail("/object", "expected a string, got " + doc["object"].dump());
  r.object = doc["object"].get<std::string>();
  r.orders = static_cast<int>(f.integer(doc["orders"], "/orders", 1, 100000));
  r.incomplete = static_cast<int>(f.integer(doc["incomplete"], "/incomplete", 0, r.orders));
  f.number(doc, "", "R_mean", 0.0, 1e4, r.mean);
  f.number(doc, "", "paper_R", 0.0, 1e4, r.paper);
  const auto& ci = doc["R_ci95"];
  if (!ci.is_array() || ci.size() != 2) f.fail("/R_ci95", "expected [low, high], got " + ci.dump());
  const nlohmann::ordered_json pair{{"lo", ci[0]}, {"hi", ci[1]}};
  f.number(pair, "/R_ci95", "lo", -1e4, 1e4, r.lo);
  f.number(pair, "/R_ci95", "hi", r.lo, 1e4, r.hi);
  return r;
}

inline void orderReport(const std::vector<std::string>& files, const std::string& plot,
                        std::ostream& os) {
  checkOutputPath(plot);
  std::vector<viz::OrderRRow> rows;
  for (const std::string& file : files) rows.push_back(readOrderResult(file));
  for (const viz::OrderRRow& r : rows) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s: R = %.2f [%.2f, %.2f] (95 %%, %d orders, %d capped), paper %.2f\n",
                  r.object.c_str(), r.mean, r.lo, r.hi, r.orders, r.incomplete, r.paper);
    os << line;
  }
  if (!plot.empty()) writeOutput(plot, viz::orderRPlot(rows));
}

}  // namespace ece::cli

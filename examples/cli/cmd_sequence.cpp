// `ece sequence PROBLEM [-o plan.json] [--svg FILE] [--json]`: the ECE graph of the problem's
// scene and robot, the cheapest ECE sequence Π from start to goal and its cost (paper §3.1;
// docs/sequencing.md). The plan file runs with `ece execute`. Exit 0 with Π, 3 without.
#include <cstdio>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "ece/app/sequence_problem.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/viz/draw_sequence.hpp"

namespace {

struct SequenceOptions {
  std::string problem;
  std::string output;
  std::string svg;
  bool json = false;
  double lambda = 10.0;
};

void runSequence(const SequenceOptions& opt) {
  ece::cli::checkOutputPath(opt.output);
  ece::cli::checkOutputPath(opt.svg);
  const ece::scene::Problem p = ece::io::loadProblem(opt.problem, ece::cli::readLimits());
  ece::sequencing::SequencingSettings settings;
  settings.lambda = opt.lambda;
  const ece::app::SequenceReport r = ece::app::sequenceProblem(p, settings);
  if (!opt.output.empty()) ece::cli::writeOutput(opt.output, r.plan_json.dump(2) + "\n");
  if (!opt.svg.empty()) ece::cli::writeOutput(opt.svg, ece::viz::drawSequence(p, r));
  const auto& g = r.graph;
  if (opt.json) {
    ece::planning::Json j;
    j["problem"] = p.name;
    j["graph"] = r.graph_json;
    j["sequence"] = r.plan_json["sequence"];
    j["found"] = r.pi.found;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("graph       %zu nodes, %zu edges (%zu regions, %zu concave edges)\n",
                g.nodes.size(), g.edges.size(), g.regions.size(), g.concave.size());
    if (r.pi.found) {
      std::printf("sequence    %zu nodes, cost %.4f (%d searches, %d edges disabled)\n",
                  r.pi.nodes.size(), r.pi.cost, r.searches, r.disabled);
      for (std::size_t i = 0; i < r.labels.size(); ++i) {
        std::printf("  %zu  %s\n", i, r.labels[i].c_str());
        if (i < r.policies.size()) std::printf("       -> %s\n", r.policies[i].c_str());
      }
      std::printf("plan steps  %zu\n", r.plan_json["steps"].size());
    } else {
      std::printf("sequence    none (%d searches, %d edges disabled)\n", r.searches, r.disabled);
    }
    std::printf("time        build %.2f ms, search %.2f ms\n", 1e3 * r.build_seconds,
                1e3 * r.search_seconds);
  }
  if (!opt.output.empty()) std::cerr << "wrote " << opt.output << "\n";
  if (!r.pi.found) throw CLI::RuntimeError(p.file + ": no ECE sequence reaches the goal", 3);
}

const ece::cli::Register reg{
    "sequence", [](CLI::App& app) {
      auto opt = std::make_shared<SequenceOptions>();
      auto* sub = app.add_subcommand(
          "sequence", "Build the ECE graph and search the ECE sequence from start to goal");
      sub->add_option("problem", opt->problem, "Problem JSON file")->required();
      sub->add_option("-o,--output", opt->output, "Plan JSON to write (runs with ece execute)");
      sub->add_option("--svg", opt->svg, "SVG of the scene, the graph and the sequence");
      sub->add_flag("--json", opt->json, "Print the whole graph and the sequence as JSON");
      sub->add_option("--lambda", opt->lambda, "Weight of the uncertainty term in edge costs")
          ->check(CLI::Range(0.0, 1e6));
      sub->callback([opt] {
        try {
          runSequence(*opt);
        } catch (const CLI::Error&) {
          throw;
        } catch (const std::exception& e) {
          throw CLI::RuntimeError(e.what(), 2);
        }
      });
    }};

}  // namespace

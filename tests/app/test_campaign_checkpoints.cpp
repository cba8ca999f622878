// Anytime checkpoints (docs/campaigns.md): the contingent solver reports every change of its
// verified P(π) and the last report is the solve's P(π); a campaign line's checkpoints are
// non-decreasing and end at the line's P(π); a conformant run's agree with its status and time;
// a bad checkpoint spec is refused with its JSON pointer.
#include <catch2/catch.hpp>
#include <string>

#include "ece/app/campaign.hpp"
#include "ece/app/solve.hpp"
#include "ece/io/problem_io.hpp"
#include "ece/planning/contingent_solver.hpp"

namespace ea = ece::app;

namespace {

ea::CampaignSpec parse(const ea::Json& j) {
  std::string file = ECE_DATA_DIR;  // appended: GCC 12 warns falsely on string&& + literal
  return ea::parseCampaign(j, file.append("/campaign.json"));
}

ea::Json spec(const char* planner, ea::Json budget, const char* field, ea::Json checkpoints) {
  ea::Json j = {{"campaign", "anytime_test"},
                {"seed", 3},
                {"problems", {"problems/gripper_pomdp.json"}},
                {"planners", {planner}},
                {"budget", std::move(budget)}};
  j[field] = std::move(checkpoints);
  return j;
}

bool solvedAt(const ea::Json& c) {
  return c["status"] == "EXACT_SOLUTION" ||
         (c["status"] == "APPROXIMATE_SOLUTION" && c["p_pi"].get<double>() > 0.0);
}

}  // namespace

TEST_CASE("campaign: the contingent solver reports each change of P(pi), the last is the result") {
  const auto problem =
      ece::io::loadProblem(std::string(ECE_DATA_DIR) + "/problems/gripper_pomdp.json");
  std::vector<ece::planning::ProgressPoint> trace;
  const ece::planning::ProgressObserver record = [&](const auto& p) { trace.push_back(p); };
  ea::SolveOptions o;
  o.planner = "concerrt";
  o.seed = 3;
  o.max_iterations = 3000;
  o.progress = record;
  const ea::SolveResult r = ea::solveProblem(problem, o);
  REQUIRE(r.p_pi > 0.0);
  REQUIRE(!trace.empty());
  CHECK(trace.back().p_pi == r.p_pi);
  CHECK(trace.back().iterations == r.iterations);
  CHECK(trace.back().seconds == r.time);
  for (std::size_t i = 1; i < trace.size(); ++i) {
    if (i + 1 < trace.size()) CHECK(trace[i].p_pi != trace[i - 1].p_pi);  // a change, or the end
    CHECK(trace[i].iterations >= trace[i - 1].iterations);
    CHECK(trace[i].seconds >= trace[i - 1].seconds);
  }
  // A solve without the option reports nothing to it.
  const std::size_t n = trace.size();
  o.progress = {};
  (void)ea::solveProblem(problem, o);
  CHECK(trace.size() == n);
}

TEST_CASE("campaign: a contingent run's checkpoints are non-decreasing and end at its P(pi)") {
  ea::Json its = ea::Json::array();
  for (int k = 1; k < 30; ++k) its.push_back(100 * k);
  const auto s = parse(spec("concerrt", {{"max_iterations", 3000}}, "checkpoint_iterations", its));
  const auto runs = ea::expandCampaign(s);
  REQUIRE(runs.size() == 1);
  const ea::Json line = ea::runCampaignRun(s, runs[0]);
  REQUIRE(line["status"] != "ERROR");
  const auto& cs = line["checkpoints"];
  REQUIRE(cs.size() == its.size());
  double before = 0.0;
  bool rose = false;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    CHECK(cs[k]["iterations"] == its[k]);
    CHECK(!cs[k].contains("t"));  // no time: the line stays the same bytes
    const double p = cs[k]["p_pi"].get<double>();
    CHECK(p >= before);
    rose = rose || p > before;
    before = p;
  }
  CHECK(rose);
  // Past the run's end (it ends at its budget or at coverage 1) the checkpoint is the line.
  const ea::Json last = ea::campaignCheckpoints(
      parse(spec("concerrt", {{"max_iterations", 100000}}, "checkpoint_iterations", {3000})), line,
      {});
  CHECK(last[0]["p_pi"] == line["p_pi"]);
  CHECK(last[0]["status"] == line["status"]);
  CHECK(ea::runCampaignRun(s, runs[0])["checkpoints"] == cs);  // deterministic
}

TEST_CASE("campaign: the envelope of a noisy trace is non-decreasing and ends at the final P") {
  const auto s = parse(
      spec("concerrt", {{"max_iterations", 1000}}, "checkpoint_iterations", {100, 200, 300, 400}));
  const ea::Json line = {
      {"status", "APPROXIMATE_SOLUTION"}, {"time", 1.0}, {"iterations", 350}, {"p_pi", 0.5}};
  // 0.7 at 150 was sampling error: the final 0.5 bounds it.
  const auto c =
      ea::campaignCheckpoints(s, line, {{0.1, 50, 0.3}, {0.2, 150, 0.7}, {1.0, 350, 0.5}});
  REQUIRE(c.size() == 4);
  CHECK(c[0]["p_pi"] == 0.3);
  CHECK(c[1]["p_pi"] == 0.5);
  CHECK(c[1]["status"] == "APPROXIMATE_SOLUTION");
  CHECK(c[2]["p_pi"] == 0.5);
  CHECK(c[3]["p_pi"] == 0.5);  // past the end: the line
  const auto none = ea::campaignCheckpoints(s, line, {{0.2, 150, 0.7}, {1.0, 350, 0.5}});
  CHECK(none[0]["status"] == "TIMEOUT");  // nothing reported by iteration 100
  CHECK(none[0]["p_pi"] == 0.0);
}

TEST_CASE("campaign: a conformant run's checkpoints agree with its status and time") {
  const auto s = parse(spec("cerrt", {{"time_limit", 60.0}}, "checkpoints", {0.001, 0.5, 59.0}));
  const auto runs = ea::expandCampaign(s);
  const ea::Json line = ea::runCampaignRun(s, runs[0]);
  REQUIRE(line["status"] == "EXACT_SOLUTION");  // gripper_pomdp solves in about a second
  const double time = line["time"].get<double>();
  const auto& cs = line["checkpoints"];
  REQUIRE(cs.size() == 3);
  for (const auto& c : cs) {
    INFO(c.dump());
    const bool done = time <= c["t"].get<double>();
    CHECK(solvedAt(c) == done);
    CHECK(c["status"] == (done ? line["status"] : ea::Json("TIMEOUT")));
    CHECK(c["p_pi"] == (done ? 1.0 : 0.0));
    CHECK(c["iterations"] == (done ? line["iterations"] : ea::Json(nullptr)));
  }
  CHECK(!solvedAt(cs[0]));  // no solve in a millisecond
  CHECK(solvedAt(cs[2]));
  // Synthetic: solved at 2.5 s after 100 iterations.
  const ea::Json l = {
      {"status", "EXACT_SOLUTION"}, {"time", 2.5}, {"iterations", 100}, {"p_pi", 1.0}};
  const auto c = ea::campaignCheckpoints(
      parse(spec("cerrt", {{"time_limit", 20.0}}, "checkpoints", {1.0, 3.0})), l, {});
  CHECK(c[0]["status"] == "TIMEOUT");
  CHECK(c[1]["status"] == "EXACT_SOLUTION");
  CHECK(c[1]["iterations"] == 100);
}

TEST_CASE("campaign: a bad checkpoint spec names the pointer and the value") {
  auto bad = [](ea::Json budget, const char* field, ea::Json v, const char* ptr, const char* says) {
    INFO(ptr);
    CHECK_THROWS_WITH(
        parse(spec("cerrt", std::move(budget), field, std::move(v))),
        Catch::Contains(std::string("campaign.json: ") + ptr) && Catch::Contains(says));
  };
  const ea::Json t60 = {{"time_limit", 60.0}};
  bad(t60, "checkpoints", {10, 5}, "/checkpoints/1",
      "more than the checkpoint before it (10), got 5");
  bad(t60, "checkpoints", {10, 60}, "/checkpoints/1",
      "less than /budget/time_limit (60.0), got 60");
  bad(t60, "checkpoints", {10, 10}, "/checkpoints/1", "got 10");
  bad(t60, "checkpoints", {-1}, "/checkpoints/0", "got -1");
  bad(t60, "checkpoints", "10", "/checkpoints", "increasing times in seconds, got \"10\"");
  bad(t60, "checkpoints", ea::Json::array(), "/checkpoints", "got []");
  const ea::Json n500 = {{"max_iterations", 500}};
  bad(n500, "checkpoint_iterations", {100, 500}, "/checkpoint_iterations/1",
      "less than /budget/max_iterations (500), got 500");
  bad(n500, "checkpoint_iterations", {1.5}, "/checkpoint_iterations/0", "integer");
  auto both = spec("cerrt", t60, "checkpoints", {10});
  both["checkpoint_iterations"] = {100};
  CHECK_THROWS_WITH(parse(both),
                    Catch::Contains("/checkpoint_iterations") && Catch::Contains("not both"));
}

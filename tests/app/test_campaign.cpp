// Campaigns: a spec expands to a stable run list whose seeds follow the run keys; shards and job
// slots give the same results as one process; finished runs are never run again, a torn last
// line (a kill mid-write) is repaired, and a directory of another spec is refused.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>

#include "ece/app/campaign.hpp"
#include "ece/io/load_error.hpp"

namespace ea = ece::app;
namespace fs = std::filesystem;

namespace {

// Iteration-capped, no time limit: every run is deterministic, so results can be compared.
ea::Json smokeSpec() {
  return ea::Json::parse(R"({
    "campaign": "test_smoke", "seed": 7,
    "problems": ["problems/gripper_pomdp.json"],
    "planners": ["cerrt", "rrt"],
    "replicates": 2,
    "budget": {"max_iterations": 300},
    "grid": [{"pointer": "/sigma_motion", "values": [[0.1, 0.1], [0.2, 0.2]]}],
    "trials": 20
  })");
}

ea::CampaignSpec parse(const ea::Json& j) {
  std::string file = ECE_DATA_DIR;  // appended: GCC 12 warns falsely on string&& + literal
  return ea::parseCampaign(j, file.append("/campaign.json"));
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ece_test_campaign_" + name);
  fs::remove_all(d);
  return d;
}

// Every result line of a directory by key, without what may differ between runs of one build
// (wall and planner times, the host, when it finished).
std::map<std::string, ea::Json> results(const fs::path& dir) {
  std::map<std::string, ea::Json> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".jsonl") continue;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      auto j = ea::Json::parse(line);
      for (const char* k : {"wall", "time", "host", "finished"}) j.erase(k);
      out[j["key"].get<std::string>()] = j;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("campaign: the run list is stable and seeds follow the keys, not the order") {
  const auto spec = parse(smokeSpec());
  const auto runs = ea::expandCampaign(spec);
  REQUIRE(runs.size() == 8);  // 1 problem × 2 planners × 2 σ × 2 replicates
  CHECK(runs[0].key == "gripper_pomdp/cerrt/sigma_motion=[0.1,0.1]/r1");
  CHECK(runs[3].key == "gripper_pomdp/cerrt/sigma_motion=[0.2,0.2]/r2");
  CHECK(runs[4].planner == "rrt");
  auto reordered = smokeSpec();
  reordered["planners"] = {"rrt", "cerrt"};
  std::map<std::string, std::uint64_t> seed_of;
  for (const auto& r : runs) seed_of[r.key] = r.seed;
  for (const auto& r : ea::expandCampaign(parse(reordered))) CHECK(seed_of.at(r.key) == r.seed);
  CHECK(seed_of.size() == 8);
  CHECK(runs[0].seed != runs[1].seed);
  CHECK(parse(reordered).fingerprint != spec.fingerprint);
}

TEST_CASE("campaign: a bad spec names the field") {
  auto bad = [](const char* field, ea::Json v, const char* says) {
    auto j = smokeSpec();
    j[ea::Json::json_pointer(field)] = std::move(v);
    INFO(field);
    CHECK_THROWS_WITH(parse(j), Catch::Contains(field) && Catch::Contains(says));
  };
  bad("/planners/1", "rrtstar", "unknown planner");
  bad("/budget", ea::Json::object(), "needs time_limit");
  bad("/budget/time_limit", -1.0, "expected a number in");
  bad("/grid/0/pointer", "sigma_motion", "JSON pointer");
  bad("/replicates", 0, "expected an integer in");
  bad("/problems", ea::Json::array(), "non-empty array");
}

TEST_CASE("campaign: shards and job slots give the results of one process") {
  const auto spec = parse(smokeSpec());
  const auto one = freshDir("one");
  const auto s = ea::runCampaign(spec, one.string(), {});
  CHECK(s.total == 8);
  CHECK(s.ran == 8);
  CHECK(s.failed == 0);
  const auto want = results(one);
  REQUIRE(want.size() == 8);
  int executed = 0;
  for (const auto& [key, line] : want) executed += line.contains("execution");
  CHECK(executed > 0);  // solved runs were executed M = 20 times
  const auto sharded = freshDir("sharded");
  for (int k = 0; k < 3; ++k) {
    ea::CampaignOptions o;
    o.shard = {k, 3};
    o.jobs = 2;
    ea::runCampaign(spec, sharded.string(), o);
  }
  CHECK(results(sharded) == want);
  fs::remove_all(sharded);
  // Re-running finds every run finished.
  const auto again = ea::runCampaign(spec, one.string(), {});
  CHECK(again.skipped == 8);
  CHECK(again.ran == 0);
  fs::remove_all(one);
}

TEST_CASE("campaign: a torn last line runs again, another spec's directory is refused") {
  const auto spec = parse(smokeSpec());
  const auto dir = freshDir("torn");
  ea::CampaignOptions o;
  o.shard = {1, 4};  // runs 1 and 5
  ea::runCampaign(spec, dir.string(), o);
  const auto file = dir / "results-1-of-4.jsonl";
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto cut = text.find('\n') + 1 + 40;  // the second line, cut 40 bytes in
  REQUIRE(cut < text.size());
  fs::resize_file(file, cut);
  CHECK(ea::finishedKeys(dir.string()).size() == 1);
  const auto s = ea::runCampaign(spec, dir.string(), o);
  CHECK(s.skipped == 1);
  CHECK(s.ran == 1);
  CHECK(results(dir).size() == 2);
  auto other = smokeSpec();
  other["seed"] = 8;
  CHECK_THROWS_WITH(ea::runCampaign(parse(other), dir.string(), o),
                    Catch::Contains("another campaign spec"));
  fs::remove_all(dir);
}

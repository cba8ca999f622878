// Fuzz target: a contingent plan's "policy" graph (ece::app::policyGraphFromJson) against both
// bundled robots. A document without "policy" is read as the policy object itself, so the
// fuzzer need not find the wrapper. Only LoadError and std::invalid_argument may come out.
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "ece/app/plan_from_json.hpp"
#include "ece/app/problem_setup.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ece::fuzz::guarded([&] {
    const auto doc = ece::fuzz::planDocument(ece::fuzz::text(data, size));
    const auto& pj = doc.is_object() && doc.contains("policy") ? doc["policy"] : doc;
    for (const char* name : {"gripper", "wam"}) {
      const ece::scene::Problem& p = ece::fuzz::bundled(name);
      ece::fuzz::guarded([&] {
        ece::io::visitRobot(p.robot, [&](const auto& robot) {
          using T = ece::app::ProblemTraits<std::decay_t<decltype(robot)>>;
          (void)ece::app::policyGraphFromJson<T>(ece::app::makeSensor(p.sensor), pj);
        });
      });
    }
  });
  return 0;
}

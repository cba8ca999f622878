// Fuzz target: a conformant plan's "steps" (ece::app::linearPlanFromJson) read back against
// both bundled robots: the planar gripper of gripper_pomdp (tactile) and the WAM of wam_wall
// (force sensor). Only LoadError (not JSON) and std::invalid_argument may come out.
#include <cstddef>
#include <cstdint>

#include "ece/app/plan_from_json.hpp"
#include "ece/app/problem_setup.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ece::fuzz::guarded([&] {
    const auto plan = ece::fuzz::planDocument(ece::fuzz::text(data, size));
    for (const char* name : {"gripper", "wam"}) {
      const ece::scene::Problem& p = ece::fuzz::bundled(name);
      ece::fuzz::guarded([&] {
        ece::io::visitRobot(p.robot, [&](const auto& robot) {
          (void)ece::app::linearPlanFromJson(robot, p.scene, ece::app::makeSensor(p.sensor), plan);
        });
      });
    }
  });
  return 0;
}

// Every hook of the Expand and Partition policies is stated in a concept, so a policy that
// misspells or forgets one does not model it (and Planner's static_assert names the policy)
// instead of silently losing a feature. The Partition's concept picks the algorithm.
#include <catch2/catch.hpp>
#include <optional>
#include <type_traits>
#include <vector>

#include "ece/planning/guided.hpp"
#include "ece/planning/planner.hpp"
#include "ece/robot/planar_gripper.hpp"
#include "ece/sensing/contact_sensors.hpp"

namespace ep = ece::planning;
using T = ep::PlannerTraits<ece::robot::PlanarGripper, ece::sensing::TactileSensor,
                            ece::policy::PaperNoise<2>>;

namespace {

/// An Expand policy with everything but the two hooks under test.
struct ExpandBase {
  ExpandBase(const T::Context&, const ep::PlanningProblem<T::Configuration>&,
             const ep::PlannerSettings&) {}
  std::optional<ep::Proposal<T>> propose(const ep::Tree<T>&, const T::Context&, ece::belief::Rng&) {
    return std::nullopt;
  }
  void added(const ep::Tree<T>&, int) {}
};
struct CompleteExpand : ExpandBase {
  using ExpandBase::ExpandBase;
  void feedback(const ep::Tree<T>&, int, int, int) {}
  void excludeFailuresAbove(int) {}
};
struct MisspeltFeedback : ExpandBase {
  using ExpandBase::ExpandBase;
  void feedbak(const ep::Tree<T>&, int, int, int) {}  // the typo the concept must catch
  void excludeFailuresAbove(int) {}
};
struct MisspeltExclusion : ExpandBase {
  using ExpandBase::ExpandBase;
  void feedback(const ep::Tree<T>&, int, int, int) {}
  void excludeFailureAbove(int) {}
};
struct FeedbackWrongArity : ExpandBase {
  using ExpandBase::ExpandBase;
  void feedback(const ep::Tree<T>&, int) {}
  void excludeFailuresAbove(int) {}
};

struct PartitionBase {
  static constexpr bool kConformant = false;
  void split(const T::Sensor&, T::Belief&, double, std::vector<ep::Cell<T>>&) const {}
};
struct CompleteContingent : PartitionBase {
  ep::PartitionSettings settings;
  static void refill(ep::Cell<T>&, int, ece::belief::Rng&) {}
};
struct MisspeltRefill : PartitionBase {
  ep::PartitionSettings settings;
  static void refil(ep::Cell<T>&, int, ece::belief::Rng&) {}
};
struct MisspeltSettings : PartitionBase {
  ep::PartitionSettings setings;
  static void refill(ep::Cell<T>&, int, ece::belief::Rng&) {}
};
struct NoConformantFlag {
  void split(const T::Sensor&, T::Belief&, double, std::vector<ep::Cell<T>>&) const {}
};

}  // namespace

static_assert(ep::ExpandPolicy<CompleteExpand, T>);
static_assert(!ep::ExpandPolicy<MisspeltFeedback, T>);
static_assert(!ep::ExpandPolicy<MisspeltExclusion, T>);
static_assert(!ep::ExpandPolicy<FeedbackWrongArity, T>);
static_assert(ep::ExpandPolicy<ep::RandomExpand<T>, T> && ep::ExpandPolicy<ep::CetExpand<T>, T> &&
              ep::ExpandPolicy<ep::CeetExpand<T>, T>);

static_assert(ep::ContingentPartition<CompleteContingent, T>);
static_assert(!ep::ContingentPartition<MisspeltRefill, T>);
static_assert(!ep::ContingentPartition<MisspeltSettings, T>);
static_assert(!ep::PartitionPolicy<NoConformantFlag, T>);
static_assert(ep::ConformantPartition<ep::NoPartition<T>, T> &&
              !ep::ContingentPartition<ep::NoPartition<T>, T>);
static_assert(ep::ContingentPartition<ep::ContactPartition<T>, T> &&
              ep::ContingentPartition<ep::StrictContactPartition<T>, T> &&
              !ep::ConformantPartition<ep::ContactPartition<T>, T>);

// The concept of the Partition picks Algorithm 1 or 2.
static_assert(std::is_base_of_v<ep::ConformantSolver<T, ep::RandomExpand<T>, ep::NoPartition<T>>,
                                ep::Cerrt<T>>);
static_assert(
    std::is_base_of_v<ep::ConformantSolver<T, ep::CeetExpand<T>, ep::NoPartition<T>>, ep::Ceet<T>>);
static_assert(
    std::is_base_of_v<ep::ContingentSolver<T, ep::RandomExpand<T>, ep::ContactPartition<T>>,
                      ep::ConCerrt<T>>);
static_assert(std::is_base_of_v<ep::ContingentSolver<T, ep::CetExpand<T>, ep::ContactPartition<T>>,
                                ep::ConCet<T>>);
static_assert(!ep::Cet<T>::kContingent && ep::ConCeet<T>::kContingent);

TEST_CASE("a complete user-written Expand policy composes a planner") {
  // Checked at compile time above; here the composed planner exists and starts empty.
  using Custom = ep::ConformantSolver<T, CompleteExpand, ep::NoPartition<T>>;
  STATIC_REQUIRE(!Custom::kContingent);
  STATIC_REQUIRE(std::is_same_v<Custom::ExpandType, CompleteExpand>);
}

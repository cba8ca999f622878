// ece/policy/action.hpp — the local policies' commands: what the robot is told to do (paper §4.1).
//
// Usage:
//   ece::policy::Action<R> u;
//   u.type = ece::policy::ActionType::GuardedMove;
//   u.from = b_near.mean;     // the believed start: commands are open loop from the belief
//   u.target = q_rand;        // connect: goal of the line; guarded: gives the direction
//
// Every particle receives the same joint command as the nominal (belief mean) state, so a
// particle j of a connect ends near p_j + (target − from) (original §2.6). Slides carry the
// contact they slide on (body, plane, contact point in the body's link frame) so that a plan can
// be replayed from its JSON alone.
#pragma once

#include <string_view>

#include "ece/geometry/shapes.hpp"
#include "ece/robot/robot.hpp"

namespace ece::policy {

enum class ActionType { Connect, GuardedMove, Slide, GuardedSlide };

inline std::string_view actionName(ActionType t) {
  constexpr std::string_view names[] = {"connect", "guarded_move", "slide", "guarded_slide"};
  return names[static_cast<int>(t)];
}

inline bool parseActionType(std::string_view s, ActionType& out) {
  for (int i = 0; i < 4; ++i)
    if (actionName(static_cast<ActionType>(i)) == s) {
      out = static_cast<ActionType>(i);
      return true;
    }
  return false;
}

template <robot::Robot R>
struct Action {
  using Configuration = typename R::Configuration;
  ActionType type = ActionType::Connect;
  Configuration from = Configuration::Zero();    ///< nominal start (the belief mean)
  Configuration target = Configuration::Zero();  ///< q_rand, or the goal for goal connect
  // Slides only: the surface slid on.
  int slide_body = -1;
  int slide_obstacle = -1;
  int slide_surface = -1;
  geometry::Vec3 plane_normal = geometry::Vec3::UnitZ();  ///< outward, toward the robot
  geometry::Vec3 plane_point = geometry::Vec3::Zero();
  geometry::Vec3 contact_local = geometry::Vec3::Zero();  ///< contact point in the link frame

  bool isSlide() const { return type == ActionType::Slide || type == ActionType::GuardedSlide; }
};

/// Why a particle's motion ended.
enum class StopEvent { Target, Contact, LostContact, Cap, Invalid, Aborted };

inline std::string_view stopEventName(StopEvent e) {
  constexpr std::string_view names[] = {"target", "contact", "lost_contact",
                                        "cap",    "invalid", "aborted"};
  return names[static_cast<int>(e)];
}

}  // namespace ece::policy

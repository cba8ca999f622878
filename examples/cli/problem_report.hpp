// examples/cli/problem_report.hpp — what `ece check` says about a configuration of a problem.
#pragma once

#include <sstream>
#include <string>

#include "ece/sensing/contact_detector.hpp"

namespace ece::cli {

struct ConfigurationReport {
  bool valid = false;
  std::string summary;  ///< "free", "in contact: left_tip–block", or why it is invalid
};

template <robot::Robot R>
ConfigurationReport describeConfiguration(const R& robot, const scene::Scene& scene,
                                          const typename R::Configuration& q) {
  ConfigurationReport r;
  std::ostringstream o;
  if (!robot::withinLimits(robot, q)) {
    o << "outside the joint limits";
    for (int i = 0; i < R::kDof; ++i)
      if (q[i] < robot.lowerLimits()[i] || q[i] > robot.upperLimits()[i])
        o << " (joint " << i + 1 << " = " << q[i] << " not in [" << robot.lowerLimits()[i] << ", "
          << robot.upperLimits()[i] << "])";
    r.summary = o.str();
    return r;
  }
  sensing::ContactDetector<R> detector(robot, scene, 0.0);
  belief::ContactList contacts;
  const auto status = detector.classify(q, contacts);
  const auto bodies = robot.bodies();
  const auto obstacles = scene.obstacles();
  if (status == sensing::ContactStatus::Invalid && contacts.empty()) {
    r.summary = "self-collision";
    return r;
  }
  r.valid = status != sensing::ContactStatus::Invalid;
  if (contacts.empty()) {
    r.summary = "free";
    return r;
  }
  o << (r.valid ? "in contact:" : "in collision:");
  for (const auto& c : contacts) {
    const auto& b = bodies[static_cast<std::size_t>(c.body)];
    o << ' ' << b.name << (b.is_sensor ? "" : " (not a sensor)") << "–"
      << obstacles[static_cast<std::size_t>(c.obstacle)].name;
  }
  r.summary = o.str();
  return r;
}

}  // namespace ece::cli

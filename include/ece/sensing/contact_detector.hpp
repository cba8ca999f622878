// ece/sensing/contact_detector.hpp — which contacts a configuration is in, and whether it is valid.
//
// Usage:
//   ece::sensing::ContactDetector<R> det(robot, scene, /*margin=*/1e-3);
//   if (det.touches(q)) ...;                          // boolean, cheapest: any body near an
//   obstacle ece::belief::ContactList contacts; switch (det.classify(q, contacts)) { case
//   ContactStatus::Invalid: ... }
//
// C_valid (paper §3): inside the joint limits, no self-collision, and no contact on a body that
// is not a sensor. Two shapes are "in contact" when their distance is at most the security
// margin, so a configuration backed off to the margin boundary touches robustly without
// penetrating. The detector owns scratch buffers (poses, contacts): one per thread.
#pragma once

#include <span>
#include <vector>

#include "ece/belief/particle.hpp"
#include "ece/robot/robot.hpp"
#include "ece/scene/scene.hpp"

namespace ece::sensing {

enum class ContactStatus { Free, Contact, Invalid };

/// Cheap per-step test: Infeasible (limits, self-collision), Free, or Touch (any body near).
enum class Probe { Infeasible, Free, Touch };

template <robot::Robot R>
class ContactDetector {
 public:
  using Configuration = typename R::Configuration;

  ContactDetector(const R& robot, const scene::Scene& scene, double margin)
      : robot_(&robot), scene_(&scene), margin_(margin) {
    poses_.resize(robot.bodies().size());
    contacts_.reserve(16);
    sensor_.clear();
    for (const auto& b : robot.bodies()) sensor_.push_back(b.is_sensor);
  }

  const R& robot() const { return *robot_; }
  const scene::Scene& scene() const { return *scene_; }
  double margin() const { return margin_; }
  bool isSensor(int body) const { return sensor_[static_cast<std::size_t>(body)] != 0; }

  /// Joint limits and self-collision (FK into the scratch poses as a side effect).
  bool feasible(const Configuration& q) const {
    if (!robot::withinLimits(*robot_, q)) return false;
    robot_->bodyPoses(q, std::span<geometry::Pose>(poses_));
    return !scene::selfCollides(robot_->bodies(), poses_, robot_->selfCollisionPairs());
  }

  /// Any robot body within the margin of an obstacle (boolean query, stops at the first).
  bool touches(const Configuration& q) const {
    robot_->bodyPoses(q, std::span<geometry::Pose>(poses_));
    return touchesAtCurrentPoses();
  }

  /// One FK, limits, self-collision and a boolean scene query: the per-step test.
  Probe probe(const Configuration& q) const {
    if (!feasible(q)) return Probe::Infeasible;
    return touchesAtCurrentPoses() ? Probe::Touch : Probe::Free;
  }

  /// Full classification (limits, self-collision, contacts with normals and surfaces).
  ContactStatus classify(const Configuration& q, belief::ContactList& out) const {
    out.clear();
    if (!feasible(q)) return ContactStatus::Invalid;
    if (!touchesAtCurrentPoses()) return ContactStatus::Free;
    return detailAtCurrentPoses(out);
  }

  /// True when a body overlaps an obstacle (distance < 0, not merely within the margin).
  bool penetrates(const Configuration& q) const {
    robot_->bodyPoses(q, std::span<geometry::Pose>(poses_));
    contacts_.clear();
    scene::ContactQuery query;
    query.enable_contact = false;
    query.security_margin = 0.0;
    query.stop_at_first = true;
    return scene::collideBodies(*scene_, robot_->bodies(), poses_, query, contacts_);
  }

  /// For b_0 (paper §3, original §2.2: colliding samples are redrawn): a particle is admitted
  /// when valid and not penetrating; its contacts are filled in. A sensor body sunk into an
  /// obstacle is "valid" for classify() but can never leave it conformantly (it stays in contact
  /// for more than escape_steps), so such a start belief could not grow.
  bool admit(belief::Particle<R>& p) const {
    p.valid = classify(p.q, p.contacts) != ContactStatus::Invalid &&
              (p.contacts.empty() || !penetrates(p.q));
    return p.valid;
  }

 private:
  bool touchesAtCurrentPoses() const {
    contacts_.clear();
    scene::ContactQuery query;
    query.enable_contact = false;
    query.security_margin = margin_;
    query.stop_at_first = true;
    return scene::collideBodies(*scene_, robot_->bodies(), poses_, query, contacts_);
  }

  ContactStatus detailAtCurrentPoses(belief::ContactList& out) const {
    contacts_.clear();
    scene::ContactQuery query;
    query.enable_contact = true;
    query.security_margin = margin_;
    scene::collideBodies(*scene_, robot_->bodies(), poses_, query, contacts_);
    bool invalid = false;
    for (const auto& c : contacts_) {
      if (!isSensor(c.body)) invalid = true;
      belief::ContactPoint p;
      p.body = c.body;
      p.obstacle = c.obstacle;
      p.surface = scene_->surfaceOf(c.obstacle, c.contact);
      p.normal = c.contact.normal;
      p.point = c.contact.point;
      out.push_back(p);
      if (out.size() == out.capacity()) break;
    }
    if (invalid) return ContactStatus::Invalid;
    return out.empty() ? ContactStatus::Free : ContactStatus::Contact;
  }

  const R* robot_;
  const scene::Scene* scene_;
  double margin_;
  std::vector<char> sensor_;
  mutable std::vector<geometry::Pose> poses_;
  mutable std::vector<scene::BodyContact> contacts_;
};

}  // namespace ece::sensing

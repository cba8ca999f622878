// ece/sensing/contact_detector.hpp — which contacts a configuration is in, and whether it is valid.
//
// Usage:
//   ece::sensing::ContactDetector<R> det(robot, scene, /*margin=*/1e-3);
//   if (det.touches(q)) ...;          // boolean, cheapest: any body near an obstacle
//   ece::belief::ContactList contacts;
//   if (det.classify(q, contacts) == ContactStatus::Invalid) ...;
//   det.beginMotion();                 // then per step dq of a joint-space line:
//   if (det.probeStep(q + dq, dq) == Probe::Free) ...;  // probe(q + dq)'s answer, often no FK
//
// C_valid (paper §3): inside the joint limits, no self-collision, and no contact on a body that
// is not a sensor. Two shapes are "in contact" when their distance is at most the security
// margin, so a configuration backed off to the margin boundary touches robustly without
// penetrating. The detector owns scratch buffers (poses, contacts): one per thread.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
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
    // The swept bounds as matrices (one product per step). A pair moves relative to itself only
    // through the joints between its two links: the nearer body's link frame carries the
    // farther body along every other joint, so its row holds the farther body's bounds there.
    const auto bounds = robot.motionBounds();
    const auto nb = static_cast<Eigen::Index>(robot.bodies().size());
    if (bounds.size() != robot.bodies().size() * static_cast<std::size_t>(R::kDof) ||
        std::any_of(bounds.begin(), bounds.end(), [](double v) { return v < 0.0; }))
      throw std::invalid_argument(
          "ContactDetector: robot '" + std::string(robot.name()) + "' has " +
          std::to_string(bounds.size()) + " motion bounds (expected bodies x dof = " +
          std::to_string(robot.bodies().size() * R::kDof) + ", none negative)");
    const auto& pairs = robot.selfCollisionPairs();
    body_bounds_.setZero(nb, R::kDof);
    pair_bounds_.setZero(static_cast<Eigen::Index>(pairs.size()), R::kDof);
    for (Eigen::Index b = 0; b < nb; ++b)
      for (int j = 0; j < R::kDof; ++j)
        body_bounds_(b, j) = bounds[static_cast<std::size_t>(b * R::kDof + j)];
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [a, c] = pairs[k];
      const int la = robot.bodies()[static_cast<std::size_t>(a)].link;
      const int lc = robot.bodies()[static_cast<std::size_t>(c)].link;
      const int distal = la < lc ? c : a;
      for (int j = std::min(la, lc); j < std::max(la, lc); ++j)
        pair_bounds_(static_cast<Eigen::Index>(k), j) = body_bounds_(distal, j);
    }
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

  /// Forget the free-motion certificate: the next probeStep probes in full.
  void beginMotion() const {
    certified_ = certified_on_ = false;
    backoff_ = wait_ = skipped_ = 0;
  }

  /// probe(next) for the step dq that led to `next` along a motion (beginMotion() before its
  /// first step), with the same answer: a step that the swept-motion bounds prove cannot have
  /// brought any body within the margin of an obstacle, nor two bodies of a self-collision pair
  /// together, since the last full probe is Free without FK. Each Free full probe renews the
  /// certificate from its poses (conservative advancement, Schwarzer, Saha & Latombe 2005).
  Probe probeStep(const Configuration& next, const Configuration& dq) const {
    if (certified_) {
      if (!robot::withinLimits(*robot_, next)) return Probe::Infeasible;
      if (advanceCertificate(dq)) {
        ++skipped_;
        ++certified_steps_;
        return Probe::Free;
      }
    }
    const Probe p = probe(next);
    if (p == Probe::Free) maybeCertify();
    return p;
  }

  /// Steps probeStep answered from a certificate so far (diagnostics and tests).
  std::int64_t certifiedSteps() const { return certified_steps_; }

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

  // The bounds are exact arithmetic bounds, and every separation they are held against is one
  // no query overstates: box gaps, or the boolean kernel probe() runs itself, with headroom.
  // kSlack (0.1 µm) covers the rounding of the boxes and sums, orders above it.
  static constexpr double kSlack = 1e-7;

  // Where the clearance is too small to skip a single step (a sensor sliding along a wall),
  // certifying is pure cost: after a certificate that skipped nothing the next 1, 3, 7, 8 Free
  // probes do not certify. Only the speed depends on this, never an answer.
  void maybeCertify() const {
    if (certified_on_ && skipped_ == 0) backoff_ = std::min(2 * backoff_ + 1, 8);
    if (certified_on_ && skipped_ > 0) backoff_ = 0;
    certified_on_ = false;
    if (wait_ > 0) {
      --wait_;
      return;
    }
    wait_ = backoff_;
    skipped_ = 0;
    certified_on_ = true;
    certify();
  }

  // Pair separations start as box gaps and become exact distances (at the certificate's poses,
  // kept in cert_poses_) only for a pair whose gap runs out: most pairs never need one.
  void certify() const {
    const auto n = poses_.size();
    const auto bodies = robot_->bodies();
    boxes_.resize(n);
    swept_.setZero(static_cast<Eigen::Index>(n));
    clear_.resize(static_cast<Eigen::Index>(n));
    for (std::size_t b = 0; b < n; ++b) {
      boxes_[b] = geometry::aabb(bodies[b].shape, poses_[b]);
      clear_[static_cast<Eigen::Index>(b)] = scene_->boxClearance(boxes_[b]) - margin_ - kSlack;
    }
    const auto& pairs = robot_->selfCollisionPairs();
    const auto np = static_cast<Eigen::Index>(pairs.size());
    pair_clear_.resize(np);
    pair_swept_.setZero(np);
    pair_exact_.assign(pairs.size(), 0);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto a = static_cast<std::size_t>(pairs[k].first);
      const auto c = static_cast<std::size_t>(pairs[k].second);
      pair_clear_[static_cast<Eigen::Index>(k)] = boxes_[a].gap(boxes_[c]) - kSlack;
    }
    cert_poses_ = poses_;
    certified_ = true;
  }

  // Adds the step's swept bound to every body and pair; false (and the certificate dropped) as
  // soon as a body may have used up its clearance or a pair its separation.
  bool advanceCertificate(const Configuration& dq) const {
    const Configuration step = dq.cwiseAbs();
    swept_.noalias() += body_bounds_ * step;
    if (!(swept_.array() < clear_.array()).all()) return certified_ = false;
    pair_swept_.noalias() += pair_bounds_ * step;
    if ((pair_swept_.array() < pair_clear_.array()).all()) return true;
    const auto& pairs = robot_->selfCollisionPairs();
    const auto bodies = robot_->bodies();
    for (Eigen::Index k = 0; k < pair_swept_.size(); ++k) {
      if (pair_swept_[k] < pair_clear_[k]) continue;
      const auto u = static_cast<std::size_t>(k);
      if (pair_exact_[u]) return certified_ = false;
      const auto a = static_cast<std::size_t>(pairs[u].first);
      const auto c = static_cast<std::size_t>(pairs[u].second);
      // The boolean kernel probe() uses, with headroom for the steps to come: it never reports
      // a separation that is not there, where a GJK distance may overstate one.
      const double room = 2.0 * pair_swept_[k] + margin_;
      geometry::CollisionResult hit;
      if (geometry::collide(bodies[a].shape, cert_poses_[a], bodies[c].shape, cert_poses_[c],
                            {false, room}, hit))
        return certified_ = false;
      pair_clear_[k] = room - kSlack;
      pair_exact_[u] = 1;
      if (!(pair_swept_[k] < pair_clear_[k])) return certified_ = false;
    }
    return true;
  }

  const R* robot_;
  const scene::Scene* scene_;
  double margin_;
  std::vector<char> sensor_;
  mutable std::vector<geometry::Pose> poses_;
  mutable std::vector<scene::BodyContact> contacts_;
  // The free-motion certificate (probeStep): per body its box, how far it may have moved since
  // the certificate and how far it may move in all; per self-collision pair the separation.
  mutable bool certified_ = false;
  mutable bool certified_on_ = false;  ///< the last full probe certified (backoff bookkeeping)
  mutable int skipped_ = 0, backoff_ = 0, wait_ = 0;
  mutable std::int64_t certified_steps_ = 0;
  mutable std::vector<geometry::Aabb> boxes_;
  using Bounds = Eigen::Matrix<double, Eigen::Dynamic, R::kDof>;
  Bounds body_bounds_, pair_bounds_;  ///< bodies x dof and pairs x dof swept-motion bounds
  mutable Eigen::VectorXd swept_, clear_, pair_clear_, pair_swept_;
  mutable std::vector<char> pair_exact_;
  mutable std::vector<geometry::Pose> cert_poses_;
};

}  // namespace ece::sensing

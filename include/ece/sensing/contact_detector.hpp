// ece/sensing/contact_detector.hpp — which contacts a configuration is in, and whether it is valid.
//
// Usage:
//   ece::sensing::ContactDetector<R> det(robot, scene, /*margin=*/1e-3);
//   if (det.touches(q)) ...;          // boolean, cheapest: any body near an obstacle
//   ece::belief::ContactList c; if (det.classify(q, c) == ContactStatus::Invalid) ...;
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
#include <limits>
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
  using Bounds = Eigen::Matrix<double, Eigen::Dynamic, R::kDof>;  ///< rows x dof swept bounds

  ContactDetector(const R& robot, const scene::Scene& scene, double margin)
      : robot_(&robot), scene_(&scene), margin_(margin) {
    poses_.resize(robot.bodies().size());
    contacts_.reserve(16);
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
    for (const auto& [a, c] : pairs)  // checked once here, not on every probe
      if (a < 0 || c < 0 || a >= nb || c >= nb)
        throw std::invalid_argument("ContactDetector: robot '" + std::string(robot.name()) +
                                    "' has a self-collision pair outside its bodies: (" +
                                    std::to_string(a) + ", " + std::to_string(c) + ")");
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
    body_rate_ = body_bounds_.rowwise().maxCoeff();
    pair_rate_ = pairs.empty() ? Eigen::VectorXd() : pair_bounds_.rowwise().maxCoeff().eval();
    boxes_.resize(robot.bodies().size());
    body_out_.assign(boxes_.size(), 0);
    pair_out_.assign(pairs.size(), 0);
  }

  const R& robot() const { return *robot_; }
  const scene::Scene& scene() const { return *scene_; }
  double margin() const { return margin_; }
  bool isSensor(int body) const { return sensor_[static_cast<std::size_t>(body)] != 0; }

  /// Joint limits and self-collision (FK into the scratch poses as a side effect).
  bool feasible(const Configuration& q) const {
    if (!robot::withinLimits(*robot_, q)) return false;
    robot_->bodyPoses(q, std::span<geometry::Pose>(poses_));
    return !selfCollidesAtCurrentPoses();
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
    certified_on_ = tracking_ = false;
    backoff_ = wait_ = skipped_ = 0;
  }

  /// probe(next) for the step dq that led to `next` along a motion (beginMotion() before its
  /// first step), with the same answer. A step that the swept-motion bounds prove cannot have
  /// brought any body within the margin of an obstacle, nor two bodies of a self-collision pair
  /// together, since the certificate is Free without FK (conservative advancement, Schwarzer,
  /// Saha & Latombe 2005); else only the bodies and pairs it no longer covers are queried, and
  /// a Free answer renews it.
  Probe probeStep(const Configuration& next, const Configuration& dq) const {
    if (!tracking_) {
      const Probe p = probe(next);
      if (p == Probe::Free) maybeCertify();
      return p;
    }
    travel_ += dq.cwiseAbs();  // every step counts toward the swept bounds
    travel_l1_ += dq.cwiseAbs().sum();
    if (!robot::withinLimits(*robot_, next)) return Probe::Infeasible;
    if (travel_l1_ < budget_ || !markExhausted()) {
      ++skipped_;
      ++certified_steps_;
      return Probe::Free;
    }
    const Probe p = probeExhausted(next);
    if (p == Probe::Free) maybeCertify();
    return p;
  }

  /// Steps probeStep answered from a certificate so far (tests).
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

  // scene::selfCollides with each body's box once per configuration, not once per pair (pairs
  // validated in the constructor); certify() reuses the boxes.
  bool selfCollidesAtCurrentPoses() const {
    const auto bodies = robot_->bodies();
    for (std::size_t b = 0; b < poses_.size(); ++b)
      boxes_[b] = geometry::aabb(bodies[b].shape, poses_[b]);
    for (const auto& [a, c] : robot_->selfCollisionPairs()) {
      const auto i = static_cast<std::size_t>(a), k = static_cast<std::size_t>(c);
      if (!boxes_[i].overlaps(boxes_[k])) continue;
      geometry::CollisionResult res;
      if (geometry::collide(bodies[i].shape, poses_[i], bodies[k].shape, poses_[k], {}, res))
        return true;
    }
    return false;
  }

  // The bounds are exact, and each separation they are held against is one no query overstates
  // (box gaps, the boolean kernel); kSlack (0.1 µm) covers rounding, orders above it.
  static constexpr double kSlack = 1e-7;

  // Where no step can be skipped (a sensor along a wall) certifying is pure cost: after one that
  // skipped nothing the next 1, 3, 7, 8 Free probes do not certify (speed only, never answers).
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

  // A certificate at the current poses and boxes. Within a motion the last one still bounds each
  // body's clearance by its own less what it swept since (travel_ counts every step): a body that
  // used less than half keeps the rest, no scene query. Pairs keep the larger of the rest and
  // their box gap; an exact separation (at cert_poses_) only when that runs out.
  void certify() const {
    const auto n = static_cast<Eigen::Index>(poses_.size());
    const auto& pairs = robot_->selfCollisionPairs();
    const auto np = static_cast<Eigen::Index>(pairs.size());
    if (!tracking_) {
      clear_.setConstant(n, -1.0);
      pair_clear_.setConstant(np, -1.0);
      travel_.setZero();
    }
    sweep(body_bounds_, swept_);
    for (Eigen::Index b = 0; b < n; ++b) {
      const double left = clear_[b] - swept_[b];
      clear_[b] =
          left >= 0.5 * clear_[b] && left > 0.0
              ? left
              : scene_->boxClearance(boxes_[static_cast<std::size_t>(b)]) - margin_ - kSlack;
    }
    sweep(pair_bounds_, pair_swept_);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto a = static_cast<std::size_t>(pairs[k].first);
      const auto c = static_cast<std::size_t>(pairs[k].second);
      const auto i = static_cast<Eigen::Index>(k);
      pair_clear_[i] = std::max(pair_clear_[i] - pair_swept_[i], boxes_[a].gap(boxes_[c]) - kSlack);
    }
    pair_exact_.assign(pairs.size(), 0);
    travel_.setZero();
    travel_l1_ = 0.0;
    swept_.setZero();
    pair_swept_.setZero();
    cert_poses_ = poses_;
    tracking_ = true;
    refreshBudget();
  }

  // The joint travel Σ_j |Δq_j| the certificate admits with one comparison per step: body b
  // sweeps at most rate_b (its largest bound) per unit of it, so below the least room / rate_b
  // every body and pair is clear. A body that cannot move (rate 0) needs a positive clearance.
  void refreshBudget() const {  // swept_ and pair_swept_ are those of travel_
    double room = std::numeric_limits<double>::infinity();
    auto limit = [&room](double clear, double swept, double rate) {
      const double left = clear - swept;
      if (rate > 0.0)
        room = std::min(room, left / rate);
      else if (!(left > 0.0))
        room = -std::numeric_limits<double>::infinity();
    };
    for (Eigen::Index b = 0; b < swept_.size(); ++b) limit(clear_[b], swept_[b], body_rate_[b]);
    for (Eigen::Index k = 0; k < pair_clear_.size(); ++k)
      limit(pair_clear_[k], pair_swept_[k], pair_rate_[k]);
    budget_ = travel_l1_ + room;
  }

  // Marks the bodies and pairs that may have used up their clearance (a pair gets one exact
  // separation first); false, with a new travel budget, when none has.
  bool markExhausted() const {
    sweep(body_bounds_, swept_);
    bool any = false;
    for (Eigen::Index b = 0; b < swept_.size(); ++b)
      any |= (body_out_[static_cast<std::size_t>(b)] = !(swept_[b] < clear_[b]));
    const auto& pairs = robot_->selfCollisionPairs();
    sweep(pair_bounds_, pair_swept_);
    for (Eigen::Index k = 0; k < pair_swept_.size(); ++k) {
      const auto u = static_cast<std::size_t>(k);
      pair_out_[u] = !(pair_swept_[k] < pair_clear_[k]);
      if (pair_out_[u] && !pair_exact_[u]) {
        pair_exact_[u] = 1;
        const double room =
            confirmedSeparation(static_cast<std::size_t>(pairs[u].first),
                                static_cast<std::size_t>(pairs[u].second), pair_swept_[k]);
        if (room >= 0.0) pair_clear_[k] = room - kSlack;
        pair_out_[u] = !(pair_swept_[k] < pair_clear_[k]);
      }
      any |= pair_out_[u];
    }
    if (!any) refreshBudget();
    return any;
  }

  // probe(q) with the marked bodies' and pairs' queries only (the rest are proven clear).
  Probe probeExhausted(const Configuration& q) const {
    robot_->bodyPoses(q, std::span<geometry::Pose>(poses_));
    const auto bodies = robot_->bodies();
    for (std::size_t b = 0; b < poses_.size(); ++b)
      boxes_[b] = geometry::aabb(bodies[b].shape, poses_[b]);
    const auto& pairs = robot_->selfCollisionPairs();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (!pair_out_[k]) continue;
      const auto a = static_cast<std::size_t>(pairs[k].first);
      const auto c = static_cast<std::size_t>(pairs[k].second);
      geometry::CollisionResult res;
      if (boxes_[a].overlaps(boxes_[c]) &&
          geometry::collide(bodies[a].shape, poses_[a], bodies[c].shape, poses_[c], {}, res))
        return Probe::Infeasible;
    }
    scene::ContactQuery query;
    query.enable_contact = false;
    query.security_margin = margin_;
    query.stop_at_first = true;
    const std::span<const geometry::Pose> poses(poses_);
    for (std::size_t b = 0; b < poses.size(); ++b) {
      if (!body_out_[b]) continue;
      contacts_.clear();
      if (scene::collideBodies(*scene_, bodies.subspan(b, 1), poses.subspan(b, 1), query,
                               contacts_))
        return Probe::Touch;
    }
    return Probe::Free;
  }

  // What each row of bounds (body or pair) swept over travel_: Eigen's dynamic-size product was
  // a seventh of ConCERRT's time here, a loop over the fixed joint count is not.
  void sweep(const Bounds& bounds, Eigen::VectorXd& out) const {
    out.resize(bounds.rows());
    for (Eigen::Index r = 0; r < bounds.rows(); ++r) {
      double s = 0.0;
      for (int j = 0; j < R::kDof; ++j) s += bounds(r, j) * travel_[j];
      out[r] = s;
    }
  }

  // A separation of bodies a and c at cert_poses_ that the boolean kernel confirms (a GJK
  // distance may overstate one), or -1: most of the distance first, so a pair whose boxes
  // overlap (the long diagonal capsules) lasts many steps; else twice what it swept.
  double confirmedSeparation(std::size_t a, std::size_t c, double swept) const {
    const auto& A = robot_->bodies()[a].shape;
    const auto& C = robot_->bodies()[c].shape;
    geometry::DistanceResult d;
    const double far = 0.9 * geometry::distance(A, cert_poses_[a], C, cert_poses_[c], {false}, d);
    for (const double room : {far, 2.0 * swept + margin_}) {
      if (!(room > swept)) continue;
      geometry::CollisionResult hit;
      if (!geometry::collide(A, cert_poses_[a], C, cert_poses_[c], {false, room}, hit)) return room;
    }
    return -1.0;
  }

  const R* robot_;
  const scene::Scene* scene_;
  double margin_;
  std::vector<char> sensor_;
  mutable std::vector<geometry::Pose> poses_;
  mutable std::vector<geometry::Aabb> boxes_;  ///< of poses_, after feasible() and probeStep
  mutable std::vector<scene::BodyContact> contacts_;
  // The free-motion certificate (probeStep): per body and pair a clearance and what it swept
  // over the joint travel since the certificate (per joint and summed).
  mutable bool certified_on_ = false;  ///< the last Free probe certified (backoff bookkeeping)
  mutable bool tracking_ = false;      ///< a certificate of this motion exists
  mutable int skipped_ = 0, backoff_ = 0, wait_ = 0;
  mutable std::int64_t certified_steps_ = 0;
  Bounds body_bounds_, pair_bounds_;       ///< bodies x dof and pairs x dof swept-motion bounds
  Eigen::VectorXd body_rate_, pair_rate_;  ///< their row maxima
  mutable Configuration travel_ = Configuration::Zero();
  mutable double travel_l1_ = 0.0, budget_ = 0.0;
  mutable Eigen::VectorXd swept_, clear_, pair_clear_, pair_swept_;
  mutable std::vector<char> pair_exact_, body_out_, pair_out_;  ///< out: may have used it up
  mutable std::vector<geometry::Pose> cert_poses_;
};

}  // namespace ece::sensing

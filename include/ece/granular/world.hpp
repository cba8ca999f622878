// ece/granular/world.hpp — rigid-sphere DEM world: grains, static/kinematic half-spaces and boxes.
//
// Usage:
//   ece::granular::World w({.rule = ece::granular::CombineRule::PyBullet});
//   int ball = w.addMaterial(ece::granular::tennisBall(0.18));
//   int wood = w.addMaterial(ece::granular::rigidSurface("table"));
//   w.addHalfSpace({0, 0, 0}, {0, 0, 1}, wood);  // table z >= 0 is free space
//   w.addGrain({0, 0, 0.1}, 0.027, ball);
//   w.finalize();                                // pair table, dt, COR calibration
//   w.advance(1.0);                              // simulate one second
//
// Model (docs/granular.md): Hertz normal force with calibrated damping (contact.hpp), Mindlin
// tangential spring with history capped by Coulomb friction, rolling and spinning springs with
// sliders (EPSD/SDS form), velocity Verlet. Contact history lives in two generation-stamped
// hash tables (contact_table.hpp). Broad phase: a Verlet neighbour list (pairs closer than
// r_i + r_j + skin), rebuilt only when some grain moved more than skin/2 since the last build,
// by all pairs or, above options.grid_threshold grains, a uniform cell grid; the list is kept
// in (i, j) order, so forces sum in the same order as an all-pairs sweep. Bodies are culled by
// their world bounding box. Steps allocate nothing once the world is finalised (the list may
// grow on a rebuild).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ece/core/config.hpp"
#include "ece/geometry/shapes.hpp"
#include "ece/granular/clump.hpp"
#include "ece/granular/contact.hpp"
#include "ece/granular/contact_table.hpp"
#include "ece/granular/material.hpp"

namespace ece::granular {

using geometry::Mat3;
using geometry::Vec3;

/// One grain: a rigid sphere with its dynamic state (geometry::Sphere is only the shape).
struct Grain {
  Vec3 x = Vec3::Zero();  ///< centre
  Vec3 v = Vec3::Zero();  ///< linear velocity
  Vec3 w = Vec3::Zero();  ///< angular velocity
  double radius = 0.0;
  double mass = 0.0;
  double inertia = 0.0;  ///< kappa m r^2; for a clump member: its clump's contact figures
  int material = 0;
  int clump = -1;  ///< owning clump, or -1 for a free sphere
};

/// A rigid multi-sphere body (clump.hpp). Its members are grains [first, first + count) whose
/// pose and velocity World sets from the clump's; they carry the clump's mass (and smallest
/// principal moment) so that contact damping sees the body that is hit. State: centre of mass,
/// orientation, and angular momentum about the centre in the world frame (conserved exactly
/// when no torque acts; omega follows from it).
struct Clump {
  Vec3 x = Vec3::Zero();  ///< centre of mass
  Vec3 v = Vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< principal frame -> world
  Vec3 L = Vec3::Zero();                                  ///< angular momentum, world frame
  Vec3 w = Vec3::Zero();                                  ///< angular velocity, world frame
  double mass = 0.0;
  Vec3 inertia = Vec3::Zero();  ///< principal moments
  int first = 0, count = 0;
  int material = 0;
  double bound = 0.0;  ///< every member sphere lies within this distance of x (body culling)
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();  ///< last step, torque about x
};

enum class BodyKind { HalfSpace, Box };

/// A static or kinematic body. Half-space: solid where (x - center) . normal < 0.
/// Box: solid |R^T (x - center)| <= half_extents componentwise.
struct Body {
  BodyKind kind = BodyKind::Box;
  int material = 0;
  bool enabled = true;
  bool kinematic = false;
  Vec3 center = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 half_extents = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 velocity = Vec3::Zero();          ///< of `center` (kinematic bodies)
  Vec3 angular_velocity = Vec3::Zero();  ///< about `center`
  Vec3 force = Vec3::Zero();             ///< force the spheres exerted on it in the last step
  int contacts = 0;                      ///< sphere contacts in the last step
  std::string name;
};

/// One grain-body contact force of the last force pass (kept only while recording).
struct GrainBodyForce {
  int grain = 0, body = 0;
  Vec3 force = Vec3::Zero();  ///< the body's force on the grain
};

struct WorldOptions {
  CombineRule rule = CombineRule::Physical;
  Vec3 gravity = Vec3(0, 0, -9.81);
  double dt = 0.0;                  ///< 0: dt = min(0.2 t_Rayleigh, t_c / 50) (autoTimeStep)
  double max_impact_speed = 2.5;    ///< for the dt rule [m/s]
  double calibration_speed = 1.0;   ///< impact speed of the COR calibration collision [m/s]
  double rolling_damping = 0.3;     ///< rolling/spinning dashpot as a fraction of critical
  double tangential_damping = 1.0;  ///< scales the Hertz-consistent tangential dashpot
  /// Bullet-style velocity damping: v *= (1 - d)^dt each step (PyBullet default 0.04).
  double linear_damping = 0.0;
  double angular_damping = 0.0;
  int grid_threshold = 100;    ///< build the neighbour list by a cell grid above this many grains
  double neighbor_skin = 0.2;  ///< Verlet skin as a fraction of the largest sphere radius
};

class World {
 public:
  explicit World(WorldOptions options = {}) : opt_(std::move(options)) {}

  int addMaterial(const Material& m);
  int addGrain(const Vec3& x, double radius, int material, const Vec3& v = Vec3::Zero(),
               const Vec3& w = Vec3::Zero());
  /// A rigid clump with its centre of mass at x, principal frame turned by q; w in world frame.
  int addClump(const ClumpModel& model, int material, const Vec3& x,
               const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity(),
               const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero());
  int addHalfSpace(const Vec3& point, const Vec3& normal, int material, std::string name = {});
  int addBox(const Vec3& center, const Mat3& rotation, const Vec3& half_extents, int material,
             bool kinematic = false, std::string name = {});
  /// Pose and velocity of a kinematic body for the next step.
  void setKinematicState(int body, const Vec3& center, const Mat3& rotation, const Vec3& velocity,
                         const Vec3& angular_velocity);
  void setEnabled(int body, bool enabled) {
    bodies_.at(static_cast<std::size_t>(body)).enabled = enabled;
  }

  /// Builds the pair table, picks dt and calibrates the damping of every sphere-bearing pair.
  /// Called by step() if needed; spheres of new materials cannot be added afterwards.
  void finalize();
  void step();
  void advance(double duration);

  double dt() const { return dt_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  const WorldOptions& options() const { return opt_; }
  /// Clump members' velocities after a step are written on the first read (here or maxSpeed):
  /// the next step sets them again before any contact needs them. So one World must not be read
  /// from two threads at once.
  std::vector<Grain>& grains() {
    syncMemberVelocities();
    return grains_;
  }
  const std::vector<Grain>& grains() const {
    syncMemberVelocities();
    return grains_;
  }
  const std::vector<Clump>& clumps() const { return clumps_; }
  Clump& clump(int c) { return clumps_.at(static_cast<std::size_t>(c)); }
  /// Call after editing a clump's x, v, q or L by hand: moves its members and sets omega.
  void syncClump(int c);
  Body& body(int i) { return bodies_.at(static_cast<std::size_t>(i)); }
  const Body& body(int i) const { return bodies_.at(static_cast<std::size_t>(i)); }
  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  const Material& material(int i) const { return materials_.at(static_cast<std::size_t>(i)); }
  int materialCount() const { return static_cast<int>(materials_.size()); }
  const PairParams& pair(int a, int b) const {
    return pairs_.at(static_cast<std::size_t>(a * static_cast<int>(materials_.size()) + b));
  }
  /// Pairs that carry a sphere and were calibrated, as (material a, material b).
  const std::vector<std::pair<int, int>>& calibratedPairs() const { return calibrated_; }

  double kineticEnergy() const;  ///< free spheres and clumps (members are not counted twice)
  double maxSpeed() const;
  std::size_t contactCount() const { return prev_.size(); }
  long newContacts() const { return new_contacts_; }   ///< contacts begun since construction
  long neighborRebuilds() const { return rebuilds_; }  ///< Verlet list builds so far

  /// For observers (force_field.hpp): while on, each force pass also keeps every grain's sum of
  /// grain-grain contact forces and the list of grain-body contact forces, split by source,
  /// which the total force cannot give back. Only extra copies are written: the stepped state
  /// is bit for bit the same either way.
  void recordContactForces(bool on) { record_ = on; }
  const std::vector<Vec3>& grainPairForces() const { return pair_force_; }
  const std::vector<GrainBodyForce>& bodyContactForces() const { return body_log_; }
  /// Total force on grain i from the last force pass, gravity included.
  const Vec3& grainForce(int i) const { return force_.at(static_cast<std::size_t>(i)); }

 private:
  void resolve(int i, const Vec3& n, double delta, double a_i, const Vec3& v_other,
               const Vec3& w_other, double r_star, int j, const PairParams& p, std::uint64_t key,
               Vec3& force, Vec3& torque_i, Vec3& couple);
  ContactState& contactState(int i, int j, std::uint64_t key);
  void rollAndSpin(ContactState& st, const PairParams& p, const Vec3& n, const Vec3& w_rel,
                   double r_star, double fn, double sq, double q4, Vec3& couple) const;
  void grainGrain(int i, int j);
  void grainBody(int i, int b);
  void computeForces();
  void growTables(std::size_t capacity);
  void allPairs();
  void gridPairs();
  bool neighborsStale() const;
  void clumpForces();
  void clumpKick(Clump& c, double h);
  void clumpDrift(int c);
  void syncClumpVelocities(int c);
  void syncMemberVelocities() const;
  const std::vector<int>& freeGrains();
  void cullBodies();
  void buildNeighbors();

  WorldOptions opt_;
  std::vector<Material> materials_;
  std::vector<PairParams> pairs_;
  std::vector<std::pair<int, int>> calibrated_;
  mutable std::vector<Grain> grains_;  // mutable: members' velocities are set lazily (grains())
  mutable bool members_stale_ = false;
  std::vector<Body> bodies_;
  std::vector<Clump> clumps_;
  std::vector<Vec3> offset_;  // member centre in its clump's principal frame, per grain
  std::vector<Vec3> force_, torque_;
  ContactTable prev_, cur_;
  // cell grid and Verlet neighbour list (pairs i < j, sorted; positions at the last build)
  std::vector<int> cell_start_, cell_items_, sphere_cell_;
  std::vector<std::pair<int, int>> nbr_;
  std::vector<Vec3> x_ref_;
  double skin_ = 0.0;
  long rebuilds_ = 0;
  // This step's enabled bodies with their world boxes (culling, world_step.hpp), and per clump
  // the ones its bounding sphere can reach, as [clump_near_start_[c], clump_near_start_[c + 1]).
  struct CullBody {
    int body = 0;
    bool half_space = false;
    geometry::Aabb box;
  };
  std::vector<CullBody> cull_;
  std::vector<int> clump_near_, clump_near_start_;
  std::vector<double> body_reach_;  // radius of each box about its centre (grainBody)
  // The members' arms R * offset and each clump's R from the last full syncClump, reused by the
  // velocity-only sync after the second kick when q is unchanged (world_clump.hpp).
  std::vector<Vec3> arm_;
  std::vector<Mat3> clump_rot_;
  std::vector<int> free_;                // freeGrains(): indices of the grains outside clumps
  std::size_t members_ = 0;              // and how many are clump members
  std::vector<Eigen::Vector4d> unit_q_;  // a q per clump that normalising leaves bit for bit
  bool finalized_ = false;
  bool forces_valid_ = false;
  double dt_ = 0.0, time_ = 0.0;
  double lin_factor_ = 1.0, ang_factor_ = 1.0;
  long steps_ = 0, new_contacts_ = 0;
  bool record_ = false;
  std::vector<Vec3> pair_force_;          // while recording: grain-grain force sum per grain
  std::vector<GrainBodyForce> body_log_;  // while recording: this pass's grain-body contacts
};

}  // namespace ece::granular

// Header-only: the members' bodies follow. Compiled (ECE_COMPILED_LIBRARY): ece::core holds
// them (src/core/granular.cpp), so a unit that steps a world does not compile the stepper.
#ifndef ECE_COMPILED_LIBRARY
#include "ece/granular/detail/neighbors_impl.hpp"
#include "ece/granular/detail/world_clump.hpp"
#include "ece/granular/detail/world_contact.hpp"
#include "ece/granular/detail/world_setup.hpp"
#include "ece/granular/detail/world_step.hpp"
#endif

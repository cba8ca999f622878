// ece/granular/pile.hpp — scenes of §7 (table, wall, corners) and random pile building.
//
// Usage:
//   std::mt19937_64 rng(seed);
//   ece::granular::PileSpec spec{.balls = 15, .layout = ece::granular::Layout::Wall};
//   ece::granular::PileScene s = ece::granular::buildScene(world, spec, surface_material);
//   ece::granular::buildPile(world, s, spec, ball_material, rng);  // drop, settle, remove frame,
//                                                                  // settle
//
// Layout in the xy plane: the square frame of side 0.77 N + 11.15 cm (§7) occupies
// [0, s] x [0, s] on the table z = 0. Walls: `wall` (180 deg) is the box x < 0; `corner90` is
// x < 0 and y < 0 (the pile sits in the concave corner); `corner270` is the block
// x < 0 and y < 0 jointly (the pile touches its convex corner at the origin). The hand
// approaches toward the wall or along the corner bisector (PileScene::approach).
#pragma once

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/granular/world.hpp"

namespace ece::granular {

enum class Layout { Free, Wall, Corner270, Corner90 };

inline const char* toString(Layout l) {
  switch (l) {
    case Layout::Free:
      return "none";
    case Layout::Wall:
      return "wall180";
    case Layout::Corner270:
      return "corner270";
    case Layout::Corner90:
      return "corner90";
  }
  return "?";
}

struct PileSpec {
  int balls = 15;
  double radius = 0.027;
  Layout layout = Layout::Free;
  bool diagonal_approach = false;  ///< approach along the corner bisector direction (H3)
  double frame_height = 0.3;
  double settle_speed = 0.01;  ///< settled when every ball is slower than this [m/s]
  double max_settle = 3.0;     ///< [s] per settling phase
};

/// §7 frame side in metres for N objects: (0.77 N + 11.15) cm.
inline double frameSide(int n) {
  return (0.77 * n + 11.15) / 100.0;
}

struct PileScene {
  double side = 0.0;
  std::vector<int> frame;  ///< frame boxes (disabled after building)
  std::vector<int> walls;  ///< static walls of the layout
  int table = -1;
  Vec3 center = Vec3::Zero();     ///< frame centre on the table
  Vec3 approach = Vec3::UnitX();  ///< hand motion direction (unit, horizontal)
  double settle_time_1 = 0.0, settle_time_2 = 0.0;
};

inline PileScene buildScene(World& w, const PileSpec& spec, int surface_material) {
  if (spec.balls < 1) throw std::invalid_argument("pile: balls = " + std::to_string(spec.balls));
  PileScene s;
  s.side = frameSide(spec.balls);
  const double L = s.side, t = 0.01, H = spec.frame_height;
  s.center = Vec3(L / 2, L / 2, 0);
  s.table = w.addHalfSpace(Vec3::Zero(), Vec3::UnitZ(), surface_material, "table");
  const Mat3 I = Mat3::Identity();
  s.frame.push_back(w.addBox(Vec3(-t / 2, L / 2, H / 2), I, Vec3(t / 2, L / 2 + t, H / 2),
                             surface_material, false, "frame_x0"));
  s.frame.push_back(w.addBox(Vec3(L + t / 2, L / 2, H / 2), I, Vec3(t / 2, L / 2 + t, H / 2),
                             surface_material, false, "frame_x1"));
  s.frame.push_back(w.addBox(Vec3(L / 2, -t / 2, H / 2), I, Vec3(L / 2 + t, t / 2, H / 2),
                             surface_material, false, "frame_y0"));
  s.frame.push_back(w.addBox(Vec3(L / 2, L + t / 2, H / 2), I, Vec3(L / 2 + t, t / 2, H / 2),
                             surface_material, false, "frame_y1"));
  const double B = 1.0, T = 0.1, WH = 0.2;  // wall extent, thickness, height
  switch (spec.layout) {
    case Layout::Free:
      break;
    case Layout::Wall:
      s.walls.push_back(w.addBox(Vec3(-T / 2, L / 2, WH / 2), I, Vec3(T / 2, B, WH / 2),
                                 surface_material, false, "wall"));
      break;
    case Layout::Corner90:
      s.walls.push_back(w.addBox(Vec3(-T / 2, B / 2 - T, WH / 2), I, Vec3(T / 2, B / 2, WH / 2),
                                 surface_material, false, "wall_x"));
      s.walls.push_back(w.addBox(Vec3(B / 2 - T, -T / 2, WH / 2), I, Vec3(B / 2, T / 2, WH / 2),
                                 surface_material, false, "wall_y"));
      break;
    case Layout::Corner270:
      s.walls.push_back(w.addBox(Vec3(-B / 2, -B / 2, WH / 2), I, Vec3(B / 2, B / 2, WH / 2),
                                 surface_material, false, "block"));
      break;
  }
  // The hand pushes toward the wall (180 deg) or along the corner bisector into the corner.
  const bool diag =
      spec.layout == Layout::Corner90 || spec.layout == Layout::Corner270 || spec.diagonal_approach;
  s.approach = diag ? Vec3(-1, -1, 0).normalized() : Vec3(-1, 0, 0);
  return s;
}

/// Settles until every ball is slower than spec.settle_speed (after at least 0.3 s) or max_settle.
inline double settle(World& w, const PileSpec& spec) {
  const double t0 = w.time();
  const long check = std::max(1L, std::lround(0.01 / w.dt()));
  for (long k = 0;; ++k) {
    w.step();
    if (k % check == 0 && w.time() - t0 > 0.3 && w.maxSpeed() < spec.settle_speed) break;
    if (w.time() - t0 > spec.max_settle) break;
  }
  return w.time() - t0;
}

/// Random non-overlapping start positions inside the frame, stacked in a column (§7: "dropping
/// the objects into a cube-like frame"); all draws come from `rng`.
inline std::vector<Vec3> dropPositions(const PileSpec& spec, double side, std::mt19937_64& rng) {
  const double r = spec.radius, gap = 0.002;
  if (side < 2 * r + 2 * gap) throw std::invalid_argument("pile: frame smaller than a ball");
  std::uniform_real_distribution<double> u(r + gap, side - r - gap);
  std::vector<Vec3> xs;
  double top = r + 0.01 +
               2 * r * std::ceil(spec.balls * 4 * r * r / ((side - 2 * r) * (side - 2 * r)) * 2.0);
  while (static_cast<int>(xs.size()) < spec.balls) {
    bool placed = false;
    for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
      std::uniform_real_distribution<double> uz(r + 0.01, top);
      const Vec3 x(u(rng), u(rng), uz(rng));
      bool ok = true;
      for (const Vec3& y : xs) ok = ok && (x - y).squaredNorm() > (2 * r + gap) * (2 * r + gap);
      if (ok) {
        xs.push_back(x);
        placed = true;
      }
    }
    if (!placed) top += 2 * r;
  }
  return xs;
}

/// Drops the balls, settles, removes the frame, settles again (§7 protocol).
inline void buildPile(World& w, PileScene& scene, const PileSpec& spec, int ballMaterial,
                      std::mt19937_64& rng) {
  for (const Vec3& x : dropPositions(spec, scene.side, rng))
    w.addGrain(x, spec.radius, ballMaterial);
  scene.settle_time_1 = settle(w, spec);
  for (int f : scene.frame) w.setEnabled(f, false);
  scene.settle_time_2 = settle(w, spec);
}

}  // namespace ece::granular

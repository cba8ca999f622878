// ece/granular/clump_presets.hpp — clumps approximating true solids (cylinder, spheroid), the
// paper's object set (§7 table) and the measured shape error of each approximation.
//
// Usage:
//   ece::granular::ObjectPreset lime = ece::granular::limePreset();
//   ece::granular::ShapeError err = ece::granular::shapeError(lime.shape, lime.solid);
//   ece::granular::ClumpModel m = ece::granular::makeClump(lime.shape, lime.mass, "lime");
//
// Every generated ball is inscribed in its solid (radius = distance of its centre to the
// surface, or a stated gap inside it), so the union U lies inside the solid S and the Hausdorff
// distance of the two sets is max over the surface of S of the distance to U, which the union of
// balls gives exactly: min_i(|p - c_i| - r_i). shapeError samples the surface densely.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ece/granular/clump.hpp"
#include "ece/granular/material.hpp"

namespace ece::granular {

/// The true solid a clump stands for, symmetric about its own z axis and centred at 0.
struct Solid {
  enum class Kind { Cylinder, Spheroid } kind = Kind::Cylinder;
  double radius = 0.0;       ///< cylinder radius or equatorial semi-axis a [m]
  double half_height = 0.0;  ///< cylinder h/2 or polar semi-axis c [m]

  double volume() const {
    const double r = radius, c = half_height;
    return kind == Kind::Cylinder ? std::numbers::pi * r * r * 2 * c
                                  : 4.0 / 3.0 * std::numbers::pi * r * r * c;
  }
  /// Principal moments (x, y, z) of the homogeneous solid of this mass.
  Vec3 inertia(double mass) const {
    const double r = radius, c = half_height;
    if (kind == Kind::Cylinder) {
      const double ix = mass * (3 * r * r + 4 * c * c) / 12.0;
      return {ix, ix, 0.5 * mass * r * r};
    }
    const double ix = mass * (r * r + c * c) / 5.0;
    return {ix, ix, 0.4 * mass * r * r};
  }
  /// Surface points: n_around azimuths by n_along meridian steps (plus caps for a cylinder).
  std::vector<Vec3> surfaceSamples(int n_around = 360, int n_along = 180) const {
    std::vector<Vec3> p;
    for (int i = 0; i < n_around; ++i) {
      const double t = 2 * std::numbers::pi * i / n_around, ct = std::cos(t), st = std::sin(t);
      for (int k = 0; k <= n_along; ++k) {
        const double u = static_cast<double>(k) / n_along;
        if (kind == Kind::Cylinder) {
          p.emplace_back(radius * ct, radius * st, half_height * (2 * u - 1));
          for (double z : {-half_height, half_height})
            p.emplace_back(radius * u * ct, radius * u * st, z);
        } else {
          const double f = std::numbers::pi * u;
          p.emplace_back(radius * std::sin(f) * ct, radius * std::sin(f) * st,
                         half_height * std::cos(f));
        }
      }
    }
    return p;
  }
};

/// How far a clump is from its solid (all lengths in metres).
struct ShapeError {
  int spheres = 0;
  double volume_error = 0.0;   ///< (V_union - V_solid) / V_solid
  double inertia_error = 0.0;  ///< max over principal moments of |I_clump / I_solid - 1|, same mass
  double hausdorff = 0.0;      ///< max over the solid's surface of the distance to the union
  double mean_gap = 0.0;       ///< mean of that distance over the surface samples
  double protrusion = 0.0;     ///< max over balls of r_i - dist(c_i, surface); 0 when inscribed
};

inline ShapeError shapeError(const ClumpShape& s, const Solid& solid, int resolution = 400) {
  const MassProperties mp = unionMassProperties(s, resolution);
  ShapeError e;
  e.spheres = static_cast<int>(s.radii.size());
  e.volume_error = mp.volume / solid.volume() - 1.0;
  // Compare the moments about the solid's axes: the presets are symmetric about z, so the
  // union's tensor is diagonal there up to the quadrature error.
  const Vec3 ref = solid.inertia(1.0);
  const Vec3 got = mp.inertia.diagonal() / mp.volume;
  for (int k = 0; k < 3; ++k)
    e.inertia_error = std::max(e.inertia_error, std::abs(got[k] / ref[k] - 1));
  const std::vector<Vec3> pts = solid.surfaceSamples();
  std::vector<double> to_surface(s.radii.size(), 1e300);
  for (const Vec3& p : pts) {
    double d = 1e300;
    for (std::size_t i = 0; i < s.radii.size(); ++i) {
      const double c = (p - s.centers[i]).norm();
      d = std::min(d, c - s.radii[i]);
      to_surface[i] = std::min(to_surface[i], c);
    }
    d = std::max(d, 0.0);
    e.hausdorff = std::max(e.hausdorff, d);
    e.mean_gap += d;
  }
  e.mean_gap /= static_cast<double>(pts.size());
  for (std::size_t i = 0; i < s.radii.size(); ++i)
    e.protrusion = std::max(e.protrusion, s.radii[i] - to_surface[i]);
  return e;
}

namespace detail {
/// Distance from (rho, z) in a meridian plane to the ellipse (a sin t, c cos t), by dense
/// sampling (spacing < 2e-4 of the perimeter; the minimum is flat, so the error is second order).
inline double ellipseDistance(double a, double c, double rho, double z) {
  double d = 1e300;
  const int n = 20000;
  for (int k = 0; k <= n; ++k) {
    const double t = std::numbers::pi * k / n;
    d = std::min(d, std::hypot(a * std::sin(t) - rho, c * std::cos(t) - z));
  }
  return d;
}
}  // namespace detail

/// Cylinder of radius r and height h along z: a core of balls of radius min(r, h/2) on the axis
/// (a circular cross-section, so a lying cylinder rolls smoothly), plus at each end a ring of
/// rim_count balls of radius rim_radius whose bottoms lie in the end face (it stands on them).
/// The rim balls touch the side from inside, never beyond the core's circle, so a lying cylinder
/// rolls on a round section without bumps (its height over the floor never rises).
inline ClumpShape cylinderClump(double r, double h, double rim_radius, int rim_count) {
  if (!(r > 0 && h > 0 && rim_radius > 0 && rim_radius < 0.5 * h && rim_radius < 0.5 * r &&
        rim_count >= 3 && rim_count <= 1000))
    throw std::invalid_argument("cylinderClump: r " + std::to_string(r) + ", h " +
                                std::to_string(h) + ", rim " + std::to_string(rim_radius));
  ClumpShape s;
  const double rc = std::min(r, 0.5 * h), span = 0.5 * h - rc;
  const int n = span > 0 ? static_cast<int>(std::ceil(2 * span / (0.25 * rc) - 1e-9)) + 1 : 1;
  for (int k = 0; k < n; ++k) {
    s.centers.emplace_back(0, 0, n == 1 ? 0.0 : -span + 2 * span * k / (n - 1));
    s.radii.push_back(rc);
  }
  const double ring = r - rim_radius;
  for (double z : {-(0.5 * h - rim_radius), 0.5 * h - rim_radius})
    for (int k = 0; k < rim_count; ++k) {
      const double t = 2 * std::numbers::pi * k / rim_count;
      s.centers.emplace_back(ring * std::cos(t), ring * std::sin(t), z);
      s.radii.push_back(rim_radius);
    }
  return s;
}

/// Spheroid with equatorial semi-axis a and polar semi-axis c (along z), balls inscribed.
/// Prolate (c > a): `count` balls on the axis up to the evolute tip c - a^2/c. Oblate or sphere:
/// one ball at the centre and a ring of `count` balls in the equator at a - c^2/a (where the
/// inscribed ball first reaches the equator).
inline ClumpShape spheroidClump(double a, double c, int count) {
  if (!(a > 0 && c > 0 && count >= 1 && count <= 1000))
    throw std::invalid_argument("spheroidClump: a " + std::to_string(a) + ", c " +
                                std::to_string(c) + ", count " + std::to_string(count));
  ClumpShape s;
  const double margin = 1e-7;  // > the sampling error of ellipseDistance
  auto add = [&](const Vec3& p) {
    s.centers.push_back(p);
    s.radii.push_back(detail::ellipseDistance(a, c, std::hypot(p.x(), p.y()), p.z()) - margin);
  };
  if (c > a) {
    const double zmax = c - a * a / c;
    for (int k = 0; k < count; ++k)
      add({0, 0, count == 1 ? 0.0 : -zmax + 2 * zmax * k / (count - 1)});
  } else {
    add(Vec3::Zero());
    const double rho = a - c * c / a;
    if (rho > 0)
      for (int k = 0; k < count; ++k) {
        const double t = 2 * std::numbers::pi * k / count;
        add({rho * std::cos(t), rho * std::sin(t), 0});
      }
  }
  return s;
}

/// One object kind of the paper's table: its clump, the solid it stands for and its mass.
struct ObjectPreset {
  std::string name;
  ClumpShape shape;
  Solid solid;
  double mass = 0.0;  ///< [kg]
};

/// Cylinder, 45 g, r 20 mm, h 50 mm: 3 core balls + 2 rings of 16 rim balls (r 6 mm); of the
/// variants tried (rim r 4-9 mm, 10-18 per ring, 1-2 rings per end) the best volume error per
/// ball; the corner torus a ring of balls cannot fill is what is left (docs/granular.md).
inline ObjectPreset cylinderPreset() {
  return {"cylinder",
          cylinderClump(0.020, 0.050, 0.006, 16),
          {Solid::Kind::Cylinder, 0.020, 0.025},
          0.045};
}

/// Apple, 168 g, oblate: the table's r = 70 mm is read as the width (a = 35 mm) and h = 64 mm as
/// the height (c = 32 mm); a = 70 mm would give 0.26 g/cm^3, a = 35 mm 1.02 g/cm^3. 1 + 6 balls.
inline ObjectPreset applePreset() {
  return {"apple", spheroidClump(0.035, 0.032, 6), {Solid::Kind::Spheroid, 0.035, 0.032}, 0.168};
}

/// Lime (net bag), 87 g, prolate: width 49 mm (a = 24.5 mm; "r" read as for the apple, the only
/// reading under which the lime is prolate), h = 68 mm (c = 34 mm). 5 balls on the axis.
inline ObjectPreset limePreset() {
  return {"lime", spheroidClump(0.0245, 0.034, 5), {Solid::Kind::Spheroid, 0.0245, 0.034}, 0.087};
}

/// Tennis ball, 60 g, r 27 mm: one ball, simulated as a plain grain (the sphere fast path).
inline ObjectPreset tennisBallPreset(double mass = 0.060) {
  return {"tennis_ball", {{Vec3::Zero()}, {0.027}}, {Solid::Kind::Spheroid, 0.027, 0.027}, mass};
}

inline ObjectPreset objectPreset(const std::string& name) {
  if (name == "cylinder") return cylinderPreset();
  if (name == "apple") return applePreset();
  if (name == "lime") return limePreset();
  if (name == "tennis_ball") return tennisBallPreset();
  throw std::invalid_argument("unknown object preset '" + name +
                              "' (cylinder, apple, lime, tennis_ball)");
}

/// Material of an object kind (orders, the H2 cylinders): the study's 60 g ball parameters for
/// every kind (COR 0.72, friction 0.5, Bullet rolling/spinning 0.001); a clump's own mass decides
/// its inertia, a single ball's density is set from the preset's mass.
inline Material orderMaterial(const ObjectPreset& o) {
  Material m = tennisBall(0.06);
  m.name = o.name;
  if (o.shape.radii.size() == 1) {
    const double r = o.shape.radii[0];
    m.density = o.mass / (4.0 / 3.0 * std::numbers::pi * r * r * r);
  }
  return m;
}

}  // namespace ece::granular

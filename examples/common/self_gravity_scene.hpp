// Helpers shared by the self-gravity test scenes (examples/plummer_3d,
// evrard_3d, cold_collapse_3d): an isolated system of radius R at the centre of a
// closed (non-periodic) cubic box, Newton's G in the run's internal units,
// isotropic random directions, dark-matter particle data, and the shift to the
// centre-of-mass frame.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "scene_support.hpp"
#include "units/physical_constants_cgs.hpp"

namespace sphs::scene_support {

// An InternalUnitSystem key in cgs; unset keys are 1 (the schema's defaults: cgs),
// also for callers that bypass the schema, such as tests.
inline double internal_unit(const SceneParameters& p, const char* key) {
  return p.is_set("InternalUnitSystem", key) ? p.get_double("InternalUnitSystem", key) : 1.0;
}

// G in internal units, G_cgs M_u T_u^2 / L_u^3 with T_u = L_u / V_u. The scenes read it so that a
// system built to be in equilibrium is in equilibrium for the G the gravity solver uses, in any
// unit system; the examples' params.yml choose UnitMass_in_cgs = 1 / G_cgs (length 1 cm, velocity 1
// cm/s), which makes G = 1.
inline double newton_G_internal(const SceneParameters& p) {
  const double mass = internal_unit(p, "UnitMass_in_cgs");
  const double length = internal_unit(p, "UnitLength_in_cgs");
  const double velocity = internal_unit(p, "UnitVelocity_in_cgs");
  return cgs::newton_G * mass / (length * velocity * velocity);
}

// Scene:particles as a count >= minimum (the schema range says the same; this
// guards callers that bypass the schema, such as tests).
inline long long particle_count(const SceneParameters& p, long long minimum) {
  const long long n = p.get_int("Scene", "particles");
  if (n < minimum) throw InputError("Scene:particles must be >= " + std::to_string(minimum));
  return n;
}

// The closed cubic box holding a system of outer radius `radius` at its centre:
// side Scene:box_size, or `automatic_radii` radii when that key is 0. A closed box
// refuses particles outside it, so a side that does not hold the sphere is an error.
inline Box isolated_box(const SceneParameters& p, double radius, double automatic_radii) {
  const double given = p.get_double("Scene", "box_size");
  const double side = given > 0 ? given : automatic_radii * radius;
  if (!(side > 2.0 * radius)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "Scene:box_size: %.6g does not hold the system (diameter %.6g)", side,
                  2.0 * radius);
    throw InputError(text);
  }
  Box box;
  box.dimension = 3;
  box.size = {side, side, side};
  box.periodic = false;
  return box;
}

inline Point box_centre(const Box& box) {
  return {0.5 * box.size[0], 0.5 * box.size[1], 0.5 * box.size[2]};
}

// A unit vector uniform on the sphere: cos(theta) uniform in [-1, 1), phi in [0, 2 pi)
// (Archimedes: equal z-slabs of the sphere have equal areas).
inline Point random_direction(std::mt19937_64& rng) {
  const double z = 2.0 * unit_random(rng) - 1.0;
  const double phi = 2.0 * std::numbers::pi * unit_random(rng);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

// A standard normal deviate (Box-Muller; the first of the pair). 1 - u keeps log > -inf.
inline double normal_random(std::mt19937_64& rng) {
  const double u = 1.0 - unit_random(rng);
  const double v = unit_random(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

// The points of a uniform cube inside the unit sphere, centred on 0: a cell-centred lattice
// of spacing dx = (4 pi / 3 N)^(1/3), one point per volume dx^3 of the sphere, over a cube of
// an even number of points per side (symmetric, no point at r = 0), or the glass of
// Scene:glass_file scaled to the same cube (uniform_positions). Spherical scenes move them
// radially to their mass profile.
inline std::vector<Point> unit_sphere_points(const SceneParameters& p, long long n_target) {
  const double dx = std::cbrt(4.0 * std::numbers::pi / (3.0 * static_cast<double>(n_target)));
  const long long side = 2 * static_cast<long long>(std::ceil(1.0 / dx));
  const double L = static_cast<double>(side) * dx;
  std::vector<Point> points;
  for (Point x : uniform_positions(p, 3, side, L)) {
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      x[d] -= 0.5 * L;
      r2 += x[d] * x[d];
    }
    if (r2 < 1.0 && r2 > 0.0) points.push_back(x);
  }
  return points;
}

// Equal masses: the centre of mass is the mean position and the total momentum is
// m times the mean velocity. Subtracting both (long-double sums, so that N = 1e6 still
// leaves round-off) puts the system at rest at the origin.
inline void to_centre_of_mass_frame(std::vector<Point>& x, std::vector<Point>& v) {
  for (std::vector<Point>* list : {&x, &v}) {
    if (list->empty()) continue;
    long double sum[3] = {0, 0, 0};
    for (const Point& q : *list)
      for (int d = 0; d < 3; ++d) sum[d] += q[d];
    for (int d = 0; d < 3; ++d) {
      const double mean = static_cast<double>(sum[d] / static_cast<long double>(list->size()));
      for (Point& q : *list) q[d] -= mean;
    }
  }
}

// Dark-matter particles (PartType1) of equal mass at centre + x with velocities v,
// ids 1..N.
inline ParticleData make_dark_matter(const std::vector<Point>& x, const std::vector<Point>& v,
                                     double mass, const Point& centre) {
  ParticleData dm(x.size(), collisionless_fields());
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      dm.at(Field::position, i, d) = centre[d] + x[i][d];
      dm.at(Field::velocity, i, d) = v[i][d];
    }
    dm.at(Field::mass, i) = mass;
    dm.id()[i] = static_cast<std::int64_t>(i) + 1;
  }
  return dm;
}

// The Scene keys every self-gravity scene has: the box and the system's mass.
// clang-format off
#define SPHS_ISOLATED_SYSTEM_KEYS(default_n, min_n, n_text, automatic_box)         \
  {"particles", SceneKeyType::integer, default_n, min_n, 1e300, false, false,      \
   "", n_text},                                                                    \
  {"mass", SceneKeyType::real, "1.0", 0, 1e300, true, false, "internal mass",      \
   "total mass M of the particles"},                                               \
  {"box_size", SceneKeyType::real, "0", 0, 1e300, false, false, "internal length", \
   "side of the closed cubic box, the system at its centre; 0 = " automatic_box}
// clang-format on

}  // namespace sphs::scene_support

// evrard_3d: the adiabatic collapse of a cold gas sphere (Evrard 1988, MNRAS 235,
// 911): mass M, radius R, density rho(r) = M / (2 pi R^2 r) (so M(<r) = M r^2 / R^2),
// specific internal energy u = 0.05 G M / R everywhere, at rest, gamma = 5/3.
// Equal-mass gas particles: the points of a uniform cube (a cubic lattice of about
// Scene:particles points in the unit sphere, or a relaxed glass from
// Scene:glass_file, whose count then sets N) inside the unit sphere are moved
// radially, r -> R r^(3/2). A uniform sphere holds the fraction r^3 of its points
// inside r, and that fraction must become (r_new / R)^2, hence the power 3/2; the
// lattice's exact counts make M(<r) follow r^2 to the lattice's surface
// noise. The thermal energy per particle is about a twentieth of its binding
// energy, so the sphere falls in, bounces at t ~ 1 (in sqrt(R^3 / G M)) with a
// shock running outwards, and settles into a virialised core.
// Smoothing lengths are left to validate_initial_conditions (the local number
// density), as in the other scenes.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "../common/self_gravity_scene.hpp"

namespace sphs {
namespace {

const SceneKey evrard_3d_keys[] = {
    SPHS_ISOLATED_SYSTEM_KEYS(
        "10000", 8, "about this many particles (equal masses; the lattice inside the sphere)",
        "10 radii"),
    {"radius", SceneKeyType::real, "1.0", 0, 1e300, true, false, "internal length",
     "radius R of the sphere"},
    {"internal_energy", SceneKeyType::real, "0.05", 0, 1e300, false, false, "G M / R",
     "specific internal energy u of every particle (Evrard 1988: 0.05)"},
    SPHS_GLASS_KEYS};

InitialConditions generate_evrard_3d(const SceneParameters& p) {
  using namespace scene_support;
  require_dimension(p, 3, "evrard_3d");
  const long long n_target = particle_count(p, 8);
  const double M = p.get_double("Scene", "mass");
  const double R = p.get_double("Scene", "radius");
  const double u = p.get_double("Scene", "internal_energy") * newton_G_internal(p) * M / R;

  std::vector<Point> points = unit_sphere_points(p, n_target);
  for (Point& x : points) {
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) r2 += x[d] * x[d];
    // r -> r^(3/2): the unit vector times r^(3/2) is x times r^(1/2).
    const double stretch = R * std::pow(r2, 0.25);
    for (int d = 0; d < 3; ++d) x[d] *= stretch;
  }
  if (points.size() < 8) throw InputError("Scene:particles: fewer than 8 points in the sphere");

  InitialConditions ic;
  ic.box = isolated_box(p, R, 10.0);
  const Point c = box_centre(ic.box);
  for (Point& x : points)
    for (int d = 0; d < 3; ++d) x[d] += c[d];
  ic.gas = make_gas(points, 3);
  const double mass = M / static_cast<double>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) r2 += (points[i][d] - c[d]) * (points[i][d] - c[d]);
    ic.gas.at(Field::mass, i) = mass;
    // The analytic density, a first guess only: the first density loop replaces it.
    ic.gas.at(Field::density, i) = M / (2.0 * std::numbers::pi * R * R * std::sqrt(r2));
    ic.gas.at(Field::entropy, i) = u;  // entropy_flag = false: the column holds u
  }
  ic.entropy_flag = false;
  return ic;
}

}  // namespace
}  // namespace sphs

SPHS_REGISTER_SCENE(evrard_3d, "Evrard (1988) collapse of a cold gas sphere, rho ~ 1/r",
                    generate_evrard_3d, evrard_3d_keys)

// cooling_halo: a hot gas halo in hydrostatic equilibrium inside a static NFW dark-matter
// halo, slowly rotating (Kaufmann et al. 2007, MNRAS 375, 53; Hobbs et al. 2013, MNRAS 434,
// 1849; docs/cooling-halo.md). The dark matter is the run's NFWPotential section (M_200, c,
// h, epsilon: SWIFT's keys), centred in the box; the gas follows it, rho_g = f_b rho_NFW, out
// to Scene:gas_radius R_200, with the pressure of hydrostatic equilibrium in that potential
// (physics/potentials/hydrostatic_halo.hpp). The potential stands for all the mass, gas
// included, so the gas needs no self-gravity while it keeps its initial profile.
// Equal-mass particles: the points of a uniform cube (a lattice of about Scene:particles
// points in the unit sphere, or a relaxed glass from Scene:glass_file) inside the unit sphere
// are moved radially so that the fraction r_u^3 of them inside r_u becomes the fraction of
// the gas mass inside r. Rotation about z: v_phi = v_0 R / r (R cylindrical, r spherical),
// whose specific angular momentum grows with radius as in cosmological haloes (j ~ r, Bullock
// et al. 2001, ApJ 555, 240), with v_0 set by the spin parameter
// lambda' = J / (sqrt(2) M V_200 R_200) of the gas inside R_200 (their eq. 5).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "../common/cosmology_scene.hpp"
#include "potentials/hydrostatic_halo.hpp"

namespace sphs {
namespace {

const SceneKey cooling_halo_keys[] = {
    {"particles", SceneKeyType::integer, "20000", 64, 1e300, false, false, "",
     "about this many gas particles (equal masses; the lattice inside the sphere)"},
    {"gas_fraction", SceneKeyType::real, "0.1", 0, 1, true, false, "",
     "gas density over the NFW density, f_b"},
    {"gas_radius", SceneKeyType::real, "3.0", 0, 1e300, true, false, "R_200",
     "outer radius of the gas (beyond R_200 it holds the halo up, docs/cooling-halo.md)"},
    {"spin_parameter", SceneKeyType::real, "0.04", 0, 1e300, false, false, "",
     "lambda' = J / (sqrt(2) M V_200 R_200) of the gas inside R_200 (Bullock et al. 2001)"},
    {"box_size", SceneKeyType::real, "0", 0, 1e300, false, false, "internal length",
     "side of the closed cubic box, the halo at its centre; 0 = 10 gas radii"},
    SPHS_GLASS_KEYS};

potentials::ExternalPotential scene_nfw(const SceneParameters& p, double G) {
  const char* S = "NFWPotential";
  if (!p.is_set(S, "M_200"))
    throw InputError("Scene:name cooling_halo needs an NFWPotential section (its M_200)");
  if (p.is_set(S, "useabspos") && p.get_int(S, "useabspos") != 0)
    throw InputError("NFWPotential:useabspos: cooling_halo puts the halo at the box centre (0)");
  if (p.is_set(S, "position"))
    for (double x : p.get_doubles(S, "position"))
      if (x != 0.0)
        throw InputError(
            "NFWPotential:position: cooling_halo puts the halo at the box centre ([0, 0, 0])");
  const double H0 = scene_support::internal_hubble_constant(p, p.get_double(S, "h"));
  return potentials::nfw_halo(G, H0, p.get_double(S, "M_200"), p.get_double(S, "concentration"),
                              p.get_double(S, "epsilon"));
}

InitialConditions generate_cooling_halo(const SceneParameters& p) {
  using namespace scene_support;
  require_dimension(p, 3, "cooling_halo");
  const long long n_target = p.get_int("Scene", "particles");
  const double G = newton_G_internal(p);
  const potentials::ExternalPotential nfw = scene_nfw(p, G);
  const potentials::HydrostaticGasHalo halo(nfw, G, p.get_double("Scene", "gas_fraction"));
  const double R200 = potentials::virial_radius(nfw);
  const double r_gas = p.get_double("Scene", "gas_radius") * R200;
  const double M_gas = halo.enclosed_mass(r_gas);

  std::vector<Point> points = unit_sphere_points(p, n_target);
  std::vector<double> radius;
  for (Point& x : points) {
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) r2 += x[d] * x[d];
    const double r_u = std::sqrt(r2);
    const double r = halo.radius_enclosing(r_u * r_u * r_u * M_gas);
    for (int d = 0; d < 3; ++d) x[d] *= r / r_u;
    radius.push_back(r);
  }
  if (points.size() < 64) throw InputError("Scene:particles: fewer than 64 points in the sphere");

  const std::vector<double> pressure = halo.pressure(radius);

  // v_0 from the spin of the gas inside R_200: J = m v_0 sum R^2 / r there.
  const double mass = M_gas / static_cast<double>(points.size());
  double lever = 0.0, inside = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (radius[i] < R200) {
      lever += (points[i][0] * points[i][0] + points[i][1] * points[i][1]) / radius[i];
      inside += 1.0;
    }
  const double lambda = p.get_double("Scene", "spin_parameter");
  const double v0 = lever > 0.0 ? lambda * std::numbers::sqrt2 * potentials::virial_velocity(nfw) *
                                      R200 * inside / lever
                                : 0.0;

  InitialConditions ic;
  ic.box = isolated_box(p, r_gas, 10.0);
  const Point c = box_centre(ic.box);
  const double gamma = adiabatic_index(p);
  std::vector<Point> placed(points);
  for (Point& x : placed)
    for (int d = 0; d < 3; ++d) x[d] += c[d];
  ic.gas = make_gas(placed, 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    // The analytic density, a first guess only: the first density loop replaces it. The
    // temperature is the hydrostatic one, u = P / ((gamma - 1) rho), held while the density
    // becomes the SPH estimate.
    const double rho = halo.density(radius[i]);
    ic.gas.at(Field::mass, i) = mass;
    ic.gas.at(Field::density, i) = rho;
    ic.gas.at(Field::entropy, i) = pressure[i] / ((gamma - 1.0) * rho);  // u (entropy_flag false)
    ic.gas.at(Field::velocity, i, 0) = -v0 * points[i][1] / radius[i];
    ic.gas.at(Field::velocity, i, 1) = v0 * points[i][0] / radius[i];
  }
  ic.entropy_flag = false;
  return ic;
}

}  // namespace
}  // namespace sphs

SPHS_REGISTER_SCENE(cooling_halo,
                    "hot gas halo in hydrostatic equilibrium in a static NFW halo, rotating",
                    generate_cooling_halo, cooling_halo_keys)

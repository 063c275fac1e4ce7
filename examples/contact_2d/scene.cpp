// contact_2d: a static contact discontinuity in pressure equilibrium, the
// "square test" of Saitoh & Makino (2013, ApJ 768, 44; repeated by Hopkins
// 2015, MNRAS 450, 53) with a much larger contrast: a square of side
// Scene:square_size at the centre of the periodic unit box, density_contrast
// times denser than the gas around it, the same pressure everywhere, at rest.
// The exact solution is static; what an SPH run does instead (pressure blips
// at the interface, surface tension rounding the square, particles thrown
// across the contact) is numerical error. The stability runs use 1:1000
// (docs/stability.md).
//
// Particles: the outer gas is the cell-centred square lattice of
// particles_per_side per unit length minus the square; the square holds a
// lattice spacing_ratio times finer. spacing_ratio = 1 (default): equal
// spacing, masses in the density ratio (1:1000 at the default contrast, the
// SPHS multimass case of physics.md 6.6); spacing_ratio = sqrt(contrast):
// equal masses. The masses fill each region with its density exactly.
//
// Thermal state: by default each phase has A = P / rho^gamma of its own density (the
// exact, sharp contact). With equal spacing and unequal masses the standard SPH
// density of a light particle within a kernel of the square counts heavy neighbours
// (up to ~rho_in/2 at the interface), so its pressure starts up to contrast x P:
// the sharp contact is not in pressure equilibrium as such a scheme sees it.
// Scene:scheme_equilibrium = true gives the column P instead (ThermalColumn::pressure)
// and the engine sets A at step 0 so that the scheme's own pressure is P everywhere:
// the contact is smeared over a kernel in A (light gas near the square is colder),
// which is then the static state whose preservation is tested.
#include <cmath>
#include <vector>

#include "../common/scene_support.hpp"

namespace sphs {
namespace {

constexpr double inf = 1e300;
const SceneKey contact_2d_keys[] = {
    {"density", SceneKeyType::real, "1.0", 0, inf, true, false, "internal density",
     "density of the gas around the square"},
    {"density_contrast", SceneKeyType::real, "1000.0", 0, inf, true, false, "",
     "rho_square / rho_outside"},
    {"pressure", SceneKeyType::real, "1.0", 0, inf, true, false, "internal pressure",
     "uniform pressure"},
    {"square_size", SceneKeyType::real, "0.5", 0, 1, true, true, "internal length",
     "side of the dense square centred at (0.5, 0.5)"},
    {"spacing_ratio", SceneKeyType::real, "1.0", 0, inf, true, false, "",
     "lattice spacing outside / inside the square (1: equal spacing, sqrt(contrast): equal "
     "masses)"},
    {"scheme_equilibrium", SceneKeyType::boolean, "false", 0, 0, false, false, "",
     "true: entropies set at step 0 so that the scheme's own pressure is uniform (contact "
     "smeared over a kernel); false: A = P / rho^gamma of each phase (sharp)"},
};

InitialConditions generate_contact_2d(const SceneParameters& p) {
  using namespace scene_support;
  require_dimension(p, 2, "contact_2d");
  const long long side = particles_per_side(p, 4);
  const double rho_out = p.get_double("Scene", "density");
  const double rho_in = rho_out * p.get_double("Scene", "density_contrast");
  const double P = p.get_double("Scene", "pressure");
  const double S = p.get_double("Scene", "square_size");
  const double ratio = p.get_double("Scene", "spacing_ratio");
  const double gamma = p.get_double("EoS", "gamma");
  const double lo = 0.5 - 0.5 * S, hi = 0.5 + 0.5 * S;
  auto inside = [&](const Point& x) { return x[0] >= lo && x[0] < hi && x[1] >= lo && x[1] < hi; };

  std::vector<Point> lattice, points;
  append_lattice(lattice, 2, {side, side, 1}, {0, 0, 0}, {1, 1, 1});
  for (const Point& x : lattice)
    if (!inside(x)) points.push_back(x);
  const std::size_t n_out = points.size();
  const long long n_side_in =
      std::max<long long>(1, std::llround(S * static_cast<double>(side) * ratio));
  lattice.clear();
  append_lattice(lattice, 2, {n_side_in, n_side_in, 1}, {lo, lo, 0}, {hi, hi, 1});
  points.insert(points.end(), lattice.begin(), lattice.end());
  const std::size_t n_in = points.size() - n_out;
  if (n_out == 0) throw InputError("Scene:square_size leaves no lattice point outside the square");

  InitialConditions ic;
  ic.box.dimension = 2;
  ic.box.size = {1.0, 1.0, 1.0};
  ic.box.periodic = true;
  ic.gas = make_gas(points, 2);
  const double m_out = rho_out * (1.0 - S * S) / static_cast<double>(n_out);
  const double m_in = rho_in * S * S / static_cast<double>(n_in);
  const bool scheme_equilibrium = p.get_bool("Scene", "scheme_equilibrium");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool in = i >= n_out;
    // Pressure equilibrium in the entropy variable: A = P / rho^gamma per phase.
    set_gas_state(ic.gas, i, in ? m_in : m_out, in ? rho_in : rho_out, P, gamma);
    if (scheme_equilibrium) ic.gas.at(Field::entropy, i) = P;
  }
  ic.entropy_flag = true;
  ic.pressure_given = scheme_equilibrium;
  return ic;
}

}  // namespace
}  // namespace sphs

SPHS_REGISTER_SCENE(contact_2d,
                    "Square contact discontinuity in pressure equilibrium (Saitoh & Makino 2013)",
                    generate_contact_2d, contact_2d_keys)

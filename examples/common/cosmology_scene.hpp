// Helpers shared by the comoving scenes (examples/cosmological_box, zeldovich_3d): the
// run's Cosmology section checked, H0 in the run's internal units, and the comoving
// internal energy u' = a^{3(gamma-1)} u(T) of a gas at temperature T (docs/cosmology.md
// "Comoving hydrodynamics"), all from the scene's parameters.
#pragma once

#include "cosmology/background.hpp"
#include "cosmology/initial_conditions.hpp"
#include "self_gravity_scene.hpp"
#include "settings/cosmology_section.hpp"

namespace sphs::scene_support {

// EoS:gamma (5/3 when unset, the schema's default).
inline double adiabatic_index(const SceneParameters& p) {
  return p.is_set("EoS", "gamma") ? p.get_double("EoS", "gamma") : 5.0 / 3.0;
}

// The Cosmology section of a comoving scene, or one line naming what is wrong.
inline cosmology::CosmologyParameters scene_cosmology(const SceneParameters& p, const char* scene) {
  require_dimension(p, 3, scene);
  if (!p.is_set("Cosmology", "a_begin"))
    throw InputError(std::string("Scene:name ") + scene + " needs a Cosmology section");
  const cosmology::CosmologyParameters c = cosmology_parameters(p);
  if (const auto errors = cosmology::parameter_errors(c); !errors.empty())
    throw InputError(errors.front());
  return c;
}

// H0 = 100 h km/s/Mpc in the internal units of the scene's parameters.
inline double internal_hubble_constant(const SceneParameters& p, double h) {
  const double time_unit =
      internal_unit(p, "UnitLength_in_cgs") / internal_unit(p, "UnitVelocity_in_cgs");
  return cosmology::hubble_constant(h, 1e6 * cgs::parsec, time_unit);
}

// u' of an ideal gas at temperature T (K) with mean molecular weight mu at scale factor a.
inline double comoving_internal_energy_at(const SceneParameters& p, double T, double mu, double a) {
  const double gamma = adiabatic_index(p);
  const double v = internal_unit(p, "UnitVelocity_in_cgs");
  const double m = internal_unit(p, "UnitMass_in_cgs");
  const double u = cosmology::internal_energy_from_temperature(
      T, mu, gamma, cgs::boltzmann_k / (m * v * v), cgs::hydrogen_mass / m);
  return cosmology::comoving_internal_energy(u, a, gamma);
}

}  // namespace sphs::scene_support

// cosmological_box: a periodic box of cold dark matter at Cosmology:a_begin, on a
// lattice displaced by the Zel'dovich (and 2LPT) displacements of a Gaussian random
// field with the linear power spectrum of the run's background (docs/cosmology.md:
// "Power spectrum and normalisation", "Gaussian random field", "Zel'dovich and 2LPT
// displacements"), optionally with a Hoffman-Ribak peak at the centre ("Constrained
// peak"), so that a massive halo forms there (the Santa Barbara set-up). Positions
// comoving, velocities peculiar (as in any initial-condition file); masses fill the
// box with Omega_m rho_crit. Deterministic for a Scene:seed, on any thread count.
#include <cmath>
#include <string>

#include "../common/cosmology_scene.hpp"
#include "cosmology/power_spectrum.hpp"

namespace sphs {
namespace {

const SceneKey cosmological_box_keys[] = {
    {"box_size", SceneKeyType::real, nullptr, 0, 1e300, true, false, "internal length",
     "comoving side L of the periodic box (no h)"},
    {"seed", SceneKeyType::integer, "1", 0, 1e18, false, false, "",
     "seed of the random field (the same seed gives the same particles)"},
    {"transfer_function", SceneKeyType::string, "eisenstein_hu", 0, 0, false, false, "",
     "bbks (Bardeen et al. 1986) or eisenstein_hu (Eisenstein & Hu 1998, no wiggles)"},
    {"bbks_shape", SceneKeyType::real, "0", 0, 1e300, false, false, "",
     "BBKS shape Gamma; 0: Sugiyama's from Omega_m, Omega_b, h"},
    {"sigma_8", SceneKeyType::real, "0.9", 0, 1e300, true, false, "",
     "rms linear density today in spheres of 8 Mpc/h"},
    {"n_s", SceneKeyType::real, "1.0", -1e300, 1e300, false, false, "",
     "primordial spectral index"},
    {"second_order", SceneKeyType::boolean, "true", 0, 0, false, false, "",
     "add the second-order (2LPT) displacement"},
    {"peak_height", SceneKeyType::real, "0", 0, 1e300, false, false, "",
     "height nu (in sigma_R) of a peak imposed at the centre; 0: none"},
    {"peak_radius", SceneKeyType::real, "0", 0, 1e300, false, false, "internal length",
     "Gaussian smoothing radius R of the peak"},
    {"initial_temperature", SceneKeyType::real, "100", 0, 1e300, false, false, "K",
     "temperature of the gas at a_begin (with Cosmology:Omega_b > 0)"},
    {"hydrogen_mass_fraction", SceneKeyType::real, "0.76", 0, 1, false, false, "",
     "X of the gas: mean molecular weight 4/(1+3X) below 1e4 K, 4/(8-5(1-X)) above"},
};

// Particle data of one species from the lattice's particles: peculiar velocities,
// ids from 1.
void fill_particles(const cosmology::Particles& lp, double a_begin, const FieldSet& fields,
                    ParticleData& out) {
  out = ParticleData(lp.size(), fields);
  for (std::size_t i = 0; i < lp.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      out.at(Field::position, i, d) = lp.position[i][std::size_t(d)];
      out.at(Field::velocity, i, d) =
          cosmology::peculiar_from_internal_velocity(lp.velocity[i][std::size_t(d)], a_begin);
    }
    out.at(Field::mass, i) = lp.mass[i];
    out.id()[i] = lp.id[i] + 1;
  }
}

InitialConditions generate_cosmological_box(const SceneParameters& p) {
  using namespace scene_support;
  const cosmology::CosmologyParameters c = scene_cosmology(p, "cosmological_box");
  const cosmology::Background background(c);
  const double length_unit = internal_unit(p, "UnitLength_in_cgs");
  const double H0 = internal_hubble_constant(p, c.h);

  cosmology::PowerSpectrumParameters ps;
  const std::string transfer = p.get_string("Scene", "transfer_function");
  if (transfer == "bbks")
    ps.transfer = cosmology::TransferModel::bbks;
  else if (transfer != "eisenstein_hu")
    throw InputError("Scene:transfer_function must be bbks or eisenstein_hu (got " + transfer +
                     ")");
  ps.bbks_shape = p.get_double("Scene", "bbks_shape");
  ps.sigma_8 = p.get_double("Scene", "sigma_8");
  ps.n_s = p.get_double("Scene", "n_s");
  const cosmology::LinearPowerSpectrum power(ps, background.Omega_m(), c.Omega_b, c.h);

  cosmology::LatticeSettings lattice;
  lattice.particles_per_side = static_cast<int>(p.get_int("Scene", "particles_per_side"));
  if (lattice.particles_per_side < 2 || lattice.particles_per_side % 2 != 0)
    throw InputError("Scene:particles_per_side must be even and >= 2 for cosmological_box");
  lattice.box_size = p.get_double("Scene", "box_size");
  lattice.seed = static_cast<std::uint64_t>(p.get_int("Scene", "seed"));
  lattice.second_order = p.get_bool("Scene", "second_order");
  const double L = lattice.box_size;
  if (p.get_double("Scene", "peak_height") > 0.0) {
    if (!(p.get_double("Scene", "peak_radius") > 0.0))
      throw InputError("Scene:peak_radius must be > 0 with a peak_height");
    lattice.peak = cosmology::PeakConstraint{p.get_double("Scene", "peak_height"),
                                             p.get_double("Scene", "peak_radius"),
                                             {0.5 * L, 0.5 * L, 0.5 * L}};
  }
  const cosmology::StartingTime start = cosmology::starting_time(background, H0, c.a_begin);
  const double mass = cosmology::lattice_particle_mass(
      background.Omega_m(), H0, newton_G_internal(p), L, lattice.particles_per_side);
  const cosmology::Particles lp = cosmology::lattice_initial_conditions(
      lattice, power.in_length_unit(length_unit / (1e6 * cgs::parsec)), start, mass);

  InitialConditions ic;
  ic.box.dimension = 3;
  ic.box.periodic = true;
  ic.box.size = {L, L, L};
  // With baryons each lattice particle becomes a dark-matter and a gas particle
  // (SWIFT's generate_gas), the gas at Scene:initial_temperature.
  const double f_b = c.Omega_b / background.Omega_m();
  const cosmology::GasAndDarkMatter split =
      f_b > 0.0 ? cosmology::split_baryons(lp, f_b, L, L / lattice.particles_per_side)
                : cosmology::GasAndDarkMatter{{}, lp};
  fill_particles(split.dark_matter, c.a_begin, collisionless_fields(), ic.dark_matter);
  fill_particles(split.gas, c.a_begin, core_fields(), ic.gas);
  if (ic.gas.size() > 0) {
    // SWIFT's comoving internal energy u' = a^{3(gamma-1)} u (docs/cosmology.md
    // "Comoving hydrodynamics"): what an initial-condition file holds.
    const double T = p.get_double("Scene", "initial_temperature");
    const double X = p.get_double("Scene", "hydrogen_mass_fraction");
    const double mu = T < 1e4 ? 4.0 / (1.0 + 3.0 * X) : 4.0 / (8.0 - 5.0 * (1.0 - X));
    const double u_comoving = comoving_internal_energy_at(p, T, mu, c.a_begin);
    for (std::size_t i = 0; i < ic.gas.size(); ++i) ic.gas.at(Field::entropy, i) = u_comoving;
    ic.entropy_flag = false;  // the column holds u'
  }
  return ic;
}

}  // namespace
}  // namespace sphs

SPHS_REGISTER_SCENE(cosmological_box,
                    "periodic box of cold dark matter (and gas with Omega_b > 0): Zel'dovich/2LPT "
                    "lattice of a Gaussian field with the run's background (needs a Cosmology "
                    "section)",
                    generate_cosmological_box, cosmological_box_keys)

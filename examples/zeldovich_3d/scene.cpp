// zeldovich_3d: a plane-wave perturbation of a uniform gas in an Einstein-de Sitter
// universe (Zel'dovich 1970), SWIFT's ZeldovichPancake_3D set-up: before the caustic
// at z_c every gas element follows the exact Lagrangian solution (docs/cosmology.md
// "Zel'dovich pancake"), with k = 2 pi / L along x and q the Lagrangian coordinate,
//   x = q - (1 + z_c)/(1 + z) sin(kq)/k,      v_pec = -H0 (1 + z_c)/sqrt(1 + z) sin(kq)/k,
//   rho/rho_bar = 1 / (1 - (1 + z_c)/(1 + z) cos(kq)),
// and adiabatically T = T_i [((1 + z)/(1 + z_i))^3 rho/rho_bar]^(2/3). Equal masses on
// an n^3 lattice in q fill the box with Omega_b rho_crit (the run must be gas only,
// Omega_b = 1). Positions comoving, velocities peculiar, u comoving (SWIFT's u').
#include <cmath>
#include <numbers>
#include <string>

#include "../common/cosmology_scene.hpp"

namespace sphs {
namespace {

const SceneKey zeldovich_keys[] = {
    {"box_size", SceneKeyType::real, "64", 0, 1e300, true, false, "internal length",
     "comoving side L of the periodic box: the wavelength of the perturbation"},
    {"caustic_redshift", SceneKeyType::real, "1", 0, 1e300, false, false, "",
     "z_c, when the pancake's first caustic forms"},
    {"initial_temperature", SceneKeyType::real, "100", 0, 1e300, false, false, "K",
     "temperature T_i of the gas at a_begin"},
    {"hydrogen_mass_fraction", SceneKeyType::real, "0.76", 0, 1, false, false, "",
     "X of the gas (mean molecular weight 4/(1+3X), neutral)"},
};

InitialConditions generate_zeldovich(const SceneParameters& p) {
  using namespace scene_support;
  const cosmology::CosmologyParameters c = scene_cosmology(p, "zeldovich_3d");
  const cosmology::Background background(c);
  if (std::abs(background.Omega_m() - 1.0) > 1e-12 || c.Omega_lambda != 0.0 || c.Omega_cdm != 0.0)
    throw InputError(
        "Scene:name zeldovich_3d needs a gas-only Einstein-de Sitter universe "
        "(Cosmology: Omega_b 1, Omega_cdm 0, Omega_lambda 0)");
  const double H0 = internal_hubble_constant(p, c.h);
  const double L = p.get_double("Scene", "box_size");
  const long long n = p.get_int("Scene", "particles_per_side");
  if (n < 2) throw InputError("Scene:particles_per_side must be >= 2 for zeldovich_3d");
  const double a = c.a_begin, z = 1.0 / a - 1.0;
  const double z_c = p.get_double("Scene", "caustic_redshift");
  if (!(z_c < z))
    throw InputError("Scene:caustic_redshift must be below the starting redshift 1/a_begin - 1");
  const double growth = (1.0 + z_c) / (1.0 + z);
  const double k = 2.0 * std::numbers::pi / L;
  const double mass = cosmology::lattice_particle_mass(1.0, H0, newton_G_internal(p), L, int(n));

  const double T = p.get_double("Scene", "initial_temperature");
  const double X = p.get_double("Scene", "hydrogen_mass_fraction");
  const double gamma = adiabatic_index(p);
  const double u_comoving = comoving_internal_energy_at(p, T, 4.0 / (1.0 + 3.0 * X), a);

  InitialConditions ic;
  ic.box.dimension = 3;
  ic.box.periodic = true;
  ic.box.size = {L, L, L};
  const std::size_t N = static_cast<std::size_t>(n * n * n);
  ic.gas = ParticleData(N, core_fields());
  const double dq = L / double(n);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t ix = i % std::size_t(n), iy = (i / std::size_t(n)) % std::size_t(n),
                      iz = i / std::size_t(n * n);
    const double q = (double(ix) + 0.5) * dq;
    const double x = q - growth * std::sin(k * q) / k;
    ic.gas.at(Field::position, i, 0) = ic.box.wrap(x, 0);
    ic.gas.at(Field::position, i, 1) = (double(iy) + 0.5) * dq;
    ic.gas.at(Field::position, i, 2) = (double(iz) + 0.5) * dq;
    ic.gas.at(Field::velocity, i, 0) = -H0 * (1.0 + z_c) / std::sqrt(1.0 + z) * std::sin(k * q) / k;
    ic.gas.at(Field::mass, i) = mass;
    // The adiabatic temperature of the perturbed element: T_i (rho/rho_bar)^(2/3).
    const double contrast = 1.0 / (1.0 - growth * std::cos(k * q));
    ic.gas.at(Field::entropy, i) = u_comoving * std::pow(contrast, gamma - 1.0);
    ic.gas.id()[i] = static_cast<std::int64_t>(i) + 1;
  }
  ic.entropy_flag = false;  // the column holds u'
  return ic;
}

}  // namespace
}  // namespace sphs

SPHS_REGISTER_SCENE(zeldovich_3d,
                    "Zel'dovich pancake: a plane wave of gas collapsing in an Einstein-de Sitter "
                    "box, exact before the caustic (needs a Cosmology section)",
                    generate_zeldovich, zeldovich_keys)

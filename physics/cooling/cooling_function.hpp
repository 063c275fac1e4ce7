// The cooling function Lambda(T, n_H) / n_H^2 of primordial H/He gas in collisional
// ionisation equilibrium (KWH96 Table 1 with the abundances of ionisation_equilibrium.hpp),
// and the thermal state of that gas (docs/cooling.md). cgs throughout.
#pragma once

#include "cooling/ionisation_equilibrium.hpp"

namespace sphs::cooling {

// The constants the cooling needs, in cgs (the engine passes engine/units'
// physical_constants_cgs.hpp).
struct CgsConstants {
  double boltzmann_k = 0.0;            // erg / K
  double proton_mass = 0.0;            // g
  double electron_mass = 0.0;          // g
  double speed_of_light = 0.0;         // cm / s
  double thomson_cross_section = 0.0;  // cm^2
  double stefan_boltzmann = 0.0;       // erg cm^-2 s^-1 K^-4
};

// Lambda / n_H^2 by process [erg cm^3 s^-1]; net cooling is positive.
struct CoolingTerms {
  double excitation = 0.0;     // collisional excitation of H0, He(2^3S), He+
  double ionisation = 0.0;     // collisional ionisation of H0, He0, He+, He(2^3S)
  double recombination = 0.0;  // radiative (H+, He+, He++) and dielectronic (He+)
  double free_free = 0.0;      // bremsstrahlung of all ions
  double compton = 0.0;        // inverse Compton off the CMB (< 0: heating, below T_CMB)

  double total() const { return excitation + ionisation + recombination + free_free + compton; }
};

// The processes at temperature T [K] and hydrogen density n_H [cm^-3] of the gas with
// the equilibrium abundances `a` (per n_H). The He(2^3S) terms go as n_e^2 n_He+, so
// they alone make Lambda / n_H^2 depend on n_H (as n_H); Compton cooling goes as n_e,
// i.e. as 1 / n_H. compton_coefficient: compton_coefficient() of the redshift, or 0.
CoolingTerms cooling_terms(double T, double n_H, const Abundances& a, double compton_coefficient,
                           double cmb_temperature);

// The collisional part of Lambda / n_H^2 at T: two_body + n_H three_body [erg cm^3 s^-1;
// three_body erg cm^6 s^-1]; Compton cooling adds compton_cooling() / n_H.
struct DensityDependence {
  double two_body = 0.0, three_body = 0.0;
};
DensityDependence density_dependence(double T, const Abundances& a);

// Inverse Compton cooling off a black body of temperature T_CMB [K]: the rate per
// electron and kelvin, Lambda_C = C n_e (T - T_CMB), C = 4 sigma_T a_R k_B T_CMB^4 /
// (m_e c) with a_R = 4 sigma_SB / c (KWH96 eq. 24: 5.41e-36 (1+z)^4 erg cm^3 s^-1 K^-1
// for their T_0 = 2.7 K) [erg s^-1 K^-1].
double compton_coefficient(double cmb_temperature, const CgsConstants& c);
// Compton cooling per hydrogen nucleus, Lambda_C / n_H = C x_e (T - T_CMB) [erg s^-1], of
// the coefficient C above and x_e = n_e / n_H (KWH96 eq. 24); its part of Lambda / n_H^2
// is this / n_H.
inline double compton_cooling(double coefficient, double electrons, double T,
                              double cmb_temperature) {
  return coefficient * electrons * (T - cmb_temperature);
}

// A primordial gas of hydrogen mass fraction X and adiabatic index gamma: number
// densities and internal energy from the density and the abundances.
struct PrimordialGas {
  double hydrogen_mass_fraction = 0.76;
  double gamma = 5.0 / 3.0;
  CgsConstants constants;

  double helium_ratio() const { return cooling::helium_ratio(hydrogen_mass_fraction); }
  // n_H = X rho / m_p [cm^-3].
  double hydrogen_density(double rho) const {
    return hydrogen_mass_fraction * rho / constants.proton_mass;
  }
  // mu = rho / (m_p n) with n = n_H (1 + y + x_e) every free particle, rho = n_H m_p / X.
  double mean_molecular_weight(const Abundances& a) const {
    return 1.0 / (hydrogen_mass_fraction * (1.0 + helium_ratio() + a.electrons));
  }
  // u = k_B T / ((gamma - 1) mu m_p) [erg / g].
  double internal_energy(double T, const Abundances& a) const {
    return constants.boltzmann_k * T /
           ((gamma - 1.0) * mean_molecular_weight(a) * constants.proton_mass);
  }
};

}  // namespace sphs::cooling

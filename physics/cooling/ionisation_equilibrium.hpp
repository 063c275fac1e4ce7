// Collisional ionisation equilibrium of primordial H/He gas without a UV background
// (KWH96 section 3, eqs. 33-38 with the photoionisation rates Gamma_gamma = 0;
// docs/cooling.md "Abundances").
#pragma once

namespace sphs::cooling {

// Number densities per hydrogen nucleus n_X / n_H.
struct Abundances {
  double H0 = 1.0, H_plus = 0.0;
  double He0 = 0.0, He_plus = 0.0, He_plus_plus = 0.0;
  double electrons = 0.0;  // n_e / n_H = n_H+ + n_He+ + 2 n_He++ (eq. 38)
};

// The helium-to-hydrogen number ratio y = n_He / n_H = Y / (4 (1 - Y)) of a gas of
// hydrogen mass fraction X = 1 - Y (no metals; a helium atom of 4 hydrogen masses).
inline double helium_ratio(double hydrogen_mass_fraction) {
  return (1.0 - hydrogen_mass_fraction) / (4.0 * hydrogen_mass_fraction);
}

// The equilibrium at temperature T [K] for helium ratio y. With Gamma_gamma = 0 every
// ionisation and recombination rate is proportional to n_e, which cancels from eqs.
// 33-37: KWH96's iteration on n_e converges in its first pass, and the abundances
// depend on T alone (not on the density).
Abundances ionisation_equilibrium(double T, double helium_ratio);

}  // namespace sphs::cooling

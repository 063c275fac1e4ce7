// The atomic rates of primordial H/He gas of Katz, Weinberg & Hernquist (1996, ApJS
// 105, 19; KWH96), which adopt Cen's (1992) fits, with the (1 + T5^1/2)^-1 factors that
// keep the collisional rates finite above 1e5 K (docs/cooling.md "Rates"). T in K.
//   Table 2: radiative recombination (H+, He+, He++), dielectronic recombination (He+)
//            and collisional ionisation (H0, He0, He+) coefficients [cm^3 s^-1].
//   Table 1: cooling coefficients [erg cm^3 s^-1], each multiplied by n_e and the
//            density of the species it names (the two He(2^3S) terms by n_e^2 n_He+:
//            [erg cm^6 s^-1]).
// Every fit is evaluated as printed, except the dielectronic cooling term: its
// exponent is exp(-470000/T), the sign of KWH96's Table 2 rate and of Cen (1992)
// eq. 14 (Table 1 of the journal version prints +470000/T).
#pragma once

#include <cmath>

namespace sphs::cooling::kwh96 {

// The temperature factors the fits share.
struct TemperatureFactors {
  double T;       // K
  double sqrt_T;  // T^1/2
  double T3_02;   // (T / 1e3)^-0.2
  double d5;      // (1 + (T / 1e5)^1/2)^-1
  double d6;      // (1 + (T / 1e6)^0.7)^-1

  explicit TemperatureFactors(double temperature)
      : T(temperature),
        sqrt_T(std::sqrt(temperature)),
        T3_02(std::pow(temperature / 1e3, -0.2)),
        d5(1.0 / (1.0 + std::sqrt(temperature / 1e5))),
        d6(1.0 / (1.0 + std::pow(temperature / 1e6, 0.7))) {}
};

// KWH96 Table 2 [cm^3 s^-1].
struct RateCoefficients {
  double recombination_H_plus;        // alpha_H+
  double recombination_He_plus;       // alpha_He+ (radiative)
  double dielectronic_He_plus;        // alpha_d
  double recombination_He_plus_plus;  // alpha_He++
  double ionisation_H0;               // Gamma_eH0
  double ionisation_He0;              // Gamma_eHe0
  double ionisation_He_plus;          // Gamma_eHe+
};

inline RateCoefficients rate_coefficients(const TemperatureFactors& f) {
  const double T = f.T;
  RateCoefficients r;
  r.recombination_H_plus = 8.40e-11 / f.sqrt_T * f.T3_02 * f.d6;
  r.recombination_He_plus = 1.50e-10 * std::pow(T, -0.6353);
  r.dielectronic_He_plus =
      1.9e-3 * std::pow(T, -1.5) * std::exp(-470000.0 / T) * (1.0 + 0.3 * std::exp(-94000.0 / T));
  r.recombination_He_plus_plus = 3.36e-10 / f.sqrt_T * f.T3_02 * f.d6;
  r.ionisation_H0 = 5.85e-11 * f.sqrt_T * std::exp(-157809.1 / T) * f.d5;
  r.ionisation_He0 = 2.38e-11 * f.sqrt_T * std::exp(-285335.4 / T) * f.d5;
  r.ionisation_He_plus = 5.68e-12 * f.sqrt_T * std::exp(-631515.0 / T) * f.d5;
  return r;
}

// KWH96 Table 1 [erg cm^3 s^-1; the He(2^3S) terms erg cm^6 s^-1].
struct CoolingCoefficients {
  // collisional excitation: n_e n_H0, n_e^2 n_He+ (He(2^3S)), n_e n_He+
  double excitation_H0, excitation_He_triplet, excitation_He_plus;
  // collisional ionisation: n_e n_H0, n_e n_He0, n_e n_He+, n_e^2 n_He+ (He(2^3S))
  double ionisation_H0, ionisation_He0, ionisation_He_plus, ionisation_He_triplet;
  // recombination: n_e n_H+, n_e n_He+, n_e n_He+ (dielectronic), n_e n_He++
  double recombination_H_plus, recombination_He_plus, dielectronic_He_plus,
      recombination_He_plus_plus;
  // free-free: n_e (n_H+ + n_He+ + 4 n_He++)
  double free_free;
};

// The free-free Gaunt factor KWH96 use (Spitzer 1978; Black 1981):
// g_ff = 1.1 + 0.34 exp(-(5.5 - log10 T)^2 / 3).
inline double free_free_gaunt_factor(double T) {
  const double x = 5.5 - std::log10(T);
  return 1.1 + 0.34 * std::exp(-x * x / 3.0);
}

inline CoolingCoefficients cooling_coefficients(const TemperatureFactors& f) {
  const double T = f.T;
  const double T_01687 = std::pow(T, -0.1687);
  CoolingCoefficients c;
  c.excitation_H0 = 7.50e-19 * std::exp(-118348.0 / T) * f.d5;
  c.excitation_He_triplet = 9.10e-27 * T_01687 * std::exp(-13179.0 / T) * f.d5;
  c.excitation_He_plus = 5.54e-17 * std::pow(T, -0.397) * std::exp(-473638.0 / T) * f.d5;
  c.ionisation_H0 = 1.27e-21 * f.sqrt_T * std::exp(-157809.1 / T) * f.d5;
  c.ionisation_He0 = 9.38e-22 * f.sqrt_T * std::exp(-285335.4 / T) * f.d5;
  c.ionisation_He_plus = 4.95e-22 * f.sqrt_T * std::exp(-631515.0 / T) * f.d5;
  c.ionisation_He_triplet = 5.01e-27 * T_01687 * std::exp(-55338.0 / T) * f.d5;
  c.recombination_H_plus = 8.70e-27 * f.sqrt_T * f.T3_02 * f.d6;
  c.recombination_He_plus = 1.55e-26 * std::pow(T, 0.3647);
  c.dielectronic_He_plus =
      1.24e-13 * std::pow(T, -1.5) * std::exp(-470000.0 / T) * (1.0 + 0.3 * std::exp(-94000.0 / T));
  c.recombination_He_plus_plus = 3.48e-26 * f.sqrt_T * f.T3_02 * f.d6;
  c.free_free = 1.42e-27 * free_free_gaunt_factor(T) * f.sqrt_T;
  return c;
}

}  // namespace sphs::cooling::kwh96

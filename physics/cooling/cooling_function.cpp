#include "cooling/cooling_function.hpp"

#include "cooling/primordial_rates.hpp"

namespace sphs::cooling {

CoolingTerms cooling_terms(double T, double n_H, const Abundances& a, double compton_coefficient,
                           double cmb_temperature) {
  const kwh96::CoolingCoefficients c = kwh96::cooling_coefficients(kwh96::TemperatureFactors(T));
  const double ne = a.electrons;
  // Per n_H^2: n_e n_X / n_H^2 = x_e x_X; n_e^2 n_He+ / n_H^2 = n_H x_e^2 x_He+.
  const double three_body = n_H * ne * ne * a.He_plus;
  CoolingTerms t;
  t.excitation = ne * (c.excitation_H0 * a.H0 + c.excitation_He_plus * a.He_plus) +
                 three_body * c.excitation_He_triplet;
  t.ionisation =
      ne * (c.ionisation_H0 * a.H0 + c.ionisation_He0 * a.He0 + c.ionisation_He_plus * a.He_plus) +
      three_body * c.ionisation_He_triplet;
  t.recombination = ne * (c.recombination_H_plus * a.H_plus +
                          (c.recombination_He_plus + c.dielectronic_He_plus) * a.He_plus +
                          c.recombination_He_plus_plus * a.He_plus_plus);
  t.free_free = ne * c.free_free * (a.H_plus + a.He_plus + 4.0 * a.He_plus_plus);
  // n_e (T - T_CMB) C / n_H^2 = x_e (T - T_CMB) C / n_H.
  if (compton_coefficient != 0.0)
    t.compton = compton_cooling(compton_coefficient, ne, T, cmb_temperature) / n_H;
  return t;
}

DensityDependence density_dependence(double T, const Abundances& a) {
  const kwh96::CoolingCoefficients c = kwh96::cooling_coefficients(kwh96::TemperatureFactors(T));
  DensityDependence d;
  // cooling_terms at n_H = 0: its He(2^3S) terms vanish. (It evaluates the coefficients c
  // again; sharing them changes which products the compiler fuses into FMAs, and so the
  // table's last bits and every primordial run's output.)
  d.two_body = cooling_terms(T, 0.0, a, 0.0, 0.0).total();
  d.three_body =
      a.electrons * a.electrons * a.He_plus * (c.excitation_He_triplet + c.ionisation_He_triplet);
  return d;
}

double compton_coefficient(double cmb_temperature, const CgsConstants& c) {
  const double radiation_constant = 4.0 * c.stefan_boltzmann / c.speed_of_light;
  const double T2 = cmb_temperature * cmb_temperature;
  return 4.0 * c.thomson_cross_section * radiation_constant * c.boltzmann_k * T2 * T2 /
         (c.electron_mass * c.speed_of_light);
}

}  // namespace sphs::cooling

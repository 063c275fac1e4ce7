#include "cooling/ionisation_equilibrium.hpp"

#include "cooling/primordial_rates.hpp"

namespace sphs::cooling {

Abundances ionisation_equilibrium(double T, double y) {
  const kwh96::RateCoefficients r = kwh96::rate_coefficients(kwh96::TemperatureFactors(T));
  Abundances a;
  // eq. 33: n_H0 = n_H alpha_H+ / (alpha_H+ + Gamma_eH0); eq. 34: n_H+ = n_H - n_H0.
  a.H0 = r.recombination_H_plus / (r.recombination_H_plus + r.ionisation_H0);
  a.H_plus = r.ionisation_H0 / (r.recombination_H_plus + r.ionisation_H0);
  // eqs. 35-37 as ratios of neighbouring stages, He0 : He+ : He++ = 1 : q1 : q1 q2 with
  // q1 = Gamma_eHe0 / (alpha_He+ + alpha_d), q2 = Gamma_eHe+ / alpha_He++: finite where
  // the ionisation rates underflow to 0 (eq. 36 divides by them).
  const double q1 = r.ionisation_He0 / (r.recombination_He_plus + r.dielectronic_He_plus);
  const double q2 = r.ionisation_He_plus / r.recombination_He_plus_plus;
  const double norm = y / (1.0 + q1 + q1 * q2);
  a.He0 = norm;
  a.He_plus = norm * q1;
  a.He_plus_plus = norm * q1 * q2;
  a.electrons = a.H_plus + a.He_plus + 2.0 * a.He_plus_plus;  // eq. 38
  return a;
}

}  // namespace sphs::cooling

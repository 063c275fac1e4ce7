// Shared set-up of the cooling tests: the model's parameters with the engine's cgs
// constants, and the isochoric reference solution of du/dt = -Lambda n_H^2 / rho from
// the rates themselves (not the model's table), by GSL quadrature (physics/cosmology's
// Quadrature) and root finding.
#pragma once

#include "cooling/cooling_model.hpp"
#include "modules/cooling/cooling_settings.hpp"

namespace sphs::cooling::test {

inline CoolingParameters parameters(Model model, double minimum_temperature,
                                    double lambda_nH2 = 0.0, double X = 0.76) {
  CoolingParameters p;
  p.model = model;
  p.hydrogen_mass_fraction = X;
  p.minimum_temperature = minimum_temperature;
  p.lambda_nH2 = lambda_nH2;
  p.constants = cooling_cgs_constants();
  return p;
}

// The primordial gas of the parameters, evaluated from the rates directly: u(T), its
// inverse, Lambda(T(u)) and the time t(u) = int_u^u0 du' / (rate Lambda) the gas of
// density rho takes to cool from u0 to u.
class DirectPrimordial {
 public:
  DirectPrimordial(const CoolingParameters& p, double rho, double redshift = 0.0);
  double internal_energy(double T) const;
  double temperature(double u) const;                     // Brent's method on internal_energy
  double lambda(double u) const;                          // Lambda / n_H^2 at T(u)
  double cooling_time(double u_from, double u_to) const;  // GSL QAGS of du / (rate Lambda)
  // u(t) from u0, never below u_floor: the root of cooling_time(u0, u) = t.
  double solution(double u0, double t, double u_floor) const;
  double rate() const { return rate_; }  // n_H^2 / rho
  double hydrogen_density() const { return n_H_; }

 private:
  PrimordialGas gas_;
  double n_H_, rate_, compton_, T_cmb_;
};

}  // namespace sphs::cooling::test

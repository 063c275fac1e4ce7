// Radiative cooling of a gas particle at fixed density over its step: the models of
// section Cooling (docs/cooling.md) behind one interface, in cgs.
//   constant_lambda  Lambda / n_H^2 = lambda_nH2 (SWIFT's constant-Lambda model, its
//                    temperature convention: neutral below 1e4 K, fully ionised above);
//   primordial_cie   H/He in collisional ionisation equilibrium with the rates of
//                    Katz, Weinberg & Hernquist (1996), Compton cooling off the CMB at
//                    a redshift (set_redshift; none by default).
// The update is exact for both (closed form; piecewise power law, cooling_curve.hpp),
// so any step is stable, and the gas never cools below minimum_temperature.
#pragma once

#include <optional>
#include <vector>

#include "cooling/cooling_curve.hpp"
#include "cooling/cooling_function.hpp"

namespace sphs::cooling {

enum class Model { none, constant_lambda, primordial_cie };

struct CoolingParameters {
  Model model = Model::none;
  double hydrogen_mass_fraction = 0.76;   // X
  double minimum_temperature = 100.0;     // K: the gas does not cool below it
  double lambda_nH2 = 0.0;                // constant_lambda: Lambda / n_H^2 [erg cm^3 s^-1]
  double gamma = 5.0 / 3.0;               // adiabatic index of the gas
  double cmb_temperature_today = 2.7255;  // K (Fixsen 2009)
  CgsConstants constants;                 // required: no defaults
};

class CoolingModel {
 public:
  // The primordial model tabulates its cooling curve here (9001 nodes, 10 K to 1e10 K).
  explicit CoolingModel(const CoolingParameters& parameters);

  const CoolingParameters& parameters() const { return p_; }
  // Compton cooling off the CMB at redshift z (primordial_cie): T_CMB = T_0 (1 + z). Not
  // thread-safe with the other calls; O(nodes) multiplications.
  void set_redshift(double z);

  // n_H = X rho / m_p [cm^-3] of the mass density rho [g cm^-3].
  double hydrogen_density(double rho) const { return gas_.hydrogen_density(rho); }
  // Lambda / n_H^2 at specific energy u [erg / g] and hydrogen density n_H (0 at or
  // below the floor) [erg cm^3 s^-1].
  double lambda(double u, double n_H) const;
  // du/dt of the cooling alone at (u, rho) [erg g^-1 s^-1], <= 0.
  double energy_rate(double u, double rho) const;
  // u after cooling for dt [s] at the fixed density rho: the exact solution of
  // du/dt = -Lambda n_H^2 / rho, at least minimum_energy() (and u if u is below it).
  double cooled_energy(double u, double rho, double dt) const;
  // The temperature of u [K] and the u of T [erg / g].
  double temperature(double u) const;
  double internal_energy(double T) const;
  // The u of minimum_temperature.
  double minimum_energy() const { return u_floor_; }

 private:
  // Constant Lambda: u of T (SWIFT's convention, one mean molecular weight per side of
  // 1e4 K) and its inverse.
  double constant_lambda_energy(double T) const;
  double constant_lambda_temperature(double u) const;

  CoolingParameters p_;
  PrimordialGas gas_;
  double u_floor_ = 0.0;
  std::optional<CoolingCurve> curve_;
  std::vector<double> node_electrons_;  // n_e / n_H at the curve's nodes (Compton cooling)
};

// The cooling curve of primordial gas in collisional ionisation equilibrium between
// 10^log_T_min and 10^log_T_max K, `per_decade` nodes per decade, without Compton cooling
// (CoolingModel::set_redshift adds it); `electrons` receives n_e / n_H at the nodes.
CoolingCurve primordial_cooling_curve(const PrimordialGas& gas, std::vector<double>& electrons,
                                      double log_T_min = 1.0, double log_T_max = 10.0,
                                      int per_decade = 1000);

}  // namespace sphs::cooling

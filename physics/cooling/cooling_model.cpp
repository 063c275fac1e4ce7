#include "cooling/cooling_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sphs::cooling {
namespace {

// SWIFT's hydrogen ionisation temperature (SPH:H_ionization_temperature, 1e4 K) of its
// constant-Lambda model: the gas is neutral below it and fully ionised above.
constexpr double ionisation_temperature = 1e4;

}  // namespace

CoolingCurve primordial_cooling_curve(const PrimordialGas& gas, std::vector<double>& electrons,
                                      double log_T_min, double log_T_max, int per_decade) {
  const int n = static_cast<int>(std::lround((log_T_max - log_T_min) * per_decade)) + 1;
  std::vector<CoolingCurve::Node> nodes(static_cast<std::size_t>(n));
  electrons.resize(nodes.size());
  for (int k = 0; k < n; ++k) {
    CoolingCurve::Node& node = nodes[static_cast<std::size_t>(k)];
    node.T = std::pow(10.0, log_T_min + (log_T_max - log_T_min) * k / (n - 1));
    const Abundances a = ionisation_equilibrium(node.T, gas.helium_ratio());
    node.u = gas.internal_energy(node.T, a);
    const DensityDependence d = density_dependence(node.T, a);
    node.two_body = d.two_body;
    node.three_body = d.three_body;
    electrons[static_cast<std::size_t>(k)] = a.electrons;
  }
  return CoolingCurve(std::move(nodes));
}

CoolingModel::CoolingModel(const CoolingParameters& parameters)
    : p_(parameters),
      gas_{parameters.hydrogen_mass_fraction, parameters.gamma, parameters.constants} {
  if (!(p_.constants.boltzmann_k > 0.0 && p_.constants.proton_mass > 0.0))
    throw std::invalid_argument("CoolingModel: the cgs constants are not set");
  if (p_.model == Model::primordial_cie) curve_ = primordial_cooling_curve(gas_, node_electrons_);
  const double T_min = p_.minimum_temperature;
  u_floor_ = T_min > 0.0 ? internal_energy(T_min) : 0.0;
}

void CoolingModel::set_redshift(double z) {
  if (!curve_) return;
  const double T_cmb = p_.cmb_temperature_today * (1.0 + z);
  const double C = compton_coefficient(T_cmb, p_.constants);
  std::vector<double> compton(curve_->size());
  for (std::size_t k = 0; k < compton.size(); ++k)
    compton[k] = compton_cooling(C, node_electrons_[k], curve_->temperatures()[k], T_cmb);
  curve_->set_compton(compton);
}

double CoolingModel::lambda(double u, double n_H) const {
  if (!(u > u_floor_)) return 0.0;
  switch (p_.model) {
    case Model::constant_lambda:
      return p_.lambda_nH2;
    case Model::primordial_cie:
      return curve_->lambda(u, n_H);
    default:
      return 0.0;
  }
}

double CoolingModel::energy_rate(double u, double rho) const {
  const double n_H = hydrogen_density(rho);
  return -lambda(u, n_H) * n_H * n_H / rho;
}

double CoolingModel::cooled_energy(double u, double rho, double dt) const {
  if (!(u > u_floor_) || !(dt > 0.0) || !(rho > 0.0)) return u;
  const double n_H = hydrogen_density(rho);
  const double rate = n_H * n_H / rho;
  switch (p_.model) {
    case Model::constant_lambda:  // du/dt constant at fixed density
      return std::max(u - rate * p_.lambda_nH2 * dt, u_floor_);
    case Model::primordial_cie:
      return curve_->cool(u, n_H, rate, dt, u_floor_);
    default:
      return u;
  }
}

double CoolingModel::temperature(double u) const {
  if (p_.model == Model::primordial_cie) return curve_->temperature(u);
  return constant_lambda_temperature(u);
}

double CoolingModel::internal_energy(double T) const {
  if (p_.model == Model::primordial_cie)
    return gas_.internal_energy(T, ionisation_equilibrium(T, gas_.helium_ratio()));
  return constant_lambda_energy(T);
}

// mu = 4 / (1 + 3 X) neutral, 4 / (3 + 5 X) fully ionised (SWIFT's mu_neutral, mu_ionised).
double CoolingModel::constant_lambda_energy(double T) const {
  const double X = p_.hydrogen_mass_fraction;
  const double mu = T < ionisation_temperature ? 4.0 / (1.0 + 3.0 * X) : 4.0 / (3.0 + 5.0 * X);
  return p_.constants.boltzmann_k * T / ((p_.gamma - 1.0) * mu * p_.constants.proton_mass);
}

// SWIFT's cooling_get_temperature of the constant-Lambda model: T = mu (gamma - 1) m_p
// u / k_B with the neutral mu below the ionisation temperature and the ionised one
// above; between the two the gas is ionising at 1e4 K.
double CoolingModel::constant_lambda_temperature(double u) const {
  const double X = p_.hydrogen_mass_fraction;
  const double T_over_mu =
      (p_.gamma - 1.0) * u * p_.constants.proton_mass / p_.constants.boltzmann_k;
  const double mu_ionised = 4.0 / (3.0 + 5.0 * X), mu_neutral = 4.0 / (1.0 + 3.0 * X);
  if (T_over_mu * mu_ionised >= ionisation_temperature) return T_over_mu * mu_ionised;
  if (T_over_mu * mu_neutral < ionisation_temperature) return T_over_mu * mu_neutral;
  return ionisation_temperature;
}

}  // namespace sphs::cooling

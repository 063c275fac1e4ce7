#include "cooling_test_support.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <functional>

#include "cosmology/quadrature.hpp"

namespace sphs::cooling::test {
namespace {

double call(double x, void* f) {
  return (*static_cast<std::function<double(double)>*>(f))(x);
}

// The root of f in [lo, hi] (f(lo), f(hi) of opposite signs) to relative 1e-14.
double brent(std::function<double(double)> f, double lo, double hi) {
  gsl_function F{&call, &f};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, lo, hi);
  double x = 0.5 * (lo + hi);
  for (int k = 0; k < 500; ++k) {
    gsl_root_fsolver_iterate(s);
    x = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0.0,
                               1e-14) == GSL_SUCCESS)
      break;
  }
  gsl_root_fsolver_free(s);
  return x;
}

}  // namespace

DirectPrimordial::DirectPrimordial(const CoolingParameters& p, double rho, double redshift)
    : gas_{p.hydrogen_mass_fraction, p.gamma, p.constants} {
  cosmology::use_gsl_status_codes();
  n_H_ = gas_.hydrogen_density(rho);
  rate_ = n_H_ * n_H_ / rho;
  T_cmb_ = p.cmb_temperature_today * (1.0 + redshift);
  compton_ = redshift > 0.0 ? compton_coefficient(T_cmb_, p.constants) : 0.0;
}

double DirectPrimordial::internal_energy(double T) const {
  return gas_.internal_energy(T, ionisation_equilibrium(T, gas_.helium_ratio()));
}

double DirectPrimordial::temperature(double u) const {
  return std::exp(brent([&](double lT) { return internal_energy(std::exp(lT)) - u; }, std::log(1.0),
                        std::log(1e11)));
}

double DirectPrimordial::lambda(double u) const {
  const double T = temperature(u);
  return cooling_terms(T, n_H_, ionisation_equilibrium(T, gas_.helium_ratio()), compton_, T_cmb_)
      .total();
}

// In ln u: dt = u dln u / (rate Lambda(u)), smooth over the decades the gas crosses.
double DirectPrimordial::cooling_time(double u_from, double u_to) const {
  cosmology::Quadrature quadrature("the cooling time", 1e-10);
  return quadrature.singular(
      [&](double lu) {
        const double u = std::exp(lu);
        return u / (rate_ * lambda(u));
      },
      std::log(u_to), std::log(u_from));
}

double DirectPrimordial::solution(double u0, double t, double u_floor) const {
  if (t <= 0.0) return u0;
  if (cooling_time(u0, u_floor) <= t) return u_floor;
  return std::exp(brent([&](double lu) { return cooling_time(u0, std::exp(lu)) - t; },
                        std::log(u_floor), std::log(u0)));
}

}  // namespace sphs::cooling::test

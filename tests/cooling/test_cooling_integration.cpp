// The thermal update of the cooling models (physics/cooling/cooling_model.hpp): an
// isochoric gas cell cooled step by step against the solution of du/dt = -Lambda n_H^2
// / rho computed from the rates directly (GSL quadrature of dt = du / (rate Lambda) and
// root finding, cooling_test_support.cpp), for steps from 0.01 to 100 cooling times;
// the floor; constant Lambda against its closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cooling_test_support.hpp"
#include "units/physical_constants_cgs.hpp"

namespace sphs::cooling::test {
namespace {

// The mass density [g cm^-3] of hydrogen density n_H [cm^-3], hydrogen mass fraction X.
double density_of(double n_H, double X = 0.76) {
  return n_H * cgs::proton_mass / X;
}

struct Case {
  double T0, T_min, n_H;
};

// Largest relative error in T of the cell's state at the end of each step, for steps of
// `steps_per_cooling_time`^-1 initial cooling times, up to 3 initial cooling times and
// at least one step. The error of a state u_n at t_n off the curve is its distance in
// u along the curve, rate Lambda(u_n) |t(u_n) - t_n|, as a temperature.
double worst_temperature_error(const Case& c, double step_in_cooling_times, int* floor_steps) {
  const CoolingParameters p = parameters(Model::primordial_cie, c.T_min);
  const CoolingModel model(p);
  const double rho = density_of(c.n_H);
  const DirectPrimordial direct(p, rho);
  const double u0 = direct.internal_energy(c.T0);
  const double t_cool = u0 / (direct.rate() * direct.lambda(u0));
  const double dt = step_in_cooling_times * t_cool;
  const double u_floor = model.minimum_energy();
  const int steps = std::max(3, static_cast<int>(std::lround(3.0 / step_in_cooling_times)));
  double u = u0, worst = 0.0;
  *floor_steps = 0;
  for (int n = 1; n <= steps; ++n) {
    u = model.cooled_energy(u, rho, dt);
    const double t = n * dt;
    EXPECT_GE(u, u_floor) << "below the floor at step " << n;
    if (u <= u_floor) {
      ++*floor_steps;
      // The reference has reached the floor too, or is within the tolerance of it.
      const double u_ref = direct.solution(u0, t, u_floor);
      worst = std::max(worst, direct.temperature(u_ref) / direct.temperature(u) - 1.0);
      continue;
    }
    const double t_ref = direct.cooling_time(u0, u);
    const double du = direct.rate() * direct.lambda(u) * (t_ref - t);
    worst = std::max(worst, std::abs(direct.temperature(u + du) / direct.temperature(u) - 1.0));
  }
  return worst;
}

// Steps of 0.01 to 100 initial cooling times, from a hot halo gas (1e7 K) and from the
// He+ peak (1e5 K), down to floors at 1e4 K and 2e4 K, and below 1e4 K where the gas,
// short of electrons, creeps on with ever longer cooling times (floor 5e3 K). Tolerance 1e-3; the
// error is the table's interpolation between nodes 1/1000 dex apart.
TEST(CoolingIntegration, IsochoricCellFollowsTheOdeSolutionAtAnyStep) {
  for (const Case& c :
       {Case{1e7, 1e4, 0.1}, Case{1e5, 2e4, 1.0}, Case{3e6, 1.2e4, 1e-3}, Case{1e6, 5e3, 0.1}}) {
    for (double f : {0.01, 0.1, 1.0, 10.0, 100.0}) {
      int floor_steps = 0;
      const double e = worst_temperature_error(c, f, &floor_steps);
      std::printf("T0 %.0e K, T_min %.1e K, n_H %.0e: steps of %g t_cool: max error %.2e\n", c.T0,
                  c.T_min, c.n_H, f, e);
      EXPECT_LT(e, 1e-3) << "T0 " << c.T0 << " n_H " << c.n_H << " step " << f << " t_cool";
      if (f >= 10.0 && c.T_min >= 1e4) {
        EXPECT_GT(floor_steps, 0) << "a step of " << f << " cooling times";
      }
    }
  }
}

// One long step and the same time in many short ones land on the same state: the
// update is exact for the tabulated curve, so steps compose (to rounding).
TEST(CoolingIntegration, StepsCompose) {
  const CoolingModel model(parameters(Model::primordial_cie, 1e4));
  const double rho = density_of(0.1);
  const double u0 = model.internal_energy(3e6), dt = 1e13;
  double u = u0;
  for (int n = 0; n < 1000; ++n) u = model.cooled_energy(u, rho, dt);
  const double once = model.cooled_energy(u0, rho, 1000 * dt);
  EXPECT_LT(u, 0.5 * u0);  // it did cool
  EXPECT_NEAR(u / once, 1.0, 1e-10);
}

// The floor: never crossed, never raised from below, and the gas stays there.
TEST(CoolingIntegration, NeverBelowTheMinimumTemperature) {
  for (Model m : {Model::primordial_cie, Model::constant_lambda}) {
    const CoolingModel model(parameters(m, 3e4, 1e-22));
    const double rho = density_of(1.0), u_floor = model.minimum_energy();
    EXPECT_NEAR(model.temperature(u_floor) / 3e4, 1.0, 1e-4);
    for (double dt : {1e10, 1e13, 1e16, 1e20}) {
      const double u = model.cooled_energy(model.internal_energy(1e6), rho, dt);
      EXPECT_GE(u, u_floor);
      EXPECT_EQ(model.cooled_energy(u_floor, rho, dt), u_floor);
    }
    const double cold = 0.5 * u_floor;  // a gas below the floor is not heated
    EXPECT_EQ(model.cooled_energy(cold, rho, 1e16), cold);
    EXPECT_EQ(model.cooled_energy(model.internal_energy(1e6), rho, 1e20), u_floor);
  }
}

// Constant Lambda: du/dt = -lambda_nH2 n_H^2 / rho at fixed density, u linear in t to the
// floor (SWIFT's model): the update is the closed form to rounding at any step.
TEST(CoolingIntegration, ConstantLambdaClosedForm) {
  const double lambda = 1e-22, rho = density_of(0.1);
  const CoolingModel model(parameters(Model::constant_lambda, 1e4, lambda));
  const double n_H = model.hydrogen_density(rho), rate = lambda * n_H * n_H / rho;
  const double u0 = model.internal_energy(1e6), u_floor = model.minimum_energy();
  const double t_floor = (u0 - u_floor) / rate;
  for (double f : {0.01, 0.3, 1.0, 10.0}) {
    double u = u0;
    const double dt = f * u0 / rate;
    for (int n = 1; n * dt < 2.0 * t_floor; ++n) {
      u = model.cooled_energy(u, rho, dt);
      const double exact = std::max(u0 - rate * n * dt, u_floor);
      ASSERT_NEAR(u / exact, 1.0, 1e-12) << "step " << n << " of " << f << " t_cool";
    }
  }
  EXPECT_NEAR(model.energy_rate(u0, rho) / -rate, 1.0, 1e-14);
  EXPECT_EQ(model.energy_rate(u_floor, rho), 0.0);
  // SWIFT's temperature of the model: neutral mu = 4 / (1 + 3X) below 1e4 K, ionised
  // 4 / (3 + 5X) above.
  const double kT = cgs::boltzmann_k * 5e3, mu_n = 4.0 / (1.0 + 3.0 * 0.76);
  EXPECT_NEAR(model.internal_energy(5e3) / (1.5 * kT / (mu_n * cgs::proton_mass)), 1.0, 1e-14);
  EXPECT_NEAR(model.temperature(model.internal_energy(2e6)) / 2e6, 1.0, 1e-14);
  EXPECT_NEAR(model.temperature(model.internal_energy(5e3)) / 5e3, 1.0, 1e-14);
}

// The table against the rates: Lambda between the nodes (relative error of the power-law
// interpolation between nodes 1/1000 dex apart; measured 8e-5, where hydrogen ionises at
// 1.3-1.6e4 K), with the three-body and Compton terms of a low and a high density and a
// redshift.
TEST(CoolingIntegration, TableFollowsTheRates) {
  for (double z : {0.0, 3.0}) {
    CoolingModel model(parameters(Model::primordial_cie, 10.0));
    if (z > 0.0) model.set_redshift(z);
    for (double n_H : {1e-4, 1e3}) {
      const DirectPrimordial direct(model.parameters(), density_of(n_H), z);
      double worst = 0.0;
      for (double lT = 4.1; lT < 9.0; lT += 0.0137) {
        const double u = direct.internal_energy(std::pow(10.0, lT));
        worst = std::max(worst, std::abs(model.lambda(u, n_H) / direct.lambda(u) - 1.0));
      }
      EXPECT_LT(worst, 2e-4) << "n_H " << n_H << " z " << z;
    }
  }
}

// The rate the time-step criterion uses is the derivative of the update.
TEST(CoolingIntegration, EnergyRateIsTheUpdatesDerivative) {
  const CoolingModel model(parameters(Model::primordial_cie, 1e4));
  const double rho = density_of(0.1);
  for (double T : {2e4, 1e5, 1e6, 1e8}) {
    const double u = model.internal_energy(T), rate = model.energy_rate(u, rho);
    const double dt = 1e-6 * u / -rate;
    EXPECT_NEAR((model.cooled_energy(u, rho, dt) - u) / dt / rate, 1.0, 1e-5) << T;
  }
}

}  // namespace
}  // namespace sphs::cooling::test

// The formulas of physics/potentials/external_potential.hpp against closed forms:
// the Hernquist and NFW enclosed masses, the isothermal sphere's constant circular
// velocity, and a = -grad phi by central differences for every model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "potentials/external_potential.hpp"

namespace sphs {
namespace {

using potentials::ExternalPotential;
using potentials::Model;

ExternalPotential isothermal(double eps) {
  ExternalPotential p;
  p.model = Model::isothermal;
  p.vrot = 200.0;
  p.epsilon = eps;
  return p;
}
ExternalPotential hernquist(double eps) {
  ExternalPotential p;
  p.model = Model::hernquist;
  p.gm = 3.0;
  p.scale_length = 0.7;
  p.epsilon = eps;
  return p;
}
ExternalPotential nfw(double eps) {
  ExternalPotential p;
  p.model = Model::nfw;
  p.gm = 2.0;
  p.scale_length = 0.4;
  p.concentration = 8.0;
  p.epsilon = eps;
  return p;
}

TEST(ExternalPotentialFormulas, HernquistEnclosedMass) {
  const ExternalPotential p = hernquist(0.0);
  for (double r : {0.01, 0.3, 0.7, 2.0, 50.0}) {
    // M(<r) = M r^2 / (r + a)^2 (Hernquist 1990 eq. 3), and G M(<r) = r^2 |a(r)|.
    const double closed = 3.0 * r * r / ((r + 0.7) * (r + 0.7));
    EXPECT_NEAR(potentials::enclosed_gm(p, r), closed, 1e-14 * closed) << r;
    const auto e = potentials::evaluate(p, {r, 0.0, 0.0});
    EXPECT_NEAR(-e.acceleration[0] * r * r, closed, 1e-13 * closed) << r;
    EXPECT_NEAR(e.potential, -3.0 / (r + 0.7), 1e-14) << r;
  }
  // Half the mass within (1 + sqrt 2) a.
  EXPECT_NEAR(potentials::enclosed_gm(p, (1.0 + std::sqrt(2.0)) * 0.7), 1.5, 1e-13);
}

TEST(ExternalPotentialFormulas, NfwEnclosedMass) {
  const ExternalPotential p = nfw(0.0);
  const double rs = 0.4, c = 8.0, f = std::log(1.0 + c) - c / (1.0 + c);
  // M(<R_200) = M_200 at R_200 = c r_s.
  EXPECT_NEAR(potentials::enclosed_gm(p, c * rs), 2.0, 1e-13);
  for (double r : {0.01, 0.4, 1.0, 3.2, 20.0}) {
    // The integral of 4 pi r^2 rho, rho = rho_0 / (x (1 + x)^2), by the midpoint rule.
    const int n = 200000;
    const double rho0 = 2.0 / (4.0 * std::numbers::pi * rs * rs * rs * f);
    double m = 0.0;
    for (int k = 0; k < n; ++k) {
      const double q = (k + 0.5) * r / n, x = q / rs;
      m += 4.0 * std::numbers::pi * q * q * rho0 / (x * (1.0 + x) * (1.0 + x)) * (r / n);
    }
    EXPECT_NEAR(potentials::enclosed_gm(p, r), m, 1e-8 * m) << r;
    const auto e = potentials::evaluate(p, {0.0, r, 0.0});
    EXPECT_NEAR(-e.acceleration[1] * r * r, potentials::enclosed_gm(p, r), 1e-13 * m) << r;
  }
}

TEST(ExternalPotentialFormulas, IsothermalCircularVelocityIsConstant) {
  const ExternalPotential p = isothermal(0.0);
  for (double r : {1e-3, 0.1, 1.0, 10.0, 1e4}) {
    EXPECT_NEAR(potentials::circular_velocity(p, r), 200.0, 1e-11) << r;
    const auto e = potentials::evaluate(p, {0.0, 0.0, r});
    EXPECT_NEAR(std::sqrt(-e.acceleration[2] * r), 200.0, 1e-10) << r;
  }
}

// a = -grad phi by fourth-order central differences, softened and not, at points off the
// axes; relative error < 1e-8.
TEST(ExternalPotentialFormulas, AccelerationIsMinusGradientOfPotential) {
  double worst = 0.0;
  for (double eps : {0.0, 0.05}) {
    for (const ExternalPotential& p : {isothermal(eps), hernquist(eps), nfw(eps)}) {
      for (const std::array<double, 3> x :
           {std::array<double, 3>{0.3, -0.2, 0.1}, std::array<double, 3>{1.5, 0.7, -2.0},
            std::array<double, 3>{-0.02, 0.03, 0.01}}) {
        const auto a = potentials::evaluate(p, x).acceleration;
        const double amag = std::hypot(a[0], a[1], a[2]);
        for (int d = 0; d < 3; ++d) {
          const double h = 1e-3 * std::hypot(x[0], x[1], x[2]);
          auto phi = [&](double s) {
            std::array<double, 3> y = x;
            y[d] += s;
            return potentials::evaluate(p, y).potential;
          };
          const double grad = (-phi(2 * h) + 8 * phi(h) - 8 * phi(-h) + phi(-2 * h)) / (12 * h);
          const double err = std::abs(a[d] + grad) / amag;
          worst = std::max(worst, err);
          EXPECT_LT(err, 1e-8) << int(p.model) << " eps " << eps << " d " << d;
        }
      }
    }
  }
  std::printf("a = -grad phi: worst relative error %.3g\n", worst);
}

// SWIFT's criteria: a fraction of the circular period (Hernquist, NFW), |a|/|da/dt| on a
// circular orbit = r / v_c = period / 2 pi (isothermal).
TEST(ExternalPotentialFormulas, TimeSteps) {
  ExternalPotential h = hernquist(0.0);
  h.timestep_mult = 0.01;
  const double r = 1.3, vc = potentials::circular_velocity(h, r);
  const auto a = potentials::evaluate(h, {r, 0.0, 0.0}).acceleration;
  EXPECT_NEAR(potentials::time_step(h, {r, 0, 0}, {0, vc, 0}, a),
              0.01 * 2 * std::numbers::pi * r / vc, 1e-12);
  ExternalPotential s = isothermal(0.0);
  s.timestep_mult = 0.1;
  const auto as = potentials::evaluate(s, {r, 0.0, 0.0}).acceleration;
  EXPECT_NEAR(potentials::time_step(s, {r, 0, 0}, {0, 200.0, 0}, as), 0.1 * r / 200.0, 1e-14);
  s.timestep_mult = 0.0;
  EXPECT_TRUE(std::isinf(potentials::time_step(s, {r, 0, 0}, {0, 200.0, 0}, as)));
}

}  // namespace
}  // namespace sphs

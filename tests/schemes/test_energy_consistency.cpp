// The SPHS energy-consistent thermal equation (SPH:thermal_equation, decision
// 11.4; physics.md 4.1): with it, the pressure force and the entropy rate
// together conserve total energy pair by pair. Without dissipation,
//   dE/dt = sum_i m_i [v_i . a_i + rho_i^(gamma-1)/(gamma-1) dA_i/dt
//                      + (P_i/rho_i^2) d rho_i/dt],
// where the last term is the adiabatic heating of constant A as the standard
// density changes, d rho_i/dt = f_i sum_j m_j v_ij . grad_i W(r_ij, H_i)
// (f = 1/Omega, physics.md 3.3), summed here independently by brute force.
// The paper's entropy equation (`energy_consistent = false`) must leave a
// visible residual on the same particles, or the test would prove nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

template <int Dim, class K>
double energy_rate(bool energy_consistent, int n) {
  SphsParameters params;
  params.viscosity = false;
  params.entropy_dissipation = false;
  params.mass_dissipation = false;
  params.energy_consistent = energy_consistent;
  const SphsScheme<Dim, K> scheme(params, test::gas());
  auto box = test::unit_box(scheme);
  box.perturbed_lattice(n, 0.3, 21);
  const ParticleData& p = box.particles();
  // Strong entropy contrasts make the pressure vary within a kernel (where the
  // OSPH force and constant A disagree); unequal masses are allowed.
  test::randomise_state(box.particles(), Dim, 1.0, 0.8, 1.0, 0.3, 22);
  box.step();

  const double gamma = scheme.eos().gamma;
  const std::size_t N = p.size();
  double E = 0.0, Eabs = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double Hi = p.at(Field::smoothing_length, i);
    double rho_rate = 0.0, rho_dh = 0.0;
    for (std::size_t j = 0; j < N; ++j) {
      double dx[3] = {0, 0, 0}, r2 = 0.0, w = 0.0;
      for (int d = 0; d < Dim; ++d) {
        // The nearest image is the only one in reach (H < L/2).
        dx[d] = box.box().nearest(p.at(Field::position, i, d) - p.at(Field::position, j, d), d);
        r2 += dx[d] * dx[d];
      }
      if (r2 >= Hi * Hi) continue;
      const double r = std::sqrt(r2);
      rho_dh += p.at(Field::mass, j) * kernel_values<Dim, K>(r, 1.0 / Hi).dW_dH;
      if (r2 == 0.0) continue;
      for (int d = 0; d < Dim; ++d)
        w += (p.at(Field::velocity, i, d) - p.at(Field::velocity, j, d)) * dx[d] / r;
      rho_rate += p.at(Field::mass, j) * kernel_dW_dr<Dim, K>(r, Hi) * w;
    }
    const double m = p.at(Field::mass, i), rho = p.at(Field::density, i);
    rho_rate /= 1.0 + Hi * rho_dh / (Dim * rho);  // f = 1/Omega (3.3)
    double va = 0.0;
    for (int d = 0; d < Dim; ++d)
      va += p.at(Field::velocity, i, d) * p.at(Field::acceleration, i, d);
    const double terms[3] = {
        m * va, m * std::pow(rho, gamma - 1.0) / (gamma - 1.0) * p.at(Field::entropy_rate, i),
        m * p.at(Field::pressure, i) / (rho * rho) * rho_rate};
    for (double t : terms) {
      E += t;
      Eabs += std::fabs(t);
    }
  }
  return std::fabs(E) / Eabs;
}

template <int Dim, class K>
void check(int n) {
  const double consistent = energy_rate<Dim, K>(true, n);
  const double paper = energy_rate<Dim, K>(false, n);
  std::printf("%dD %-8s |dE/dt| / sum |terms|: energy_consistent %.2e, entropy (paper) %.2e\n", Dim,
              std::string(K::name).c_str(), consistent, paper);
  EXPECT_LT(consistent, 1e-12);  // rounding of sums of ~N_H terms per particle
  EXPECT_GT(paper, 1e-4);        // the residual the term removes
}

TEST(EnergyConsistency, OneD) {
  check<1, Hoct4Kernel>(120);
}
TEST(EnergyConsistency, TwoD) {
  check<2, Hoct4Kernel>(24);
  check<2, CubicKernel>(24);
}
TEST(EnergyConsistency, ThreeD) {
  check<3, Hoct4Kernel>(12);
}

// Mass dissipation changes rho_i = sum_j m_j W_ij without any motion, by
// sum_j (dm_j/dt) W(r_ij, H_i); SPHS keeps u_i under it (decision 11.16):
// dA_i/dt gains -(gamma-1) (A_i/rho_i) sum_j (dm_j/dt) W_ij, the dm/dt being those
// of the particles' last kicks (Field::kicked_mass_rate). Then
//   sum_i m_i [rho_i^(gamma-1)/(gamma-1) delta(dA_i/dt) + (P_i/rho_i^2) d rho_i/dt|_m] = 0,
// delta = the entropy rates with the preset dm/dt minus those with dm/dt = 0 (same
// particles), and d rho/dt|_m summed here by brute force.
template <int Dim, class K>
double mass_density_energy_rate(int n) {
  SphsParameters params;  // mass dissipation on (donor cell), energy_consistent
  const SphsScheme<Dim, K> scheme(params, test::gas());
  auto box = test::unit_box(scheme);
  box.perturbed_lattice(n, 0.3, 31);
  ParticleData& p = box.particles();
  test::randomise_state(p, Dim, 1.0, 0.5, 1.0, 0.5, 32);
  test::set_alpha(p, 1.0);
  const std::size_t N = p.size();
  // The preset dm/dt: a fixed pseudo-random function of the (randomised) mass.
  // The first rates travel in a field the step does not touch (mass_full,
  // written by kicks only).
  const auto mdot_of = [](double m) { return 0.1 * std::sin(1.0 + 7300.0 * m); };
  box.step();  // converge H first
  for (std::size_t i = 0; i < N; ++i)
    p.at(Field::kicked_mass_rate, i) = mdot_of(p.at(Field::mass, i));
  box.step();
  for (std::size_t i = 0; i < N; ++i) p.at(Field::mass_full, i) = p.at(Field::entropy_rate, i);
  for (std::size_t i = 0; i < N; ++i) p.at(Field::kicked_mass_rate, i) = 0.0;
  box.step();
  const double gamma = scheme.eos().gamma;
  double E = 0.0, Eabs = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double Hi = p.at(Field::smoothing_length, i);
    double rho_m = 0.0;
    for (std::size_t j = 0; j < N; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double dx =
            box.box().nearest(p.at(Field::position, i, d) - p.at(Field::position, j, d), d);
        r2 += dx * dx;
      }
      if (r2 < Hi * Hi)
        rho_m += mdot_of(p.at(Field::mass, j)) * kernel_W<Dim, K>(std::sqrt(r2), Hi);
    }
    const double m = p.at(Field::mass, i), rho = p.at(Field::density, i);
    const double terms[2] = {m * std::pow(rho, gamma - 1.0) / (gamma - 1.0) *
                                 (p.at(Field::mass_full, i) - p.at(Field::entropy_rate, i)),
                             m * p.at(Field::pressure, i) / (rho * rho) * rho_m};
    for (double t : terms) {
      E += t;
      Eabs += std::fabs(t);
    }
  }
  EXPECT_GT(Eabs, 0.0);
  return std::fabs(E) / Eabs;
}

TEST(EnergyConsistency, MassDrivenDensityChange) {
  const double e1 = mass_density_energy_rate<1, Hoct4Kernel>(120);
  const double e2 = mass_density_energy_rate<2, Hoct4Kernel>(24);
  const double e3 = mass_density_energy_rate<3, CubicKernel>(10);
  std::printf("mass-driven density change |dE/dt| / sum |terms|: 1D %.2e 2D %.2e 3D %.2e\n", e1, e2,
              e3);
  for (double e : {e1, e2, e3}) EXPECT_LT(e, 1e-12);
}

}  // namespace
}  // namespace sphs

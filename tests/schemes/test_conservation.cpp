// One force evaluation on a disordered box with random velocities, entropies
// (and masses): total momentum change vanishes to rounding; with the
// dissipation terms on, the total energy rate of the dissipation vanishes to
// rounding; SPHS mass dissipation conserves mass, momentum and energy.
//
// Energy: the pressure force of OSPH/SPHS (4.1) is not energy-conserving by
// construction (A is evolved, physics.md 4.1 note), and in the entropy
// formulation the adiabatic energy exchange has no explicit rate. The test
// therefore isolates the dissipative part: rates with dissipation on minus
// rates with it off (same particles, same densities),
//   dE/dt = sum_i [m_i v_i . da_i + m_i du_i + mdot_i (v_i^2/2 + u_i)],
//   du_i = rho_i^(gamma-1)/(gamma-1) dA_i/dt,
// normalised by the sum of the absolute values of the terms.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

struct Conservation {
  double momentum;  // |sum (m a + mdot v)| / sum m |a|
  double energy;    // |dE/dt| / sum |terms|
  double mass;      // |sum mdot| / sum |mdot| (0 when no mass dissipation)
  double max_mdot;  // max |mdot| / m (to show the test is not vacuous)
};

template <int Dim, class On, class Off>
Conservation check(const On& on, const Off& off, int n, double mass_spread) {
  static_assert(On::dimension == Dim && Off::dimension == Dim);
  auto box = test::unit_box(on);
  box.perturbed_lattice(n, 0.3, 11);
  const ParticleData& p = box.particles();
  test::randomise_state(box.particles(), Dim, 1.0, 0.3, 1.0, mass_spread, 12);
  test::set_alpha(box.particles(), 1.0);
  box.step();
  const std::size_t N = p.size();
  const double gamma = on.eos().gamma;
  std::vector<double> a_on(3 * N), Adot_on(N), mdot(N, 0.0);
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < 3; ++d) a_on[3 * i + d] = p.at(Field::acceleration, i, d);
    Adot_on[i] = p.at(Field::entropy_rate, i);
    if (p.has(Field::mass_rate)) mdot[i] = p.at(Field::mass_rate, i);
  }
  // Momentum (everything on).
  double P[3] = {0, 0, 0}, Pabs = 0, M = 0, Mabs = 0, max_mdot = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double m = p.at(Field::mass, i);
    double a2 = 0;
    for (int d = 0; d < Dim; ++d) {
      P[d] += m * a_on[3 * i + d] + mdot[i] * p.at(Field::velocity, i, d);
      a2 += a_on[3 * i + d] * a_on[3 * i + d];
    }
    Pabs += m * std::sqrt(a2);
    M += mdot[i];
    Mabs += std::fabs(mdot[i]);
    max_mdot = std::max(max_mdot, std::fabs(mdot[i]) / m);
  }
  // Dissipation off, same state (H starts from the converged one).
  auto box_off = test::unit_box(off);
  box_off.from_particles(p);
  box_off.step();  // re-derives alpha etc. from the off parameters
  const ParticleData& q = box_off.particles();
  double E = 0, Eabs = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double m = q.at(Field::mass, i);
    double v2 = 0, vda = 0;
    for (int d = 0; d < Dim; ++d) {
      const double v = q.at(Field::velocity, i, d);
      v2 += v * v;
      vda += v * (a_on[3 * i + d] - q.at(Field::acceleration, i, d));
    }
    const double du = std::pow(q.at(Field::density, i), gamma - 1.0) / (gamma - 1.0) *
                      (Adot_on[i] - q.at(Field::entropy_rate, i));
    const double u = test::internal_energy(q, i, gamma);
    const double terms[3] = {m * vda, m * du, mdot[i] * (0.5 * v2 + u)};
    for (double t : terms) {
      E += t;
      Eabs += std::fabs(t);
    }
  }
  double Pn = 0;
  for (double x : P) Pn += x * x;
  return {std::sqrt(Pn) / Pabs, std::fabs(E) / Eabs, Mabs > 0 ? std::fabs(M) / Mabs : 0.0,
          max_mdot};
}

void report(const char* what, const Conservation& c) {
  std::printf("%-28s momentum %.2e  energy %.2e  mass %.2e  max|mdot/m| %.2e\n", what, c.momentum,
              c.energy, c.mass, c.max_mdot);
}

constexpr double kMomentumTol = 1e-12;  // required: |sum m a| / sum m |a| < 1e-12
// The energy rate is a difference of two force evaluations whose pressure parts
// (~|a_P|) cancel: rounding ~1e-16 |a_P| / |a_diss| per particle. Stated tolerance:
constexpr double kEnergyTol = 1e-11;

template <int Dim, class K>
void check_schemes(int n) {
  {
    const auto c = check<Dim>(test::classic<Dim, K>(true), test::classic<Dim, K>(false), n, 0.3);
    report((std::to_string(Dim) + "D classic/" + std::string(K::name)).c_str(), c);
    EXPECT_LT(c.momentum, kMomentumTol);
    EXPECT_LT(c.energy, kEnergyTol);
  }
  {
    const auto c = check<Dim>(test::osph<Dim, K>(true), test::osph<Dim, K>(false), n, 0.3);
    report((std::to_string(Dim) + "D osph/" + std::string(K::name)).c_str(), c);
    EXPECT_LT(c.momentum, kMomentumTol);
    EXPECT_LT(c.energy, kEnergyTol);
  }
  for (auto frame : {MassDissipationFrame::donor_cell, MassDissipationFrame::pair_mean,
                     MassDissipationFrame::particle}) {
    const auto c = check<Dim>(test::sphs_scheme<Dim, K>(true, frame),
                              test::sphs_scheme<Dim, K>(false), n, 0.3);
    const char* name = frame == MassDissipationFrame::donor_cell  ? " donor"
                       : frame == MassDissipationFrame::pair_mean ? " pair"
                                                                  : " particle";
    report((std::to_string(Dim) + "D sphs/" + std::string(K::name) + name).c_str(), c);
    EXPECT_LT(c.momentum, kMomentumTol);
    EXPECT_LT(c.energy, kEnergyTol);
    EXPECT_LT(c.mass, 1e-12);
    EXPECT_GT(c.max_mdot, 1e-3);  // mass dissipation really acted
  }
}

TEST(Conservation, OneD) {
  check_schemes<1, CubicKernel>(100);
  check_schemes<1, Hoct4Kernel>(100);
}
TEST(Conservation, TwoD) {
  check_schemes<2, CubicKernel>(24);
  check_schemes<2, QuinticKernel>(24);
  check_schemes<2, WendlandC2Kernel>(24);
  check_schemes<2, WendlandC4Kernel>(24);
  check_schemes<2, WendlandC6Kernel>(32);
  check_schemes<2, Hoct4Kernel>(32);
}
TEST(Conservation, ThreeD) {
  check_schemes<3, CubicKernel>(10);
  check_schemes<3, QuinticKernel>(12);
}
TEST(Conservation, ThreeDHoct4) {
  check_schemes<3, Hoct4Kernel>(16);
}

}  // namespace
}  // namespace sphs

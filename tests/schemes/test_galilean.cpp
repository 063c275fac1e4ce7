// Galilean invariance: boosting every velocity by 100 sound speeds leaves the
// accelerations and dA/dt unchanged (physics.md 1: everything depends on v_ij and
// the fit is re-centred on v_i, 5.4). Stated tolerance: max |delta| / max |value|
// < 1e-9 (rounding of v_ij = (v_i + U) - (v_j + U) costs ~|U|/|v_ij| eps ~ 1e-14).
// The paper's particle-frame mass dissipation (eqs. 39-40) is NOT invariant; the
// test shows it (the default donor-cell frame, decision 11.16, and the pair-mean frame,
// 11.12, use only relative velocities).
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

struct Change {
  double a, Adot;
};

template <int Dim, class Scheme>
Change boost_change(const Scheme& s, int n, double mass_spread) {
  static_assert(Scheme::dimension == Dim);
  auto box = test::unit_box(s);
  box.perturbed_lattice(n, 0.3, 21);
  ParticleData& p = box.particles();
  test::randomise_state(p, Dim, 1.0, 0.3, 0.5, mass_spread, 22);
  test::set_alpha(p, 1.0);
  box.step();
  const std::size_t N = p.size();
  std::vector<double> a(3 * N), Adot(N);
  double cmax = 0, amax = 0, Amax = 0;
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < 3; ++d) a[3 * i + d] = p.at(Field::acceleration, i, d);
    Adot[i] = p.at(Field::entropy_rate, i);
    cmax = std::max(cmax, p.at(Field::sound_speed, i));
  }
  const double U[3] = {100.0 * cmax, -70.0 * cmax, 50.0 * cmax};
  for (std::size_t i = 0; i < N; ++i)
    for (int d = 0; d < Dim; ++d) p.at(Field::velocity, i, d) += U[d];
  test::set_alpha(p, 1.0);
  box.step();
  double da = 0, dA = 0;
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < Dim; ++d) {
      amax = std::max(amax, std::fabs(a[3 * i + d]));
      da = std::max(da, std::fabs(p.at(Field::acceleration, i, d) - a[3 * i + d]));
    }
    Amax = std::max(Amax, std::fabs(Adot[i]));
    dA = std::max(dA, std::fabs(p.at(Field::entropy_rate, i) - Adot[i]));
  }
  return {da / amax, dA / Amax};
}

constexpr double kTol = 1e-9;

template <int Dim>
void check_cheap(int n) {
  const auto c1 = boost_change<Dim>(test::classic<Dim, CubicKernel>(true), n, 0.3);
  const auto c4 = boost_change<Dim>(test::sphs_scheme<Dim, WendlandC4Kernel>(true), n, 0.3);
  std::printf("Galilean %dD (boost 100 c): classic/cubic %.1e %.1e | sphs/wendland_c4 %.1e %.1e\n",
              Dim, c1.a, c1.Adot, c4.a, c4.Adot);
  for (const Change& c : {c1, c4}) {
    EXPECT_LT(c.a, kTol);
    EXPECT_LT(c.Adot, kTol);
  }
}
template <int Dim>
void check_hoct4(int n) {
  const auto c2 = boost_change<Dim>(test::osph<Dim, Hoct4Kernel>(true), n, 0.3);
  const auto c3 = boost_change<Dim>(test::sphs_scheme<Dim, Hoct4Kernel>(true), n, 0.3);
  const auto c5 = boost_change<Dim>(
      test::sphs_scheme<Dim, Hoct4Kernel>(true, MassDissipationFrame::particle), n, 0.3);
  std::printf(
      "Galilean %dD (boost 100 c): osph/hoct4 %.1e %.1e | sphs/hoct4 %.1e %.1e | "
      "sphs/hoct4 particle-frame %.1e %.1e\n",
      Dim, c2.a, c2.Adot, c3.a, c3.Adot, c5.a, c5.Adot);
  for (const Change& c : {c2, c3}) {
    EXPECT_LT(c.a, kTol);
    EXPECT_LT(c.Adot, kTol);
  }
  EXPECT_GT(c5.a, 1e-3);  // eqs. 39-40 depend on the frame
}

TEST(GalileanInvariance, OneD) {
  check_cheap<1>(100);
  check_hoct4<1>(100);
}
TEST(GalileanInvariance, TwoD) {
  check_cheap<2>(24);
  check_hoct4<2>(32);
}
TEST(GalileanInvariance, ThreeD) {
  check_cheap<3>(10);
}
TEST(GalileanInvariance, ThreeDHoct4) {
  check_hoct4<3>(16);
}

}  // namespace
}  // namespace sphs

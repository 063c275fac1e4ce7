// Two accuracy comparisons between classic SPH (cubic) and SPHS (HOCT4):
//  * Gresho-Chan vortex (physics.md 8.3) on a lattice disordered by 5% of the
//    spacing: the pressure acceleration should be -v_phi^2/R r_hat.
//  * The E0 error (physics.md 4.3) per kernel and neighbour number on a perturbed
//    3D lattice (the table is copied into docs/physics-decisions.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

// Gresho profile (physics.md 8.3).
double gresho_vphi(double R) {
  return R < 0.2 ? 5 * R : (R < 0.4 ? 2 - 5 * R : 0.0);
}
double gresho_P(double R) {
  if (R < 0.2) return 5 + 12.5 * R * R;
  if (R < 0.4) return 9 + 12.5 * R * R - 20 * R + 4 * std::log(5 * R);
  return 3 + 4 * std::log(2.0);
}

struct GreshoError {
  double particle;  // sum_i |a_i - a_exact(x_i)| / sum_i |a_exact(x_i)|
  double profile;   // the same for the azimuthal mean a_R in rings of width 0.02
};

// Initial state: the Gresho velocity, and entropies set from the analytic
// pressure and the SPH density (A_i = P(R_i) / rho_i^gamma), so that P_i = P(R_i)
// exactly and the error measured is that of the force discretisation alone.
template <class Scheme>
GreshoError gresho_error(const Scheme& s, int n, double neighbours) {
  auto box = test::unit_box(s);
  box.perturbed_lattice(n, 0.05, 31).set_neighbours(neighbours);
  ParticleData& p = box.particles();
  const double gamma = s.eos().gamma;
  auto radius = [&](std::size_t i, double& x, double& y) {
    x = p.at(Field::position, i, 0) - 0.5;
    y = p.at(Field::position, i, 1) - 0.5;
    return std::hypot(x, y);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    double x, y;
    const double R = radius(i, x, y);
    p.at(Field::entropy, i) = gresho_P(R);
    const double v = gresho_vphi(R);
    p.at(Field::velocity, i, 0) = R > 0 ? -v * y / R : 0.0;
    p.at(Field::velocity, i, 1) = R > 0 ? v * x / R : 0.0;
  }
  box.density();
  for (std::size_t i = 0; i < p.size(); ++i) {
    double x, y;
    p.at(Field::entropy, i) = gresho_P(radius(i, x, y)) * std::pow(p.at(Field::density, i), -gamma);
  }
  box.density();
  box.gradient();
  box.force();
  constexpr int nb = 25;
  double err = 0, norm = 0, ring_a[nb] = {}, ring_exact[nb] = {};
  for (std::size_t i = 0; i < p.size(); ++i) {
    double x, y;
    const double R = radius(i, x, y);
    if (R == 0) continue;
    const double v = gresho_vphi(R);
    const double ar = -v * v / R;
    const double ax = p.at(Field::acceleration, i, 0), ay = p.at(Field::acceleration, i, 1);
    err += std::hypot(ax - ar * x / R, ay - ar * y / R);
    norm += std::fabs(ar);
    const int b = static_cast<int>(R / 0.02);
    if (b < nb) {
      ring_a[b] += (ax * x + ay * y) / R;
      ring_exact[b] += ar;
    }
  }
  double perr = 0, pnorm = 0;
  for (int b = 0; b < nb; ++b) {
    perr += std::fabs(ring_a[b] - ring_exact[b]);
    pnorm += std::fabs(ring_exact[b]);
  }
  return {err / norm, perr / pnorm};
}

// Equal particle number (128^2), neighbour numbers as named (cubic-48,
// HOCT4-442; in 2D these are more neighbours than the same-eta equivalents 15
// and 70, which are printed for comparison). With 5% disorder the per-particle
// error is dominated by the E0 term (2 P / rho) E0 (physics.md 4.3; P ~ 6 here):
// it does not converge with resolution, only with neighbour number.
TEST(Gresho, SphsHoct4BeatsClassicCubic) {
  const int n = 128;
  ClassicParameters cp;
  cp.alpha = 0.0;  // pressure acceleration only
  SphsParameters sp;
  sp.viscosity = false;
  OsphParameters op;
  op.alpha = 0.0;
  const ClassicScheme<2, CubicKernel> classic(cp, test::gas());
  const SphsScheme<2, Hoct4Kernel> sphs(sp, test::gas());
  const auto c48 = gresho_error(classic, n, 48);
  const auto c15 = gresho_error(classic, n, CubicKernel::recommended_neighbours<2>());
  const auto s442 = gresho_error(sphs, n, 442);
  const auto s70 = gresho_error(sphs, n, Hoct4Kernel::recommended_neighbours<2>());
  const auto o442 = gresho_error(OsphScheme<2, Hoct4Kernel>(op, test::gas()), n, 442);
  std::printf(
      "Gresho 128^2, 5%% disorder: error per particle / of the ring profile\n"
      "  classic/cubic-48 %.3f / %.3f   classic/cubic-15 %.3f / %.3f\n"
      "  sphs/hoct4-442 %.3f / %.3f   sphs/hoct4-70 %.3f / %.3f   osph/hoct4-442 %.3f / %.3f\n",
      c48.particle, c48.profile, c15.particle, c15.profile, s442.particle, s442.profile,
      s70.particle, s70.profile, o442.particle, o442.profile);
  EXPECT_LT(s442.particle, c48.particle);
  EXPECT_LT(s442.profile, c48.profile);
  EXPECT_LT(s70.particle, c15.particle);  // also at the same-eta neighbour numbers
  EXPECT_LT(s442.profile, 0.12);          // the ring-mean acceleration follows -v_phi^2/R
}

// E0_i = sum_j V_j grad_i Wbar_ij (physics.md 4.3), measured through the real
// OSPH force with a uniform pressure P0 and v = 0: a_i = -(2 P0 / rho_i) E0_i.
// Returned: mean and rms of |E0_i| H_i (dimensionless).
template <class K>
std::pair<double, double> e0_error(double neighbours, int n, double perturb) {
  OsphParameters op;
  op.weighted_density = false;
  op.alpha = 0.0;
  const OsphScheme<3, K> s(op, test::gas());
  auto box = test::unit_box(s);
  box.perturbed_lattice(n, perturb, 41)
      .set_entropy([](const Vec3&) { return 1.0; })
      .set_neighbours(neighbours);
  box.density();
  ParticleData& p = box.particles();
  const double P0 = 1.0, gamma = s.eos().gamma;
  for (std::size_t i = 0; i < p.size(); ++i)
    p.at(Field::entropy, i) = P0 * std::pow(p.at(Field::density, i), -gamma);
  box.density();  // P_i = P0 now
  box.force();
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double e2 = 0;
    for (int d = 0; d < 3; ++d) {
      const double e = -p.at(Field::acceleration, i, d) * p.at(Field::density, i) / (2 * P0);
      e2 += e * e;
    }
    const double eH = std::sqrt(e2) * p.at(Field::smoothing_length, i);
    sum += eH;
    sum2 += eH * eH;
  }
  const double N = static_cast<double>(p.size());
  return {sum / N, std::sqrt(sum2 / N)};
}

TEST(E0Error, Hoct4With442BeatsCubicWith48) {
  struct Row {
    const char* kernel;
    double NH;
    std::pair<double, double> e;
  };
  const int n = 16;
  const double perturb = 0.1;  // +-10% of the spacing per coordinate
  Row rows[] = {
      {"cubic", 32, e0_error<CubicKernel>(32, n, perturb)},
      {"cubic", 48, e0_error<CubicKernel>(48, n, perturb)},
      {"cubic", 64, e0_error<CubicKernel>(64, n, perturb)},
      {"quintic", 180, e0_error<QuinticKernel>(180, n, perturb)},
      {"wendland_c2", 100, e0_error<WendlandC2Kernel>(100, n, perturb)},
      {"wendland_c4", 200, e0_error<WendlandC4Kernel>(200, n, perturb)},
      {"wendland_c6", 400, e0_error<WendlandC6Kernel>(400, n, perturb)},
      {"hoct4", 100, e0_error<Hoct4Kernel>(100, n, perturb)},
      {"hoct4", 442, e0_error<Hoct4Kernel>(442, n, perturb)},
  };
  std::printf("| kernel | N_H | mean abs(E0) H | rms abs(E0) H |\n|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %.0f | %.3e | %.3e |\n", r.kernel, r.NH, r.e.first, r.e.second);
  EXPECT_LT(rows[8].e.first, rows[1].e.first);    // HOCT4-442 < cubic-48 (mean)
  EXPECT_LT(rows[8].e.second, rows[1].e.second);  // and rms
}

}  // namespace
}  // namespace sphs

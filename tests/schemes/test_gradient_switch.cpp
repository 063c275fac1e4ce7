// The SPHS gradient estimator (physics.md 5.4) is exact for linear velocity
// fields on a random particle distribution and gives grad(div v) exactly for a
// quadratic field; the alpha_loc switch (6.1) is zero for uniform compression and
// rigid rotation and positive ahead of a converging flow. Also: the standard SPH
// div/curl of the classic scheme (5.1) has the right sign and size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <utility>

#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

// Velocity field v_c(x) = G_cb y_b + (1/2) Q_cab y_a y_b, y = x - centre.
struct Field2 {
  double G[3][3] = {};
  double Q[3][3][3] = {};  // symmetric in (a, b)
  double centre = 0.5;
  void velocity(const double x[3], double v[3], int dim) const {
    double y[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) y[d] = x[d] - centre;
    for (int c = 0; c < dim; ++c) {
      v[c] = 0.3;  // offset: the fit must not care
      for (int b = 0; b < dim; ++b) v[c] += G[c][b] * y[b];
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b) v[c] += 0.5 * Q[c][a][b] * y[a] * y[b];
    }
  }
  // grad v at x
  double gradient(const double x[3], int c, int b, int dim) const {
    double g = G[c][b];
    for (int a = 0; a < dim; ++a) g += Q[c][b][a] * (x[a] - centre);
    return g;
  }
  // d_a(div v) = sum_c Q_c a c (constant)
  double grad_div(int a, int dim) const {
    double s = 0;
    for (int c = 0; c < dim; ++c) s += Q[c][a][c];
    return s;
  }
};

Field2 random_field(int dim, bool quadratic, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Field2 f;
  for (int c = 0; c < dim; ++c)
    for (int b = 0; b < dim; ++b) f.G[c][b] = u(rng);
  if (quadratic)
    for (int c = 0; c < dim; ++c)
      for (int a = 0; a < dim; ++a)
        for (int b = a; b < dim; ++b) f.Q[c][a][b] = f.Q[c][b][a] = 4.0 * u(rng);
  return f;
}

// Random closed box, the field applied, one density + gradient pass (every
// dissipation term on, as SphsParameters' defaults).
template <int Dim, class K>
ParticleData gradient_pass(const Field2& field, std::size_t N, double neighbours,
                           const SphsParameters& params = {}) {
  auto box = test::unit_box(SphsScheme<Dim, K>{params, test::gas()}, /*periodic=*/false);
  box.random(N, 5)
      .set_neighbours(neighbours)
      .set_velocity([&](const Vec3& x) {
        Vec3 v{0.0, 0.0, 0.0};
        field.velocity(x.data(), v.data(), Dim);
        return v;
      })
      .set_entropy([](const Vec3&) { return 1.0; });
  box.density();
  box.gradient();
  return box.particles();
}

template <int Dim, class K>
void check_fit(bool quadratic, std::size_t N, double neighbours, double tol) {
  const Field2 f = random_field(Dim, quadratic, 7 + Dim);
  ParticleData p = gradient_pass<Dim, K>(f, N, neighbours);
  double scale = 0, err = 0, gd_scale = 0, gd_err = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double x[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) x[d] = p.at(Field::position, i, d);
    for (int c = 0; c < Dim; ++c)
      for (int b = 0; b < Dim; ++b) {
        const double exact = f.gradient(x, c, b, Dim);
        scale = std::max(scale, std::fabs(exact));
        err = std::max(err, std::fabs(p.at(Field::velocity_gradient, i, 3 * c + b) - exact));
      }
    for (int a = 0; a < Dim; ++a) {
      gd_scale = std::max(gd_scale, std::fabs(f.grad_div(a, Dim)));
      gd_err =
          std::max(gd_err, std::fabs(p.at(Field::grad_div_velocity, i, a) - f.grad_div(a, Dim)));
    }
  }
  std::printf("fit %dD %-11s %s N=%zu N_H=%.0f: max rel. grad v error %.2e, grad div error %.2e\n",
              Dim, std::string(K::name).c_str(), quadratic ? "quadratic" : "linear   ", p.size(),
              neighbours, err / scale, gd_scale > 0 ? gd_err / gd_scale : gd_err);
  EXPECT_LT(err / scale, tol);
  if (quadratic)
    EXPECT_LT(gd_err / gd_scale, tol);
  else
    EXPECT_LT(gd_err, tol);
}

TEST(GradientFit, ExactForLinearFieldsOnRandomPoints) {
  // 1D random points with ~10 neighbours cluster: the 3x3 fit is then poorly
  // conditioned and exact only to ~1e-9 (stated tolerance 1e-6 in 1D).
  check_fit<1, CubicKernel>(false, 300, 8, 1e-6);
  check_fit<1, Hoct4Kernel>(false, 300, 10, 1e-6);
  check_fit<2, CubicKernel>(false, 900, 24, 1e-10);
  check_fit<2, Hoct4Kernel>(false, 900, 70, 1e-10);
  check_fit<3, CubicKernel>(false, 2000, 60, 1e-10);
  check_fit<3, WendlandC4Kernel>(false, 2000, 200, 1e-10);
}

TEST(GradientFit, GradDivExactForQuadraticFields) {
  check_fit<1, CubicKernel>(true, 300, 8, 1e-6);
  check_fit<2, WendlandC2Kernel>(true, 900, 30, 1e-8);
  check_fit<2, Hoct4Kernel>(true, 900, 70, 1e-8);
  check_fit<3, CubicKernel>(true, 2000, 60, 1e-8);
  check_fit<3, Hoct4Kernel>(true, 3000, 442, 1e-8);
}

// alpha_loc for a linear flow: uniform compression and rigid rotation.
template <int Dim, class K>
double max_alpha_loc(const Field2& f) {
  ParticleData p = gradient_pass<Dim, K>(f, Dim == 1 ? 300 : (Dim == 2 ? 900 : 2000),
                                         K::template recommended_neighbours<Dim>() * 1.3);
  double m = 0;
  for (std::size_t i = 0; i < p.size(); ++i) m = std::max(m, p.at(Field::viscosity_alpha_local, i));
  return m;
}

TEST(AlphaSwitch, ZeroForUniformCompression) {
  for (int dim = 1; dim <= 3; ++dim) {
    Field2 f;
    for (int d = 0; d < dim; ++d) f.G[d][d] = -1.0;  // v = -(x - centre)
    const double a =
        dim == 1 ? max_alpha_loc<1, Hoct4Kernel>(f)
                 : (dim == 2 ? max_alpha_loc<2, Hoct4Kernel>(f) : max_alpha_loc<3, CubicKernel>(f));
    std::printf("uniform compression %dD: max alpha_loc %.2e\n", dim, a);
    EXPECT_LT(a, 1e-8);
  }
}

TEST(AlphaSwitch, ZeroForRigidRotation) {
  Field2 f2;
  f2.G[0][1] = -1.0;
  f2.G[1][0] = 1.0;  // v = Omega z x y, Omega = 1
  const double a2 = max_alpha_loc<2, Hoct4Kernel>(f2);
  Field2 f3;  // Omega = (0.3, -0.5, 0.8)
  const double W[3] = {0.3, -0.5, 0.8};
  f3.G[0][1] = -W[2];
  f3.G[0][2] = W[1];
  f3.G[1][0] = W[2];
  f3.G[1][2] = -W[0];
  f3.G[2][0] = -W[1];
  f3.G[2][1] = W[0];
  const double a3 = max_alpha_loc<3, CubicKernel>(f3);
  std::printf("rigid rotation: max alpha_loc 2D %.2e 3D %.2e\n", a2, a3);
  EXPECT_LT(a2, 1e-8);
  EXPECT_LT(a3, 1e-8);
}

// The floor of alpha (6.3) scaled by the Balsara factor (decision 11.17): in a
// pure shear flow (div v = 0, curl v = -1) alpha rises to alpha_min only without
// the factor; under uniform compression (curl v = 0, f_B ~ 1) to alpha_min with or
// without it.
TEST(AlphaSwitch, FloorFollowsBalsaraFactor) {
  Field2 shear, compression;
  shear.G[0][1] = 1.0;  // v_x = y - centre
  compression.G[0][0] = compression.G[1][1] = -1.0;
  for (bool scaled : {true, false}) {
    SphsParameters params;
    params.alpha_min = 0.2;
    params.alpha_min_balsara = scaled;
    auto alpha_range = [&](const Field2& f) {
      const ParticleData p = gradient_pass<2, Hoct4Kernel>(f, 900, 90.0, params);
      double lo = 1e30, hi = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        lo = std::min(lo, p.at(Field::viscosity_alpha, i));
        hi = std::max(hi, p.at(Field::viscosity_alpha, i));
      }
      return std::pair{lo, hi};
    };
    const auto [shear_lo, shear_hi] = alpha_range(shear);
    const auto [comp_lo, comp_hi] = alpha_range(compression);
    std::printf("floor %s: alpha in shear [%.2e, %.2e], in compression [%.3f, %.3f]\n",
                scaled ? "alpha_min f_B" : "alpha_min    ", shear_lo, shear_hi, comp_lo, comp_hi);
    if (scaled) {
      EXPECT_LT(shear_hi, 1e-3 * params.alpha_min);
    } else {
      EXPECT_DOUBLE_EQ(shear_lo, params.alpha_min);
    }
    EXPECT_NEAR(comp_lo, params.alpha_min, 1e-3 * params.alpha_min);
    EXPECT_NEAR(comp_hi, params.alpha_min, 1e-3 * params.alpha_min);
  }
}

// Converging flow v_x = -V tanh((x - 1/2)/ell), at t = 0 (before any crossing):
// the switch fires where the compression rate changes over a kernel length, and
// not far from the front (|x - 1/2| > 8 ell), which must hold particles more
// than H from the walls: 8 ell + H < 1/2 (3D: H ~ 0.11, so ell = 0.04).
template <int Dim, class K>
void converging(double ell) {
  auto box = test::unit_box(test::sphs_scheme<Dim, K>(true), /*periodic=*/false);
  const int n = Dim == 1 ? 400 : (Dim == 2 ? 60 : 20);
  box.perturbed_lattice(n, 0.05, 3)
      .set_velocity([&](const Vec3& x) {
        return Vec3{-std::tanh((x[0] - 0.5) / ell), 0.0, 0.0};
      })
      .set_entropy([](const Vec3&) { return 0.6; });  // c ~ 1
  box.density();
  box.gradient();
  const ParticleData& p = box.particles();
  double ahead_min = 1e30, far_max = 0;
  int ahead = 0, far = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = std::fabs(p.at(Field::position, i, 0) - 0.5) / ell;
    bool interior = true;  // away from the closed walls
    for (int d = 0; d < Dim; ++d) {
      const double x = p.at(Field::position, i, d);
      interior = interior && x > p.at(Field::smoothing_length, i) &&
                 x < 1 - p.at(Field::smoothing_length, i);
    }
    if (!interior) continue;
    const double a = p.at(Field::viscosity_alpha_local, i);
    if (s > 1.0 && s < 2.0) {
      ahead_min = std::min(ahead_min, a);
      ++ahead;
    }
    if (s > 8.0) {
      far_max = std::max(far_max, a);
      ++far;
    }
  }
  std::printf(
      "converging flow %dD %s: alpha_loc ahead (1 < |x|/ell < 2) >= %.3f, far (> 8 ell) <= %.2e\n",
      Dim, std::string(K::name).c_str(), ahead_min, far_max);
  // Both regions must hold interior particles, or the bounds below hold vacuously.
  EXPECT_GT(ahead, 0);
  EXPECT_GT(far, 0);
  EXPECT_GT(ahead_min, 0.1);
  EXPECT_LT(far_max, 1e-3);
}

TEST(AlphaSwitch, PositiveAheadOfConvergingFlow) {
  converging<1, Hoct4Kernel>(0.03);
  converging<2, Hoct4Kernel>(0.05);
  converging<3, CubicKernel>(0.04);
}

// Classic (physics.md 5.1): rigid rotation gives curl_z = 2 Omega, div ~ 0, f_B ~ 0.
TEST(ClassicDerivatives, RigidRotationCurlAndBalsara) {
  ClassicParameters cp;  // Balsara on
  auto box = test::unit_box(ClassicScheme<2, CubicKernel>(cp, test::gas()), /*periodic=*/false);
  box.lattice(40)
      .set_velocity([](const Vec3& x) {
        return Vec3{-(x[1] - 0.5), x[0] - 0.5, 0.0};
      })
      .set_entropy([](const Vec3&) { return 1.0; })
      .set_neighbours(20);
  box.density_at_fixed_h();  // H for 20 neighbours at the lattice number density
  const ParticleData& p = box.particles();
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.at(Field::position, i, 0), y = p.at(Field::position, i, 1);
    const double H = p.at(Field::smoothing_length, i);
    if (x < H || x > 1 - H || y < H || y > 1 - H) continue;
    EXPECT_NEAR(p.at(Field::velocity_curl, i, 2), 2.0, 0.05);
    EXPECT_NEAR(p.at(Field::velocity_divergence, i), 0.0, 1e-10);
    EXPECT_LT(p.at(Field::balsara, i), 1e-8);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace sphs

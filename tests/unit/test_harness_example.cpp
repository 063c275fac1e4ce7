// The worked example of tests/README.md: a physics unit test on a small box
// with the harness (physics/harness/small_box.hpp). Keep it in sync with the README.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "eos/equation_of_state.hpp"
#include "harness/small_box.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "kernels/kernel.hpp"
#include "reference/brute_force.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "support/density_only_scheme.hpp"
#include "support/errors.hpp"

namespace sphs {
namespace {

// --- README example begins ---------------------------------------------------
// A sinusoidal pressure perturbation P = P0 (1 + eps sin 2 pi x) on a uniform
// 2D lattice: the SPH pressure force must approximate -(1/rho) dP/dx.
TEST(HarnessExample, PressureGradientOfASineWave) {
  using Scheme = ClassicScheme<2, CubicKernel>;  // dimension and kernel: template parameters
  const double P0 = 1.0, eps = 0.01, k = 2.0 * std::numbers::pi;

  SmallBox<Scheme> box(Scheme(ClassicParameters{}, EquationOfState::ideal_gas(5.0 / 3.0)),
                       Box{2, {1.0, 1.0, 1.0}, /*periodic=*/true});
  box.lattice(32)                                    // 32 x 32 particles
      .set_density([](const Vec3&) { return 1.0; })  // masses for rho = 1
      .set_pressure([&](const Vec3& x) { return P0 * (1.0 + eps * std::sin(k * x[0])); })
      .set_velocity([](const Vec3&) {
        return Vec3{0.0, 0.0, 0.0};
      });
  box.step();  // brute force: density (with the H iteration) -> force

  double worst = 0.0;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double x = box.position(i)[0];
    const double expected = -P0 * eps * k * std::cos(k * x);  // -(1/rho) dP/dx, rho = 1
    worst = std::max(worst, std::abs(box.value(Field::acceleration, i, 0) - expected));
    EXPECT_NEAR(box.value(Field::acceleration, i, 1), 0.0, 1e-12);  // no y force
  }
  // Kernel smoothing damps the sine (measured 0.6% of the amplitude): bound 3%.
  EXPECT_LT(worst, 0.03 * P0 * eps * k);
  // Pairwise forces: total momentum change zero to rounding.
  EXPECT_NEAR(box.mass_weighted_sum(Field::acceleration, 0), 0.0, 1e-15);
}
// --- README example ends -----------------------------------------------------

TEST(Harness, UniformStateHasNoForce) {
  auto box = make_small_box<ClassicScheme, 3, WendlandC2Kernel>(
      ClassicParameters{}, EquationOfState::ideal_gas(1.4), Box{3, {1.0, 1.0, 1.0}, true});
  box.lattice(8).set_pressure([](const Vec3&) { return 1.0; });
  box.step();
  for (std::size_t i = 0; i < box.size(); ++i) {
    EXPECT_NEAR(box.value(Field::density, i), 1.0, 1e-2);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(box.value(Field::acceleration, i, d), 0.0, 1e-12);
  }
}

TEST(Harness, ParticleSetsAndReadBack) {
  using Scheme = testing::DensityOnlyScheme<1, QuinticKernel>;
  SmallBox<Scheme> box(Scheme{}, Box{1, {2.0, 1.0, 1.0}, true});
  // Perturbed lattice: every particle within 10% of a spacing of its site, inside the box.
  box.perturbed_lattice(50, 0.1, 3);
  ASSERT_EQ(box.size(), 50u);
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double site = (i + 0.5) * 2.0 / 50.0, x = box.position(i)[0];
    EXPECT_LE(std::abs(x - site), 0.1 * 2.0 / 50.0 + 1e-15);
    EXPECT_EQ(box.particles().id()[i], static_cast<std::int64_t>(i + 1));
  }
  box.density();
  // Mean density of any periodic set is total mass / volume when the sum runs
  // over the whole box: equal masses 2/50, so rho ~ 1 here, and N ~ target.
  for (double N : box.field(Field::weighted_neighbours))
    EXPECT_NEAR(N, QuinticKernel::recommended_neighbours<1>(), 1e-4);
  // Random set and explicit arrays with masses.
  box.random(40, 9);
  EXPECT_EQ(box.size(), 40u);
  box.from_arrays({{0.1, 0, 0}, {0.7, 0, 0}, {1.5, 0, 0}}, {1.0, 2.0, 3.0});
  EXPECT_EQ(box.value(Field::mass, 2), 3.0);
  box.set_neighbours(5.0).density();
  EXPECT_NEAR(box.value(Field::weighted_neighbours, 0), 5.0, 1e-4);
  EXPECT_GT(box.value(Field::density, 0), 0.0);
  // A target below the self term (quintic 1D: 3.30) is rejected with a clear error.
  EXPECT_THROW(box.set_neighbours(3.0).density(), RunError);
}

TEST(Harness, FixedHDensityAndCopiedParticles) {
  using Scheme = ClassicScheme<2, CubicKernel>;
  const EquationOfState gas = EquationOfState::ideal_gas(5.0 / 3.0);
  const Box periodic{2, {1.0, 1.0, 1.0}, true};
  SmallBox<Scheme> box(Scheme(ClassicParameters{}, gas), periodic);
  box.perturbed_lattice(16, 0.2, 4).set_pressure([](const Vec3&) { return 1.0; });
  const ParticleData start = box.particles();
  // At fixed H: one density evaluation at the number-density guess, H kept.
  box.density_at_fixed_h();
  EXPECT_EQ(box.counts().density_passes, 1);
  const double guess = smoothing_length_guess<2>(CubicKernel::recommended_neighbours<2>(), 256.0);
  ParticleData ref = start;
  for (std::size_t i = 0; i < ref.size(); ++i) ref.at(Field::smoothing_length, i) = guess;
  brute_force_density_fixed_h<2>(box.scheme(), ref, periodic);
  for (std::size_t i = 0; i < box.size(); ++i) {
    EXPECT_EQ(box.value(Field::smoothing_length, i), guess);
    EXPECT_EQ(box.value(Field::density, i), ref.at(Field::density, i));
  }
  // A copy of the state iterates H from the same start as the original.
  SmallBox<Scheme> copy(box.scheme(), periodic);
  copy.from_particles(box.particles()).density();
  box.density();
  EXPECT_GT(box.counts().density_passes, 1);
  for (std::size_t i = 0; i < box.size(); ++i)
    EXPECT_EQ(copy.value(Field::smoothing_length, i), box.value(Field::smoothing_length, i));
  // A scheme that needs fields the particles lack (SPHS's fit moments) is refused.
  using Sphs = SphsScheme<2, CubicKernel>;
  SmallBox<Sphs> sphs(Sphs(SphsParameters{}, gas), periodic);
  EXPECT_THROW(sphs.from_particles(box.particles()), std::invalid_argument);
}

}  // namespace
}  // namespace sphs

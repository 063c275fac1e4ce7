// Time-integration hooks of the schemes: Courant step, the SPHS alpha decay
// (physics.md 6.3, exact exponential) and mass kick (6.6, 7.1), and the classic
// Morris & Monaghan alpha (9).
#include <gtest/gtest.h>

#include <cmath>

#include "scheme_fixtures.hpp"
#include "timestep/kick_drift.hpp"

namespace sphs {
namespace {

TEST(TimeIntegration, CourantStep) {
  const auto s = test::sphs_scheme<3, Hoct4Kernel>(true);
  ParticleData p(2, s.fields());
  p.at(Field::smoothing_length, 0) = 0.1;
  p.at(Field::signal_velocity, 0) = 2.0;
  EXPECT_DOUBLE_EQ(s.timestep(p, 0), 0.2 * 0.1 / 2.0);  // C = 0.2 (physics.md 7.2)
  p.at(Field::smoothing_length, 1) = 0.1;               // no signal: no limit
  EXPECT_GT(s.timestep(p, 1), 1e300);
}

TEST(TimeIntegration, SphsAlphaDecaysExponentiallyToTarget) {
  SphsParameters sp;  // alpha_min 0.2, alpha_max 1, decay 1
  const SphsScheme<2, CubicKernel> s(sp, test::gas());
  ParticleData p(3, s.fields());
  for (std::size_t i = 0; i < 3; ++i) {
    p.at(Field::smoothing_length, i) = 0.1;
    p.at(Field::signal_velocity, i) = 2.0;  // tau = H / v_max = 0.05
    p.at(Field::mass, i) = 1.0;
    p.at(Field::balsara, i) = 1.0;  // compressive flow: the floor is alpha_min (11.17)
  }
  p.at(Field::viscosity_alpha, 0) = 0.9;
  p.at(Field::viscosity_alpha_local, 0) = 0.3;
  s.kick_extra(p, 0, 0.05);
  EXPECT_NEAR(p.at(Field::viscosity_alpha, 0), 0.3 + 0.6 * std::exp(-1.0), 1e-14);
  // alpha_loc below alpha_min: decays towards alpha_min.
  p.at(Field::viscosity_alpha, 1) = 0.9;
  p.at(Field::viscosity_alpha_local, 1) = 0.0;
  s.kick_extra(p, 1, 0.1);
  EXPECT_NEAR(p.at(Field::viscosity_alpha, 1), 0.2 + 0.7 * std::exp(-2.0), 1e-14);
  // Below the target: raised at once (instant rise, eq. 22).
  p.at(Field::viscosity_alpha, 2) = 0.0;
  p.at(Field::viscosity_alpha_local, 2) = 0.5;
  s.kick_extra(p, 2, 0.1);
  EXPECT_DOUBLE_EQ(p.at(Field::viscosity_alpha, 2), 0.5);
  // In shear (f_B = 0.25) the floor is alpha_min f_B = 0.05 (decision 11.17).
  p.at(Field::viscosity_alpha, 1) = 0.9;
  p.at(Field::balsara, 1) = 0.25;
  s.kick_extra(p, 1, 0.1);
  EXPECT_NEAR(p.at(Field::viscosity_alpha, 1), 0.05 + 0.85 * std::exp(-2.0), 1e-14);
}

TEST(TimeIntegration, SphsMassKickConservesMomentumAndEntropyMass) {
  // The multimass kick (kick_drift.hpp, decision 11.16): the mass has a KDK state;
  // the kick updates m v and m A: (m v)' = m v + dp/dt dt, A' = A + dA/dt dt m/m'.
  const SphsScheme<2, CubicKernel> s(SphsParameters{}, test::gas());
  ParticleData p(1, s.fields());
  p.at(Field::mass, 0) = 1.0;
  p.at(Field::entropy, 0) = 2.0;
  p.at(Field::smoothing_length, 0) = 0.1;
  p.at(Field::density, 0) = 1.0;
  initialise_kick_state<2>(p, 0);
  // A light receiver: gains 9x its mass in one kick of a mixing with A_donor = 0.02
  // (rate m dA/dt = in (A_donor - A)); the plain A + dA/dt dt would be -16.
  const double in = 90.0, dt = 0.1;
  p.at(Field::mass_rate, 0) = in;
  p.at(Field::entropy_rate, 0) = in * (0.02 - 2.0);
  p.at(Field::acceleration, 0, 0) = in * (3.0 - 0.0);  // donor velocity 3, own 0
  store_momentum_rate<2>(p, 0);                        // dp/dt = m a + mdot v = in * 3
  kick<2>(s, p, 0, dt, KickHalf::opening);
  EXPECT_DOUBLE_EQ(p.at(Field::mass_full, 0), 10.0);
  EXPECT_DOUBLE_EQ(p.at(Field::mass, 0), 1.0);  // opening kick: prediction untouched
  EXPECT_NEAR(p.at(Field::entropy_full, 0), (1.0 * 2.0 + 9.0 * 0.02) / 10.0, 1e-14);
  EXPECT_NEAR(p.at(Field::velocity_full, 0, 0), 9.0 * 3.0 / 10.0, 1e-14);
  // The drift predicts the mass; the closing kick synchronises it.
  drift_core<2>(p, 0, dt);
  EXPECT_DOUBLE_EQ(p.at(Field::mass, 0), 10.0);
  p.at(Field::mass_rate, 0) = -0.5;
  p.at(Field::entropy_rate, 0) = 0.0;
  p.at(Field::acceleration, 0, 0) = 0.0;
  store_momentum_rate<2>(p, 0);
  kick<2>(s, p, 0, dt, KickHalf::closing);
  EXPECT_DOUBLE_EQ(p.at(Field::mass, 0), 9.95);
  EXPECT_NEAR(p.at(Field::entropy, 0), (1.0 * 2.0 + 9.0 * 0.02) / 10.0, 1e-14);  // donor: A kept
  EXPECT_NEAR(p.at(Field::velocity, 0, 0), 9.0 * 3.0 / 10.0, 1e-14);             // ... and v
}

TEST(TimeIntegration, SphsGradientFinishRaisesAlphaInstantly) {
  // A converging flow raises alpha to alpha_loc within the same step.
  auto box = test::unit_box(test::sphs_scheme<1, Hoct4Kernel>(true), /*periodic=*/false);
  box.lattice(200)
      .set_velocity([](const Vec3& x) {
        return Vec3{-std::tanh((x[0] - 0.5) / 0.03), 0.0, 0.0};
      })
      .set_entropy([](const Vec3&) { return 0.6; })
      .set_neighbours(10);
  box.density();
  box.gradient();
  const ParticleData& p = box.particles();
  double max_alpha = 0, min_alpha = 1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = p.at(Field::viscosity_alpha, i);
    // The floor alpha_min f_B (decision 11.17): f_B ~ 1 where the flow converges,
    // -> 0 far from it, where the velocity is uniform.
    EXPECT_DOUBLE_EQ(
        a, std::max(p.at(Field::viscosity_alpha_local, i), 0.2 * p.at(Field::balsara, i)));
    max_alpha = std::max(max_alpha, a);
    min_alpha = std::min(min_alpha, a);
  }
  EXPECT_GT(max_alpha, 0.5);
  EXPECT_LT(min_alpha, 0.01);  // uniform flow far from the convergence: no floor
}

TEST(TimeIntegration, ClassicMorrisMonaghanAlpha) {
  ClassicParameters cp;
  cp.time_dependent_alpha = true;  // alpha_min 0.1, alpha_max 2, ell 0.2
  const ClassicScheme<3, CubicKernel> s(cp, test::gas());
  ParticleData p(1, s.fields());
  p.at(Field::smoothing_length, 0) = 0.1;
  p.at(Field::sound_speed, 0) = 1.0;  // tau = H / (ell c) = 0.5
  p.at(Field::velocity_divergence, 0) = -10.0;
  p.at(Field::viscosity_alpha, 0) = 0.1;
  s.kick_extra(p, 0, 0.01);
  const double eq = 0.1 + 10.0 * 0.5;
  EXPECT_NEAR(p.at(Field::viscosity_alpha, 0), eq + (0.1 - eq) * std::exp(-0.02), 1e-14);
  s.kick_extra(p, 0, 100.0);  // long step: clamped to alpha_max, no overshoot
  EXPECT_DOUBLE_EQ(p.at(Field::viscosity_alpha, 0), 2.0);
  p.at(Field::velocity_divergence, 0) = 1.0;  // expansion: decays to alpha_min
  s.kick_extra(p, 0, 100.0);
  EXPECT_NEAR(p.at(Field::viscosity_alpha, 0), 0.1, 1e-12);
}

}  // namespace
}  // namespace sphs

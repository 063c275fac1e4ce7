// Equation of state round trips (physics.md 1) and the time-step criteria,
// kick and drift (physics.md 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "eos/equation_of_state.hpp"
#include "particles/particle_data.hpp"
#include "timestep/kick_drift.hpp"
#include "timestep/timestep.hpp"

namespace sphs {
namespace {

TEST(EquationOfState, IdealGasRoundTrips) {
  for (double gamma : {5.0 / 3.0, 1.4, 1.1}) {
    const EquationOfState eos = EquationOfState::ideal_gas(gamma);
    for (double rho : {1e-3, 0.125, 1.0, 42.0}) {
      for (double u : {1e-4, 1.5, 3e3}) {
        const double A = eos.entropy_from_internal_energy(rho, u);
        EXPECT_NEAR(eos.internal_energy_from_entropy(rho, A), u, 1e-13 * u);
        const double P = eos.pressure_from_entropy(rho, A);
        EXPECT_NEAR(P, (gamma - 1) * rho * u, 1e-13 * P);  // P = (gamma-1) rho u
        EXPECT_NEAR(eos.pressure_from_internal_energy(rho, u), P, 1e-13 * P);
        EXPECT_NEAR(eos.entropy_from_pressure(rho, P), A, 1e-13 * A);
        const double c = eos.sound_speed(rho, P);
        EXPECT_NEAR(c * c, gamma * P / rho, 1e-13 * c * c);
      }
    }
  }
  // Sod left state: rho = 1, P = 1, gamma = 1.4 -> c = sqrt(1.4), u = 2.5.
  const EquationOfState eos = EquationOfState::ideal_gas(1.4);
  EXPECT_NEAR(eos.sound_speed(1.0, 1.0), std::sqrt(1.4), 1e-15);
  EXPECT_NEAR(eos.internal_energy_from_entropy(1.0, eos.entropy_from_pressure(1.0, 1.0)), 2.5,
              1e-14);
}

TEST(EquationOfState, IsothermalIgnoresEntropy) {
  const double gamma = 5.0 / 3.0, u_iso = 0.7;
  const EquationOfState eos = EquationOfState::isothermal(gamma, u_iso);
  for (double rho : {0.01, 1.0, 30.0}) {
    const double P1 = eos.pressure_from_entropy(rho, 1.0);
    const double P2 = eos.pressure_from_entropy(rho, 123.0);
    EXPECT_EQ(P1, P2);
    EXPECT_NEAR(P1, (gamma - 1) * rho * u_iso, 1e-14 * P1);
    EXPECT_EQ(eos.internal_energy_from_entropy(rho, 5.0), u_iso);
    // The A consistent with (rho, u_iso) gives back P through the ideal-gas relation.
    const double A = eos.entropy_from_internal_energy(rho, 99.0);
    EXPECT_NEAR(A * std::pow(rho, gamma), P1, 1e-13 * P1);
    EXPECT_NEAR(eos.sound_speed(rho, P1), std::sqrt(gamma * (gamma - 1) * u_iso), 1e-14);
  }
  EXPECT_EQ(eos.kind_name(), "isothermal");
}

TEST(Timestep, CourantAndAcceleration) {
  // dt = C H / v_sig (physics.md 7.2).
  EXPECT_DOUBLE_EQ(courant_timestep(0.2, 4.0, 0.25), 0.0125);
  EXPECT_TRUE(std::isinf(courant_timestep(0.2, 0.0, 0.25)));
  // dt = C_acc sqrt(H/|a|); off for C_acc = 0 or a = 0.
  EXPECT_DOUBLE_EQ(acceleration_timestep(0.5, 8.0, 0.3), 0.3 * 0.25);
  EXPECT_TRUE(std::isinf(acceleration_timestep(0.5, 8.0, 0.0)));
  EXPECT_TRUE(std::isinf(acceleration_timestep(0.5, 0.0, 0.3)));
  TimestepSettings s;
  s.cfl = 0.2;
  s.acceleration_factor = 0.1;
  // Courant 0.2*1/2 = 0.1, acceleration 0.1*sqrt(1/100) = 0.01 -> the smaller.
  EXPECT_DOUBLE_EQ(hydro_timestep(1.0, 2.0, 100.0, s), 0.01);
  s.acceleration_factor = 0.0;
  EXPECT_DOUBLE_EQ(hydro_timestep(1.0, 2.0, 100.0, s), 0.1);
  // From the particle fields: |a| = 5 from (3, 4).
  ParticleData p(1);
  p.at(Field::smoothing_length, 0) = 0.5;
  p.at(Field::signal_velocity, 0) = 10.0;
  p.at(Field::acceleration, 0, 0) = 3.0;
  p.at(Field::acceleration, 0, 1) = 4.0;
  s.acceleration_factor = 1.0;
  EXPECT_DOUBLE_EQ(hydro_timestep<2>(p, 0, s), std::min(0.2 * 0.5 / 10.0, std::sqrt(0.5 / 5.0)));
  s.acceleration_factor = 0.0;
  EXPECT_DOUBLE_EQ(hydro_timestep<2>(p, 0, s), 0.01);
}

TEST(Timestep, SaitohMakinoLimiter) {
  EXPECT_DOUBLE_EQ(limit_by_neighbours(1.0, 0.1), 0.4);  // capped at 4 x 0.1
  EXPECT_DOUBLE_EQ(limit_by_neighbours(0.3, 0.1), 0.3);  // within the factor
  EXPECT_DOUBLE_EQ(limit_by_neighbours(1.0, 0.1, 2.0), 0.2);
  EXPECT_TRUE(needs_wakeup(0.5, 0.1));   // 0.5 > 4 x 0.1
  EXPECT_FALSE(needs_wakeup(0.4, 0.1));  // exactly the factor: no
  EXPECT_FALSE(needs_wakeup(0.05, 0.1));
  EXPECT_EQ(neighbour_bin_difference(4.0), 2);
  EXPECT_EQ(neighbour_bin_difference(8.0), 3);
  EXPECT_EQ(neighbour_bin_difference(2.0), 1);
}

TEST(KickDrift, LeapfrogOfAConstantAcceleration) {
  // One particle, constant a: KDK must reproduce x = x0 + v0 t + a t^2 / 2 exactly
  // (physics.md 7.1), and A must follow dA/dt linearly.
  ParticleData p(1);
  p.at(Field::position, 0, 0) = 1.0;
  p.at(Field::velocity, 0, 0) = 0.5;
  p.at(Field::entropy, 0) = 2.0;
  p.at(Field::smoothing_length, 0) = 0.1;
  p.at(Field::density, 0) = 3.0;
  initialise_kick_state<1>(p, 0);
  p.at(Field::acceleration, 0, 0) = -2.0;
  p.at(Field::entropy_rate, 0) = 0.25;
  const double dt = 0.1;
  double t = 0.0;
  for (int step = 0; step < 10; ++step) {
    kick_core<1>(p, 0, 0.5 * dt, KickHalf::opening);
    drift_core<1>(p, 0, dt);
    // The prediction at the end of the step is v_n + a dt, A_n + dA/dt dt, i.e.
    // the synchronised values (not the half-step velocity pushed by a full dt).
    EXPECT_NEAR(p.at(Field::velocity, 0, 0), 0.5 - 2.0 * (t + dt), 1e-13);
    EXPECT_NEAR(p.at(Field::entropy, 0), 2.0 + 0.25 * (t + dt), 1e-13);
    kick_core<1>(p, 0, 0.5 * dt, KickHalf::closing);
    t += dt;
  }
  EXPECT_NEAR(p.at(Field::position, 0, 0), 1.0 + 0.5 * t - 1.0 * t * t, 1e-13);
  EXPECT_NEAR(p.at(Field::velocity, 0, 0), 0.5 - 2.0 * t, 1e-13);
  EXPECT_NEAR(p.at(Field::velocity_full, 0, 0), 0.5 - 2.0 * t, 1e-13);
  EXPECT_NEAR(p.at(Field::entropy, 0), 2.0 + 0.25 * t, 1e-13);
  // H and rho are not predicted by the drift (kick_drift.hpp): they stay those of the
  // last density loop.
  EXPECT_EQ(p.at(Field::smoothing_length, 0), 0.1);
  EXPECT_EQ(p.at(Field::density, 0), 3.0);
}

// The kick integrates the sum of the acceleration terms: hydro alone is that term
// exactly; without any term (collisionless particles without gravity) it is zero.
TEST(KickDrift, AccelerationTerms) {
  ParticleData p(1);
  p.at(Field::acceleration, 0, 1) = -0.3;
  EXPECT_EQ(p.acceleration_terms().size(), 1u);
  EXPECT_EQ(kick_acceleration(p, 0, 1), -0.3);
  ParticleData dm(1, collisionless_fields());
  EXPECT_TRUE(dm.acceleration_terms().empty());
  EXPECT_EQ(kick_acceleration(dm, 0, 0), 0.0);
}

TEST(KickDrift, EntropyFloor) {
  ParticleData p(1);
  p.at(Field::entropy, 0) = 1.0;
  initialise_kick_state<3>(p, 0);
  p.at(Field::entropy_rate, 0) = -100.0;
  kick_core<3>(p, 0, 0.1, KickHalf::closing);  // would give -9: halved instead
  EXPECT_DOUBLE_EQ(p.at(Field::entropy_full, 0), 0.5);
  EXPECT_DOUBLE_EQ(p.at(Field::entropy, 0), 0.5);
}

}  // namespace
}  // namespace sphs

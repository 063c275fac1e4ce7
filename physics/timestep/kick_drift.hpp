// Kick and drift of the core fields (physics.md 7.1, leapfrog KDK with
// individual steps; structure as SWIFT's Gadget2 hydro.h kick_extra / predict_extra).
//
// State: velocity_full and entropy_full are the kick-drift-kick state (updated
// only by kicks); velocity and entropy are the values predicted to the drift
// time, which the neighbour loops read.
//
//   kick(dt):   v_full += a dt,  A_full += dA/dt dt
//               closing kick (kick2, end of a step): v = v_full, A = A_full, because
//               v_full is then the synchronised velocity at the particle's time;
//               opening kick (kick1): the predicted v, A are left alone. After it
//               v_full is the half-step velocity v_(n+1/2) = v_n + a_n dt/2, and a
//               prediction started from it would run ahead by a_n dt/2: the
//               neighbour loops at the end of the step would see v_n + 1.5 a_n dt and
//               A_n + 1.5 dA/dt dt instead of v_n + a_n dt, A_n + dA/dt dt (GADGET-2
//               and SWIFT predict from the synchronised values; SWIFT resets the
//               predicted values in kick2 only).
//   drift(dt):  x += v_full dt                      (positions move with the full velocity)
//               v += a dt,  A += dA/dt dt           (prediction for inactive neighbours)
// H and rho of an inactive particle are not predicted (SWIFT and GADGET extrapolate
// them with dH/dt = H div v / nu): they stay those of its last density loop
// (docs/physics-decisions.md "Drift prediction"). Pressure and sound speed are
// NOT recomputed here either: that is the scheme's drift_extra (OSPH/SPHS pressure
// is not EoS(rho, A) of the standard density).
// The acceleration a is the sum of the particle's acceleration terms (the fields
// tagged acceleration_term: hydro now, gravity's tree and mesh terms later), so a
// module adds a force by adding a field, not by editing the kick.
// Alpha is the scheme's kick_extra; the multimass mass is kicked and predicted here (below).
//
// Entropy floor in the kick (decision, as SWIFT Gadget2 hydro_kick_extra): an
// entropy change that would remove more than half of A_full in one kick halves
// A_full instead, so A stays positive even for an over-large dissipation step.
//
// Multimass (Field::mass_full present: SPHS mass dissipation, physics.md 6.6;
// decision 11.16). The mass has a kick state like v and A: kick: m_full += dm/dt dt
// (closing: m = m_full); drift: m += dm/dt dt (the prediction the loops, statistics
// and snapshots read, so mass, velocity and entropy are predicted to the same time).
// The kick updates the conserved quantities m v and m A (m u at the fixed density of
// a kick) and divides by the new mass m' = m + dm/dt dt:
//   (m v)' = m v + dp/dt dt,      A' = A + dA/dt dt m/m',
// i.e. (m A)' = m A + (m dA/dt + mdot A) dt. The momentum rate
//   dp/dt = m a + mdot v         (Field::momentum_rate, store_momentum_rate)
// is formed once, by the scheme's force finish, from the PREDICTED m and v the force
// loop read: the pair terms (pressure m_i m_j (...), the donor cell's mdot (v_d - v_r)
// to the receiver) cancel pairwise in sum_i (m a + mdot v) only with the m and v they
// were formed with, not with the kick state m_full, v_full (which differ from the
// prediction by O(dt) and which the closing kick overwrites before the opening one
// runs). Both kicks, the wake-up's undo and the drift use that stored rate, so total
// momentum changes by sum_i dp_i/dt dt = 0 to round-off per common step (decision
// 11.18). With mdot = 0 it is the kick above. With the donor-cell exchange one kick is
// a mass-weighted mixing however much mass a light particle receives (in dt >> m: the
// receiver's u' = [(m - out dt) u + in dt u_donor]/m' > 0), where v + a dt,
// A + dA/dt dt overshoot (to negative A at 1:1000). The floor applies to the
// conserved m A: it acts when (m A)' < m A / 2 and then sets (m A)' = m A / 2.
// The drift predicts v and A the same way from the predicted mass.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "particles/particle_data.hpp"

namespace sphs {

// |a_i| over the first Dim components.
template <int Dim>
inline double acceleration_norm(const ParticleData& p, std::size_t i) {
  double s = 0.0;
  for (int d = 0; d < Dim; ++d) {
    const double a = p.at(Field::acceleration, i, d);
    s += a * a;
  }
  return std::sqrt(s);
}

// Component d of the acceleration the kick integrates: the sum of i's acceleration
// terms in table order (one term: that term exactly). 0 without any (dark matter
// without gravity).
inline double kick_acceleration(const ParticleData& p, std::size_t i, int d) {
  const std::vector<Field>& terms = p.acceleration_terms();
  if (terms.empty()) return 0.0;
  double a = p.at(terms[0], i, d);
  for (std::size_t k = 1; k < terms.size(); ++k) a += p.at(terms[k], i, d);
  return a;
}

// The terms other than the hydrodynamic one (multimass: the hydro part of the
// momentum rate is Field::momentum_rate).
inline double other_acceleration(const ParticleData& p, std::size_t i, int d) {
  double a = 0.0;
  for (const Field f : p.acceleration_terms())
    if (f != Field::acceleration) a += p.at(f, i, d);
  return a;
}

// Which half of the KDK step a kick is (see the header comment).
enum class KickHalf { opening, closing };

// The lengths one kick (or one prediction) applies the rates with: `hydro` for the
// hydrodynamic rates (Field::acceleration, dA/dt, dm/dt, the scheme's extras),
// `gravity` for the other acceleration terms. The same outside a comoving run; in one
// (gamma = 5/3) they are the integrals of dt/a^2 and dt/a (docs/cosmology.md
// "Comoving hydrodynamics").
struct KickFactors {
  double hydro = 0.0;
  double gravity = 0.0;
  static KickFactors same(double dt) { return {dt, dt}; }
  bool uniform() const { return hydro == gravity; }
  KickFactors operator-() const { return {-hydro, -gravity}; }
};

// m / (m + dm): the factor of the multimass kick (header comment); 1 if the new mass
// would not be positive (the scheme's time step keeps it so).
inline double mass_change_factor(double m, double dm) {
  const double m_new = m + dm;
  return m_new > 0.0 ? m / m_new : 1.0;
}

// mass_change_factor for the mass field `m` (mass_full in a kick, mass in a drift) and
// dm = dm/dt dt; 1 without a mass kick state.
inline double mass_kick_factor(const ParticleData& p, Field m_field, std::size_t i, double dt) {
  if (!p.has(Field::mass_full)) return 1.0;
  return mass_change_factor(p.at(m_field, i), p.at(Field::mass_rate, i) * dt);
}

// d(m v)/dt = m a + (dm/dt) v of particle i from its force rates and the predicted m, v
// the force loop read (header comment): the scheme's force finish calls it (multimass).
template <int Dim>
inline void store_momentum_rate(ParticleData& p, std::size_t i) {
  const double m = p.at(Field::mass, i), mdot = p.at(Field::mass_rate, i);
  for (int d = 0; d < Dim; ++d)
    p.at(Field::momentum_rate, i, d) =
        m * p.at(Field::acceleration, i, d) + mdot * p.at(Field::velocity, i, d);
}

// v' with (m v)' = m v + dp and m' = m + dm, written v + (dp - dm v)/m' (a zero change
// leaves v exact); m' <= 0 (the scheme's time step keeps m' > 0) divides by m instead.
inline double kick_velocity(double v, double m, double dp, double dm) {
  const double m_new = m + dm;
  return v + (dp - dm * v) / (m_new > 0.0 ? m_new : m);
}

// Component d of i's velocity v (kick state or prediction) kicked over dt (< 0: taken
// back), with the mass field m_field of the same state. Multimass: (m v)' = m v +
// dp/dt dt with the stored momentum rate (header comment). Fixed masses, and a particle
// that exchanges no mass (dm/dt = 0 exactly: dp/dt = m a, the same kick up to rounding):
// per unit mass, dp/dt = a and dm = 0, i.e. v + a dt; through kick_velocity a dt is
// rounded before the addition whatever the compiler contracts (dp - 0 v is dp), as the
// plain kick always rounded it, so such runs (classic, SPHS at equal masses) are bit for
// bit those of v + a dt.
inline double kicked_velocity(const ParticleData& p, Field m_field, std::size_t i, int d, double v,
                              KickFactors k) {
  const double dt = k.hydro;
  if (p.has(Field::mass_full) && p.at(Field::mass_rate, i) != 0.0) {
    double dp = p.at(Field::momentum_rate, i, d) * dt;
    if (p.acceleration_terms().size() > 1) {
      if (k.uniform())
        dp = (p.at(Field::momentum_rate, i, d) + p.at(m_field, i) * other_acceleration(p, i, d)) *
             dt;
      else
        dp += p.at(m_field, i) * other_acceleration(p, i, d) * k.gravity;
    }
    return kick_velocity(v, p.at(m_field, i), dp, p.at(Field::mass_rate, i) * dt);
  }
  // Fixed masses: the sum of the terms times one length (bit for bit the kick of a
  // non-comoving run), or each kind of term with its own length.
  if (k.uniform()) return kick_velocity(v, 1.0, kick_acceleration(p, i, d) * dt, 0.0);
  const double hydro = p.has(Field::acceleration) ? p.at(Field::acceleration, i, d) : 0.0;
  return kick_velocity(v, 1.0, hydro * dt + other_acceleration(p, i, d) * k.gravity, 0.0);
}

// A' from A, dA = dA/dt dt and f = m/m' (conserved m A; floor on it, header comment).
inline double kick_entropy(double A, double dA, double f) {
  // (m A)' / m = A + dA/dt dt + (mdot dt/m) A = A/f + dA; floor when < A/2.
  return A / f + dA < 0.5 * A ? 0.5 * A * f : A + dA * f;
}

template <int Dim>
inline void kick_core(ParticleData& p, std::size_t i, KickFactors k, KickHalf half) {
  const double dt = k.hydro;
  const bool multimass = p.has(Field::mass_full);
  const double f = mass_kick_factor(p, Field::mass_full, i, dt);
  for (int d = 0; d < Dim; ++d) {
    double& v_full = p.at(Field::velocity_full, i, d);
    v_full = kicked_velocity(p, Field::mass_full, i, d, v_full, k);
    if (half == KickHalf::closing) p.at(Field::velocity, i, d) = v_full;
  }
  double& A_full = p.at(Field::entropy_full, i);
  A_full = kick_entropy(A_full, p.at(Field::entropy_rate, i) * dt, f);
  if (half == KickHalf::closing) p.at(Field::entropy, i) = A_full;
  if (multimass) {
    double& m_full = p.at(Field::mass_full, i);
    m_full += p.at(Field::mass_rate, i) * dt;
    if (half == KickHalf::closing) p.at(Field::mass, i) = m_full;
  }
}
template <int Dim>
inline void kick_core(ParticleData& p, std::size_t i, double dt, KickHalf half) {
  kick_core<Dim>(p, i, KickFactors::same(dt), half);
}

// An impulse: the changes (dv[3], dA, dm) that pairs integrated on a neighbour's time
// line give particle i at one instant (TimeIntegration:conservative_pairs,
// engine_impl.hpp), to the kick state and to the prediction alike (the engine applies it
// right after a closing kick, which has made the one the other). Applied as a kick of
// rates dv, dA, dm over a unit time. Multimass, the first three are the momentum
// change dp = m dv + dm v formed with the predicted m, v the pairs were evaluated with
// (as Field::momentum_rate; header comment), applied as (m v)' = m v + dp, and
// (m A)' = m A + m dA + dm A with the kick's entropy floor.
inline constexpr std::size_t impulse_components = 5;  // dv[3] (multimass dp[3]), dA, dm

// i's force rates in the impulse's form (dv/dt, multimass dp/dt = Field::momentum_rate;
// dA/dt; dm/dt): what a kick of i over dt applies, as an impulse per unit time.
inline void impulse_rates(const ParticleData& p, std::size_t i,
                          double (&rates)[impulse_components]) {
  const bool multimass = p.has(Field::mass_full);
  const Field dv = multimass ? Field::momentum_rate : Field::acceleration;
  for (int d = 0; d < 3; ++d) rates[d] = p.at(dv, i, d);
  rates[3] = p.at(Field::entropy_rate, i);
  rates[4] = multimass ? p.at(Field::mass_rate, i) : 0.0;
}

template <int Dim>
inline void apply_impulse(ParticleData& p, std::size_t i,
                          const double (&impulse)[impulse_components]) {
  double f_full = 1.0, f = 1.0;  // m/m' of the kick state and of the prediction
  if (p.has(Field::mass_full)) {
    double& m_full = p.at(Field::mass_full, i);
    double& m = p.at(Field::mass, i);
    for (int d = 0; d < Dim; ++d) {
      double& v_full = p.at(Field::velocity_full, i, d);
      double& v = p.at(Field::velocity, i, d);
      v_full = kick_velocity(v_full, m_full, impulse[d], impulse[4]);
      v = kick_velocity(v, m, impulse[d], impulse[4]);
    }
    f_full = mass_change_factor(m_full, impulse[4]);
    f = mass_change_factor(m, impulse[4]);
    m_full += impulse[4];
    m += impulse[4];
  } else {
    for (int d = 0; d < Dim; ++d) {
      p.at(Field::velocity_full, i, d) += impulse[d];
      p.at(Field::velocity, i, d) += impulse[d];
    }
  }
  double& A_full = p.at(Field::entropy_full, i);
  A_full = kick_entropy(A_full, impulse[3], f_full);
  double& A = p.at(Field::entropy, i);
  A = kick_entropy(A, impulse[3], f);
}

// Take back dt_undo of an opening kick (the time-step limiter's wake-up, physics.md
// 7.4): v_full -= a dt_undo (multimass: (m v)_full -= dp/dt dt_undo),
// A_full -= dA/dt dt_undo m/m', m_full -= mdot dt_undo with m' = m_full - mdot dt_undo;
// no floor. The predicted v, A, m stay.
template <int Dim>
inline void undo_kick_core(ParticleData& p, std::size_t i, KickFactors undo) {
  const double dt_undo = undo.hydro;
  const double f = mass_kick_factor(p, Field::mass_full, i, -dt_undo);
  for (int d = 0; d < Dim; ++d) {
    double& v_full = p.at(Field::velocity_full, i, d);
    v_full = kicked_velocity(p, Field::mass_full, i, d, v_full, -undo);
  }
  p.at(Field::entropy_full, i) -= p.at(Field::entropy_rate, i) * dt_undo * f;
  if (p.has(Field::mass_full)) p.at(Field::mass_full, i) -= p.at(Field::mass_rate, i) * dt_undo;
}

// x moves by v_full times `position`; the prediction applies the rates with k.
template <int Dim>
inline void drift_core(ParticleData& p, std::size_t i, double position, KickFactors k) {
  const double dt = k.hydro;
  const double f = mass_kick_factor(p, Field::mass, i, dt);
  for (int d = 0; d < Dim; ++d) {
    p.at(Field::position, i, d) += p.at(Field::velocity_full, i, d) * position;
    double& v = p.at(Field::velocity, i, d);
    v = kicked_velocity(p, Field::mass, i, d, v, k);  // the kick's rate, predicted mass
  }
  double& A = p.at(Field::entropy, i);
  A = kick_entropy(A, p.at(Field::entropy_rate, i) * dt, f);  // same floor as the kick
  if (p.has(Field::mass_full)) p.at(Field::mass, i) += p.at(Field::mass_rate, i) * dt;
}
template <int Dim>
inline void drift_core(ParticleData& p, std::size_t i, double dt) {
  drift_core<Dim>(p, i, dt, KickFactors::same(dt));
}

// Initialise the KDK state from the predicted values (start of a run, after
// reading initial conditions).
template <int Dim>
inline void initialise_kick_state(ParticleData& p, std::size_t i) {
  for (int d = 0; d < 3; ++d) p.at(Field::velocity_full, i, d) = p.at(Field::velocity, i, d);
  p.at(Field::entropy_full, i) = p.at(Field::entropy, i);
  if (p.has(Field::mass_full)) p.at(Field::mass_full, i) = p.at(Field::mass, i);
}

// Velocity damping for relaxing a glass (TimeIntegration:velocity_damping_time; a
// numerical device, not physics): after a kick of length dt, v_full and the predicted v
// shrink by exp(-dt/tau), so that a relaxing distribution loses its kinetic energy instead
// of oscillating about the glass. The engine applies it in the kicks, not the drift, so
// that inactive particles' predictions stay those of plain leapfrog.
template <int Dim>
inline void damp_velocity(ParticleData& p, std::size_t i, double dt, double tau) {
  const double f = std::exp(-dt / tau);
  for (int d = 0; d < Dim; ++d) {
    p.at(Field::velocity_full, i, d) *= f;
    p.at(Field::velocity, i, d) *= f;
  }
}

// The whole step with the scheme's extra fields: scheme.kick_extra / drift_extra.
template <int Dim, class Scheme>
inline void kick(const Scheme& scheme, ParticleData& p, std::size_t i, KickFactors k,
                 KickHalf half) {
  kick_core<Dim>(p, i, k, half);
  scheme.kick_extra(p, i, k.hydro);
}
template <int Dim, class Scheme>
inline void kick(const Scheme& scheme, ParticleData& p, std::size_t i, double dt, KickHalf half) {
  kick<Dim>(scheme, p, i, KickFactors::same(dt), half);
}
template <int Dim, class Scheme>
inline void drift(const Scheme& scheme, ParticleData& p, std::size_t i, double position,
                  KickFactors k) {
  drift_core<Dim>(p, i, position, k);
  scheme.drift_extra(p, i, k.hydro);
}
template <int Dim, class Scheme>
inline void drift(const Scheme& scheme, ParticleData& p, std::size_t i, double dt) {
  drift<Dim>(scheme, p, i, dt, KickFactors::same(dt));
}

}  // namespace sphs

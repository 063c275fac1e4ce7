// The catalogue of per-particle fields sphs can store.
//
// Every field is a block of `components` doubles per particle, stored
// component-major (struct of arrays): component c of particle i lives at
// column(f, c)[i]. A field is allocated only when a module in use asks for it
// (see ParticleData::activate), so a classic-SPH run never carries the SPHS
// gradient-fit moments and a pure-hydro run never carries gravity fields.
//
// Adding a field: one enumerator here and one row in field_table().
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <string_view>

namespace sphs {

enum class Field : unsigned {
  // --- core state, always present -----------------------------------------
  position,               // 3 components, internal length units
  velocity,               // 3, internal velocity units
  acceleration,           // 3, hydrodynamic acceleration dv/dt
  mass,                   // 1
  smoothing_length,       // 1, kernel SUPPORT radius H (GADGET convention; W = 0 for r >= H)
  density,                // 1
  pressure,               // 1
  sound_speed,            // 1
  entropy,                // 1, entropic function A = P / rho^gamma
  entropy_rate,           // 1, dA/dt
  signal_velocity,        // 1, max_j v_sig,ij from the last force loop (Courant condition)
  smoothing_length_rate,  // 1, dH/dt, used to predict H in the drift

  // --- density loop auxiliaries --------------------------------------------
  weighted_neighbours,     // 1, sum_j W(r_ij, H_i) * V_nu H_i^nu (the neighbour number being fixed)
  weighted_neighbours_dh,  // 1, d(weighted_neighbours)/dH, for the Newton step on H
  density_dh,              // 1, d(rho_i)/dH_i (grad-h term of Springel & Hernquist 2002)
  grad_h_factor,           // 1, classic: psi_i, f_ij = 1 - psi_i/m_j; SPHS: f_i = 1/Omega_i
  pressure_weighted_sum,   // 1, OSPH: sum_j m_j A_j^(1/gamma) W_ij (physics.md 3.4)

  // --- velocity derivatives -------------------------------------------------
  velocity_divergence,  // 1
  velocity_curl,        // 3 (only z is non-zero in 2D)
  balsara,              // 1, Balsara (1995) shear limiter f_B
  velocity_gradient,    // 9, d v_a / d x_b, row-major (a, b); SPHS high-order estimator
  grad_div_velocity,    // 3, grad(div v); SPHS switch (Read & Hayfield 2012 eq. 21)
  gradient_moments,     // 55, upper triangle of the 10x10 normal matrix of the quadratic fit
                        //     (transient, particle-major: see is_particle_major)
  gradient_rhs,         // 30, 10 fit right-hand sides per velocity component

  // --- dissipation switch ---------------------------------------------------
  viscosity_alpha,        // 1, alpha_i
  viscosity_alpha_local,  // 1, alpha_loc,i (target of the switch)
  viscosity_alpha_rate,   // 1, d alpha / dt
  max_signal_speed,       // 1, v_max,i for the SPHS decay time tau_i = H_i / v_max,i

  // --- multimass (SPHS mass dissipation) --------------------------------------
  mass_rate,  // 1, dm/dt (Read & Hayfield 2012 eq. 36)

  // --- time line ---------------------------------------------------------------
  velocity_full,      // 3, velocity at the last full kick (the kick-drift-kick state)
  entropy_full,       // 1, entropy at the last full kick
  mass_full,          // 1, mass at the last full kick (multimass: SPHS mass dissipation)
  density_mass_rate,  // 1, sum_j (dm_j/dt) W(r_ij, H_i): rho's rate from mass dissipation
  kicked_mass_rate,   // 1, dm/dt of the last kick (read by the gradient loop, not by the force)
  momentum_rate,      // 3, d(m v)/dt = m a + (dm/dt) v at force time (multimass; kick_drift.hpp)

  count_  // number of fields; keep last
};

inline constexpr std::size_t field_count = static_cast<std::size_t>(Field::count_);

struct FieldInfo {
  Field field;
  std::string_view name;  // snake_case, physicist's name
  int components;
};

// One row per field, in enum order.
constexpr std::array<FieldInfo, field_count> field_table() {
  return {{
      {Field::position, "position", 3},
      {Field::velocity, "velocity", 3},
      {Field::acceleration, "acceleration", 3},
      {Field::mass, "mass", 1},
      {Field::smoothing_length, "smoothing_length", 1},
      {Field::density, "density", 1},
      {Field::pressure, "pressure", 1},
      {Field::sound_speed, "sound_speed", 1},
      {Field::entropy, "entropy", 1},
      {Field::entropy_rate, "entropy_rate", 1},
      {Field::signal_velocity, "signal_velocity", 1},
      {Field::smoothing_length_rate, "smoothing_length_rate", 1},
      {Field::weighted_neighbours, "weighted_neighbours", 1},
      {Field::weighted_neighbours_dh, "weighted_neighbours_dh", 1},
      {Field::density_dh, "density_dh", 1},
      {Field::grad_h_factor, "grad_h_factor", 1},
      {Field::pressure_weighted_sum, "pressure_weighted_sum", 1},
      {Field::velocity_divergence, "velocity_divergence", 1},
      {Field::velocity_curl, "velocity_curl", 3},
      {Field::balsara, "balsara", 1},
      {Field::velocity_gradient, "velocity_gradient", 9},
      {Field::grad_div_velocity, "grad_div_velocity", 3},
      {Field::gradient_moments, "gradient_moments", 55},
      {Field::gradient_rhs, "gradient_rhs", 30},
      {Field::viscosity_alpha, "viscosity_alpha", 1},
      {Field::viscosity_alpha_local, "viscosity_alpha_local", 1},
      {Field::viscosity_alpha_rate, "viscosity_alpha_rate", 1},
      {Field::max_signal_speed, "max_signal_speed", 1},
      {Field::mass_rate, "mass_rate", 1},
      {Field::velocity_full, "velocity_full", 3},
      {Field::entropy_full, "entropy_full", 1},
      {Field::mass_full, "mass_full", 1},
      {Field::density_mass_rate, "density_mass_rate", 1},
      {Field::kicked_mass_rate, "kicked_mass_rate", 1},
      {Field::momentum_rate, "momentum_rate", 3},
  }};
}

constexpr int components_of(Field f) {
  return field_table()[static_cast<std::size_t>(f)].components;
}
constexpr std::string_view name_of(Field f) {
  return field_table()[static_cast<std::size_t>(f)].name;
}

// Transient accumulators: meaningful only inside one loop of one step (reset
// before every use). They are not state: snapshots, restarts and determinism
// checks ignore them.
constexpr bool is_transient(Field f) {
  return f == Field::gradient_moments || f == Field::gradient_rhs;
}

// Fields stored particle-major (all components of particle i contiguous, read
// through ParticleData::block) instead of component-major: the SPHS fit adds
// its 85 sums per particle once per gather call, and one contiguous block is a
// vectorised add where 85 separate columns were 85 cache misses.
constexpr bool is_particle_major(Field f) {
  return is_transient(f);
}

// A set of fields, e.g. what a scheme needs.
class FieldSet {
 public:
  constexpr FieldSet() = default;
  constexpr FieldSet(std::initializer_list<Field> fields) {
    for (Field f : fields) add(f);
  }
  constexpr FieldSet& add(Field f) {
    bits_[static_cast<std::size_t>(f)] = true;
    return *this;
  }
  constexpr FieldSet& add(const FieldSet& other) {
    for (std::size_t i = 0; i < field_count; ++i) bits_[i] = bits_[i] || other.bits_[i];
    return *this;
  }
  constexpr bool contains(Field f) const { return bits_[static_cast<std::size_t>(f)]; }

 private:
  std::array<bool, field_count> bits_{};
};

// Fields every run carries, whatever the scheme.
inline FieldSet core_fields() {
  return {Field::position,
          Field::velocity,
          Field::acceleration,
          Field::mass,
          Field::smoothing_length,
          Field::density,
          Field::pressure,
          Field::sound_speed,
          Field::entropy,
          Field::entropy_rate,
          Field::signal_velocity,
          Field::smoothing_length_rate,
          Field::velocity_full,
          Field::entropy_full,
          Field::weighted_neighbours,
          Field::weighted_neighbours_dh};
}

}  // namespace sphs

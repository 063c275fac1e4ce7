// The catalogue of per-particle fields sphs can store, for every species.
//
// A field is a block of `components` values per particle of one element type
// (real = double, int64, int8), stored component-major (struct of arrays:
// component c of particle i at column(f, c)[i]) unless the table marks it
// particle-major. A field is allocated only when a module in use asks for it
// (ParticleData::activate), so a classic-SPH run never carries the SPHS fit
// moments and dark matter never carries SPH fields.
//
// Every quantity the engine keeps per particle is a field (the time line, the
// conservative-pairs impulses, the positions at the last rebuild), and its tags
// say what it is, so that one table drives the reordering at a rebuild, the
// checkpoint and (with MPI) the migration of a particle between ranks:
//   evolved       integrated in time (kicked or drifted): the particle's state;
//   travels       must follow the particle when it is reordered or moves to another
//                 rank (everything that is not transient);
//   checkpointed  written to checkpoints (everything that is not transient);
//   transient     scratch of one loop or one pass, written before it is read:
//                 not reordered, not checkpointed, not compared for determinism;
//   acceleration  one term of the acceleration the kick integrates (hydro now; tree
//                 and mesh gravity add theirs with one row each, the kick sums them).
//
// Adding a field: one enumerator here and one row in field_table().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace sphs {

enum class Field : unsigned {
  // --- identity and time line (int) ----------------------------------------------
  id,                      // int64, unique over all species
  time_bin,                // int8, dt = dt_max / 2^bin
  ti_begin,                // int64, integer time of the start of the current step
  ti_end,                  // int64, ... and of its end; active when ti_end == now
  ti_drift,                // int64, integer time the positions (and predictions) refer to
  wakeup,                  // int8, woken by the Saitoh & Makino limiter in this step
  new_time_bin,            // int8, the bin the timestep task chose (transient)
  limited_time_bin,        // int8, ... after the limiter (transient)
  neighbour_time_bin,      // int8, largest bin among the neighbours (limiter; transient)
  neighbour_active_bin,    // int8, ... among the active neighbours (limiter; transient)
  time_step,               // real, the step the criteria allow (timestep task; transient)
  rebuild_position,        // real 3, position at the last rebuild (the space's criterion)
  smoothing_length_saved,  // real, H before a pass, restored when the pass is aborted

  // --- core state ------------------------------------------------------------------
  position,          // 3, internal length units
  velocity,          // 3; gas: the prediction the loops read; dark matter: the kick state
  acceleration,      // 3, hydrodynamic acceleration dv/dt
  mass,              // 1
  smoothing_length,  // 1, kernel SUPPORT radius H (GADGET convention; W = 0 for r >= H)
  density,           // 1
  pressure,          // 1
  sound_speed,       // 1
  entropy,           // 1, entropic function A = P / rho^gamma
  entropy_rate,      // 1, dA/dt
  signal_velocity,   // 1, max_j v_sig,ij from the last force loop (Courant condition)

  // --- density loop auxiliaries ------------------------------------------------------
  weighted_neighbours,     // 1, sum_j W(r_ij, H_i) * V_nu H_i^nu (the neighbour number being fixed)
  weighted_neighbours_dh,  // 1, d(weighted_neighbours)/dH, for the Newton step on H
  density_dh,              // 1, d(rho_i)/dH_i (grad-h term of Springel & Hernquist 2002)
  grad_h_factor,           // 1, classic: psi_i, f_ij = 1 - psi_i/m_j; SPHS: f_i = 1/Omega_i
  pressure_weighted_sum,   // 1, OSPH: sum_j m_j A_j^(1/gamma) W_ij (physics.md 3.4)

  // --- velocity derivatives ----------------------------------------------------------
  velocity_divergence,  // 1
  velocity_curl,        // 3 (only z is non-zero in 2D)
  balsara,              // 1, Balsara (1995) shear limiter f_B
  velocity_gradient,    // 9, d v_a / d x_b, row-major (a, b); SPHS high-order estimator
  grad_div_velocity,    // 3, grad(div v); SPHS switch (Read & Hayfield 2012 eq. 21)
  gradient_moments,     // 55, upper triangle of the 10x10 normal matrix of the quadratic fit
                        //     (transient, particle-major)
  gradient_rhs,         // 30, 10 fit right-hand sides per velocity component

  // --- dissipation switch ------------------------------------------------------------
  viscosity_alpha,        // 1, alpha_i
  viscosity_alpha_local,  // 1, alpha_loc,i (target of the switch)

  // --- multimass (SPHS mass dissipation) ---------------------------------------------
  mass_rate,  // 1, dm/dt (Read & Hayfield 2012 eq. 36)

  // --- kick-drift-kick state -----------------------------------------------------------
  velocity_full,      // 3, velocity at the last full kick (the kick-drift-kick state)
  entropy_full,       // 1, entropy at the last full kick
  mass_full,          // 1, mass at the last full kick (multimass: SPHS mass dissipation)
  density_mass_rate,  // 1, sum_j (dm_j/dt) W(r_ij, H_i): rho's rate from mass dissipation
  kicked_mass_rate,   // 1, dm/dt of the last kick (read by the gradient loop, not by the force)
  momentum_rate,      // 3, d(m v)/dt = m a + (dm/dt) v at force time (multimass; kick_drift.hpp)

  // --- conservative pairs (TimeIntegration:conservative_pairs) ------------------------
  reaction_impulse,  // 10, this pass's reaction impulses, closing and opening halves
                     //     (transient, particle-major)
  deferred_impulse,  // 5, impulses waiting for the particle's next closing kick
                     //    (particle-major)
  wake_excess,       // int64, by how much the limiter shortened the current step after
                     //        its opening kick

  // --- self-gravity (docs/gravity.md) ----------------------------------------------------
  gravity_acceleration,  // 3, the tree's gravitational acceleration (periodic boxes: the
                         //    short-range share; kicked on the particle's own step)
  potential,             // 1, gravitational potential (without the particle's self term)
  mesh_acceleration,     // 3, periodic boxes: the mesh's long-range acceleration at the last
                         //    mesh step (kicked on the mesh step)
  mesh_potential,        // 1, periodic boxes: the mesh's share of potential at the last mesh step
  gravity_interactions,  // int64, sources that reached the particle this pass (force checks;
                         //        transient)

  // --- radiative cooling (docs/cooling.md) ---------------------------------------------
  radiated_energy,  // 1, energy the particle has radiated since the start of the run

  // --- static external potential (docs/external-potentials.md) -----------------------
  external_acceleration,  // 3, the external potential's acceleration at the last evaluation
  external_potential,     // 1, the external potential there (per unit mass)

  count_  // number of fields; keep last
};

inline constexpr std::size_t field_count = static_cast<std::size_t>(Field::count_);

// Element type of a field's values.
enum class FieldKind : std::uint8_t { real, int64, int8 };

// Tags (bit set), see the header comment.
enum FieldTag : std::uint8_t {
  evolved = 1,
  travels = 2,
  checkpointed = 4,
  transient = 8,
  acceleration_term = 16,
  particle_major = 32,  // layout: all components of particle i contiguous (block(f))
};

struct FieldInfo {
  Field field;
  std::string_view name;  // snake_case, physicist's name
  int components;
  FieldKind kind;
  std::uint8_t tags;
};

namespace field_rows {
inline constexpr std::uint8_t state = evolved | travels | checkpointed;  // integrated in time
inline constexpr std::uint8_t kept = travels | checkpointed;  // derived, read in later steps
inline constexpr std::uint8_t scratch = transient;
}  // namespace field_rows

// One row per field, in enum order.
constexpr std::array<FieldInfo, field_count> field_table() {
  using namespace field_rows;
  constexpr FieldKind R = FieldKind::real, I = FieldKind::int64, B = FieldKind::int8;
  return {{
      {Field::id, "id", 1, I, kept},
      {Field::time_bin, "time_bin", 1, B, state},
      {Field::ti_begin, "ti_begin", 1, I, state},
      {Field::ti_end, "ti_end", 1, I, state},
      {Field::ti_drift, "ti_drift", 1, I, state},
      {Field::wakeup, "wakeup", 1, B, state},
      {Field::new_time_bin, "new_time_bin", 1, B, scratch},
      {Field::limited_time_bin, "limited_time_bin", 1, B, scratch},
      {Field::neighbour_time_bin, "neighbour_time_bin", 1, B, scratch},
      {Field::neighbour_active_bin, "neighbour_active_bin", 1, B, scratch},
      {Field::time_step, "time_step", 1, R, scratch},
      {Field::rebuild_position, "rebuild_position", 3, R, kept},
      {Field::smoothing_length_saved, "smoothing_length_saved", 1, R, scratch},
      {Field::position, "position", 3, R, state},
      {Field::velocity, "velocity", 3, R, state},
      {Field::acceleration, "acceleration", 3, R, kept | acceleration_term},
      {Field::mass, "mass", 1, R, state},
      {Field::smoothing_length, "smoothing_length", 1, R, state},
      {Field::density, "density", 1, R, kept},
      {Field::pressure, "pressure", 1, R, kept},
      {Field::sound_speed, "sound_speed", 1, R, kept},
      {Field::entropy, "entropy", 1, R, state},
      {Field::entropy_rate, "entropy_rate", 1, R, kept},
      {Field::signal_velocity, "signal_velocity", 1, R, kept},
      {Field::weighted_neighbours, "weighted_neighbours", 1, R, kept},
      {Field::weighted_neighbours_dh, "weighted_neighbours_dh", 1, R, kept},
      {Field::density_dh, "density_dh", 1, R, kept},
      {Field::grad_h_factor, "grad_h_factor", 1, R, kept},
      {Field::pressure_weighted_sum, "pressure_weighted_sum", 1, R, kept},
      {Field::velocity_divergence, "velocity_divergence", 1, R, kept},
      {Field::velocity_curl, "velocity_curl", 3, R, kept},
      {Field::balsara, "balsara", 1, R, kept},
      {Field::velocity_gradient, "velocity_gradient", 9, R, kept},
      {Field::grad_div_velocity, "grad_div_velocity", 3, R, kept},
      {Field::gradient_moments, "gradient_moments", 55, R, scratch | particle_major},
      {Field::gradient_rhs, "gradient_rhs", 30, R, scratch | particle_major},
      {Field::viscosity_alpha, "viscosity_alpha", 1, R, state},
      {Field::viscosity_alpha_local, "viscosity_alpha_local", 1, R, kept},
      {Field::mass_rate, "mass_rate", 1, R, kept},
      {Field::velocity_full, "velocity_full", 3, R, state},
      {Field::entropy_full, "entropy_full", 1, R, state},
      {Field::mass_full, "mass_full", 1, R, state},
      {Field::density_mass_rate, "density_mass_rate", 1, R, kept},
      {Field::kicked_mass_rate, "kicked_mass_rate", 1, R, kept},
      {Field::momentum_rate, "momentum_rate", 3, R, kept},
      {Field::reaction_impulse, "reaction_impulse", 10, R, scratch | particle_major},
      {Field::deferred_impulse, "deferred_impulse", 5, R, state | particle_major},
      {Field::wake_excess, "wake_excess", 1, I, state},
      {Field::gravity_acceleration, "gravity_acceleration", 3, R, kept | acceleration_term},
      {Field::potential, "potential", 1, R, kept},
      {Field::mesh_acceleration, "mesh_acceleration", 3, R, kept},
      {Field::mesh_potential, "mesh_potential", 1, R, kept},
      {Field::gravity_interactions, "gravity_interactions", 1, I, scratch},
      {Field::radiated_energy, "radiated_energy", 1, R, state},
      {Field::external_acceleration, "external_acceleration", 3, R, kept | acceleration_term},
      {Field::external_potential, "external_potential", 1, R, kept},
  }};
}

inline constexpr std::array<FieldInfo, field_count> field_rows_table = field_table();

constexpr const FieldInfo& field_info(Field f) {
  return field_rows_table[static_cast<std::size_t>(f)];
}
constexpr int components_of(Field f) {
  return field_info(f).components;
}
constexpr std::string_view name_of(Field f) {
  return field_info(f).name;
}
constexpr FieldKind kind_of(Field f) {
  return field_info(f).kind;
}
constexpr bool has_tag(Field f, FieldTag tag) {
  return (field_info(f).tags & tag) != 0;
}

// Scratch of one loop or pass (see the tags): snapshots, restarts and determinism
// checks ignore it.
constexpr bool is_transient(Field f) {
  return has_tag(f, transient);
}
// Stored particle-major (all components of particle i contiguous, read through
// ParticleData::block): the SPHS fit adds its 85 sums per particle once per
// gather call, and one contiguous block is a vectorised add where 85 separate
// columns were 85 cache misses.
constexpr bool is_particle_major(Field f) {
  return has_tag(f, particle_major);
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
  constexpr bool operator==(const FieldSet&) const = default;

 private:
  std::array<bool, field_count> bits_{};
};

// Fields every particle of every species carries: identity and the time line.
inline FieldSet time_line_fields() {
  return {Field::id, Field::time_bin, Field::ti_begin, Field::ti_end, Field::ti_drift};
}

// Fields every gas particle carries, whatever the scheme.
inline FieldSet core_fields() {
  FieldSet f = time_line_fields();
  f.add({Field::wakeup, Field::position, Field::velocity, Field::acceleration, Field::mass,
         Field::smoothing_length, Field::density, Field::pressure, Field::sound_speed,
         Field::entropy, Field::entropy_rate, Field::signal_velocity, Field::velocity_full,
         Field::entropy_full, Field::weighted_neighbours, Field::weighted_neighbours_dh});
  return f;
}

// Fields of collisionless particles (dark matter): position, velocity (the kick
// state: nothing is predicted), mass; gravity adds its acceleration terms.
inline FieldSet collisionless_fields() {
  FieldSet f = time_line_fields();
  f.add({Field::position, Field::velocity, Field::mass});
  return f;
}

}  // namespace sphs

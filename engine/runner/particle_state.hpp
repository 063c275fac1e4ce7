// The particles of a checkpoint (restarts): every allocated field except the
// transient accumulators (is_transient: reset before every use, so they carry
// nothing from one step to the next), and the integer bookkeeping (ids, time
// bins, step starts, drift times, limiter flags). Fields are stored by name, so
// a file from a run with other fields is refused rather than misread.
#pragma once

#include "core/state_archive.hpp"
#include "particles/particle_data.hpp"

namespace sphs {

void save_particles(StateWriter& out, const ParticleData& particles);
// Replaces `particles` by the stored ones, with `fields` allocated; the stored
// fields must be exactly the non-transient ones of `fields` (InputError otherwise).
void restore_particles(StateReader& in, ParticleData& particles, const FieldSet& fields);

}  // namespace sphs

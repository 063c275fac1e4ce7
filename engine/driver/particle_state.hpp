// The particles of a checkpoint: every species, and in each every allocated field
// tagged checkpointed (particle_fields.hpp: all but the transient scratch). Fields
// are stored by name, so a file from a run with other fields is refused rather
// than misread.
#pragma once

#include <array>

#include "core/state_archive.hpp"
#include "particles/particle_set.hpp"

namespace sphs {

void save_particles(StateWriter& out, const ParticleSet& particles);

// Replaces `particles` by the stored ones, each species with `fields` allocated; the
// stored fields must be exactly the checkpointed ones of `fields` (InputError otherwise).
void restore_particles(StateReader& in, ParticleSet& particles,
                       const std::array<FieldSet, species_count>& fields);

}  // namespace sphs

// The particles of a checkpoint (restarts): every allocated field except the
// transient accumulators (is_transient: reset before every use, so they carry
// nothing from one step to the next), and the integer bookkeeping (ids, time
// bins, step starts, drift times, limiter flags). Fields are stored by name, so
// a file from a run with other fields is refused rather than misread.
#pragma once

#include <string>

#include "core/state_archive.hpp"
#include "particles/particle_data.hpp"

namespace sphs {

// Whether field f of a run with `fields` goes into a checkpoint.
inline bool checkpointed_field(const FieldSet& fields, Field f) {
  return fields.contains(f) && !is_transient(f);
}

inline void save_particles(StateWriter& out, const ParticleData& p) {
  out.tag("particles");
  const std::uint64_t n = p.size();
  out.value(n);
  std::uint32_t count = 0;
  for (std::size_t f = 0; f < field_count; ++f)
    if (checkpointed_field(p.active_fields(), static_cast<Field>(f))) ++count;
  out.value(count);
  for (std::size_t f = 0; f < field_count; ++f) {
    const Field field = static_cast<Field>(f);
    if (!checkpointed_field(p.active_fields(), field)) continue;
    out.string(name_of(field));
    out.value<std::int32_t>(components_of(field));
    for (int c = 0; c < components_of(field); ++c) out.array(p.column(field, c), n);
  }
  out.array(p.id(), n);
  out.array(p.time_bin(), n);
  out.array(p.ti_begin(), n);
  out.array(p.ti_drift(), n);
  out.array(p.wakeup(), n);
}

// Replaces `particles` by the stored ones, with `fields` allocated; the stored
// fields must be exactly the non-transient ones of `fields` (InputError otherwise).
inline void restore_particles(StateReader& in, ParticleData& p, const FieldSet& fields) {
  in.expect_tag("particles");
  const auto n = in.value<std::uint64_t>();
  // Every particle takes more than one byte: a larger count is a corrupted file.
  if (n > in.remaining()) in.fail("restart data is cut short (truncated file?)");
  p = ParticleData(static_cast<std::size_t>(n), fields);
  std::uint32_t expected = 0;
  for (std::size_t f = 0; f < field_count; ++f)
    if (checkpointed_field(fields, static_cast<Field>(f))) ++expected;
  const auto count = in.value<std::uint32_t>();
  if (count != expected)
    in.fail("the checkpoint holds " + std::to_string(count) + " particle fields, this run uses " +
            std::to_string(expected) + " (written with other scheme options?)");
  FieldSet seen;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::string name = in.string();
    const auto components = in.value<std::int32_t>();
    Field field = Field::count_;
    for (std::size_t f = 0; f < field_count; ++f)
      if (name_of(static_cast<Field>(f)) == name) field = static_cast<Field>(f);
    if (field == Field::count_ || !checkpointed_field(fields, field) || seen.contains(field) ||
        components != components_of(field))
      in.fail("the checkpoint holds particle field '" + name.substr(0, 40) +
              "', which this run does not use (written with other scheme options?)");
    seen.add(field);
    for (int c = 0; c < components; ++c) in.into(p.column(field, c), n);
  }
  in.into(p.id(), n);
  in.into(p.time_bin(), n);
  in.into(p.ti_begin(), n);
  in.into(p.ti_drift(), n);
  in.into(p.wakeup(), n);
}

}  // namespace sphs

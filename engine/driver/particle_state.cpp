#include "driver/particle_state.hpp"

#include <string>

namespace sphs {
namespace {

bool checkpointed_field(const FieldSet& fields, Field f) {
  return fields.contains(f) && has_tag(f, checkpointed);
}

// Every component of field f of p, whatever its kind and layout.
void write_field(StateWriter& out, const ParticleData& p, Field f) {
  const std::size_t n = p.size();
  const auto nc = static_cast<std::size_t>(components_of(f));
  switch (kind_of(f)) {
    case FieldKind::real:
      if (is_particle_major(f))
        out.array(p.block(f), n * nc);
      else
        for (std::size_t c = 0; c < nc; ++c) out.array(p.column(f, static_cast<int>(c)), n);
      return;
    case FieldKind::int64:
      out.array(p.ints(f), n * nc);
      return;
    case FieldKind::int8:
      out.array(p.bytes(f), n * nc);
      return;
  }
}

void read_field(StateReader& in, ParticleData& p, Field f) {
  const std::size_t n = p.size();
  const auto nc = static_cast<std::size_t>(components_of(f));
  switch (kind_of(f)) {
    case FieldKind::real:
      if (is_particle_major(f))
        in.into(p.block(f), n * nc);
      else
        for (std::size_t c = 0; c < nc; ++c) in.into(p.column(f, static_cast<int>(c)), n);
      return;
    case FieldKind::int64:
      in.into(p.ints(f), n * nc);
      return;
    case FieldKind::int8:
      in.into(p.bytes(f), n * nc);
      return;
  }
}

}  // namespace

void save_particles(StateWriter& out, const ParticleSet& particles) {
  out.tag("particles");
  for (Species s : all_species()) {
    const ParticleData& p = particles[s];
    out.value<std::uint64_t>(p.size());
    std::uint32_t count = 0;
    for (std::size_t f = 0; f < field_count; ++f)
      if (checkpointed_field(p.active_fields(), static_cast<Field>(f))) ++count;
    out.value(count);
    for (std::size_t f = 0; f < field_count; ++f) {
      const Field field = static_cast<Field>(f);
      if (!checkpointed_field(p.active_fields(), field)) continue;
      out.string(name_of(field));
      out.value<std::int32_t>(components_of(field));
      write_field(out, p, field);
    }
  }
}

void restore_particles(StateReader& in, ParticleSet& particles,
                       const std::array<FieldSet, species_count>& fields) {
  in.expect_tag("particles");
  for (Species s : all_species()) {
    const FieldSet& wanted = fields[index_of(s)];
    const auto n = in.value<std::uint64_t>();
    // Every particle takes more than one byte: a larger count is a corrupted file.
    if (n > in.remaining()) in.fail("restart data is cut short (truncated file?)");
    ParticleData& p = particles[s];
    p = ParticleData(static_cast<std::size_t>(n), wanted);
    std::uint32_t expected = 0;
    for (std::size_t f = 0; f < field_count; ++f)
      if (checkpointed_field(wanted, static_cast<Field>(f))) ++expected;
    const auto count = in.value<std::uint32_t>();
    if (n > 0 && count != expected)
      in.fail("the checkpoint holds " + std::to_string(count) + " " +
              std::string(species_info(s).name) + " particle fields, this run uses " +
              std::to_string(expected) + " (written with other scheme options?)");
    FieldSet seen;
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::string name = in.string();
      const auto components = in.value<std::int32_t>();
      Field field = Field::count_;
      for (std::size_t f = 0; f < field_count; ++f)
        if (name_of(static_cast<Field>(f)) == name) field = static_cast<Field>(f);
      if (field == Field::count_ || seen.contains(field) || components != components_of(field) ||
          (n > 0 && !checkpointed_field(wanted, field)))
        in.fail("the checkpoint holds particle field '" + name.substr(0, 40) +
                "', which this run does not use (written with other scheme options?)");
      seen.add(field);
      if (!p.has(field)) p.activate(FieldSet{field});
      read_field(in, p, field);
    }
  }
}

}  // namespace sphs

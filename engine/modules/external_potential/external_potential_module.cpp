#include "modules/external_potential/external_potential_module.hpp"

#include <string>

#include "core/error.hpp"
#include "modules/time_integration/species_dynamics.hpp"

namespace sphs {

ExternalPotentialModule::ExternalPotentialModule(EngineCore& core)
    : core_(core), model_(core.settings.external_potential.physics) {
  const ExternalPotentialSettings& s = core.settings.external_potential;
  if (core.box.dimension != 3)
    throw InputError(std::string(s.section) +
                     ": an external potential needs a 3D run (this one is " +
                     std::to_string(core.box.dimension) + "D)");
  if (core.time_line.comoving())
    throw InputError(std::string(s.section) + ": external potentials need a non-comoving run");
  if (s.relative_to_box_centre)
    for (int d = 0; d < 3; ++d) model_.centre[d] += 0.5 * core.box.size[d];
}

void ExternalPotentialModule::add_fields(std::array<FieldSet, species_count>& fields) const {
  for (Species s : {Species::gas, Species::dark_matter})
    if (core_.particles.size(s) > 0)
      fields[index_of(s)].add({Field::external_acceleration, Field::external_potential});
}

void ExternalPotentialModule::register_tasks(TaskTypes& types) {
  type_ = types.add_type("external_potential", this);
  types.plan("external_potential", 54);  // beside the forces, before the kicks
}

void ExternalPotentialModule::build() {
  TaskGraph& g = core_.graph;
  const Space& space = core_.space;
  for (std::size_t t = 0; t < space.task_cells().size(); ++t) {
    const int ci = space.task_cells()[t];
    const Cell& c = space.cell(ci);
    const std::size_t n = c.range(Species::gas).count() + c.range(Species::dark_matter).count();
    if (n == 0) continue;
    const CellAnchors& a = core_.anchors[t];
    const TaskId id = g.add_task(type_, 0, ci, -1, double(n), static_cast<std::int64_t>(t));
    g.add_dependency(a.drift, id);
    g.add_dependency(id, a.kick2);
  }
}

bool ExternalPotentialModule::is_active(const Task& task, const PassState& pass) const {
  return pass.kind != PassKind::density_only &&
         pass.active[static_cast<std::size_t>(task.payload)] != 0;
}

// The active particles of the cell, at their drifted positions.
void ExternalPotentialModule::run_task(const Task& task, int) {
  if (core_.control.invalid()) return;
  const PassState& pass = core_.pass;
  const Cell& c = core_.task_cell(static_cast<std::size_t>(task.payload));
  for (Species s : {Species::gas, Species::dark_matter}) {
    ParticleData& p = (*pass.particles)[s];
    if (!p.has(Field::external_acceleration)) continue;
    const ParticleRange r = c.range(s);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (!pass.is_active(p, i)) continue;
      const potentials::PotentialSample e = potentials::evaluate(model_, offset(p, i));
      for (int d = 0; d < 3; ++d) p.at(Field::external_acceleration, i, d) = e.acceleration[d];
      p.at(Field::external_potential, i) = e.potential;
    }
  }
}

void ExternalPotentialModule::synchronise_velocities(ParticleSet& copy, integertime_t) const {
  for (Species s : {Species::gas, Species::dark_matter}) {
    ParticleData& p = copy[s];
    if (!p.has(Field::external_potential)) continue;
    for (std::size_t i = 0; i < p.size(); ++i)
      p.at(Field::external_potential, i) = potentials::evaluate(model_, offset(p, i)).potential;
  }
}

// SWIFT's criteria (physics/potentials/external_potential.hpp), with the velocity of the
// kick state (SWIFT's v_full) and the external acceleration.
void ExternalPotentialModule::limit_time_steps(Species, ParticleData& p, ParticleRange r,
                                               const PassState& pass) {
  if (!p.has(Field::external_acceleration) || !(model_.timestep_mult > 0.0)) return;
  const Field vf = p.has(Field::velocity_full) ? Field::velocity_full : Field::velocity;
  double* dt = p.column(Field::time_step);
  for (std::size_t i = r.begin; i < r.end; ++i) {
    if (!pass.is_active(p, i)) continue;
    std::array<double, 3> v{}, a{};
    for (int d = 0; d < 3; ++d) {
      v[d] = p.at(vf, i, d);
      a[d] = p.at(Field::external_acceleration, i, d);
    }
    lower_time_step(dt[i], potentials::time_step(model_, offset(p, i), v, a));
  }
}

// Particle i's position relative to the centre of the potential.
std::array<double, 3> ExternalPotentialModule::offset(const ParticleData& p, std::size_t i) const {
  std::array<double, 3> dx{};
  for (int d = 0; d < 3; ++d) dx[d] = p.at(Field::position, i, d) - model_.centre[d];
  return dx;
}

}  // namespace sphs

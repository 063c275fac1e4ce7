#include "driver/driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"
#include "core/state_archive.hpp"
#include "driver/particle_state.hpp"
#include "modules/cooling/cooling_module.hpp"
#include "modules/dark_matter/dark_matter_module.hpp"
#include "modules/external_potential/external_potential_module.hpp"
#include "modules/gravity/gravity_module.hpp"

namespace sphs {

Driver::Driver(ParticleSet particles, const Box& box, const EngineSettings& settings,
               const HydroMaker& make_hydro)
    : scheduler_(settings.threads) {
  core_.settings = settings;
  // Gravity's leaves are the space's blocks: they hold few particles of any species.
  if (settings.gravity.enabled) core_.settings.space.leaf_size = 32;
  core_.box = box;
  const TimeLineSettings& tl = settings.time;
  core_.particles = std::move(particles);
  if (settings.cosmology.comoving()) {
    // Comoving gas: the a-factors of gamma = 5/3 only, where all of them are the time
    // integral dt/a^2 (docs/cosmology.md "Comoving hydrodynamics"); the conservative
    // pairs' weights assume one length per kick.
    if (core_.particles.size(Species::gas) > 0) {
      if (std::abs(settings.cosmology.model->gamma() - 5.0 / 3.0) > 1e-12)
        throw InputError("EoS:gamma: a comoving run with gas needs gamma = 5/3 (this one has " +
                         std::to_string(settings.cosmology.model->gamma()) + ")");
      if (settings.gravity.enabled && !(settings.gravity.comoving_baryon_softening > 0.0))
        throw InputError("Gravity:comoving_baryon_softening: a comoving run with gas needs it > 0");
      if (tl.conservative_pairs)
        throw InputError(
            "TimeIntegration:conservative_pairs: not available in a comoving run with gas");
    }
    core_.time_line = TimeLine(settings.cosmology.model, tl.dt_max, tl.max_bin);
  } else {
    core_.time_line = TimeLine(tl.time_begin, tl.time_end, tl.dt_max, tl.max_bin);
  }
  core_.pass.particles = &core_.particles;
  core_.threads = scheduler_.threads();
  core_.counts.resize(static_cast<std::size_t>(core_.threads));

  auto ti = std::make_unique<TimeIntegrationModule>(core_);
  time_integration_ = ti.get();
  modules_.push_back(std::move(ti));
  if (core_.particles.size(Species::gas) > 0) modules_.push_back(make_hydro(core_));
  if (core_.particles.size(Species::dark_matter) > 0)
    modules_.push_back(std::make_unique<DarkMatterModule>(core_));
  if (settings.gravity.enabled) modules_.push_back(std::make_unique<GravityModule>(core_));
  if (settings.external_potential.enabled())
    modules_.push_back(std::make_unique<ExternalPotentialModule>(core_));
  if (settings.cooling.enabled()) modules_.push_back(std::make_unique<CoolingModule>(core_));

  // Fields: what the modules ask for, and the positions at the last rebuild (the
  // space's criterion).
  if (core_.particles.size(Species::gas) > 0)
    fields_[index_of(Species::gas)].add(Field::rebuild_position);
  for (const auto& m : modules_) m->add_fields(fields_);
  std::array<SpeciesDynamics*, species_count> dynamics{};
  for (Species s : all_species()) {
    ParticleData& p = core_.particles[s];
    p.activate(fields_[index_of(s)]);
    // Every particle starts at integer time 0 on bin 0; its first step is chosen at
    // the start-up pass.
    std::fill_n(p.ti_begin(), p.size(), integertime_t{0});
    std::fill_n(p.ti_end(), p.size(), integertime_t{0});
    std::fill_n(p.ti_drift(), p.size(), integertime_t{0});
    std::fill_n(p.time_bin(), p.size(), time_bin_t{0});
    if (p.has(Field::wakeup)) std::fill_n(p.wakeup(), p.size(), std::int8_t{0});
    for (const auto& m : modules_)
      if (SpeciesDynamics* d = m->dynamics(s)) dynamics[index_of(s)] = d;
    if (p.size() > 0 && !dynamics[index_of(s)])
      throw InputError(std::string("no module moves the ") + std::string(species_info(s).name) +
                       " particles of this run");
  }
  time_integration_->set_dynamics(dynamics);
  std::vector<Module*> modules;
  for (const auto& m : modules_)
    if (m.get() != time_integration_) modules.push_back(m.get());
  time_integration_->set_modules(std::move(modules));
  for (const auto& m : modules_) m->register_tasks(core_.types);
  core_.graph = TaskGraph(core_.types.names());
}

std::vector<std::string> Driver::plan_modules() const {
  std::vector<std::string> out;
  for (const auto& m : modules_)
    if (!m->name().empty()) out.emplace_back(m->name());
  return out;
}

void Driver::set_graph_dump(const std::string& path) {
  graph_dump_path_ = path;
  if (!path.empty() && core_.graph.finalized()) write_graph_csv(core_.graph, path);
}

// ---- life cycle ----------------------------------------------------------------------------
void Driver::start(ThermalColumn column) {
  rebuild();
  for (const auto& m : modules_) m->start(*this, column);
  // First full pass: every loop, time steps, kick1 for everybody.
  run_pass(PassKind::init);
  started_ = true;
}

StepReport Driver::step() {
  if (!started_) throw std::logic_error("Driver::step before start");
  if (finished()) throw std::logic_error("Driver::step after the end");
  const auto wall0 = std::chrono::steady_clock::now();
  const integertime_t ti_old = ti_current_;
  const std::size_t rebuilds0 = rebuilds_;
  ti_current_ = next_ti();
  const PassKind kind =
      ti_current_ >= core_.time_line.end() ? PassKind::final_step : PassKind::step;
  for (auto& c : core_.counts) c.value = LoopCounts{};
  StepReport report;
  // Active particles and their bins, before kick1 changes them.
  report.bin_min = 127;
  report.bin_max = -1;
  for (int cell : core_.space.task_cells()) {
    const Cell& c = core_.space.cell(cell);
    if (c.ti_end_min() != ti_current_) continue;
    for (Species s : all_species()) {
      const ParticleData& p = core_.particles[s];
      for (std::size_t i = c.range(s).begin; i < c.range(s).end; ++i)
        if (p.ti_end()[i] == ti_current_) {
          ++report.active;
          report.bin_min = std::min<int>(report.bin_min, p.time_bin()[i]);
          report.bin_max = std::max<int>(report.bin_max, p.time_bin()[i]);
        }
    }
  }
  profile_step_ = steps_ + 1;
  for (const auto& m : modules_)
    if (m->needs_rebuild()) {
      rebuild();
      break;
    }
  run_pass(kind);
  ++steps_;
  report.step = steps_;
  report.time = time();
  report.dt = core_.time_line.duration(ti_old, ti_current_);
  report.rebuilds = static_cast<int>(rebuilds_ - rebuilds0);
  for (const auto& c : core_.counts) report.counts += c.value;
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return report;
}

ParticleSet Driver::synchronised_state(double t) {
  drift_all_to(t);
  const integertime_t ti = clamp_ti(t);
  for (int attempt = 0;; ++attempt) {
    if (core_.space.needs_rebuild(core_.particles.gas())) rebuild();
    ParticleSet copy = core_.particles;
    // The modules' kicks first: the pass recomputes their forces on the copy.
    synchronise_module_kicks(copy, ti);
    core_.pass.particles = &copy;
    core_.pass.on_run_particles = false;
    prepare(PassKind::hydro_only, ti);
    run_graph();
    core_.pass.particles = &core_.particles;
    core_.pass.on_run_particles = true;
    core_.pass.all_active = false;
    if (!core_.control.invalid()) {
      throw_failure();
      synchronise_species_kicks(copy, ti);
      return copy;
    }
    // H outgrew the cells: rebuild with a wider H margin and try again.
    rebuild_with(attempt + 1);
    if (attempt > 20) throw RunError("snapshot pass: smoothing lengths keep outgrowing the cells");
  }
}

void Driver::drift_all_to(double t) {
  const integertime_t ti = clamp_ti(t);
  for (const auto& m : modules_)
    for (Species s : all_species())
      if (SpeciesDynamics* d = m->dynamics(s))
        d->drift(core_.particles[s], {0, core_.particles.size(s)}, ti);
}

ParticleSet Driver::drifted_state(double t) {
  drift_all_to(t);
  // What statistics.txt reads, and the acceleration terms the velocities need.
  FieldSet fields{Field::position,          Field::velocity,        Field::mass,
                  Field::density,           Field::entropy,         Field::potential,
                  Field::mesh_acceleration, Field::radiated_energy, Field::external_potential};
  for (std::size_t f = 0; f < field_count; ++f)
    if (has_tag(static_cast<Field>(f), acceleration_term)) fields.add(static_cast<Field>(f));
  ParticleSet copy;
  for (Species s : all_species()) copy[s] = core_.particles[s].subset(fields);
  synchronise_velocities(copy, clamp_ti(t));
  return copy;
}

void Driver::synchronise_velocities(ParticleSet& copy, integertime_t ti) const {
  synchronise_species_kicks(copy, ti);
  synchronise_module_kicks(copy, ti);
}

void Driver::synchronise_species_kicks(ParticleSet& copy, integertime_t ti) const {
  for (const auto& m : modules_)
    for (Species s : all_species())
      if (SpeciesDynamics* d = m->dynamics(s))
        d->synchronise_velocities(copy[s], {0, copy.size(s)}, ti);
}

void Driver::synchronise_module_kicks(ParticleSet& copy, integertime_t ti) const {
  for (const auto& m : modules_) m->synchronise_velocities(copy, ti);
}

void Driver::compute_hydro() {
  if (core_.space.cells().empty()) rebuild();
  run_pass(PassKind::hydro_only);
}

// ---- rebuild and graph ---------------------------------------------------------------------
void Driver::rebuild_with(int boost) {
  SpaceSettings ss = core_.settings.space;
  for (int k = 0; k < boost; ++k) ss.h_margin = 4.0 * ss.h_margin + 0.5;
  // On this run's threads (the lists' walk is parallel, Space::rebuild).
  scheduler_.execute([&] { core_.space.rebuild(core_.particles, core_.box, ss); });
  for (const auto& m : modules_) m->after_rebuild();
  build_graph();
  ++rebuilds_;
}

void Driver::build_graph() {
  core_.graph.clear();
  for (const auto& m : modules_) m->build();
  core_.graph.finalize();
  if (!graph_dump_path_.empty()) write_graph_csv(core_.graph, graph_dump_path_);
}

integertime_t Driver::next_ti() const {
  integertime_t t = core_.time_line.end();
  for (int c : core_.space.task_cells()) t = std::min(t, core_.space.cell(c).ti_end_min());
  return t;
}

integertime_t Driver::clamp_ti(double t) const {
  const integertime_t hi = finished() ? ti_current_ : next_ti();
  return std::clamp(core_.time_line.ti_of(t), ti_current_, hi);
}

// ---- passes --------------------------------------------------------------------------------
void Driver::prepare(PassKind kind, integertime_t now) {
  core_.control.reset();
  PassState& pass = core_.pass;
  pass.kind = kind;
  pass.now = now;
  // Start-up and snapshot passes treat every particle as active.
  pass.all_active =
      kind == PassKind::init || kind == PassKind::density_only || kind == PassKind::hydro_only;
  const Space& space = core_.space;
  const std::size_t nt = space.task_cells().size();
  pass.active.assign(nt, 0);
  pass.gas_active.assign(nt, 0);
  pass.near.assign(nt, 0);
  pass.drift.assign(nt, 0);
  pass.kick2.assign(nt, 0);
  pass.limiter.assign(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const Cell& c = core_.task_cell(t);
    pass.active[t] = pass.all_active || c.ti_end_min() == now;
    pass.gas_active[t] = pass.all_active || c.times[index_of(Species::gas)].ti_end_min == now;
  }
  for (std::size_t t = 0; t < nt; ++t) {
    bool near = pass.gas_active[t] != 0;
    if (!near)
      for (const Interaction& in : space.interactions(static_cast<int>(t)))
        if (pass.gas_active[core_.task_cell_index(in.cj)]) {
          near = true;
          break;
        }
    pass.near[t] = near;
  }
  for (const auto& m : modules_) m->mark_cells(pass);
  for (const auto& m : modules_) m->prepare_pass(pass);
  const TaskTypes& types = core_.types;
  core_.graph.activate(
      [&](const Task& task) { return types.owner(task.type)->is_active(task, pass); });
}

void Driver::run_graph() {
  if (profile_) profile_->set_step(profile_step_);
  const TaskTypes& types = core_.types;
  RunStatistics s = scheduler_.run(
      core_.graph,
      [&types](const Task& task, int thread) { types.owner(task.type)->run_task(task, thread); },
      profile_);
  if (stats_.runs == 0)
    stats_ = s;
  else
    stats_.merge(s);
}

// Activate, run; on a validity violation undo what the pass left behind (H, the
// only state an aborted pass may change, and timing-dependent), rebuild and run
// again.
void Driver::run_pass(PassKind kind) {
  int boost = 0;
  for (int attempt = 0;; ++attempt) {
    prepare(kind, ti_current_);
    run_graph();
    if (!core_.control.invalid()) break;
    for (const auto& m : modules_) m->abort_pass(core_.pass);
    // A drift violation is found by every drift (deterministic); an H overflow
    // only counts when the lists were valid (otherwise its detection depends on timing).
    if (!core_.control.moved()) ++boost;
    rebuild_with(boost);
    if (attempt > 20)
      throw RunError(
          "particles keep moving, or smoothing lengths growing, past their cells' "
          "margins (step " +
          std::to_string(steps_ + 1) + ")");
  }
  core_.pass.all_active = false;
  throw_failure();
}

void Driver::throw_failure() {
  const std::string m = core_.control.take_failure();
  if (!m.empty()) throw RunError(m);
}

// ---- checkpoints ---------------------------------------------------------------------------
void Driver::save_state(StateWriter& out) const {
  if (!started_) throw std::logic_error("Driver::save_state before start");
  out.tag("engine");
  core_.time_line.save_mapping(out);
  out.value(ti_current_);
  out.value(steps_);
  out.value<std::uint64_t>(rebuilds_);
  save_particles(out, core_.particles);
  core_.space.save_state(out);
  for (const auto& m : modules_) m->save_state(out);
}

void Driver::restore_state(StateReader& in) {
  if (started_) throw std::logic_error("Driver::restore_state after start");
  in.expect_tag("engine");
  core_.time_line.check_mapping(in);
  ti_current_ = in.value<integertime_t>();
  steps_ = in.value<long long>();
  rebuilds_ = static_cast<std::size_t>(in.value<std::uint64_t>());
  restore_particles(in, core_.particles, fields_);
  core_.space.restore_state(in, core_.particles);
  // A shorter time_end is fine as long as no particle's current step outlasts it.
  integertime_t latest = ti_current_;
  for (Species s : all_species())
    for (std::size_t i = 0; i < core_.particles.size(s); ++i)
      latest = std::max(latest, core_.particles[s].ti_end()[i]);
  if (ti_current_ >= core_.time_line.end() || latest > core_.time_line.end()) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "TimeIntegration:time_end = %.10g ends before the current steps of the "
                  "checkpoint's particles (t = %.10g); give a later time_end",
                  core_.settings.time.time_end, core_.time_line.time_of(latest));
    in.fail(text);
  }
  for (const auto& m : modules_) m->after_rebuild();
  for (const auto& m : modules_) m->restore_state(in);
  build_graph();
  started_ = true;
}

}  // namespace sphs

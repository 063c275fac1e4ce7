#include "modules/time_integration/time_integration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace sphs {

TimeIntegrationModule::TimeIntegrationModule(EngineCore& core)
    : core_(core), has_gas_(core.particles.size(Species::gas) > 0) {
  delta_bin_ = static_cast<int>(std::floor(std::log2(core.settings.time.limiter_factor) + 1e-12));
}

void TimeIntegrationModule::add_fields(std::array<FieldSet, species_count>& fields) const {
  for (Species s : all_species()) {
    if (core_.particles.size(s) == 0) continue;
    fields[index_of(s)].add(time_line_fields()).add({Field::new_time_bin, Field::time_step});
  }
  if (has_gas_) fields[index_of(Species::gas)].add(Field::wakeup);
  if (limiter_on())
    fields[index_of(Species::gas)].add(
        {Field::limited_time_bin, Field::neighbour_time_bin, Field::neighbour_active_bin});
}

void TimeIntegrationModule::register_tasks(TaskTypes& types) {
  first_type_ = types.add_type("drift", this);
  types.add_type("kick1", this);
  types.add_type("kick2", this);
  types.add_type("timestep", this);
  if (limiter_on()) types.add_type("limiter", this);
  types.plan("drift", 0);
  types.plan("kick1", 60);
  types.plan("kick2", 70);
  types.plan("timestep", 80);
  if (limiter_on()) types.plan("limiter", 90);
}

void TimeIntegrationModule::after_rebuild() {
  // The bins are scratch of a pass, but start each rebuild from fixed values, so
  // that nothing can depend on what an earlier order left in them.
  for (Species s : all_species()) {
    ParticleData& p = core_.particles[s];
    if (p.size() == 0) continue;
    std::fill_n(p.bytes(Field::new_time_bin), p.size(), time_bin_t{0});
    if (s == Species::gas && limiter_on()) {
      std::fill_n(p.bytes(Field::limited_time_bin), p.size(), time_bin_t{0});
      std::fill_n(p.bytes(Field::neighbour_time_bin), p.size(), time_bin_t{-1});
      std::fill_n(p.bytes(Field::neighbour_active_bin), p.size(), time_bin_t{-1});
    }
  }
  update_all_cell_times();
}

void TimeIntegrationModule::update_all_cell_times() {
  for (std::size_t t = 0; t < core_.space.task_cells().size(); ++t) update_cell_times(t);
}

void TimeIntegrationModule::build() {
  TaskGraph& g = core_.graph;
  const Space& space = core_.space;
  const std::size_t nt = space.task_cells().size();
  const bool lim = limiter_on();
  core_.anchors.assign(nt, CellAnchors{});
  for (std::size_t t = 0; t < nt; ++t) {
    const int ci = space.task_cells()[t];
    const double n = double(space.cell(ci).count());
    const auto payload = static_cast<std::int64_t>(t);
    CellAnchors& a = core_.anchors[t];
    a.drift = g.add_task(first_type_ + drift, 0, ci, -1, n, payload);
    a.kick2 = g.add_task(first_type_ + kick2, 0, ci, -1, n, payload);
    a.timestep = g.add_task(first_type_ + timestep, 0, ci, -1, n, payload);
    if (lim) a.limiter = g.add_task(first_type_ + limiter, 0, ci, -1, n, payload);
    a.kick1 = g.add_task(first_type_ + kick1, 0, ci, -1, n, payload);
  }
  const bool cons = core_.settings.time.conservative_pairs;
  for (std::size_t t = 0; t < nt; ++t) {
    const CellAnchors& me = core_.anchors[t];
    g.add_dependency(me.drift, me.kick2);
    const TaskId chosen = lim ? me.limiter : me.timestep;  // the step is final after it
    if (lim) g.add_dependency(me.timestep, me.limiter);
    if (cons) {
      g.add_dependency(chosen, me.kick2);
      g.add_dependency(me.kick2, me.kick1);
    } else {
      g.add_dependency(me.kick2, me.timestep);
      g.add_dependency(chosen, me.kick1);
    }
    if (!lim) continue;
    for (const Interaction& in : space.interactions(static_cast<int>(t))) {
      const CellAnchors& other = core_.anchors[core_.task_cell_index(in.cj)];
      if (other.kick1 == me.kick1) continue;
      g.add_dependency(other.timestep, me.limiter);
      g.add_dependency(me.limiter, other.kick1);
    }
  }
}

void TimeIntegrationModule::mark_cells(PassState& pass) {
  const bool drift_all = core_.settings.drift_all;
  rms_step_ = core_.time_line.comoving() && pass.steps_open()
                  ? rms_displacement_step(pass)
                  : std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < pass.active.size(); ++t) {
    pass.drift[t] = drift_all || pass.near[t] || pass.active[t];
    pass.kick2[t] = pass.active[t] && pass.kicks_close();
    pass.limiter[t] = limiter_on() && pass.near[t];
  }
}

bool TimeIntegrationModule::is_active(const Task& task, const PassState& pass) const {
  const std::size_t t = static_cast<std::size_t>(task.payload);
  switch (task.type - first_type_) {
    case drift:
      return pass.drift[t] != 0;
    case kick2:
      return pass.kick2[t] != 0;
    case timestep:
      return pass.active[t] && pass.steps_open();
    case limiter:
      return pass.limiter[t] && pass.steps_open();
    case kick1:
      return (pass.active[t] || pass.limiter[t]) && pass.steps_open();
    default:
      return false;
  }
}

void TimeIntegrationModule::run_task(const Task& task, int) {
  const std::size_t t = static_cast<std::size_t>(task.payload);
  const int local = task.type - first_type_;
  if (local == drift) return drift_cell(t);
  if (core_.control.invalid()) return;  // the pass is void: nothing may change any more
  switch (local) {
    case kick2:
      return kick2_cell(t);
    case timestep:
      return timestep_cell(t);
    case limiter:
      return limiter_cell(t);
    case kick1:
      return kick1_cell(t);
    default:
      return;
  }
}

void TimeIntegrationModule::drift_cell(std::size_t t) {
  const Cell& c = core_.task_cell(t);
  PassState& pass = core_.pass;
  for (Species s : all_species())
    if (dynamics_[index_of(s)] && !c.range(s).empty()) {
      dynamics_[index_of(s)]->drift((*pass.particles)[s], c.range(s), pass.now);
      dynamics_[index_of(s)]->prepare_loops((*pass.particles)[s], c.range(s), pass);
    }
  if (pass.on_run_particles && !c.gas().empty() &&
      core_.space.task_cell_exceeds_margin(core_.gas(), static_cast<int>(t)))
    core_.control.invalidate(true);
}

void TimeIntegrationModule::kick2_cell(std::size_t t) {
  const Cell& c = core_.task_cell(t);
  for (Species s : all_species())
    if (dynamics_[index_of(s)] && !c.range(s).empty())
      dynamics_[index_of(s)]->close_steps((*core_.pass.particles)[s], c.range(s), core_.pass);
  for (Module* m : modules_) m->close_kicks(t, core_.pass);
  // The last pass opens no step: the closed ones become [now, now], so that what reads a
  // particle's step afterwards (the velocity synchronisation of statistics and snapshots)
  // sees a synchronised particle rather than one half a step behind.
  if (core_.pass.kind == PassKind::final_step)
    for (Species s : all_species()) {
      ParticleData& p = (*core_.pass.particles)[s];
      for (std::size_t i = c.range(s).begin; i < c.range(s).end; ++i)
        if (p.ti_end()[i] == core_.pass.now) p.ti_begin()[i] = core_.pass.now;
    }
}

void TimeIntegrationModule::timestep_cell(std::size_t t) {
  const Cell& c = core_.task_cell(t);
  const PassState& pass = core_.pass;
  const TimeLineSettings& tl = core_.settings.time;
  for (Species s : all_species()) {
    SpeciesDynamics* dynamics = dynamics_[index_of(s)];
    const ParticleRange r = c.range(s);
    if (!dynamics || r.empty()) continue;
    ParticleData& p = (*pass.particles)[s];
    double* dt = p.column(Field::time_step);
    // dt_max on the time line's axis (comoving: a step in ln a) as a time.
    const double dt_max =
        core_.time_line.comoving()
            ? core_.time_line.step_as_time(pass.now, pass.now + core_.time_line.step_of_bin(0))
            : tl.dt_max;
    for (std::size_t i = r.begin; i < r.end; ++i)
      if (pass.is_active(p, i)) dt[i] = dt_max;
    dynamics->limit_time_steps(p, r, pass);
    for (std::size_t i = r.begin; i < r.end; ++i)
      if (pass.is_active(p, i)) lower_time_step(dt[i], rms_step_);
    for (Module* m : modules_) m->limit_time_steps(s, p, r, pass);
    time_bin_t* new_bin = p.bytes(Field::new_time_bin);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (!pass.is_active(p, i)) continue;
      if (!(core_.time_line.on_axis(dt[i], pass.now) >= tl.dt_min)) {
        const std::string who = s == Species::gas ? "" : std::string(species_info(s).name) + " ";
        core_.control.fail("time step " + std::to_string(dt[i]) + " of " + who + "particle id " +
                           std::to_string(p.id()[i]) +
                           " at t = " + std::to_string(core_.time_line.time_of(pass.now)) +
                           " is below TimeIntegration:dt_min = " + std::to_string(tl.dt_min));
        new_bin[i] = static_cast<time_bin_t>(core_.time_line.max_bin());
        continue;
      }
      new_bin[i] = static_cast<time_bin_t>(core_.time_line.bin_for_step(dt[i], pass.now));
    }
  }
}

void TimeIntegrationModule::limiter_cell(std::size_t t) {
  const Cell& c = core_.task_cell(t);
  const PassState& pass = core_.pass;
  ParticleData& gas = core_.gas();
  const ParticleRange r = c.gas();
  time_bin_t* nb = gas.bytes(Field::neighbour_time_bin);
  time_bin_t* nb_active = gas.bytes(Field::neighbour_active_bin);
  for (std::size_t i = r.begin; i < r.end; ++i) {
    nb[i] = -1;
    nb_active[i] = -1;
  }
  for (const Interaction& in : core_.space.interactions(static_cast<int>(t))) {
    // Only active neighbours matter for waking; for capping an active particle the
    // current bins of inactive neighbours count as well.
    if (!pass.gas_active[core_.task_cell_index(in.cj)] && !pass.gas_active[t]) continue;
    gather_limiter_bins(core_.box.dimension, core_.space, gas, in, pass.now);
  }
  const time_bin_t* bin = gas.time_bin();
  const time_bin_t* new_bin = gas.bytes(Field::new_time_bin);
  time_bin_t* limited = gas.bytes(Field::limited_time_bin);
  const integertime_t* ti_end = gas.ti_end();
  for (std::size_t i = r.begin; i < r.end; ++i) {
    if (ti_end[i] == pass.now)
      limited[i] = static_cast<time_bin_t>(std::max<int>(new_bin[i], nb[i] - delta_bin_));
    else
      limited[i] = static_cast<time_bin_t>(std::max<int>(bin[i], nb_active[i] - delta_bin_));
  }
}

void TimeIntegrationModule::kick1_cell(std::size_t t) {
  const Cell& c = core_.task_cell(t);
  const PassState& pass = core_.pass;
  const TimeLine& tl = core_.time_line;
  for (Species s : all_species()) {
    SpeciesDynamics* dynamics = dynamics_[index_of(s)];
    const ParticleRange r = c.range(s);
    if (!dynamics || r.empty()) continue;
    ParticleData& p = (*pass.particles)[s];
    const bool lim = s == Species::gas && limiter_on();
    const time_bin_t* chosen = p.bytes(lim ? Field::limited_time_bin : Field::new_time_bin);
    integertime_t* ti_end = p.ti_end();
    integertime_t* ti_begin = p.ti_begin();
    time_bin_t* bin = p.time_bin();
    // Steps that end now: the new bin, begin and end (the opening kicks below find
    // them by ti_begin == now; a particle still in its step began before now).
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (ti_end[i] != pass.now) continue;
      bin[i] = chosen[i];
      ti_begin[i] = pass.now;
      ti_end[i] = pass.now + tl.step_of_bin(chosen[i]);
      if (s == Species::gas) p.wakeup()[i] = 0;
    }
    dynamics->open_steps(p, r, pass);
    if (lim && pass.limiter[t])
      for (std::size_t i = r.begin; i < r.end; ++i)
        if (ti_begin[i] != pass.now && chosen[i] > bin[i]) wake_up(p, *dynamics, i, chosen[i]);
  }
  for (Module* m : modules_) m->open_kicks(t, pass);
  update_cell_times(t);
}

// Interrupt the step of an inactive particle (Saitoh & Makino 2009; SWIFT).
void TimeIntegrationModule::wake_up(ParticleData& p, SpeciesDynamics& dynamics, std::size_t i,
                                    int bin) {
  const PassState& pass = core_.pass;
  const integertime_t dt_new = core_.time_line.step_of_bin(bin);
  const integertime_t end_new = (pass.now / dt_new + 1) * dt_new;
  const integertime_t end_old = p.ti_end()[i];
  if (end_new < end_old) {
    dynamics.shorten_step(p, i, end_old, end_new, pass);
    p.ti_end()[i] = end_new;
  }
  p.time_bin()[i] = static_cast<time_bin_t>(bin);
  p.wakeup()[i] = 1;
}

// Comoving runs (SWIFT's displacement constraint): dx = v' dt / a^2, so a particle with
// the RMS v' of its species crosses max_dt_RMS_factor of the mean separation d in
// factor a^2 d / v_rms; d at most the tree's cut-off r_cut_max r_s with a mesh (beyond
// it the mesh's force, computed at the start of the step, holds). Serial sums in
// particle order: the same bits on any thread count.
double TimeIntegrationModule::rms_displacement_step(const PassState& pass) const {
  const double a = core_.time_line.scale_factor(pass.now);
  const GravitySettings& g = core_.settings.gravity;
  double d_cap = std::numeric_limits<double>::infinity();
  if (g.enabled && core_.box.periodic && g.mesh_side_length > 0)
    d_cap = g.r_cut_max * g.split_scale(core_.box.size[0]);
  double step = std::numeric_limits<double>::infinity();
  for (Species s : all_species()) {
    const ParticleData& p = (*pass.particles)[s];
    if (p.size() == 0) continue;
    double v2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double* v = p.column(Field::velocity, d);
      for (std::size_t i = 0; i < p.size(); ++i) v2 += v[i] * v[i];
    }
    if (!(v2 > 0.0)) continue;
    const double volume = core_.box.size[0] * core_.box.size[1] * core_.box.size[2];
    const double separation = std::min(d_cap, std::cbrt(volume / double(p.size())));
    step = std::min(step, core_.settings.time.max_dt_rms_factor * a * a * separation /
                              std::sqrt(v2 / double(p.size())));
  }
  return step;
}

void TimeIntegrationModule::update_cell_times(std::size_t t) {
  Cell& c = core_.space.cell(core_.space.task_cells()[t]);
  for (Species s : all_species()) {
    CellTimes& times = c.times[index_of(s)];
    times = CellTimes{};
    const ParticleRange r = c.range(s);
    if (r.empty()) continue;
    const ParticleData& p = (*core_.pass.particles)[s];
    int bmin = 127, bmax = 0;
    for (std::size_t i = r.begin; i < r.end; ++i) {
      times.ti_end_min = std::min(times.ti_end_min, p.ti_end()[i]);
      times.ti_end_max = std::max(times.ti_end_max, p.ti_end()[i]);
      bmin = std::min<int>(bmin, p.time_bin()[i]);
      bmax = std::max<int>(bmax, p.time_bin()[i]);
    }
    times.bin_min = static_cast<time_bin_t>(bmin);
    times.bin_max = static_cast<time_bin_t>(bmax);
  }
}

}  // namespace sphs

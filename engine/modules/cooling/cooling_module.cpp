#include "modules/cooling/cooling_module.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "modules/time_integration/species_dynamics.hpp"

namespace sphs {

CoolingModule::CoolingModule(EngineCore& core)
    : core_(core),
      model_(core.settings.cooling.physics),
      eos_(EquationOfState::ideal_gas(core.settings.cooling.physics.gamma)) {
  if (core.particles.size(Species::gas) == 0)
    throw InputError("Cooling: these initial conditions hold no gas to cool");
  if (core.box.dimension != 3)
    throw InputError("Cooling: radiative cooling needs a 3D run (this one is " +
                     std::to_string(core.box.dimension) +
                     "D: its densities are not mass per volume)");
}

void CoolingModule::add_fields(std::array<FieldSet, species_count>& fields) const {
  fields[index_of(Species::gas)].add(Field::radiated_energy);
}

void CoolingModule::register_tasks(TaskTypes& types) {
  type_ = types.add_type("cooling", this);
  types.plan("cooling", 57);  // after the forces (force 50, grav_down 55), before the kicks
}

// A fresh run has radiated nothing (a restart restores the particles' sums instead).
void CoolingModule::start(StartServices&, ThermalColumn) {
  ParticleData& gas = core_.particles.gas();
  std::fill_n(gas.column(Field::radiated_energy), gas.size(), 0.0);
}

void CoolingModule::build() {
  TaskGraph& g = core_.graph;
  const Space& space = core_.space;
  for (std::size_t t = 0; t < space.task_cells().size(); ++t) {
    const CellAnchors& a = core_.anchors[t];
    if (a.end_force < 0) continue;  // no gas
    const int ci = space.task_cells()[t];
    const TaskId id = g.add_task(type_, 0, ci, -1, double(space.cell(ci).gas().count()),
                                 static_cast<std::int64_t>(t));
    g.add_dependency(a.end_force, id);
    g.add_dependency(id, a.kick2);
    g.add_dependency(id, a.timestep);
  }
}

// Comoving runs: the scale factor of the pass (the steps' end) and the redshift of its
// Compton cooling, set before any task reads the model. Then what abort_pass restores:
// the kick states and radiated energies of the active gas.
void CoolingModule::prepare_pass(PassState& pass) {
  cooling_pass_ = pass.kicks_close();
  if (!cooling_pass_) return;
  const double a = core_.time_line.scale_factor(pass.now);
  if (core_.time_line.comoving() && a != model_scale_factor_) {
    model_.set_redshift(1.0 / a - 1.0);
    model_scale_factor_ = a;
  }
  const ParticleData& gas = core_.gas();
  saved_entropy_.resize(gas.size());
  saved_radiated_.resize(gas.size());
  copy_active_gas(pass, gas.column(Field::entropy_full), saved_entropy_.data());
  copy_active_gas(pass, gas.column(Field::radiated_energy), saved_radiated_.data());
}

void CoolingModule::abort_pass(PassState& pass) {
  if (!cooling_pass_) return;
  ParticleData& gas = core_.gas();
  copy_active_gas(pass, saved_entropy_.data(), gas.column(Field::entropy_full));
  copy_active_gas(pass, saved_radiated_.data(), gas.column(Field::radiated_energy));
}

// The ranges of the task cells with active gas, from one per-gas-particle array to another.
void CoolingModule::copy_active_gas(const PassState& pass, const double* from, double* to) const {
  for (std::size_t t = 0; t < pass.gas_active.size(); ++t) {
    if (!pass.gas_active[t]) continue;
    const ParticleRange r = core_.task_cell(t).gas();
    std::copy(from + r.begin, from + r.end, to + r.begin);
  }
}

bool CoolingModule::is_active(const Task& task, const PassState& pass) const {
  return cooling_pass_ && pass.gas_active[static_cast<std::size_t>(task.payload)] != 0;
}

void CoolingModule::run_task(const Task& task, int) {
  if (core_.control.invalid()) return;
  cool_cell(static_cast<std::size_t>(task.payload));
}

// The particles whose step ends now: cooled over [ti_begin, now] at fixed density. Comoving
// runs (docs/cosmology.md "Comoving hydrodynamics"): the physical density rho' / a^3 with
// rho' of the step's end and a of its middle (ln a halfway: the expansion's share of the
// density change to second order), A the physical entropy, so u(rho, A) is the physical u
// and the ratio applies to A as it stands; the step is the cosmic time between its ends.
void CoolingModule::cool_cell(std::size_t t) {
  const CoolingSettings& s = core_.settings.cooling;
  const PassState& pass = core_.pass;
  ParticleData& p = core_.gas();
  const ParticleRange r = core_.task_cell(t).gas();
  const TimeLine& tl = core_.time_line;
  const double* rho = p.column(Field::density);
  const double* m = p.column(p.has(Field::mass_full) ? Field::mass_full : Field::mass);
  double* A = p.column(Field::entropy_full);
  double* radiated = p.column(Field::radiated_energy);
  for (std::size_t i = r.begin; i < r.end; ++i) {
    if (!pass.is_active(p, i)) continue;
    const integertime_t b = p.ti_begin()[i], e = p.ti_end()[i];
    const double dt = tl.duration(b, e);
    const double a = tl.comoving() ? tl.scale_factor(b + (e - b) / 2) : 1.0;
    const double rho_cgs = rho[i] * s.density_in_cgs / (a * a * a);
    const double u_cgs = eos_.internal_energy_from_entropy(rho_cgs, A[i] * s.entropy_in_cgs);
    const double cooled = model_.cooled_energy(u_cgs, rho_cgs, dt * s.time_in_cgs);
    if (!(cooled < u_cgs)) continue;
    const double ratio = cooled / u_cgs;
    A[i] *= ratio;
    radiated[i] += m[i] * (u_cgs - cooled) / s.specific_energy_in_cgs;
  }
}

// dt <= cooling_tstep_mult u / |du/dt| (SWIFT's LambdaCooling criterion), ignored near the
// floor (u < 1.01 u_min, as SWIFT's) where the cooling stops.
void CoolingModule::limit_time_steps(Species s, ParticleData& p, ParticleRange r,
                                     const PassState& pass) {
  const CoolingSettings& c = core_.settings.cooling;
  if (s != Species::gas || !(c.cooling_tstep_mult > 0.0)) return;
  const double* rho = p.column(Field::density);
  const double* A = p.column(Field::entropy_full);
  double* dt = p.column(Field::time_step);
  const double u_min = model_.minimum_energy();
  const double a = core_.time_line.scale_factor(pass.now);
  const double rho_in_cgs = c.density_in_cgs / (a * a * a);  // physical (cool_cell)
  for (std::size_t i = r.begin; i < r.end; ++i) {
    if (!pass.is_active(p, i)) continue;
    const double rho_cgs = rho[i] * rho_in_cgs;
    const double u_cgs = eos_.internal_energy_from_entropy(rho_cgs, A[i] * c.entropy_in_cgs);
    if (u_cgs < 1.01 * u_min) continue;
    const double rate = model_.energy_rate(u_cgs, rho_cgs);  // erg/g/s
    if (!(rate < 0.0)) continue;
    lower_time_step(dt[i], c.cooling_tstep_mult * u_cgs / (-rate * c.time_in_cgs));
  }
}

}  // namespace sphs

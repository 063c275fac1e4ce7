// Radiative cooling of the gas (section Cooling; docs/cooling.md): one task per task
// cell with gas, `cooling`, after end_force and before kick2 of the cell (and before
// its timestep, which the conservative pairs put before kick2).
//
// At the end of a particle's step [t_begin, t_end], before its closing half kick, the
// task cools the kick state of its thermal energy over the whole step at the density
// of t_end, exactly (physics/cooling/cooling_model.hpp):
//     A_full <- A_full u(t_end - t_begin) / u(0),   u(0) = u(A_full, rho),
// so a step is: opening half kick of the hydrodynamic rate, cooling over the step,
// closing half kick (operator splitting with the cooling between the two halves). The
// energy removed, m u(0) (1 - u / u(0)), is added to the particle's radiated_energy,
// which statistics.txt sums (E_rad) and checkpoints keep. Only the kick state changes:
// the neighbour loops read the predicted entropy, which the closing kick then sets.
//
// The time-step criterion dt <= cooling_tstep_mult u / |du/dt| (SWIFT's) is optional:
// the update is stable and exact for any step; the limit keeps the coupling to the
// hydrodynamics (which sees the cooling once per step) close.
//
// Comoving runs: the physical density rho'/a^3 (a of the step's middle) and the physical u
// of the entropy, the cosmic time of the step, Compton cooling at the redshift of the pass;
// the radiated energy is physical.
//
// A pass that is aborted (the interaction lists do not hold) may already have cooled
// some cells: the kick states and radiated energies of the active gas are saved in
// prepare_pass and restored in abort_pass, so the pass's re-run cools them once.
#pragma once

#include <vector>

#include "cooling/cooling_model.hpp"
#include "driver/module.hpp"
#include "eos/equation_of_state.hpp"

namespace sphs {

class CoolingModule final : public Module {
 public:
  explicit CoolingModule(EngineCore& core);

  std::string_view name() const override { return "cooling"; }
  void add_fields(std::array<FieldSet, species_count>& fields) const override;
  void register_tasks(TaskTypes& types) override;
  void start(StartServices&, ThermalColumn) override;
  void build() override;
  void prepare_pass(PassState& pass) override;
  bool is_active(const Task& task, const PassState& pass) const override;
  void run_task(const Task& task, int thread) override;
  void abort_pass(PassState& pass) override;
  void limit_time_steps(Species s, ParticleData& p, ParticleRange r,
                        const PassState& pass) override;

 private:
  void cool_cell(std::size_t t);
  void copy_active_gas(const PassState& pass, const double* from, double* to) const;

  EngineCore& core_;
  cooling::CoolingModel model_;
  EquationOfState eos_;
  int type_ = 0;
  bool cooling_pass_ = false;        // this pass closes steps
  double model_scale_factor_ = 0.0;  // comoving: the scale factor of the model's redshift (0: none)
  // Per gas particle, saved for the active ones in prepare_pass (abort_pass).
  std::vector<double> saved_entropy_, saved_radiated_;
};

}  // namespace sphs

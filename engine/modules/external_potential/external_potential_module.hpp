// A static external potential (sections IsothermalPotential, HernquistPotential,
// NFWPotential; docs/external-potentials.md): one task per task cell with particles,
// `external_potential`, after the cell's drift and before its kick2. It evaluates the
// pure functions of physics/potentials/ at the active particles' positions (gas and dark
// matter) into Field::external_acceleration, an acceleration term the kicks sum, and
// Field::external_potential, which statistics.txt adds to E_pot as m phi (re-evaluated at
// the drifted positions of the output copy, so E_pot and E_kin are of the same time). Its time-step
// criterion is SWIFT's (limit_time_steps). Non-comoving runs only.
#pragma once

#include "driver/module.hpp"
#include "potentials/external_potential.hpp"

namespace sphs {

class ExternalPotentialModule final : public Module {
 public:
  explicit ExternalPotentialModule(EngineCore& core);

  std::string_view name() const override { return "external_potential"; }
  void add_fields(std::array<FieldSet, species_count>& fields) const override;
  void register_tasks(TaskTypes& types) override;
  void build() override;
  bool is_active(const Task& task, const PassState& pass) const override;
  void run_task(const Task& task, int thread) override;
  void limit_time_steps(Species s, ParticleData& p, ParticleRange r,
                        const PassState& pass) override;
  // Output: the potential of `copy` at its drifted positions (statistics.txt, snapshots).
  void synchronise_velocities(ParticleSet& copy, integertime_t now) const override;

  const potentials::ExternalPotential& potential() const { return model_; }

 private:
  std::array<double, 3> offset(const ParticleData& p, std::size_t i) const;

  EngineCore& core_;
  potentials::ExternalPotential model_;  // centre in the box's coordinates
  int type_ = 0;
};

}  // namespace sphs

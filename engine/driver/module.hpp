// A module of the engine: one piece of physics (or bookkeeping) with its fields,
// its task types, the edges that hook its tasks to the driver's fixed points and
// its task bodies (docs/architecture.md "The driver and its modules"). The
// driver runs steps; the modules say what a step does. Today: time_integration (drift, kicks, time
// steps, limiter: always present), hydro (the SPH loops, per scheme),
// dark_matter (collisionless particles), gravity and cooling; communication
// arrives the same way.
//
// Per rebuild the driver calls build() of every module in order (time_integration
// first: it creates the anchors every other module hooks onto). Per pass:
// mark_cells() (modules may extend what the anchors do), prepare_pass(), then
// is_active() for every task of the module's types, then run_task() from the
// scheduler: one virtual call per task, never per particle or per pair.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "driver/pass.hpp"
#include "driver/task_types.hpp"
#include "io/initial_conditions.hpp"
#include "particles/box.hpp"
#include "particles/particle_set.hpp"
#include "runner/simulation.hpp"
#include "space/space.hpp"
#include "task_graph.hpp"
#include "timeline/time_line.hpp"

namespace sphs {

class SpeciesDynamics;
class StateWriter;
class StateReader;

// The fixed points of one task cell, made by the time-integration module: after
// drift, the closing kick (every force summed before it), the time step, the
// limiter (-1 without it) and the opening kick; and end_force, made by the hydro
// module in cells with gas (-1 otherwise): after it the gas's hydrodynamic rates are final.
struct CellAnchors {
  TaskId drift = -1, kick2 = -1, timestep = -1, limiter = -1, kick1 = -1;
  TaskId end_force = -1;
};

// The state a run's modules share; owned by the driver.
struct EngineCore {
  EngineSettings settings;
  Box box;
  TimeLine time_line;
  ParticleSet particles;  // the run's particles
  Space space;
  TaskTypes types;
  TaskGraph graph;
  std::vector<CellAnchors> anchors;  // per task cell
  PassState pass;
  PassControl control;
  std::vector<ThreadCounts> counts;  // per thread
  int threads = 1;

  ParticleData& gas() { return (*pass.particles)[Species::gas]; }  // of the running pass
  const Cell& task_cell(std::size_t t) const { return space.cell(space.task_cells()[t]); }
  std::size_t task_cell_index(int cell) const {
    return static_cast<std::size_t>(space.cell(cell).task_cell_id);
  }
};

// What a module's start-up may ask of the driver.
class StartServices {
 public:
  virtual ~StartServices() = default;
  virtual void run_pass(PassKind kind) = 0;
  virtual void rebuild() = 0;
};

class Module {
 public:
  virtual ~Module() = default;
  // For the plan's "modules:" line; empty: not listed.
  virtual std::string_view name() const = 0;
  // The fields the module needs, added to each species' set.
  virtual void add_fields(std::array<FieldSet, species_count>& fields) const = 0;
  virtual void register_tasks(TaskTypes& types) = 0;
  // The dynamics of a species this module evolves (time integration calls it), or nullptr.
  virtual SpeciesDynamics* dynamics(Species) { return nullptr; }

  // Start-up, in module order, before the first full pass: the driver has
  // rebuilt the space once.
  virtual void start(StartServices&, ThermalColumn) {}
  // Every rebuild: after the space, before the graph.
  virtual void after_rebuild() {}
  virtual void build() = 0;

  virtual void mark_cells(PassState&) {}
  virtual void prepare_pass(PassState&) {}
  virtual bool is_active(const Task& task, const PassState& pass) const = 0;
  virtual void run_task(const Task& task, int thread) = 0;
  // The pass was stopped (the lists do not hold): undo what it left behind.
  virtual void abort_pass(PassState&) {}

  // Lower Field::time_step of the active particles of r of species s to what this
  // module's physics allows (after the species' own criteria; lower_time_step).
  virtual void limit_time_steps(Species, ParticleData&, ParticleRange, const PassState&) {}
  // Kicks of the module's own, for a force integrated on a step of its own (the
  // periodic mesh's): after the species' closing (kick2) and opening (kick1) kicks
  // of task cell t, in those tasks.
  virtual void close_kicks(std::size_t, const PassState&) {}
  virtual void open_kicks(std::size_t, const PassState&) {}
  // Output only: turn the velocities of `copy` from the state those kicks left into
  // their values at `now` (as SpeciesDynamics::synchronise_velocities).
  virtual void synchronise_velocities(ParticleSet&, integertime_t) const {}
  // Asked before every step: rebuild the space first (a deterministic criterion).
  virtual bool needs_rebuild() const { return false; }
  // What the module keeps between steps beyond the particles and the space.
  virtual void save_state(StateWriter&) const {}
  virtual void restore_state(StateReader&) {}
};

}  // namespace sphs

// The hydro module: the SPH neighbour loops of the gas as tasks (docs/physics.md
// 3-6; the scheme is a template parameter of hydro_bodies.hpp, everything here is
// compiled once).
//
// THE GRAPH (built at every rebuild). Per task cell c holding gas, with
// interaction list (cj, shift)_k (self first):
//   drift(c) -> self/pair density(c <- cj)_k, chained in list order -> ghost(c)
//   drift(cj) -> density(c <- cj)                  (cj's positions are read)
//   density(c <- cj) -> ghost(cj)                  (anti-dependency: ghost(cj) rewrites H_j, rho_j)
//   ghost(c), ghost(cj) -> gradient(c <- cj)_k chained -> extra_ghost(c)   [gradient schemes]
//   gradient(c <- cj) -> extra_ghost(cj)           (anti-dependency)
//   X(c), X(cj) -> force(c <- cj)_k chained -> end_force(c)   X = extra_ghost or ghost
//   force(c <- cj) -> kick2(cj)                    (anti-dependency: kick2 rewrites v_j, A_j)
//   every ghost -> implicit hub -> every kick2 [and extra_ghost]   (see "validity" below)
//   end_force(c) -> kick2(c)   (conservative pairs: end_force(c) -> timestep(c), and the
//                               reaction tasks between the limiter and kick2)
// drift, kick2, timestep, limiter and kick1 are the time-integration module's anchors.
// Tasks writing one cell are chained, so every sum of particle i accumulates in the
// fixed list order, whatever the thread count (no locks, no atomics on floating
// point). There is no barrier between the loops: the force tasks of a region run as
// soon as the ghosts of that region and its neighbours are done, while other regions
// are still in their density loop.
//
// ACTIVATION (each pass): loop tasks and ghosts run for cells with active gas; drift
// for those and their neighbours (lazy drift: PassState::near).
//
// VALIDITY. The interaction lists hold while no particle has moved, and no H grown,
// past its block's margin (space.hpp). drift checks positions and H, the ghost checks
// every new H. On a violation the task invalidates the pass; since all ghosts (hence
// all drifts) precede every kick2 through the implicit hub, no kick has happened yet:
// the driver restores H (abort_pass), rebuilds and re-runs the pass (the drifts are
// then no-ops). Loop tasks return at once once the pass is invalid. The hub also
// precedes every extra_ghost: the gradient finish raises SPHS's alpha (alpha =
// max(alpha, alpha_loc), docs/physics.md 6.3), persistent state that an aborted pass
// must not touch, since only H is restored; otherwise whether it ran before the abort
// depends on the threads' timing, and the re-run on the rebuilt lists (another
// summation order) would raise alpha a second time.
#pragma once

#include <cstddef>
#include <vector>

#include "driver/module.hpp"
#include "modules/hydro/pair_weights.hpp"
#include "modules/time_integration/species_dynamics.hpp"

namespace sphs {

class HydroModuleBase : public Module, public SpeciesDynamics {
 public:
  HydroModuleBase(EngineCore& core, const FieldSet& scheme_fields, bool gradient_loop);

  std::string_view name() const override { return "hydro"; }
  void add_fields(std::array<FieldSet, species_count>& fields) const override;
  void register_tasks(TaskTypes& types) override;
  SpeciesDynamics* dynamics(Species s) override { return s == Species::gas ? this : nullptr; }
  void build() override;
  void mark_cells(PassState& pass) override;
  void prepare_pass(PassState& pass) override;
  bool is_active(const Task& task, const PassState& pass) const override;
  void abort_pass(PassState& pass) override;

 protected:
  enum Local { self, pair, ghost, extra_ghost, end_force, implicit };
  enum Loop { none, density, gradient, force, reaction, loop_count };

  Local local_type(const Task& task) const { return static_cast<Local>(task.type - first_type_); }
  Loop loop_of(const Task& task) const { return loop_of_subtype_[std::size_t(task.subtype)]; }
  const Interaction& interaction_of(const Task& task) const {
    return core_.space.interactions(0).data()[task.payload];
  }
  // The weights of the conservative pairs in this pass (pair_weights.hpp).
  PairWeights pair_weights() const {
    return PairWeights(core_.gas(), core_.pass, core_.time_line, core_.settings.time.limiter,
                       wake_pass_);
  }

  EngineCore& core_;
  const FieldSet scheme_fields_;
  const bool gradient_loop_;
  const bool conservative_pairs_;
  bool reaction_pass_ = false;   // this pass runs the reaction loop (conservative pairs)
  bool wake_pass_ = false;       // a cell closes a woken step (the wake-up corrections run)
  std::vector<char> cell_wake_;  // per task cell: it closes a woken particle's step

 private:
  struct CellTasks {
    TaskId ghost = -1, extra_ghost = -1, end_force = -1;
  };
  template <class Link>
  void chain_interaction_tasks(int subtype, std::size_t t, TaskId before, TaskId after,
                               Link&& link);
  double pair_cost(const Interaction& in) const;

  int first_type_ = 0;
  int subtype_of_loop_[loop_count] = {};
  std::vector<Loop> loop_of_subtype_;
  std::vector<CellTasks> tasks_;
  TaskId hub_ = -1;
};

}  // namespace sphs

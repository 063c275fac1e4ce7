#include "modules/hydro/hydro_module.hpp"

#include <algorithm>

#include "timestep/kick_drift.hpp"

namespace sphs {

HydroModuleBase::HydroModuleBase(EngineCore& core, const FieldSet& scheme_fields,
                                 bool gradient_loop)
    : core_(core),
      scheme_fields_(scheme_fields),
      gradient_loop_(gradient_loop),
      conservative_pairs_(core.settings.time.conservative_pairs) {}

void HydroModuleBase::add_fields(std::array<FieldSet, species_count>& fields) const {
  FieldSet& gas = fields[index_of(Species::gas)];
  gas.add(scheme_fields_).add(Field::smoothing_length_saved);
  if (conservative_pairs_)
    gas.add({Field::reaction_impulse, Field::deferred_impulse, Field::wake_excess});
}

void HydroModuleBase::register_tasks(TaskTypes& types) {
  first_type_ = types.add_type("self", this);
  types.add_type("pair", this);
  types.add_type("ghost", this);
  types.add_type("extra_ghost", this);
  types.add_type("end_force", this);
  types.add_type("implicit", this);  // no-op hub (always skipped): all ghosts -> every kick2
  const char* loop_names[loop_count] = {"", "density", "gradient", "force", "reaction"};
  for (int l = density; l < loop_count; ++l) {
    if (l == gradient && !gradient_loop_) continue;
    if (l == reaction && !conservative_pairs_) continue;
    subtype_of_loop_[l] = types.subtype(loop_names[l]);
  }
  loop_of_subtype_.assign(types.names().subtypes.size(), none);
  for (int l = density; l < loop_count; ++l)
    if (subtype_of_loop_[l] > 0) loop_of_subtype_[std::size_t(subtype_of_loop_[l])] = Loop(l);
  // end_force is held too but, as in docs/conventions.md, not listed.
  types.plan("density", 10);
  types.plan("ghost", 20);
  if (gradient_loop_) {
    types.plan("gradient", 30);
    types.plan("extra_ghost", 40);
  }
  types.plan("force", 50);
  if (conservative_pairs_) types.plan("reaction", 100);
}

double HydroModuleBase::pair_cost(const Interaction& in) const {
  double cost = 0.0;
  for (const BlockPair& bp : core_.space.block_pairs(in))
    cost += double(core_.space.cell(int(bp.a)).gas().count()) *
            double(core_.space.cell(int(bp.b)).gas().count());
  return cost;
}

// The self/pair tasks of `subtype` for task cell t's interactions, chained
// before -> task_1 -> ... -> after in the list's order (one writer of the target's
// sums at a time); link(id, the source's task cell index, self) adds the rest.
template <class Link>
void HydroModuleBase::chain_interaction_tasks(int subtype, std::size_t t, TaskId before,
                                              TaskId after, Link&& link) {
  const Space& space = core_.space;
  TaskGraph& g = core_.graph;
  const int ci = space.task_cells()[t];
  TaskId prev = before;
  for (const Interaction& in : space.interactions(static_cast<int>(t))) {
    const bool self_task = space.is_self(static_cast<int>(t), in);
    const auto payload = static_cast<std::int64_t>(&in - space.interactions(0).data());
    const TaskId id = g.add_task(first_type_ + (self_task ? self : pair), subtype, ci,
                                 self_task ? -1 : in.cj, pair_cost(in), payload);
    g.add_dependency(prev, id);
    prev = id;
    link(id, core_.task_cell_index(in.cj), self_task);
  }
  g.add_dependency(prev, after);
}

void HydroModuleBase::build() {
  const Space& space = core_.space;
  TaskGraph& g = core_.graph;
  const std::size_t nt = space.task_cells().size();
  const bool grad = gradient_loop_;
  const bool lim = core_.settings.time.limiter;
  tasks_.assign(nt, CellTasks{});
  for (std::size_t t = 0; t < nt; ++t) {
    const int ci = space.task_cells()[t];
    const double n = double(space.cell(ci).gas().count());
    if (n == 0) continue;
    const auto payload = static_cast<std::int64_t>(t);
    CellTasks& ct = tasks_[t];
    ct.ghost = g.add_task(first_type_ + ghost, 0, ci, -1, n, payload);
    if (grad) ct.extra_ghost = g.add_task(first_type_ + extra_ghost, 0, ci, -1, n, payload);
    ct.end_force = g.add_task(first_type_ + end_force, 0, ci, -1, n, payload);
    core_.anchors[t].end_force = ct.end_force;
  }
  hub_ = g.add_task(first_type_ + implicit, 0, -1, -1, 0.0, 0);
  const std::vector<CellAnchors>& anchors = core_.anchors;

  for (int loop : {density, gradient, force}) {
    if (loop == gradient && !grad) continue;
    for (std::size_t t = 0; t < nt; ++t) {
      const CellTasks& me = tasks_[t];
      if (me.ghost < 0) continue;
      const TaskId before = loop == density    ? anchors[t].drift
                            : loop == gradient ? me.ghost
                                               : (grad ? me.extra_ghost : me.ghost);
      const TaskId after = loop == density    ? me.ghost
                           : loop == gradient ? me.extra_ghost
                                              : me.end_force;
      auto link = [&](TaskId id, std::size_t other, bool self_task) {
        const CellTasks& o = tasks_[other];
        if (loop == density) {
          g.add_dependency(anchors[other].drift, id);
          if (!self_task) g.add_dependency(id, o.ghost);
        } else if (loop == gradient) {
          g.add_dependency(o.ghost, id);
          if (!self_task) g.add_dependency(id, o.extra_ghost);
        } else {
          g.add_dependency(grad ? o.extra_ghost : o.ghost, id);
          if (!self_task) g.add_dependency(id, anchors[other].kick2);
        }
      };
      chain_interaction_tasks(subtype_of_loop_[loop], t, before, after, link);
    }
  }
  if (conservative_pairs_) {
    // reaction(c <- cj)_k chained per target cell, after the final bins of c and cj
    // (timestep, limiter); before kick2 of both (they rewrite the state it reads).
    for (std::size_t t = 0; t < nt; ++t) {
      if (tasks_[t].ghost < 0) continue;
      auto link = [&](TaskId id, std::size_t other, bool self_task) {
        if (self_task) return;
        g.add_dependency(lim ? anchors[other].limiter : anchors[other].timestep, id);
        g.add_dependency(id, anchors[other].kick2);
      };
      chain_interaction_tasks(subtype_of_loop_[reaction], t,
                              lim ? anchors[t].limiter : anchors[t].timestep, anchors[t].kick2,
                              link);
    }
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const CellTasks& me = tasks_[t];
    if (me.ghost < 0) continue;
    g.add_dependency(me.ghost, hub_);
    g.add_dependency(hub_, anchors[t].kick2);
    if (grad) g.add_dependency(hub_, me.extra_ghost);  // validity (header)
    g.add_dependency(me.end_force, conservative_pairs_ ? anchors[t].timestep : anchors[t].kick2);
  }
}

void HydroModuleBase::mark_cells(PassState& pass) {
  // Conservative pairs in the passes that kick (not in snapshot or density passes).
  reaction_pass_ = conservative_pairs_ && (pass.kicks_close() || pass.steps_open());
  // The reaction tasks and kick2 touch the impulses of near cells only (a reaction
  // task runs from an active source, or in an active cell).
  if (reaction_pass_)
    for (std::size_t t = 0; t < pass.near.size(); ++t)
      if (pass.near[t]) pass.kick2[t] = 1;
}

void HydroModuleBase::prepare_pass(PassState& pass) {
  ParticleData& gas = core_.gas();
  const std::size_t nt = pass.active.size();
  if (reaction_pass_) {
    double* J = gas.block(Field::reaction_impulse);
    const auto w = static_cast<std::size_t>(components_of(Field::reaction_impulse));
    for (std::size_t t = 0; t < nt; ++t) {
      if (!pass.near[t]) continue;
      const ParticleRange r = core_.task_cell(t).gas();
      std::fill(J + w * r.begin, J + w * r.end, 0.0);
    }
  }
  // Cells closing a woken particle's step: their reaction tasks also run from
  // sleeping neighbours (the wake-up's pair corrections, conservative_pairs.hpp).
  cell_wake_.assign(nt, 0);
  wake_pass_ = false;
  if (reaction_pass_ && core_.settings.time.limiter && !pass.all_active) {
    const PairWeights weights = pair_weights();
    for (std::size_t t = 0; t < nt; ++t) {
      if (!pass.gas_active[t]) continue;
      const ParticleRange r = core_.task_cell(t).gas();
      for (std::size_t i = r.begin; i < r.end && !cell_wake_[t]; ++i)
        cell_wake_[t] = weights.closes_woken_step(i);
      wake_pass_ = wake_pass_ || cell_wake_[t];
    }
  }
  // Only the ghosts of active cells change H, the one state an aborted pass leaves
  // behind: their ranges are saved (no O(N) copy in a step with few active particles).
  if (gas.size() == 0) return;
  const double* H = gas.column(Field::smoothing_length);
  double* saved = gas.column(Field::smoothing_length_saved);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!pass.gas_active[t]) continue;
    const ParticleRange r = core_.task_cell(t).gas();
    std::copy(H + r.begin, H + r.end, saved + r.begin);
  }
}

void HydroModuleBase::abort_pass(PassState& pass) {
  ParticleData& gas = core_.gas();
  if (gas.size() == 0) return;
  double* H = gas.column(Field::smoothing_length);
  const double* saved = gas.column(Field::smoothing_length_saved);
  for (std::size_t t = 0; t < pass.active.size(); ++t) {
    if (!pass.gas_active[t]) continue;
    const ParticleRange r = core_.task_cell(t).gas();
    std::copy(saved + r.begin, saved + r.end, H + r.begin);
  }
}

bool HydroModuleBase::is_active(const Task& task, const PassState& pass) const {
  const Local type = local_type(task);
  if (type == implicit) return false;
  const std::size_t t = core_.task_cell_index(task.ci);
  const bool act = pass.gas_active[t] != 0;
  const bool grad_loops = pass.kind != PassKind::density_only;
  switch (type) {
    case self:
    case pair: {
      const Loop loop = loop_of(task);
      if (loop == reaction) {
        const int source = task.cj >= 0 ? task.cj : task.ci;
        return reaction_pass_ && (pass.gas_active[core_.task_cell_index(source)] || cell_wake_[t]);
      }
      return act && (loop == density || grad_loops);
    }
    case ghost:
      return act;
    case extra_ghost:
    case end_force:
      return act && grad_loops;
    default:
      return false;
  }
}

}  // namespace sphs

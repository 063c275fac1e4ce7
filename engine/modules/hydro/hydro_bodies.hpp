// HydroModule<Scheme>: the task bodies of the hydro module and the dynamics of the
// gas for one (scheme, kernel, dimension). Included only by the generated
// instantiation units (hydro_instance.cpp.in: each includes its own scheme) and by
// tests that want one instantiation directly. The graph, the activation and the
// bookkeeping are HydroModuleBase's (hydro_module.hpp), compiled once.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "hydro/scheme_concept.hpp"
#include "modules/hydro/conservative_pairs.hpp"
#include "modules/hydro/hydro_module.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "space/interaction_gather.hpp"
#include "timestep/kick_drift.hpp"
#include "timestep/timestep.hpp"

namespace sphs {

// i is active in this pass (the gather's IsActive).
struct ActiveGas {
  const integertime_t* ti_end;
  integertime_t now;
  bool all;
  bool operator()(std::size_t i) const { return all || ti_end[i] == now; }
};

template <HydroScheme Scheme>
class HydroModule final : public HydroModuleBase {
 public:
  static constexpr int Dim = Scheme::dimension;

  HydroModule(EngineCore& core, const Scheme& scheme)
      : HydroModuleBase(core, scheme.fields(), Scheme::needs_gradient_loop),
        scheme_(scheme),
        ghost_scratch_(static_cast<std::size_t>(std::max(1, core.threads))) {}

  const Scheme& scheme() const { return scheme_; }

  // Start-up (SWIFT's fake step): density + ghost first, repeated with a rebuild
  // while H outgrows the cells; u -> A needs its rho, and the cells are rebuilt once
  // around the converged H, which may be far below a poor guess. Then the entropy
  // column's u or P becomes A (ThermalColumn, io/initial_conditions.hpp).
  void start(StartServices& driver, ThermalColumn column) override {
    ParticleData& gas = core_.particles.gas();
    for (std::size_t i = 0; i < gas.size(); ++i) initialise_kick_state<Dim>(gas, i);
    driver.run_pass(PassKind::density_only);
    driver.rebuild();
    if (column == ThermalColumn::internal_energy) {
      const auto& eos = scheme_.eos();
      double* A = gas.column(Field::entropy);
      const double* rho = gas.column(Field::density);
      for (std::size_t i = 0; i < gas.size(); ++i)
        A[i] = eos.entropy_from_internal_energy(rho[i], A[i]);
    }
    if (column == ThermalColumn::pressure) entropy_from_scheme_pressure(driver);
    if (column != ThermalColumn::entropy)
      for (std::size_t i = 0; i < gas.size(); ++i) initialise_kick_state<Dim>(gas, i);
  }

  void run_task(const Task& task, int thread) override {
    const std::size_t t = static_cast<std::size_t>(task.payload);
    switch (local_type(task)) {
      case self:
      case pair:
        return interaction_task(task, thread);
      case ghost:
        return ghost_cell(t, thread);
      case extra_ghost:
        if constexpr (Scheme::needs_gradient_loop) {
          if (core_.control.invalid()) return;
          ParticleData& gas = core_.gas();
          for_active(t, [&](std::size_t i) {
            scheme_.finish(GradientLoop{}, gas, i);
            scheme_.reset(ForceLoop{}, gas, i);
          });
        }
        return;
      case end_force: {
        if (core_.control.invalid()) return;
        ParticleData& gas = core_.gas();
        for_active(t, [&](std::size_t i) { scheme_.finish(ForceLoop{}, gas, i); });
        return;
      }
      default:
        return;
    }
  }

  // The expansion the pair loops of this pass see (comoving: the Hubble flow a^2 H in
  // the primed velocities; docs/cosmology.md "Comoving hydrodynamics").
  void prepare_pass(PassState& pass) override {
    HydroModuleBase::prepare_pass(pass);
    scheme_.set_hubble_flow(core_.time_line.hubble_flow(pass.now));
  }

  // ---- dynamics of the gas (SpeciesDynamics; kick_drift.hpp) -------------------------
  void drift(ParticleData& p, ParticleRange r, integertime_t ti) override {
    integertime_t* ti_drift = p.ti_drift();
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (ti_drift[i] >= ti) continue;
      sphs::drift<Dim>(scheme_, p, i, core_.time_line.drift_factor(ti_drift[i], ti),
                       core_.time_line.prediction(ti_drift[i], ti));
      ti_drift[i] = ti;
    }
  }
  void prepare_loops(ParticleData& p, ParticleRange r, const PassState& pass) override {
    for (std::size_t i = r.begin; i < r.end; ++i)
      if (pass.is_active(p, i)) scheme_.reset(DensityLoop{}, p, i);
  }

  void close_steps(ParticleData& p, ParticleRange r, const PassState& pass) override {
    const TimeLine& tl = core_.time_line;
    if (wake_pass_) {
      const PairWeights weights = pair_weights();
      ConservativePairs<Scheme>(scheme_, p, weights, tl, pass.now)
          .wake_own_correction(p, r.begin, r.end);
    }
    if (pass.kicks_close())
      for (std::size_t i = r.begin; i < r.end; ++i) {
        if (!pass.is_active(p, i)) continue;
        const KickFactors dt = tl.closing_kick(p.ti_begin()[i], p.ti_end()[i]);
        kick<Dim>(scheme_, p, i, dt, KickHalf::closing);
        damp(p, i, dt.hydro);
      }
    if (!reaction_pass_) return;
    // The reaction impulses of the cell's particles (conservative_pairs.hpp). The part
    // that closes an active particle's step is applied now, with the impulses deferred
    // during the step, to the kick state and to the prediction (the closing kick has
    // just made the one the other). Everything else waits for the particle's next
    // closing kick: applied at once, the sum over the pairs of one bin (large: the
    // pressure terms of a pair cancel only over all neighbours) would move the
    // particle during its step and add noise of order (P/rho H) dt^2 to the positions;
    // deferred, the impulses of a step make up, pair by pair, what the particle's own
    // kicks gave that pair (the same total weight over its step), and what moves it is
    // the correction, of order (dF/dt) dt^2. Until then the particle is predicted with
    // the rates of all its pairs (the force loop is not filtered), as without the option.
    constexpr std::size_t w = impulse_components;
    const double* J_all = p.block(Field::reaction_impulse);
    double* D_all = p.block(Field::deferred_impulse);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const double* J = J_all + impulse_width * i;
      double* D = D_all + w * i;
      if (pass.is_active(p, i)) {
        double now[w];
        bool any = false;
        for (std::size_t q = 0; q < w; ++q) {
          now[q] = J[q] + D[q];
          D[q] = J[w + q];
          any = any || now[q] != 0.0;
        }
        if (any) apply_impulse<Dim>(p, i, now);
      } else {
        for (std::size_t q = 0; q < w; ++q) D[q] += J[q] + J[w + q];
      }
    }
  }

  void limit_time_steps(ParticleData& p, ParticleRange r, const PassState& pass) override {
    const double criterion = core_.settings.time.acceleration_criterion;
    // Steps of the primed variables (comoving: of integral dt/a^2) as times.
    const double scale = core_.time_line.hydro_time_scale(pass.now);
    double* dt = p.column(Field::time_step);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (!pass.is_active(p, i)) continue;
      double a2 = 0.0;
      for (int d = 0; d < Dim; ++d)
        a2 += p.at(Field::acceleration, i, d) * p.at(Field::acceleration, i, d);
      lower_time_step(dt[i], scale * double(scheme_.timestep(p, i)));
      lower_time_step(dt[i], scale * acceleration_timestep(p.at(Field::smoothing_length, i),
                                                           std::sqrt(a2), criterion));
    }
  }

  void open_steps(ParticleData& p, ParticleRange r, const PassState& pass) override {
    integertime_t* excess = conservative_pairs_ ? p.ints(Field::wake_excess) : nullptr;
    for (std::size_t i = r.begin; i < r.end; ++i) {
      if (p.ti_begin()[i] != pass.now) continue;
      if (excess) excess[i] = 0;
      const KickFactors dt = core_.time_line.opening_kick(pass.now, p.ti_end()[i]);
      kick<Dim>(scheme_, p, i, dt, KickHalf::opening);
      damp(p, i, dt.hydro);
    }
  }

  // Undo the unused part of the first half kick: it was (end_old - begin)/2, it should
  // have been (end_new - begin)/2. The predicted v, A stay.
  void shorten_step(ParticleData& p, std::size_t i, integertime_t end_old, integertime_t end_new,
                    const PassState&) override {
    const KickFactors undo =
        core_.time_line.opening_kick_excess_factors(p.ti_begin()[i], end_old, end_new);
    const double dt_undo = undo.hydro;
    if (conservative_pairs_) {  // never comoving (Driver): one length
      // The undo is given back at the step's close, where the pairs' share of it is
      // taken back pair by pair (conservative_pairs.hpp).
      double rates[impulse_components];
      impulse_rates(p, i, rates);
      double* D = p.block(Field::deferred_impulse) + impulse_components * i;
      for (std::size_t q = 0; q < impulse_components; ++q) D[q] += rates[q] * dt_undo;
      p.ints(Field::wake_excess)[i] += end_old - end_new;
    }
    undo_kick_core<Dim>(p, i, undo);  // kick_drift.hpp (multimass: m v, m A)
    scheme_.kick_extra(p, i, -dt_undo);
  }

 private:
  struct GhostScratch {
    std::vector<SmoothingLengthIteration> state;
    std::vector<char> pending;
  };

  ActiveGas active_gas() {
    const PassState& pass = core_.pass;
    return {core_.gas().ti_end(), pass.now, pass.all_active};
  }
  template <class F>
  void for_active(std::size_t t, F&& f) {
    const ParticleRange r = core_.task_cell(t).gas();
    const ActiveGas active = active_gas();
    for (std::size_t i = r.begin; i < r.end; ++i)
      if (active(i)) f(i);
  }
  void interaction_task(const Task& task, int thread) {
    if (core_.control.invalid()) return;
    const Interaction& in = interaction_of(task);
    ParticleData& gas = core_.gas();
    LoopCounts& counts = core_.counts[static_cast<std::size_t>(thread)].value;
    const Space& space = core_.space;
    switch (loop_of(task)) {
      case density:
        counts += gather_interaction<Dim>(space, scheme_, DensityLoop{}, gas, in, active_gas());
        return;
      case gradient:
        if constexpr (Scheme::needs_gradient_loop)
          counts += gather_interaction<Dim>(space, scheme_, GradientLoop{}, gas, in, active_gas());
        return;
      case force:
        counts += gather_interaction<Dim>(space, scheme_, ForceLoop{}, gas, in, active_gas());
        return;
      case reaction: {
        const PairWeights weights = pair_weights();
        const ConservativePairs<Scheme> ops(scheme_, gas, weights, core_.time_line, core_.pass.now);
        counts += gather_interaction<Dim>(space, ops, ReactionLoop{}, gas, in,
                                          [](std::size_t) { return true; });
        return;
      }
      default:
        return;
    }
  }

  // Smoothing-length iteration (docs/physics.md 3.2a): re-run the density gather of
  // the cell's interaction list for the unconverged particles only.
  void ghost_cell(std::size_t t, int thread) {
    if (core_.control.invalid()) return;
    const Cell& c = core_.task_cell(t);
    ParticleData& p = core_.gas();
    const ParticleRange r = c.gas();
    GhostScratch& g = ghost_scratch_[static_cast<std::size_t>(thread)];
    const std::size_t n = r.count();
    const ActiveGas active = active_gas();
    g.state.assign(n, SmoothingLengthIteration{});
    g.pending.assign(n, 0);
    for (std::size_t i = r.begin; i < r.end; ++i) g.pending[i - r.begin] = active(i) ? 1 : 0;
    const auto blocks = core_.space.blocks(static_cast<int>(t));
    const auto list = core_.space.interactions(static_cast<int>(t));
    const double* H = p.column(Field::smoothing_length);
    const SmoothingLengthSettings& settings = core_.settings.smoothing;
    const bool more_loops = core_.pass.kind != PassKind::density_only;
    for (;;) {
      std::size_t left = 0;
      for (int b : blocks) {
        const Cell& block = core_.space.cell(b);
        for (std::size_t i = block.gas().begin; i < block.gas().end; ++i) {
          char& pend = g.pending[i - r.begin];
          if (!pend) continue;
          const HStatus status = update_smoothing_length(g.state[i - r.begin], p, i, settings);
          if (status == HStatus::iterate) {
            if (H[i] > block.h_limit) {  // past the interaction lists' reach: rebuild
              core_.control.invalidate(false);
              return;
            }
            scheme_.reset(DensityLoop{}, p, i);
            ++left;
          } else if (status == HStatus::converged) {
            pend = 0;
            scheme_.finish(DensityLoop{}, p, i);
            if (more_loops) {
              if constexpr (Scheme::needs_gradient_loop)
                scheme_.reset(GradientLoop{}, p, i);
              else
                scheme_.reset(ForceLoop{}, p, i);
            }
          } else {
            pend = 0;
            core_.control.fail(
                smoothing_length_failure_report(g.state[i - r.begin], p, i, settings, Dim));
          }
        }
      }
      if (left == 0) break;
      auto pending = [&g, r](std::size_t i) { return g.pending[i - r.begin] != 0; };
      LoopCounts& counts = core_.counts[static_cast<std::size_t>(thread)].value;
      for (const Interaction& in : list)
        counts += gather_interaction<Dim>(core_.space, scheme_, DensityLoop{}, p, in, pending);
    }
  }

  // The entropy column holds target pressures P_i (ThermalColumn::pressure). The density
  // pass just run gave the scheme's pressure P_s(A) with A = P_i as a first guess; since
  // P_s is proportional to A at a fixed density, A <- A P_i / P_s sets P_s = P_i in one
  // update for a density that does not depend on A (standard SPH). For one that does
  // (OSPH's and SPHS's weighted density, P_s = (sum_j m_j A_j^(1/gamma) W_ij)^gamma) the
  // update is iterated, but reaching a given P_i there is a deconvolution of the kernel
  // sum: smooth targets converge, a sharp contact does not (64^2 1:1000 contact: 2.2%
  // after 50 updates) -- and there the phase entropies are already in equilibrium as
  // that density sees them. Each update costs one density pass (which may reorder the
  // particles: the targets are kept by id).
  void entropy_from_scheme_pressure(StartServices& driver) {
    ParticleData& gas = core_.particles.gas();
    const std::size_t n = gas.size();
    std::unordered_map<std::int64_t, double> target;
    target.reserve(n);
    for (std::size_t i = 0; i < n; ++i) target[gas.id()[i]] = gas.at(Field::entropy, i);
    constexpr int max_updates = 20;
    constexpr double tolerance = 1e-12;  // max |P_s / P - 1|
    for (int update = 0;; ++update) {
      const double* P_s = gas.column(Field::pressure);
      double* A = gas.column(Field::entropy);
      double worst = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double P = target[gas.id()[i]];
        if (P == 0.0) continue;  // A = 0 stays (cold gas)
        if (!(P_s[i] > 0.0))
          throw InputError("particle " + std::to_string(gas.id()[i]) +
                           ": the scheme's pressure at step 0 is not positive, so its entropy "
                           "cannot be set from the scene's pressure");
        worst = std::max(worst, std::abs(P_s[i] / P - 1.0));
      }
      if (worst <= tolerance) return;
      if (update == max_updates)
        throw InputError(
            "the scheme's pressure does not reach the scene's at step 0 (max |P/P0 - 1| = " +
            std::to_string(worst) + " after " + std::to_string(max_updates) +
            " entropy updates): its density depends on the entropies; start from the "
            "scene's entropies instead");
      for (std::size_t i = 0; i < n; ++i) {
        const double P = target[gas.id()[i]];
        if (P != 0.0) A[i] *= P / P_s[i];
      }
      driver.run_pass(PassKind::density_only);
    }
  }

  // Glass relaxation only (physics/timestep/kick_drift.hpp); a no-op for tau = 0.
  void damp(ParticleData& p, std::size_t i, double dt) const {
    const double tau = core_.settings.time.velocity_damping_time;
    if (tau > 0.0) damp_velocity<Dim>(p, i, dt, tau);
  }

  Scheme scheme_;
  std::vector<GhostScratch> ghost_scratch_;
};

}  // namespace sphs

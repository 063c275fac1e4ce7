// Engine<Scheme>: the task graph of one (scheme, kernel, dimension), its task
// bodies and the integer time line. Included only by the generated
// instantiation units (engine_instance.cpp.in) and by tests that want one
// instantiation directly.
//
// THE GRAPH (built at every rebuild; swift-notes.md 1.3). Per task cell c, with
// interaction list (cj, shift)_k (self first):
//   drift(c) -> self/pair density(c <- cj)_k, chained in list order -> ghost(c)
//   drift(cj) -> density(c <- cj)                  (cj's positions are read)
//   density(c <- cj) -> ghost(cj)                  (anti-dependency: ghost(cj) rewrites H_j, rho_j)
//   ghost(c), ghost(cj) -> gradient(c <- cj)_k chained -> extra_ghost(c)   [gradient schemes]
//   gradient(c <- cj) -> extra_ghost(cj)           (anti-dependency)
//   X(c), X(cj) -> force(c <- cj)_k chained -> end_force(c)   X = extra_ghost or ghost
//   force(c <- cj) -> kick2(cj)                    (anti-dependency: kick2 rewrites v_j, A_j)
//   every ghost -> implicit hub -> every kick2 [and extra_ghost]   (see "validity" below)
//   end_force(c) -> kick2(c) -> timestep(c) -> [limiter] -> kick1(c)
//   limiter: timestep(cj) -> limiter(c) -> kick1(c), kick1(cj)
// Tasks writing one cell are chained, so every sum of particle i accumulates in
// the fixed list order, whatever the thread count (no locks, no atomics on
// floating point). There is no barrier between the loops: the force tasks of a
// region run as soon as the ghosts of that region and its neighbours are done,
// while other regions are still in their density loop.
//
// ACTIVATION (each step; swift-notes 1.6): a task cell is active when its
// earliest step end equals the current time. Loop tasks, ghosts and kicks run
// for active cells only; drift runs for active cells and their neighbours
// (lazy drift); limiter/kick1 also for neighbours of active cells (inactive
// particles may be woken). Every other task is skipped (pass-through).
//
// VALIDITY. The interaction lists hold while no particle has moved, and no H
// grown, past its block's margin (space.hpp). drift checks positions and H, the
// ghost checks every new H. On a violation the task sets `invalid_`; since all
// ghosts (hence all drifts) precede every kick2 through the implicit hub, no
// kick has happened yet: the engine rebuilds and re-runs the step (the drifts
// are then no-ops). Loop tasks return at once once the flag is set. The hub
// also precedes every extra_ghost: the gradient finish raises SPHS's alpha
// (alpha = max(alpha, alpha_loc), physics.md 6.3), persistent state that an
// aborted pass must not touch, since only H is restored; otherwise whether it
// ran before the abort depends on the threads' timing, and the re-run on the
// rebuilt lists (another summation order) would raise alpha a second time
// (found by ConservativePairs.OneVersusTwoThreadsBitwise).
//
// TIME LINE (physics.md 7.1, 7.3, 7.4). ti_end_[i] is the end of i's current
// step, ParticleData::ti_begin its start; i is active when ti_end_[i] equals
// the current time. kick2 closes the step with half its length, timestep
// chooses the new bin (a particle may only move to a longer step at a multiple
// of it), kick1 opens the next step with half the new length.
// Saitoh & Makino limiter, gather formulation: the limiter task of cell c reads
// the bins its neighbours chose this step (new_bin_ for active ones, the current
// bin for the others) and
//   (i) caps the new bin of an active particle i at max_j bin_j - delta_bin
//       (its step <= factor x the shortest neighbour step);
//  (ii) wakes an inactive particle i whose step is more than factor x longer
//       than an active neighbour's new step: kick1 then interrupts its step
//       (SWIFT's approach): the step now ends at the first multiple of the new
//       step after the current time, the unused part of its first half kick is
//       undone (v_full -= a (t_end_old - t_end_new) / 2, likewise A and the
//       scheme's extra fields), and kick2 at the new end closes the step with
//       half its true length.
//
// CONSERVATIVE PAIRS (TimeIntegration:conservative_pairs; issue 5). The force loop
// is a gather: with individual steps an active i takes f_ij at its own times and an
// inactive neighbour j takes f_ji at other times, so the pair impulses do not cancel
// (momentum drifts ~1e-5, SPHS's dm/dt is not conserved either). With the option each
// pair is integrated on the time line of its particle with the shorter step (AREPO's
// rule for fluxes, Springel 2010 sect. 7, adapted to KDK):
//   - In KDK an active i receives from the force evaluated at t_k the impulse
//     F_ij w_i, w_i = (s_i^- + s_i^+)/2 (kick2 closes the step s^- that ends at t_k,
//     kick1 opens the next one, s^+; s^+ = 0 at the last step, s^- = 0 at the start).
//   - Pair weight W_ij = W_ji: one particle a active, W = w_a; both active,
//     W = [min(s_i^-, s_j^-) + min(s_i^+, s_j^+)]/2, the shorter step on either side of
//     t_k (bins at force time; equal old bins with different new steps included).
//   - Reaction: after the time steps (and the limiter) of a cell and its neighbours,
//     reaction(c <- cj) tasks gather, for every particle x of c (active or not), x's
//     rates from each ACTIVE neighbour y with the weight c_xy = W_xy - [x active] w_x
//     (closing and opening halves apart), through the scheme's own force interact
//     (x-side, the function of the force loop) and the linear part of its add + finish.
//     kick2 (kick_drift.hpp apply_impulse) applies the closing part of an active
//     particle's sum at once and defers the rest to the particle's next closing kick
//     (why: kick2_cell). Every pair thus gives both particles +-F_ij W_ij for every
//     evaluation: at a time where every particle has closed its step (the run's end)
//     momentum and mass are conserved to round-off. Multimass, F_ij is the pair's
//     momentum rate m_i a_ij + mdot_ij v_i with the predicted m, v of the force loop, both
//     in the kicks (Field::momentum_rate) and in the impulses (momenta, not velocity
//     changes; force_rates), so that it cancels pair by pair.
//   - The force loop is not filtered: the rates of i sum all its pairs (the reaction
//     corrects the kicks), so the prediction of a particle (drift: v + a dt) and its
//     positions are those of the plain scheme up to the corrections; the prediction is
//     not conservative (outputs are drifted predictions, so statistics.txt still shows
//     the prediction's momentum error between synchronisation points).
//   - The reaction needs the state the force loop saw, so in this mode kick2 follows
//     the reaction: end_force -> timestep -> [limiter] -> reaction -> kick2 -> kick1
//     (kick2 and timestep only read and write i's own fields; SPHS's mass time step
//     reads the predicted instead of the closed mass).
//   - A limiter wake-up of x (kick1, wake_up) takes back the unused part of x's opening
//     kick at t0 after x's partners z received their shares of x's pairs, whose weights
//     the shorter step has changed: the pair's opening weight at t0 should have been
//     min(n_x, n_z)/2 with the shortened steps n, not min(o_x, o_z)/2 with the kicked o
//     (wake_part). There is no record of the pairs' forces at t0, so: the undo (x's own
//     rates at t0: right for x's trajectory while it waits) is given back at the close of
//     the shortened step through deferred_, and there the pair correction is taken from
//     both particles with the forces of that time, c_xz -= (min(o) - min(n)) in the
//     reaction loop (wake_correction; x also gathers from sleeping neighbours then,
//     cell_wake_), and x's rate from no pair over the excess in kick2
//     (wake_own_correction). The impulses stay antisymmetric (momentum and mass to
//     round-off, ConservativePairs.SphsLimiterWakeUpsConserve); the woken particle and its
//     partners differ from an exact per-pair undo by (dF/dt)(t - t0) x excess, the order
//     of the deferred corrections above.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/state_archive.hpp"
#include "hydro/gather.hpp"
#include "hydro/loops.hpp"
#include "hydro/scheme_concept.hpp"
#include "runner/particle_state.hpp"
#include "runner/simulation.hpp"
#include "runner/task_types.hpp"
#include "scheduler.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "space/space.hpp"
#include "task_graph.hpp"
#include "task_profile.hpp"
#include "timestep/kick_drift.hpp"
#include "timestep/timestep.hpp"

namespace sphs {

// The limiter's neighbour loop through gather_range: i gathers the largest time
// bin of its neighbours within max(H_i, H_j).
struct LimiterLoop {
  static constexpr std::string_view name = "limiter";
  static constexpr bool reach_of_both = true;
};

// The reaction loop (CONSERVATIVE PAIRS above): x gathers its rates from the
// active neighbours y within max(H_x, H_y), weighted pair by pair.
struct ReactionLoop {
  static constexpr std::string_view name = "reaction";
  static constexpr bool reach_of_both = true;
};

template <HydroScheme Scheme>
class Engine final : public Simulation {
 public:
  static constexpr int Dim = Scheme::dimension;

  Engine(const Scheme& scheme, ParticleData particles, const Box& box,
         const EngineSettings& settings)
      : scheme_(scheme),
        parts_(std::move(particles)),
        box_(box),
        settings_(settings),
        scheduler_(settings.threads),
        graph_(engine_tasks::names()) {
    parts_.activate(scheme_.fields());
    const auto& tl = settings_.time;
    if (!(tl.dt_max > 0.0) || tl.max_bin < 1 || tl.max_bin > 56)
      throw InputError("TimeIntegration:dt_max must be > 0");
    time_base_ = tl.dt_max / std::ldexp(1.0, tl.max_bin);
    const double span = (tl.time_end - tl.time_begin) / time_base_;
    if (!(span >= 0.0) || span > 4.0e18)
      throw InputError("TimeIntegration:time_end: the run spans too many dt_max (at most 2^22)");
    ti_end_run_ = static_cast<integertime_t>(std::llround(span));
    delta_bin_ = static_cast<int>(std::floor(std::log2(tl.limiter_factor) + 1e-12));
    counts_.resize(static_cast<std::size_t>(scheduler_.threads()));
    const std::size_t n = parts_.size();
    ti_end_.assign(n, 0);
    if (settings_.time.conservative_pairs) {
      deferred_.assign(impulse_components * n, 0.0);
      wake_excess_.assign(n, 0);
    }
    for (std::size_t i = 0; i < n; ++i) {
      parts_.ti_begin()[i] = 0;
      parts_.ti_drift()[i] = 0;
      parts_.time_bin()[i] = 0;
      parts_.wakeup()[i] = 0;
    }
    p_ = &parts_;
  }

  // ---- Simulation interface ------------------------------------------------------------
  using Simulation::start;
  void start(ThermalColumn column) override {
    for (std::size_t i = 0; i < parts_.size(); ++i) initialise_kick_state<Dim>(parts_, i);
    rebuild();
    // Density + ghost first (SWIFT's fake step, swift-notes 1.6; repeated with a
    // rebuild while H outgrows the cells). u -> A needs its rho; and the cells are
    // rebuilt once around the converged H, which may be far below a poor guess.
    run_pass(Mode::density_only);
    rebuild();
    if (column == ThermalColumn::internal_energy) {
      const auto& eos = scheme_.eos();
      double* A = parts_.column(Field::entropy);
      const double* rho = parts_.column(Field::density);
      for (std::size_t i = 0; i < parts_.size(); ++i)
        A[i] = eos.entropy_from_internal_energy(rho[i], A[i]);
    }
    if (column == ThermalColumn::pressure) entropy_from_scheme_pressure();
    if (column != ThermalColumn::entropy)
      for (std::size_t i = 0; i < parts_.size(); ++i) initialise_kick_state<Dim>(parts_, i);
    // First full pass: density, [gradient], force, time steps, kick1 for everybody.
    run_pass(Mode::init);
    started_ = true;
  }

  StepReport step() override {
    if (!started_) throw std::logic_error("Engine::step before start");
    if (finished()) throw std::logic_error("Engine::step after the end");
    const auto wall0 = std::chrono::steady_clock::now();
    const integertime_t ti_old = ti_current_;
    const std::size_t rebuilds0 = rebuilds_;
    ti_current_ = next_ti();
    const Mode mode = ti_current_ >= ti_end_run_ ? Mode::final_step : Mode::step;
    for (auto& c : counts_) c.value = LoopCounts{};
    StepReport report;
    // Active particles and their bins, before kick1 changes them.
    report.bin_min = 127;
    report.bin_max = -1;
    for (int cell : space_.task_cells()) {
      const Cell& c = space_.cell(cell);
      if (!has_active(c)) continue;
      for (std::size_t i = c.begin; i < c.end; ++i)
        if (is_active(i)) {
          ++report.active;
          report.bin_min = std::min<int>(report.bin_min, parts_.time_bin()[i]);
          report.bin_max = std::max<int>(report.bin_max, parts_.time_bin()[i]);
        }
    }
    profile_step_ = steps_ + 1;
    run_pass(mode);
    ++steps_;
    report.step = steps_;
    report.time = time_of(ti_current_);
    report.dt = (ti_current_ - ti_old) * time_base_;
    report.rebuilds = static_cast<int>(rebuilds_ - rebuilds0);
    for (const auto& c : counts_) report.counts += c.value;
    report.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return report;
  }

  bool finished() const override { return started_ && ti_current_ >= ti_end_run_; }
  double time() const override { return time_of(ti_current_); }
  double next_time() const override { return time_of(finished() ? ti_current_ : next_ti()); }
  long long steps_done() const override { return steps_; }

  ParticleData synchronised_state(double t) override {
    drift_all_to(t);
    const integertime_t ti = clamp_ti(t);
    const integertime_t saved = ti_current_;
    for (int attempt = 0;; ++attempt) {
      if (space_.needs_rebuild(parts_)) rebuild();
      ParticleData copy = parts_;
      p_ = &copy;
      ti_current_ = ti;
      all_active_ = true;
      prepare_run(Mode::hydro_only);
      run_graph();
      all_active_ = false;
      ti_current_ = saved;
      p_ = &parts_;
      if (!invalid_.load()) {
        throw_failure();
        return copy;
      }
      // H outgrew the cells: rebuild with a wider H margin and try again.
      rebuild(attempt + 1);
      if (attempt > 20)
        throw RunError("snapshot pass: smoothing lengths keep outgrowing the cells");
    }
  }

  void drift_all_to(double t) override {
    const integertime_t ti = clamp_ti(t);
    for (std::size_t i = 0; i < parts_.size(); ++i) drift_particle(parts_, i, ti);
  }

  void compute_hydro() override {
    if (space_.cells().empty()) rebuild();
    run_pass(Mode::hydro_only);
  }

  ParticleData& particles() override { return parts_; }
  const ParticleData& particles() const override { return parts_; }
  const Space& space() const override { return space_; }
  const TaskGraph& graph() const override { return graph_; }
  const Box& box() const override { return box_; }
  std::vector<std::string> plan_task_types() const override {
    return engine_tasks::plan_types(Scheme::needs_gradient_loop, settings_.time.limiter,
                                    settings_.time.conservative_pairs);
  }
  void set_profile(TaskProfile* profile) override { profile_ = profile; }
  void set_graph_dump(const std::string& path) override {
    graph_dump_path_ = path;
    if (!path.empty() && graph_.finalized()) write_graph_csv(graph_, path);
  }
  const RunStatistics& run_statistics() const override { return stats_; }
  void reset_run_statistics() override { stats_ = RunStatistics{}; }
  int threads() const override { return scheduler_.threads(); }
  std::size_t rebuild_count() const override { return rebuilds_; }
  integertime_t ti_current() const override { return ti_current_; }
  const std::vector<integertime_t>& ti_end() const override { return ti_end_; }

  // Between steps every other member is either derived from the settings, or
  // scratch that a step writes before reading (new_bin_ .. neighbour bins, the
  // activation flags, ghost and H scratch), or timing (stats_).
  void save_state(StateWriter& out) const override {
    if (!started_) throw std::logic_error("Engine::save_state before start");
    out.tag("engine");
    out.value(settings_.time.time_begin);
    out.value(time_base_);
    out.value(ti_current_);
    out.value(steps_);
    out.value<std::uint64_t>(rebuilds_);
    save_particles(out, parts_);
    out.vector(ti_end_);
    if (settings_.time.conservative_pairs) {
      out.vector(deferred_);
      out.vector(wake_excess_);
    }
    space_.save_state(out);
  }

  void restore_state(StateReader& in) override {
    if (started_) throw std::logic_error("Engine::restore_state after start");
    in.expect_tag("engine");
    // Bitwise equal: the integer time line maps to the same physical times.
    if (in.value<double>() != settings_.time.time_begin || in.value<double>() != time_base_)
      in.fail("the checkpoint's time line differs (TimeIntegration:time_begin or dt_max)");
    ti_current_ = in.value<integertime_t>();
    steps_ = in.value<long long>();
    rebuilds_ = static_cast<std::size_t>(in.value<std::uint64_t>());
    restore_particles(in, parts_, scheme_.fields());
    ti_end_ = in.vector<integertime_t>(parts_.size());
    // (A checkpoint of the other TimeIntegration:conservative_pairs setting does not read.)
    if (settings_.time.conservative_pairs) {
      deferred_ = in.vector<double>(impulse_components * parts_.size());
      wake_excess_ = in.vector<integertime_t>(parts_.size());
    }
    space_.restore_state(in, parts_.size());
    // A shorter time_end is fine as long as no particle's current step outlasts it.
    integertime_t latest = ti_current_;
    for (integertime_t t : ti_end_) latest = std::max(latest, t);
    if (ti_current_ >= ti_end_run_ || latest > ti_end_run_) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "TimeIntegration:time_end = %.10g ends before the current steps of the "
                    "checkpoint's particles (t = %.10g); give a later time_end",
                    settings_.time.time_end, time_of(latest));
      in.fail(text);
    }
    const std::size_t n = parts_.size();
    new_bin_.assign(n, 0);
    limited_bin_.assign(n, 0);
    neighbour_bin_.assign(n, -1);
    neighbour_active_bin_.assign(n, -1);
    p_ = &parts_;
    build_graph();
    started_ = true;
  }

  const Scheme& scheme() const { return scheme_; }

 private:
  // The entropy column holds target pressures P_i (ThermalColumn::pressure). The density
  // pass just run gave the scheme's pressure P_s(A) with A = P_i as a first guess; since
  // P_s is proportional to A at a fixed density, A <- A P_i / P_s sets P_s = P_i in one
  // update for a density that does not depend on A (standard SPH). For one that does
  // (OSPH's and SPHS's weighted density, P_s = (sum_j m_j A_j^(1/gamma) W_ij)^gamma) the
  // update is iterated, but reaching a given P_i there is a deconvolution of the kernel
  // sum: smooth targets converge, a sharp contact does not (64^2 1:1000 contact: 2.2%
  // after 50 updates) -- and there the phase entropies are already in equilibrium as
  // that density sees them. Each update costs one density pass.
  void entropy_from_scheme_pressure() {
    const std::size_t n = parts_.size();
    const double* P_s = parts_.column(Field::pressure);
    double* A = parts_.column(Field::entropy);
    const std::vector<double> P_target(A, A + n);
    constexpr int max_updates = 20;
    constexpr double tolerance = 1e-12;  // max |P_s / P - 1|
    for (int update = 0;; ++update) {
      double worst = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        if (P_target[i] == 0.0) continue;  // A = 0 stays (cold gas)
        if (!(P_s[i] > 0.0))
          throw InputError("particle " + std::to_string(parts_.id()[i]) +
                           ": the scheme's pressure at step 0 is not positive, so its entropy "
                           "cannot be set from the scene's pressure");
        worst = std::max(worst, std::abs(P_s[i] / P_target[i] - 1.0));
      }
      if (worst <= tolerance) return;
      if (update == max_updates)
        throw InputError(
            "the scheme's pressure does not reach the scene's at step 0 (max |P/P0 - 1| = " +
            std::to_string(worst) + " after " + std::to_string(max_updates) +
            " entropy updates): its density depends on the entropies; start from the "
            "scene's entropies instead");
      for (std::size_t i = 0; i < n; ++i)
        if (P_target[i] != 0.0) A[i] *= P_target[i] / P_s[i];
      run_pass(Mode::density_only);
    }
  }

  enum class Mode { density_only, hydro_only, init, step, final_step };

  struct alignas(64) PaddedCounts {
    LoopCounts value;
  };

  // ---- time line helpers -----------------------------------------------------------
  integertime_t step_of_bin(int bin) const {
    return integertime_t{1} << (settings_.time.max_bin - bin);
  }
  double time_of(integertime_t ti) const { return settings_.time.time_begin + ti * time_base_; }
  integertime_t ti_of(double t) const {
    return static_cast<integertime_t>(std::llround((t - settings_.time.time_begin) / time_base_));
  }
  integertime_t next_ti() const {
    integertime_t t = ti_end_run_;
    for (int c : space_.task_cells()) t = std::min(t, space_.cell(c).ti_end_min);
    return t;
  }
  // t on the time line, clamped to [time(), next_time()] (rounding of output times).
  integertime_t clamp_ti(double t) const {
    const integertime_t hi = finished() ? ti_current_ : next_ti();
    return std::clamp(ti_of(t), ti_current_, hi);
  }
  bool is_active(std::size_t i) const { return all_active_ || ti_end_[i] == ti_current_; }
  // The cell holds an active particle (its earliest step end is now).
  bool has_active(const Cell& c) const { return all_active_ || c.ti_end_min == ti_current_; }

  // ---- rebuild and graph --------------------------------------------------------------
  // boost > 0 widens the H margin 4^boost-fold for this rebuild (after an H
  // overflow: the lists must reach further; deterministic, unlike taking the
  // overflowing H values, which depend on which ghost saw them first).
  void rebuild(int boost = 0) {
    SpaceSettings ss = settings_.space;
    for (int k = 0; k < boost; ++k) ss.h_margin = 4.0 * ss.h_margin + 0.5;
    std::vector<std::size_t> order;
    // On this run's threads (the lists' walk is parallel, Space::rebuild).
    scheduler_.execute([&] { order = space_.rebuild(parts_, box_, ss); });
    permute_rows(ti_end_, 1, order);
    if (!deferred_.empty()) permute_rows(deferred_, impulse_components, order);
    if (!wake_excess_.empty()) permute_rows(wake_excess_, 1, order);
    new_bin_.assign(parts_.size(), 0);
    limited_bin_.assign(parts_.size(), 0);
    neighbour_bin_.assign(parts_.size(), -1);
    neighbour_active_bin_.assign(parts_.size(), -1);
    for (std::size_t k = 0; k < space_.task_cells().size(); ++k)
      update_cell_time_info(static_cast<int>(k));
    build_graph();
    ++rebuilds_;
  }

  void update_cell_time_info(int t) {
    Cell& c = space_.cell(space_.task_cells()[static_cast<std::size_t>(t)]);
    c.ti_end_min = std::numeric_limits<integertime_t>::max();
    c.ti_end_max = 0;
    int bmin = 127, bmax = 0;
    for (std::size_t i = c.begin; i < c.end; ++i) {
      c.ti_end_min = std::min(c.ti_end_min, ti_end_[i]);
      c.ti_end_max = std::max(c.ti_end_max, ti_end_[i]);
      bmin = std::min<int>(bmin, p_->time_bin()[i]);
      bmax = std::max<int>(bmax, p_->time_bin()[i]);
    }
    c.bin_min = static_cast<time_bin_t>(bmin);
    c.bin_max = static_cast<time_bin_t>(bmax);
  }

  double pair_cost(const Interaction& in) const {
    double cost = 0.0;
    for (const BlockPair& bp : space_.block_pairs(in))
      cost += double(space_.cell(int(bp.a)).count()) * double(space_.cell(int(bp.b)).count());
    return cost;
  }

  // The self/pair tasks of `subtype` for task cell t's interactions, chained
  // before -> task_1 -> ... -> after in the list's order (one writer of the target's
  // sums at a time); link(id, the source cell's tasks, self) adds the rest.
  template <class Link>
  void chain_interaction_tasks(int subtype, std::size_t t, TaskId before, TaskId after,
                               Link&& link) {
    using namespace engine_tasks;
    const int ci = space_.task_cells()[t];
    TaskId prev = before;
    for (const Interaction& in : space_.interactions(static_cast<int>(t))) {
      const bool self_task = space_.is_self(static_cast<int>(t), in);
      const std::int64_t payload = static_cast<std::int64_t>(&in - space_.interactions(0).data());
      const TaskId id = graph_.add_task(self_task ? self : pair, subtype, ci,
                                        self_task ? -1 : in.cj, pair_cost(in), payload);
      graph_.add_dependency(prev, id);
      prev = id;
      link(id, ids_[static_cast<std::size_t>(space_.cell(in.cj).task_cell_id)], self_task);
    }
    graph_.add_dependency(prev, after);
  }

  void build_graph() {
    using namespace engine_tasks;
    graph_.clear();
    const auto& tcs = space_.task_cells();
    const std::size_t nt = tcs.size();
    const bool grad = Scheme::needs_gradient_loop;
    const bool lim = settings_.time.limiter;
    ids_.assign(nt, CellTasks{});
    for (std::size_t t = 0; t < nt; ++t) {
      const int ci = tcs[t];
      const double n = double(space_.cell(ci).count());
      CellTasks& ct = ids_[t];
      ct.drift =
          graph_.add_task(engine_tasks::drift, none, ci, -1, n, static_cast<std::int64_t>(t));
      ct.ghost = graph_.add_task(ghost, none, ci, -1, n, static_cast<std::int64_t>(t));
      if (grad)
        ct.extra_ghost =
            graph_.add_task(extra_ghost, none, ci, -1, n, static_cast<std::int64_t>(t));
      ct.end_force = graph_.add_task(end_force, none, ci, -1, n, static_cast<std::int64_t>(t));
      ct.kick2 = graph_.add_task(kick2, none, ci, -1, n, static_cast<std::int64_t>(t));
      ct.timestep = graph_.add_task(timestep, none, ci, -1, n, static_cast<std::int64_t>(t));
      if (lim) ct.limiter = graph_.add_task(limiter, none, ci, -1, n, static_cast<std::int64_t>(t));
      ct.kick1 = graph_.add_task(kick1, none, ci, -1, n, static_cast<std::int64_t>(t));
    }
    hub_ = graph_.add_task(implicit, none, -1, -1, 0.0, 0);
    auto tid = [&](int cell) { return static_cast<std::size_t>(space_.cell(cell).task_cell_id); };

    const int loops[3] = {density, gradient, force};
    for (int loop : loops) {
      if (loop == gradient && !grad) continue;
      for (std::size_t t = 0; t < nt; ++t) {
        const CellTasks& me = ids_[t];
        const TaskId before = loop == density    ? me.drift
                              : loop == gradient ? me.ghost
                                                 : (grad ? me.extra_ghost : me.ghost);
        const TaskId after = loop == density    ? me.ghost
                             : loop == gradient ? me.extra_ghost
                                                : me.end_force;
        auto link = [&](TaskId id, const CellTasks& other, bool self_task) {
          if (loop == density) {
            graph_.add_dependency(other.drift, id);
            if (!self_task) graph_.add_dependency(id, other.ghost);
          } else if (loop == gradient) {
            graph_.add_dependency(other.ghost, id);
            if (!self_task) graph_.add_dependency(id, other.extra_ghost);
          } else {
            graph_.add_dependency(grad ? other.extra_ghost : other.ghost, id);
            if (!self_task) graph_.add_dependency(id, other.kick2);
          }
        };
        chain_interaction_tasks(loop, t, before, after, link);
      }
    }
    const bool cons = settings_.time.conservative_pairs;
    if (cons) {
      // reaction(c <- cj)_k chained per target cell, after the final bins of c and cj
      // (timestep, limiter); before kick2 of both (they rewrite the state it reads).
      for (std::size_t t = 0; t < nt; ++t) {
        const CellTasks& me = ids_[t];
        auto link = [&](TaskId id, const CellTasks& other, bool self_task) {
          if (self_task) return;
          graph_.add_dependency(lim ? other.limiter : other.timestep, id);
          graph_.add_dependency(id, other.kick2);
        };
        chain_interaction_tasks(reaction, t, lim ? me.limiter : me.timestep, me.kick2, link);
      }
    }
    for (std::size_t t = 0; t < nt; ++t) {
      const CellTasks& me = ids_[t];
      graph_.add_dependency(me.ghost, hub_);
      graph_.add_dependency(hub_, me.kick2);
      if (grad) graph_.add_dependency(hub_, me.extra_ghost);  // validity (header)
      if (cons) {
        graph_.add_dependency(me.end_force, me.timestep);
        graph_.add_dependency(me.kick2, me.kick1);
      } else {
        graph_.add_dependency(me.end_force, me.kick2);
        graph_.add_dependency(me.kick2, me.timestep);
      }
      if (lim) {
        graph_.add_dependency(me.timestep, me.limiter);
        graph_.add_dependency(me.limiter, me.kick1);
        for (const Interaction& in : space_.interactions(static_cast<int>(t))) {
          const CellTasks& other = ids_[tid(in.cj)];
          if (other.kick1 == me.kick1) continue;
          graph_.add_dependency(other.timestep, me.limiter);
          graph_.add_dependency(me.limiter, other.kick1);
        }
      } else {
        graph_.add_dependency(me.timestep, me.kick1);
      }
    }
    graph_.finalize();
    if (!graph_dump_path_.empty()) write_graph_csv(graph_, graph_dump_path_);
  }

  // ---- activation and running ---------------------------------------------------------
  void prepare_run(Mode mode) {
    using namespace engine_tasks;
    invalid_.store(false);
    invalid_drift_.store(false);
    failure_.clear();
    const auto& tcs = space_.task_cells();
    const std::size_t nt = tcs.size();
    cell_active_.assign(nt, 0);
    cell_drift_.assign(nt, 0);
    cell_limiter_.assign(nt, 0);
    cell_near_.assign(nt, 0);
    // Start-up and snapshot passes treat every particle as active.
    if (mode == Mode::init || mode == Mode::density_only || mode == Mode::hydro_only)
      all_active_ = true;
    for (std::size_t t = 0; t < nt; ++t) cell_active_[t] = has_active(space_.cell(tcs[t]));
    for (std::size_t t = 0; t < nt; ++t) {
      bool near = cell_active_[t] != 0;
      if (!near)
        for (const Interaction& in : space_.interactions(static_cast<int>(t)))
          if (cell_active_[static_cast<std::size_t>(space_.cell(in.cj).task_cell_id)]) {
            near = true;
            break;
          }
      cell_near_[t] = near;
      cell_drift_[t] = settings_.drift_all || near;
      cell_limiter_[t] = settings_.time.limiter && near;
    }
    const bool loops = true;
    const bool grad_loops = mode != Mode::density_only;
    const bool kicks2 = mode == Mode::step || mode == Mode::final_step;
    const bool new_steps = mode == Mode::step || mode == Mode::init;
    // Conservative pairs in the passes that kick (not in snapshot or density passes).
    reaction_pass_ = settings_.time.conservative_pairs && (kicks2 || new_steps);
    // The reaction tasks and kick2 touch the impulses of near cells only (a
    // reaction task runs from an active source, or in an active cell).
    if (reaction_pass_) {
      impulse_.resize(impulse_width * p_->size());
      for_cells(cell_near_, [&](const Cell& c) {
        std::fill(impulse_.begin() + std::ptrdiff_t(impulse_width * c.begin),
                  impulse_.begin() + std::ptrdiff_t(impulse_width * c.end), 0.0);
      });
    }
    // Cells closing a woken particle's step: their reaction tasks also run from
    // sleeping neighbours (the wake-up's pair corrections, wake_correction).
    cell_wake_.assign(nt, 0);
    wake_pass_ = false;
    if (reaction_pass_ && settings_.time.limiter && !all_active_)
      for (std::size_t t = 0; t < nt; ++t) {
        if (!cell_active_[t]) continue;
        const Cell& c = task_cell(static_cast<int>(t));
        for (std::size_t i = c.begin; i < c.end && !cell_wake_[t]; ++i)
          cell_wake_[t] = closes_woken_step(i);
        wake_pass_ = wake_pass_ || cell_wake_[t];
      }
    auto source_active = [&](const Task& task) {
      const int source = task.cj >= 0 ? task.cj : task.ci;
      return cell_active_[static_cast<std::size_t>(space_.cell(source).task_cell_id)] != 0;
    };
    graph_.activate([&](const Task& task) {
      if (task.type == implicit) return false;
      const std::size_t t = static_cast<std::size_t>(space_.cell(task.ci).task_cell_id);
      const bool act = cell_active_[t] != 0;
      switch (task.type) {
        case engine_tasks::drift:
          return cell_drift_[t] != 0;
        case self:
        case pair:
          if (task.subtype == reaction)
            return reaction_pass_ && (source_active(task) || cell_wake_[t]);
          return act && (task.subtype == density ? loops : grad_loops);
        case ghost:
          return act;
        case extra_ghost:
        case end_force:
          return act && grad_loops;
        case kick2:
          return (act && kicks2) || (reaction_pass_ && cell_near_[t]);
        case timestep:
          return act && new_steps;
        case limiter:
          return cell_limiter_[t] && new_steps;
        case kick1:
          return (act || cell_limiter_[t]) && new_steps;
        default:
          return false;
      }
    });
    mode_ = mode;
  }

  void run_graph() {
    if (profile_) profile_->set_step(profile_step_);
    RunStatistics s = scheduler_.run(
        graph_, [this](const Task& task, int thread) { run_task(task, thread); }, profile_);
    if (stats_.runs == 0)
      stats_ = s;
    else
      stats_.merge(s);
  }

  // Activate, run; on a validity violation restore H (the only state an
  // aborted pass leaves behind, and timing-dependent), rebuild and run again.
  // Only the ghosts of active cells change H: their ranges are saved, so that a
  // step with few active particles costs no O(N) copy.
  void run_pass(Mode mode) {
    int boost = 0;
    for (int attempt = 0;; ++attempt) {
      const bool saved_all = all_active_;
      prepare_run(mode);
      double* H = parts_.column(Field::smoothing_length);
      h_saved_.resize(parts_.size());
      for_cells(cell_active_, [&](const Cell& c) {
        std::copy(H + c.begin, H + c.end, h_saved_.begin() + std::ptrdiff_t(c.begin));
      });
      run_graph();
      all_active_ = saved_all;
      if (!invalid_.load()) break;
      for_cells(cell_active_, [&](const Cell& c) {
        std::copy(h_saved_.begin() + std::ptrdiff_t(c.begin),
                  h_saved_.begin() + std::ptrdiff_t(c.end), H + c.begin);
      });
      // A drift violation is found by every drift (deterministic); an H overflow
      // only counts when the lists were valid (otherwise its detection depends on timing).
      if (!invalid_drift_.load()) ++boost;
      rebuild(boost);
      if (attempt > 20)
        throw RunError(
            "particles keep moving, or smoothing lengths growing, past their cells' "
            "margins (step " +
            std::to_string(steps_ + 1) + ")");
    }
    throw_failure();
  }

  void record_failure(const std::string& message) {
    std::lock_guard<std::mutex> lock(failure_mutex_);
    if (failure_.empty()) failure_ = message;
  }
  void throw_failure() {
    if (!failure_.empty()) {
      std::string m;
      m.swap(failure_);
      throw RunError(m);
    }
  }

  // ---- task bodies -----------------------------------------------------------------
  void run_task(const Task& task, int thread) {
    using namespace engine_tasks;
    switch (task.type) {
      case engine_tasks::drift:
        drift_cell(static_cast<int>(task.payload));
        break;
      case self:
      case pair: {
        if (invalid_.load(std::memory_order_relaxed)) return;
        const Interaction& in = space_.interactions(0).data()[task.payload];
        LoopCounts& counts = counts_[static_cast<std::size_t>(thread)].value;
        auto active = [this](std::size_t i) { return is_active(i); };
        if (task.subtype == density)
          counts += gather_interaction(DensityLoop{}, in, active);
        else if (task.subtype == force)
          counts += gather_interaction(ForceLoop{}, in, active);
        else if (task.subtype == reaction)
          counts += gather_interaction(ReactionOps{this}, ReactionLoop{}, in,
                                       [](std::size_t) { return true; });
        else if constexpr (Scheme::needs_gradient_loop)
          counts += gather_interaction(GradientLoop{}, in, active);
        break;
      }
      case ghost:
        ghost_cell(static_cast<int>(task.payload), thread);
        break;
      case extra_ghost:
        if constexpr (Scheme::needs_gradient_loop) {
          if (invalid_.load(std::memory_order_relaxed)) return;
          for_active(static_cast<int>(task.payload), [&](std::size_t i) {
            scheme_.finish(GradientLoop{}, *p_, i);
            scheme_.reset(ForceLoop{}, *p_, i);
          });
        }
        break;
      case end_force:
        if (invalid_.load(std::memory_order_relaxed)) return;
        for_active(static_cast<int>(task.payload),
                   [&](std::size_t i) { scheme_.finish(ForceLoop{}, *p_, i); });
        break;
      case kick2:
        if (invalid_.load(std::memory_order_relaxed)) return;
        kick2_cell(static_cast<int>(task.payload));
        break;
      case timestep:
        if (invalid_.load(std::memory_order_relaxed)) return;
        timestep_cell(static_cast<int>(task.payload));
        break;
      case limiter:
        if (invalid_.load(std::memory_order_relaxed)) return;
        limiter_cell(static_cast<int>(task.payload));
        break;
      case kick1:
        if (invalid_.load(std::memory_order_relaxed)) return;
        kick1_cell(static_cast<int>(task.payload));
        break;
      default:
        break;
    }
  }

  const Cell& task_cell(int t) const {
    return space_.cell(space_.task_cells()[static_cast<std::size_t>(t)]);
  }
  // f(cell) for the task cells t with flags[t] set.
  template <class F>
  void for_cells(const std::vector<char>& flags, F&& f) const {
    for (std::size_t t = 0; t < flags.size(); ++t)
      if (flags[t]) f(task_cell(static_cast<int>(t)));
  }

  template <class F>
  void for_active(int t, F&& f) {
    const Cell& c = task_cell(t);
    for (std::size_t i = c.begin; i < c.end; ++i)
      if (is_active(i)) f(i);
  }

  // Per-thread scratch for the merged source ranges of one gather call.
  static std::vector<SourceRange>& source_scratch() {
    thread_local std::vector<SourceRange> scratch;
    return scratch;
  }

  template <class Loop, class IsActive>
  LoopCounts gather_interaction(Loop loop, const Interaction& in, IsActive&& active) {
    return gather_interaction(scheme_, loop, in, std::forward<IsActive>(active));
  }

  // Block pairs come grouped by target block (Space::walk_blocks descends the
  // target first); one gather call per target block with all its source
  // blocks (adjacent ones merged), so each particle adds its sums once per
  // interaction instead of once per block pair, and gather_ranges packs the
  // sources once for all targets of the block. Ops: the scheme, or the
  // limiter's gather.
  template <class Ops, class Loop, class IsActive>
  LoopCounts gather_interaction(const Ops& ops, Loop loop, const Interaction& in,
                                IsActive&& active) {
    LoopCounts counts;
    const auto pairs = space_.block_pairs(in);
    std::vector<SourceRange>& sources = source_scratch();
    for (std::size_t k = 0; k < pairs.size();) {
      const Cell& a = space_.cell(static_cast<int>(pairs[k].a));
      sources.clear();
      for (; k < pairs.size() && space_.cell(static_cast<int>(pairs[k].a)).begin == a.begin; ++k) {
        const Cell& b = space_.cell(static_cast<int>(pairs[k].b));
        if (!sources.empty() && sources.back().end == b.begin)
          sources.back().end = b.end;
        else
          sources.push_back({b.begin, b.end});
      }
      counts += gather_ranges<Dim>(ops, loop, *p_, a.begin, a.end, sources.data(), sources.size(),
                                   in.shift.data(), active);
    }
    return counts;
  }

  void drift_particle(ParticleData& p, std::size_t i, integertime_t ti) {
    integertime_t& tid = p.ti_drift()[i];
    if (tid >= ti) return;
    drift<Dim>(scheme_, p, i, (ti - tid) * time_base_);
    tid = ti;
  }

  void drift_cell(int t) {
    const Cell& c = task_cell(t);
    ParticleData& p = *p_;
    for (std::size_t i = c.begin; i < c.end; ++i) drift_particle(p, i, ti_current_);
    if (p_ == &parts_ && space_.task_cell_exceeds_margin(p, t)) {
      invalid_drift_.store(true);
      invalid_.store(true);
    }
    for (std::size_t i = c.begin; i < c.end; ++i)
      if (is_active(i)) scheme_.reset(DensityLoop{}, p, i);
  }

  struct GhostScratch {
    std::vector<SmoothingLengthIteration> state;
    std::vector<char> pending;
  };

  // Smoothing-length iteration (physics.md 3.2a): re-run the density gather of
  // the cell's interaction list for the unconverged particles only.
  void ghost_cell(int t, int thread) {
    if (invalid_.load(std::memory_order_relaxed)) return;
    const Cell& c = task_cell(t);
    ParticleData& p = *p_;
    GhostScratch& g = ghost_scratch_[static_cast<std::size_t>(thread)];
    const std::size_t n = c.count();
    g.state.assign(n, SmoothingLengthIteration{});
    g.pending.assign(n, 0);
    for (std::size_t i = c.begin; i < c.end; ++i) g.pending[i - c.begin] = is_active(i) ? 1 : 0;
    const auto blocks = space_.blocks(t);
    const auto list = space_.interactions(t);
    const double* H = p.column(Field::smoothing_length);
    for (;;) {
      std::size_t left = 0;
      for (int b : blocks) {
        const Cell& block = space_.cell(b);
        for (std::size_t i = block.begin; i < block.end; ++i) {
          char& pend = g.pending[i - c.begin];
          if (!pend) continue;
          const HStatus status =
              update_smoothing_length(g.state[i - c.begin], p, i, settings_.smoothing);
          if (status == HStatus::iterate) {
            if (H[i] > block.h_limit) {  // past the interaction lists' reach: rebuild
              invalid_.store(true);
              return;
            }
            scheme_.reset(DensityLoop{}, p, i);
            ++left;
          } else if (status == HStatus::converged) {
            pend = 0;
            scheme_.finish(DensityLoop{}, p, i);
            if (mode_ != Mode::density_only) {
              if constexpr (Scheme::needs_gradient_loop)
                scheme_.reset(GradientLoop{}, p, i);
              else
                scheme_.reset(ForceLoop{}, p, i);
            }
          } else {
            pend = 0;
            record_failure(smoothing_length_failure_report(g.state[i - c.begin], p, i,
                                                           settings_.smoothing, Dim));
          }
        }
      }
      if (left == 0) break;
      auto pending = [&g, &c](std::size_t i) { return g.pending[i - c.begin] != 0; };
      LoopCounts& counts = counts_[static_cast<std::size_t>(thread)].value;
      for (const Interaction& in : list) counts += gather_interaction(DensityLoop{}, in, pending);
    }
  }

  void kick2_cell(int t) {
    if (wake_pass_) wake_own_correction(task_cell(t));
    if (mode_ == Mode::step || mode_ == Mode::final_step)
      for_active(t, [&](std::size_t i) {
        const double dt = 0.5 * double(ti_end_[i] - p_->ti_begin()[i]) * time_base_;
        kick<Dim>(scheme_, *p_, i, dt, KickHalf::closing);
        damp(i, dt);
      });
    if (!reaction_pass_) return;
    // The reaction impulses of the cell's particles (CONSERVATIVE PAIRS). The part that
    // closes an active particle's step is applied now, with the impulses deferred
    // during the step, to the kick state and to the prediction (the closing kick has
    // just made the one the other). Everything else waits for the particle's next
    // closing kick: applied at once, the sum over the pairs of one bin (large: the
    // pressure terms of a pair cancel only over all neighbours) would move the
    // particle during its step and add noise of order (P/rho H) dt^2 to the positions;
    // deferred, the impulses of a step make up, pair by pair, what the particle's own
    // kicks gave that pair (the same total weight over its step), and what moves it is
    // the correction, of order (dF/dt) dt^2. Until then the particle is predicted with
    // the rates of all its pairs (the force loop is not filtered), as without the option.
    const Cell& c = task_cell(t);
    constexpr std::size_t w = impulse_components;
    for (std::size_t i = c.begin; i < c.end; ++i) {
      const double* J = impulse_.data() + impulse_width * i;
      double* D = deferred_.data() + w * i;
      if (is_active(i)) {
        double now[w];
        bool any = false;
        for (std::size_t q = 0; q < w; ++q) {
          now[q] = J[q] + D[q];
          D[q] = J[w + q];
          any = any || now[q] != 0.0;
        }
        if (any) apply_impulse<Dim>(*p_, i, now);
      } else {
        for (std::size_t q = 0; q < w; ++q) D[q] += J[q] + J[w + q];
      }
    }
  }

  // ---- conservative pairs (see the header comment) ------------------------------------
  // Steps in integer time of an active particle on both sides of the current time.
  integertime_t step_closed(std::size_t i) const { return ti_current_ - p_->ti_begin()[i]; }
  integertime_t step_opened(std::size_t i) const {
    if (mode_ == Mode::final_step) return 0;
    return step_of_bin(settings_.time.limiter ? limited_bin_[i] : new_bin_[i]);
  }
  // Twice the weight of i's own force rates (w_i in units of time_base / 2).
  integertime_t own_weight(std::size_t i) const { return step_closed(i) + step_opened(i); }
  // 2 c_xy for an active y: the pair weight W_xy less what x's own kicks give it, split
  // into the parts before (closing) and after (opening) the current time.
  struct PairWeight {
    integertime_t closing, opening;
    bool operator==(const PairWeight&) const = default;
  };
  PairWeight reaction_weight(std::size_t x, std::size_t y) const {
    if (!is_active(x)) return {step_closed(y), step_opened(y)};
    return {std::min(step_closed(x), step_closed(y)) - step_closed(x),
            std::min(step_opened(x), step_opened(y)) - step_opened(x)};
  }

  // Wake-ups (header comment, "A limiter wake-up"; decision 11.18, own derivation). x
  // closes now a step that the limiter shortened by wake_excess_[x] after its opening
  // kick at t0 = ti_begin[x] (closes_woken_step: conservative pairs only, as wake_excess_;
  // wake_pending: in a pass that applies the corrections, wake_pass_).
  bool closes_woken_step(std::size_t x) const {
    return wake_excess_[x] > 0 && ti_end_[x] == ti_current_;
  }
  bool wake_pending(std::size_t x) const { return wake_pass_ && closes_woken_step(x); }
  // 2 x (the opening weight that the pair x-z got at t0) - 2 x (what it should have got
  // with the shortened steps): min(o_x, o_z) - min(n_x, n_z), o the opening step at t0 as
  // kicked, n as it became (the pair weights W of the header comment). z sleeping through
  // t0 (began before): the pair was on x's time line, o_z = n_z = infinity. z began after
  // t0: its step at t0 (if any) ended by now, within x's shortened step: no change.
  integertime_t wake_part(std::size_t x, std::size_t z) const {
    const integertime_t t0 = p_->ti_begin()[x];
    const integertime_t nx = ti_current_ - t0, ox = nx + wake_excess_[x];
    const integertime_t bz = p_->ti_begin()[z];
    if (bz < t0) return ox - nx;
    if (bz > t0) return 0;
    const integertime_t nz = ti_end_[z] - bz, oz = nz + wake_excess_[z];
    return std::min(ox, oz) - std::min(nx, nz);
  }
  // The pair's correction now, the same seen from x and from z (hence antisymmetric
  // impulses): the parts of the particles that close a woken step now, once if both
  // opened at the same time (then wake_part(x, z) = wake_part(z, x) is the pair's).
  integertime_t wake_correction(std::size_t x, std::size_t z) const {
    const bool px = wake_pending(x), pz = wake_pending(z);
    if (px && pz && p_->ti_begin()[x] == p_->ti_begin()[z]) return wake_part(x, z);
    return (px ? wake_part(x, z) : 0) + (pz ? wake_part(z, x) : 0);
  }

  // x's rates from its active neighbours y, one scheme force sum per distinct weight
  // (few: one per pair of bins), converted to rates and weighted once per class.
  struct ReactionOps {
    using ForceSums = decltype(std::declval<const Scheme&>().zero_sums(ForceLoop{}));
    static constexpr int classes = 8;
    struct Sums {
      ForceSums s[classes];
      PairWeight weight[classes];
      int n = 0;
    };
    Engine* e;
    using View = typename Scheme::View;
    View view(ParticleData& p) const { return e->scheme_.view(p); }
    Sums zero_sums(ReactionLoop) const { return {}; }
    void interact(ReactionLoop, View& v, std::size_t x, std::size_t y, const PairGeometry& g,
                  Sums& s) const {
      PairWeight c{0, 0};
      if (e->is_active(y)) {
        c = e->reaction_weight(x, y);
        c.closing -= e->wake_correction(x, y);
      } else if (e->wake_pending(x)) {
        c.closing = -e->wake_part(x, y);
      }
      if (c.closing == 0 && c.opening == 0) return;
      int k = 0;
      while (k < s.n && s.weight[k] != c) ++k;
      if (k == classes) {  // more distinct weights than slots: bank them, start again
        e->add_reaction(v, x, s);
        s = Sums{};
        k = 0;
      }
      if (k == s.n) {
        s.weight[k] = c;
        ++s.n;
      }
      e->scheme_.interact(ForceLoop{}, v, x, y, g, s.s[k]);
    }
    void add(ReactionLoop, View& v, std::size_t x, const Sums& s) const {
      e->add_reaction(v, x, s);
    }
  };

  // The rates (dv/dt, dA/dt, dm/dt) the scheme's add + finish make of one force sum
  // for x, through x's own rate fields (saved and restored: no other task reads them
  // while the reaction tasks of x's cell run, see the graph). Multimass, the first three
  // are d(m v)/dt = m dv/dt + dm/dt v of x's predicted m, v (Field::momentum_rate, what
  // the kicks integrate: kick_drift.hpp), so that the pairs' momentum terms cancel.
  void force_rates(typename Scheme::View& v, std::size_t x, const auto& sums,
                   double (&out)[impulse_components]) {
    ParticleData& p = *p_;
    // mass_rate, mass_full and momentum_rate come together (SPHS mass dissipation).
    const bool multimass = p.has(Field::mass_full);
    double saved[9];
    for (int d = 0; d < 3; ++d) saved[d] = p.at(Field::acceleration, x, d);
    saved[3] = p.at(Field::entropy_rate, x);
    saved[4] = multimass ? p.at(Field::mass_rate, x) : 0.0;
    saved[5] = p.at(Field::signal_velocity, x);
    for (int d = 0; d < 3; ++d) saved[6 + d] = multimass ? p.at(Field::momentum_rate, x, d) : 0.0;
    scheme_.reset(ForceLoop{}, p, x);
    scheme_.add(ForceLoop{}, v, x, sums);
    scheme_.finish(ForceLoop{}, p, x);
    impulse_rates(p, x, out);
    for (int d = 0; d < 3; ++d) p.at(Field::acceleration, x, d) = saved[d];
    p.at(Field::entropy_rate, x) = saved[3];
    if (multimass) p.at(Field::mass_rate, x) = saved[4];
    p.at(Field::signal_velocity, x) = saved[5];
    if (multimass)
      for (int d = 0; d < 3; ++d) p.at(Field::momentum_rate, x, d) = saved[6 + d];
  }

  // impulse_[x] += sum over classes of c (time_base/2) x (rates(sums) - rates(0)): the
  // linear part of add + finish (finish may add terms that do not come from the pairs,
  // SPHS's d rho/dt|_m heating). Closing and opening parts apart (kick2_cell).
  void add_reaction(typename Scheme::View& v, std::size_t x, const typename ReactionOps::Sums& s) {
    if (s.n == 0) return;
    double base[impulse_components], rates[impulse_components];
    force_rates(v, x, scheme_.zero_sums(ForceLoop{}), base);
    double* J = impulse_.data() + impulse_width * x;
    for (int k = 0; k < s.n; ++k) {
      force_rates(v, x, s.s[k], rates);
      const double wc = 0.5 * double(s.weight[k].closing) * time_base_;
      const double wo = 0.5 * double(s.weight[k].opening) * time_base_;
      for (std::size_t q = 0; q < impulse_components; ++q) {
        J[q] += wc * (rates[q] - base[q]);
        J[impulse_components + q] += wo * (rates[q] - base[q]);
      }
    }
  }

  // The part of a woken particle's rates that comes from no pair (add_reaction: the
  // scheme's finish terms), taken back over the excess as its undo took it (the undo
  // itself is given back through deferred_, wake_up); at force time, before the kicks.
  void wake_own_correction(const Cell& c) {
    typename Scheme::View v = scheme_.view(*p_);
    for (std::size_t x = c.begin; x < c.end; ++x) {
      if (!wake_pending(x)) continue;
      double base[impulse_components];
      force_rates(v, x, scheme_.zero_sums(ForceLoop{}), base);
      const double w = 0.5 * double(wake_excess_[x]) * time_base_;
      double* J = impulse_.data() + impulse_width * x;
      for (std::size_t q = 0; q < impulse_components; ++q) J[q] -= w * base[q];
    }
  }

  // Glass relaxation only (physics/timestep/kick_drift.hpp); a no-op for tau = 0.
  void damp(std::size_t i, double dt) {
    const double tau = settings_.time.velocity_damping_time;
    if (tau > 0.0) damp_velocity<Dim>(*p_, i, dt, tau);
  }

  void timestep_cell(int t) {
    const auto& tl = settings_.time;
    for_active(t, [&](std::size_t i) {
      double a2 = 0.0;
      for (int d = 0; d < Dim; ++d)
        a2 += p_->at(Field::acceleration, i, d) * p_->at(Field::acceleration, i, d);
      const double dt_acc = acceleration_timestep(p_->at(Field::smoothing_length, i), std::sqrt(a2),
                                                  tl.acceleration_criterion);
      const double dt = std::min({double(scheme_.timestep(*p_, i)), dt_acc, tl.dt_max});
      if (!(dt >= tl.dt_min)) {
        record_failure("time step " + std::to_string(dt) + " of particle id " +
                       std::to_string(p_->id()[i]) + " at t = " + std::to_string(time()) +
                       " is below TimeIntegration:dt_min = " + std::to_string(tl.dt_min));
        new_bin_[i] = static_cast<time_bin_t>(tl.max_bin);
        return;
      }
      int bin = 0;
      const double wanted = dt / time_base_;
      while (bin<tl.max_bin&& double(step_of_bin(bin))> wanted) ++bin;
      // Longer steps only at their own synchronisation points; never past the end.
      while (bin < tl.max_bin &&
             (ti_current_ % step_of_bin(bin) != 0 || ti_current_ + step_of_bin(bin) > ti_end_run_))
        ++bin;
      new_bin_[i] = static_cast<time_bin_t>(bin);
    });
  }

  // Gather of neighbour bins for the limiter (see the header comment).
  struct LimiterOps {
    struct View {
      const time_bin_t* bin;
      const time_bin_t* new_bin;
      const integertime_t* ti_end;
      time_bin_t* nb_all;
      time_bin_t* nb_active;
      integertime_t now;
    };
    struct Sums {
      int all = -1, active = -1;
    };
    Engine* e;
    View view(ParticleData& p) const {
      return {p.time_bin(),
              e->new_bin_.data(),
              e->ti_end_.data(),
              e->neighbour_bin_.data(),
              e->neighbour_active_bin_.data(),
              e->ti_current_};
    }
    Sums zero_sums(LimiterLoop) const { return {}; }
    void interact(LimiterLoop, View& v, std::size_t, std::size_t j, const PairGeometry&,
                  Sums& s) const {
      if (v.ti_end[j] == v.now) {
        s.all = std::max<int>(s.all, v.new_bin[j]);
        s.active = std::max<int>(s.active, v.new_bin[j]);
      } else {
        s.all = std::max<int>(s.all, v.bin[j]);
      }
    }
    void add(LimiterLoop, View& v, std::size_t i, const Sums& s) const {
      v.nb_all[i] = static_cast<time_bin_t>(std::max<int>(v.nb_all[i], s.all));
      v.nb_active[i] = static_cast<time_bin_t>(std::max<int>(v.nb_active[i], s.active));
    }
  };

  void limiter_cell(int t) {
    const Cell& c = task_cell(t);
    for (std::size_t i = c.begin; i < c.end; ++i) {
      neighbour_bin_[i] = -1;
      neighbour_active_bin_[i] = -1;
    }
    LimiterOps ops{this};
    auto all = [](std::size_t) { return true; };
    for (const Interaction& in : space_.interactions(t)) {
      if (!cell_active_[static_cast<std::size_t>(space_.cell(in.cj).task_cell_id)]) {
        // Only active neighbours matter for waking; for capping an active particle
        // the current bins of inactive neighbours count as well.
        if (!cell_active_[static_cast<std::size_t>(t)]) continue;
      }
      gather_interaction(ops, LimiterLoop{}, in, all);
    }
    const time_bin_t* bin = p_->time_bin();
    for (std::size_t i = c.begin; i < c.end; ++i) {
      if (ti_end_[i] == ti_current_) {
        limited_bin_[i] =
            static_cast<time_bin_t>(std::max<int>(new_bin_[i], neighbour_bin_[i] - delta_bin_));
      } else {
        const int wake = neighbour_active_bin_[i] - delta_bin_;
        limited_bin_[i] = static_cast<time_bin_t>(std::max<int>(bin[i], wake));
      }
    }
  }

  void kick1_cell(int t) {
    const Cell& c = task_cell(t);
    ParticleData& p = *p_;
    const bool lim = settings_.time.limiter;
    for (std::size_t i = c.begin; i < c.end; ++i) {
      if (ti_end_[i] == ti_current_) {
        const int bin = lim ? limited_bin_[i] : new_bin_[i];
        p.time_bin()[i] = static_cast<time_bin_t>(bin);
        p.ti_begin()[i] = ti_current_;
        p.wakeup()[i] = 0;
        if (!wake_excess_.empty()) wake_excess_[i] = 0;
        ti_end_[i] = ti_current_ + step_of_bin(bin);
        const double dt = 0.5 * double(step_of_bin(bin)) * time_base_;
        kick<Dim>(scheme_, p, i, dt, KickHalf::opening);
        damp(i, dt);
      } else if (lim && cell_limiter_[static_cast<std::size_t>(t)] &&
                 limited_bin_[i] > p.time_bin()[i]) {
        wake_up(p, i, limited_bin_[i]);
      }
    }
    update_cell_time_info(t);
  }

  // Interrupt the step of an inactive particle (Saitoh & Makino 2009; SWIFT).
  void wake_up(ParticleData& p, std::size_t i, int bin) {
    const integertime_t dt_new = step_of_bin(bin);
    const integertime_t end_new = (ti_current_ / dt_new + 1) * dt_new;
    const integertime_t end_old = ti_end_[i];
    if (end_new < end_old) {
      // Undo the unused part of the first half kick: it was (end_old - begin)/2,
      // it should have been (end_new - begin)/2. The predicted v, A stay.
      const double dt_undo = 0.5 * double(end_old - end_new) * time_base_;
      if (!wake_excess_.empty()) {
        // Conservative pairs: the undo is given back at the step's close, where the
        // pairs' share of it is taken back pair by pair (header comment).
        double rates[impulse_components];
        impulse_rates(p, i, rates);
        double* D = deferred_.data() + impulse_components * i;
        for (std::size_t q = 0; q < impulse_components; ++q) D[q] += rates[q] * dt_undo;
        wake_excess_[i] += end_old - end_new;
      }
      undo_kick_core<Dim>(p, i, dt_undo);  // kick_drift.hpp (multimass: m v, m A)
      scheme_.kick_extra(p, i, -dt_undo);
      ti_end_[i] = end_new;
    }
    p.time_bin()[i] = static_cast<time_bin_t>(bin);
    p.wakeup()[i] = 1;
  }

  // ---- state --------------------------------------------------------------------------
  struct CellTasks {
    TaskId drift = -1, ghost = -1, extra_ghost = -1, end_force = -1, kick2 = -1, timestep = -1,
           limiter = -1, kick1 = -1;
  };

  Scheme scheme_;
  ParticleData parts_;
  ParticleData* p_ = nullptr;  // the data the tasks work on (parts_ or a snapshot copy)
  Box box_;
  EngineSettings settings_;
  Space space_;
  Scheduler scheduler_;
  TaskGraph graph_;
  TaskId hub_ = -1;
  std::vector<CellTasks> ids_;
  TaskProfile* profile_ = nullptr;
  RunStatistics stats_{};
  std::string graph_dump_path_;

  double time_base_ = 0.0;
  integertime_t ti_current_ = 0;
  integertime_t ti_end_run_ = 0;
  int delta_bin_ = 2;
  long long steps_ = 0;
  long long profile_step_ = 0;  // step number of profile records (0: start-up)
  std::size_t rebuilds_ = 0;
  bool started_ = false;
  bool all_active_ = false;
  Mode mode_ = Mode::step;

  std::vector<integertime_t> ti_end_;
  std::vector<time_bin_t> new_bin_, limited_bin_, neighbour_bin_, neighbour_active_bin_;
  std::vector<char> cell_active_, cell_drift_, cell_limiter_, cell_near_;
  // Conservative pairs: per particle the impulse (dv[3], dA, dm) of this step's reaction,
  // the parts of the steps before and after the current time.
  static constexpr std::size_t impulse_width = 2 * impulse_components;
  std::vector<double> impulse_;
  // ... and the impulses waiting for each particle's next closing kick (state: saved in
  // checkpoints; kick2_cell).
  std::vector<double> deferred_;
  // ... and by how much (integer time) the limiter shortened each particle's current
  // step after its opening kick (state; wake_up, wake_correction).
  std::vector<integertime_t> wake_excess_;
  std::vector<char> cell_wake_;  // the cell closes a woken step in this pass
  bool wake_pass_ = false;       // some cell does (the corrections run: wake_pending)
  bool reaction_pass_ = false;   // this pass runs the reaction loop (conservative pairs)
  std::vector<PaddedCounts> counts_;
  std::vector<GhostScratch> ghost_scratch_ =
      std::vector<GhostScratch>(static_cast<std::size_t>(std::max(1, scheduler_.threads())));

  std::atomic<bool> invalid_{false};        // the lists do not hold: rebuild and re-run
  std::atomic<bool> invalid_drift_{false};  // ... because a particle moved past its margin
  std::vector<double> h_saved_;
  std::mutex failure_mutex_;
  std::string failure_;
};

}  // namespace sphs

// EngineEvaluator: the small-box harness (physics/harness/small_box.hpp)
// evaluating the SPH loops through the real code path: space,
// cells, interaction lists, the task graph and the oneTBB scheduler of the
// driver with HydroModule<Scheme> (modules/hydro/), instead of the O(N^2) brute force.
//
//   SmallBox<Scheme, EngineEvaluator> box(scheme, Box{...});            // 1 thread
//   SmallBox<Scheme, EngineEvaluator> box(scheme, Box{...}, EngineEvaluator(2));
//
// It lives in the engine layer because physics must not depend on the engine;
// the harness only sees the three member templates of its Evaluator policy.
//
// ONE PASS. The engine evaluates density (with the H iteration), [gradient] and
// force in one pass of its graph (Simulation::compute_hydro: no kicks, no time
// steps; the same pass the "task graph == brute force" tests use); it has no
// public entry point for one loop alone. So
//   density()  runs the whole pass from the current H and copies every field
//              back (density-loop fields, and already the gradient and force
//              results);
//   gradient(), force() do nothing when the particle data are bit-for-bit
//              those density() (or the last pass) left, which is the case in
//              SmallBox::step() and kick_drift_kick() (one engine pass each).
//              If any field was changed since (e.g. set_velocity between
//              density() and force()), they run the pass again at FIXED H
//              (tolerance = infinity: the ghost accepts the current H after one
//              density evaluation), so the density-loop fields are re-evaluated
//              at that H from the current positions, masses, velocities and
//              entropies, then [gradient] and force. The brute-force
//              evaluator's force() instead keeps the density-loop (and
//              gradient-loop) results from before the change (e.g. classic's
//              div v, curl v and pressure); its equivalent of this pass is
//              density() [gradient()] force(). Density-loop outputs edited by
//              hand are overwritten by the re-evaluation.
//
// PARTICLE ORDER. The engine sorts the particles into cell order; the fields
// are copied back by particle id, so the harness's order (and its index i)
// is kept. Ids must be unique (SmallBox sets 1..N). Only real fields are
// copied; the time-line bookkeeping (time_bin, ti_begin, ...) stays the harness's.
//
// H ITERATION. The engine and the brute force sum in different orders, so a
// particle whose H step is near the tolerance may stop one iteration earlier or
// later on one of the two paths: compare them with a tight
// smoothing_length_settings().tolerance (1e-13, as tests/engine/brute_force_check.hpp).
//
// COUNTS. The engine does not report per-loop pair counts from this pass: the
// returned BruteForceCounts / LoopCounts are zero. last_pass() says what ran.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "harness/small_box.hpp"
#include "hydro/loops.hpp"
#include "hydro/scheme_concept.hpp"
#include "modules/hydro/make_engine.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "reference/brute_force.hpp"
#include "runner/simulation.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "space/space.hpp"
#include "task_profile.hpp"

namespace sphs {

// What the last engine pass did (tests assert that the real graph ran).
struct EnginePassReport {
  int passes = 0;              // engine passes run by this evaluator so far
  int threads = 0;             // scheduler threads
  std::size_t task_cells = 0;  // task cells of the space
  std::size_t rebuilds = 0;    // space rebuilds during the pass (>= 1)
  std::int64_t tasks_run = 0;  // task bodies executed
  bool reordered = false;      // the engine's cell order differed from the harness order
  bool fixed_h = false;        // the pass kept H (gradient()/force() after a change)
};

class EngineEvaluator {
 public:
  EngineEvaluator() = default;
  // threads: scheduler threads (Scheduler:threads); space: cell_split_size etc.
  // (defaults = the parameter defaults of a real run).
  explicit EngineEvaluator(int threads, const SpaceSettings& space = {})
      : threads_(threads), space_(space) {
    if (threads_ < 1) throw std::invalid_argument("EngineEvaluator: threads must be >= 1");
  }

  int threads() const { return threads_; }
  const SpaceSettings& space_settings() const { return space_; }
  const EnginePassReport& last_pass() const { return report_; }

  // ---- the harness's Evaluator interface (small_box.hpp) ---------------------------------
  template <int Dim, HydroScheme S>
  BruteForceCounts density(const S& scheme, ParticleData& p, const Box& box,
                           const SmoothingLengthSettings& settings) {
    static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
    neighbours_ = settings.neighbours;
    run_pass(scheme, p, box, settings, false);
    return {};
  }
  template <int Dim, HydroScheme S>
  LoopCounts gradient(const S& scheme, ParticleData& p, const Box& box) {
    static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
    if (!up_to_date(p)) run_pass(scheme, p, box, fixed_h_settings(), true);
    return {};
  }
  template <int Dim, HydroScheme S>
  LoopCounts force(const S& scheme, ParticleData& p, const Box& box) {
    static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
    if (!up_to_date(p)) run_pass(scheme, p, box, fixed_h_settings(), true);
    return {};
  }

 private:
  // Accept the current H after one density evaluation (see the header comment):
  // update_smoothing_length converges when |H_new - H| < tolerance H, and never
  // moves H on convergence; h_min = 0, h_max = inf keep the bounds out of the way.
  SmoothingLengthSettings fixed_h_settings() const {
    SmoothingLengthSettings s;
    s.neighbours = neighbours_;
    s.tolerance = std::numeric_limits<double>::infinity();
    s.h_min = 0.0;
    s.h_max = std::numeric_limits<double>::infinity();
    s.max_iterations = 1;
    return s;
  }

  template <HydroScheme S>
  void run_pass(const S& scheme, ParticleData& p, const Box& box, const SmoothingLengthSettings& hs,
                bool fixed_h) {
    if (box.dimension != S::dimension)
      throw std::invalid_argument("EngineEvaluator: box dimension " +
                                  std::to_string(box.dimension) + " differs from the scheme's " +
                                  std::to_string(S::dimension));
    const std::size_t n = p.size();
    const double* H = p.column(Field::smoothing_length);
    for (std::size_t i = 0; i < n; ++i)
      if (!(H[i] > 0.0))
        throw std::invalid_argument("EngineEvaluator: particle id " + std::to_string(p.id()[i]) +
                                    " has smoothing length " + std::to_string(H[i]) +
                                    " (call density() first, or set_smoothing_length)");
    std::unordered_map<std::int64_t, std::size_t> index;
    index.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (!index.emplace(p.id()[i], i).second)
        throw std::invalid_argument("EngineEvaluator: particle id " + std::to_string(p.id()[i]) +
                                    " is not unique (fields are mapped back by id)");

    EngineSettings es;
    es.space = space_;
    es.smoothing = hs;
    es.threads = threads_;
    const auto engine = make_hydro_engine(scheme, ParticleSet(p), box, es);
    engine->compute_hydro();
    const ParticleData& out = engine->particles();
    if (out.size() != n) throw std::logic_error("EngineEvaluator: the engine changed N");

    // Back into the harness order, by id.
    std::vector<std::size_t> to(n);
    bool reordered = false;
    for (std::size_t k = 0; k < n; ++k) {
      const auto it = index.find(out.id()[k]);
      if (it == index.end()) throw std::logic_error("EngineEvaluator: the engine lost an id");
      to[k] = it->second;
      reordered = reordered || it->second != k;
    }
    for (std::size_t f = 0; f < field_count; ++f) {
      const Field field = static_cast<Field>(f);
      if (!p.has(field) || !out.has(field) || is_transient(field)) continue;        // scratch
      if (kind_of(field) != FieldKind::real || is_particle_major(field)) continue;  // time line
      for (int c = 0; c < components_of(field); ++c) {
        const double* src = out.column(field, c);
        double* dst = p.column(field, c);
        for (std::size_t k = 0; k < n; ++k) dst[to[k]] = src[k];
      }
    }

    report_.passes += 1;
    report_.threads = engine->threads();
    report_.task_cells = engine->space().task_cells().size();
    report_.rebuilds = engine->rebuild_count();
    report_.tasks_run = engine->run_statistics().executed;
    report_.reordered = reordered;
    report_.fixed_h = fixed_h;
    snapshot_ = p;
    have_snapshot_ = true;
  }

  // True if p is bit for bit what the last pass left (every field, ids).
  bool up_to_date(const ParticleData& p) const {
    if (!have_snapshot_ || p.size() != snapshot_.size()) return false;
    const std::size_t n = p.size();
    if (n == 0) return true;
    if (std::memcmp(p.id(), snapshot_.id(), n * sizeof(std::int64_t)) != 0) return false;
    for (std::size_t f = 0; f < field_count; ++f) {
      const Field field = static_cast<Field>(f);
      if (p.has(field) != snapshot_.has(field)) return false;
      if (!p.has(field) || is_transient(field)) continue;  // scratch, not state
      if (kind_of(field) != FieldKind::real || is_particle_major(field)) continue;  // ids above
      for (int c = 0; c < components_of(field); ++c)
        if (std::memcmp(p.column(field, c), snapshot_.column(field, c), n * sizeof(double)) != 0)
          return false;
    }
    return true;
  }

  int threads_ = 1;
  SpaceSettings space_{};
  double neighbours_ = 48.0;  // target of the last density(); only recorded in fixed-H passes
  EnginePassReport report_{};
  ParticleData snapshot_{};
  bool have_snapshot_ = false;
};

}  // namespace sphs

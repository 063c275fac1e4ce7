// Engine benchmark: a periodic uniform box (default 64^3) at rest,
// for classic/cubic/48 and SPHS/HOCT4/442 neighbours. Reports per step: wall
// time, particle updates and interactions per second per core, bytes per
// particle, the 2-thread speed-up, time outside task bodies (scheduler overhead
// + work between graph runs), and the replayed speed-up on 4..128 threads
// (list scheduling of the measured task costs, tasks/replay.hpp).
//
//   bench_engine [--side N] [--steps S] [--threads-max T] [--only classic|sphs]
//                [--block B] [--split S] [--top T] [--top-fill F]
//                (SpaceSettings::block_size, cell_split_size, max_top_cells, top_fill)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "replay.hpp"
#include "runner/factory.hpp"
#include "runner/simulation.hpp"
#include "task_graph.hpp"
#include "task_profile.hpp"

namespace {

using namespace sphs;

ParticleData lattice(int dim, int side, const FieldSet& fields) {
  std::size_t n = 1;
  for (int d = 0; d < dim; ++d) n *= static_cast<std::size_t>(side);
  ParticleData p(n, fields);
  std::size_t k = 0;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < (dim > 1 ? side : 1); ++b)
      for (int c = 0; c < (dim > 2 ? side : 1); ++c, ++k) {
        const int idx[3] = {a, b, c};
        for (int d = 0; d < dim; ++d) p.at(Field::position, k, d) = (idx[d] + 0.5) / side;
        p.at(Field::mass, k) = 1.0 / double(n);
        p.at(Field::entropy, k) = 1.0;
        p.id()[k] = static_cast<std::int64_t>(k + 1);
      }
  return p;
}

struct Result {
  double seconds_per_step = 0, busy = 0, overhead = 0, outside = 0;
  double interactions = 0, candidates = 0;
  std::size_t particles = 0, bytes = 0, tasks = 0, cells = 0;
  ReplayPrediction replay;
};

int g_block = 0, g_split = 0, g_top = 0;
double g_top_fill = -1.0;

Result run(const SchemeChoice& c, double neighbours, int side, int steps, int threads,
           bool replay) {
  const int dim = 3;
  Box box;
  box.dimension = dim;
  box.periodic = true;
  ParticleData p = lattice(dim, side, scheme_fields(c));
  const double n = double(p.size());
  // H from N_H = V_3 H^3 n.
  const double H = std::cbrt(neighbours / (4.0 / 3.0 * M_PI * n));
  for (std::size_t i = 0; i < p.size(); ++i) p.at(Field::smoothing_length, i) = H;
  EngineSettings es;
  es.threads = threads;
  es.smoothing.neighbours = neighbours;
  es.smoothing.tolerance = 1e-4;
  es.time.time_end = 1.0;
  es.time.dt_max = 1e-3;
  if (g_block > 0) es.space.block_size = g_block;
  if (g_split > 0) es.space.cell_split_size = g_split;
  if (g_top > 0) es.space.max_top_cells = g_top;
  if (g_top_fill >= 0.0) es.space.top_fill = g_top_fill;
  auto sim = make_simulation(c, std::move(p), box, es);
  sim->start(true);
  sim->reset_run_statistics();
  Result r;
  TaskProfile profile;
  double wall = 0.0;
  LoopCounts counts;
  for (int s = 0; s < steps; ++s) {
    if (replay && s == steps - 1) sim->set_profile(&profile);
    const StepReport rep = sim->step();
    wall += rep.wall_seconds;
    counts += rep.counts;
  }
  sim->set_profile(nullptr);
  const RunStatistics& st = sim->run_statistics();
  r.seconds_per_step = wall / steps;
  r.busy = st.total_busy_ns() * 1e-9 / steps;
  r.overhead = st.total_overhead_ns() * 1e-9 / steps;
  // Time per step not spent in task bodies, per thread: scheduler overhead, idle,
  // activation, graph set-up.
  r.outside = r.seconds_per_step - r.busy / threads;
  r.interactions = double(counts.interactions) / steps;
  r.candidates = double(counts.candidates) / steps;
  r.particles = sim->particles().size();
  r.bytes = sim->particles().bytes();
  r.tasks = sim->graph().size();
  r.cells = sim->space().task_cells().size();
  if (replay) {
    const auto records = profile.records();
    const auto costs = measured_costs(sim->graph(), records, -1);
    r.replay = predict_speedup(sim->graph(), costs, 128);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int side = 64, steps = 3, tmax = 2;
  std::string only;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--side"))
      side = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--steps"))
      steps = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--threads-max"))
      tmax = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--only"))
      only = argv[a + 1];
    else if (!std::strcmp(argv[a], "--block"))
      g_block = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--split"))
      g_split = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--top"))
      g_top = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--top-fill"))
      g_top_fill = std::atof(argv[a + 1]);
  }
  struct Config {
    const char* scheme;
    const char* kernel;
    double neighbours;
  };
  for (const Config& cfg : {Config{"classic", "cubic", 48.0}, Config{"sphs", "hoct4", 442.0}}) {
    if (!only.empty() && only != cfg.scheme) continue;
    SchemeChoice c;
    c.dimension = 3;
    c.scheme = cfg.scheme;
    c.kernel = cfg.kernel;
    c.eos = EquationOfState::ideal_gas(5.0 / 3.0);
    std::printf("== %s / %s / %g neighbours, %d^3 periodic uniform box, %d steps ==\n", cfg.scheme,
                cfg.kernel, cfg.neighbours, side, steps);
    double t1 = 0.0;
    for (int threads = 1; threads <= tmax; threads *= 2) {
      const Result r = run(c, cfg.neighbours, side, steps, threads, threads == 1);
      if (threads == 1) t1 = r.seconds_per_step;
      const double updates = double(r.particles) / r.seconds_per_step / threads;
      std::printf(
          "threads %d: %.4f s/step  %.3g updates/s/core (%.3f us/update/core)  %.3g "
          "interactions/s/core  (%.3g interactions, %.3g candidates per step)\n"
          "           speed-up %.2f  task bodies %.4f s/step (summed)  scheduler overhead %.4f "
          "s/step  outside task bodies %.4f s/step per thread\n"
          "           %zu particles, %.0f bytes/particle, %zu task cells, %zu tasks\n",
          threads, r.seconds_per_step, updates, 1e6 / updates,
          r.interactions / r.seconds_per_step / threads, r.interactions, r.candidates,
          t1 / r.seconds_per_step, r.busy, r.overhead, r.outside, r.particles,
          double(r.bytes) / double(r.particles), r.cells, r.tasks);
      if (threads == 1)
        std::printf("replay of one step (measured task costs):\n%s", r.replay.table().c_str());
    }
  }
  return 0;
}

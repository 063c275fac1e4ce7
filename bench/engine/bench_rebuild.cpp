// Space rebuild benchmark: the cost of one Space::rebuild (sort, tree,
// interaction lists) of a jittered periodic lattice, and what it leaves the task
// graph to do (task cells, interactions, block pairs), for the supports of
// classic/cubic-48 and SPHS/HOCT4-442. In one process, for an A/B the shared
// machine's noise cannot fake:
//   top grid   reach-wide top cells (SpaceSettings::top_fill = 0, the grid before
//              this benchmark) against the default (no finer than cells of
//              cell_split_size particles on average);
//   threads    the lists' walk on 1 and on 2 threads (tbb::task_arena).
// Reports the minimum wall time over repetitions.
//
//   bench_rebuild [--side N] [--reps R] [--jitter J] (J lattice spacings)
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include "harness/small_box.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "particles/box.hpp"
#include "space/space.hpp"

namespace {

using namespace sphs;

// A classic/cubic particle set (its fields are what a rebuild permutes) on a
// lattice displaced by up to +-jitter/2 spacings (physics/harness/small_box.hpp).
ParticleData jittered_lattice(int side, double H, double jitter, std::uint64_t seed) {
  using Scheme = ClassicScheme<3, kernels::CubicKernel>;
  SmallBox<Scheme> box(Scheme(ClassicParameters{}, EquationOfState::ideal_gas(5.0 / 3.0)),
                       Box{3, {1.0, 1.0, 1.0}, true});
  box.perturbed_lattice(side, 0.5 * jitter, seed).set_smoothing_length([H](const Vec3&) {
    return H;
  });
  return std::move(box.particles());
}

struct Timing {
  double seconds = 1e300;
  std::size_t task_cells = 0, interactions = 0, block_pairs = 0;
};

Timing time_rebuild(const ParticleData& initial, const SpaceSettings& settings, int threads,
                    int reps) {
  Box box;
  box.dimension = 3;
  box.periodic = true;
  Timing t;
  tbb::task_arena arena(threads);
  for (int r = 0; r < reps; ++r) {
    ParticleSet p(initial);
    Space space;
    const auto t0 = std::chrono::steady_clock::now();
    arena.execute([&] { space.rebuild(p, box, settings); });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.seconds = std::min(t.seconds, s);
    t.task_cells = space.task_cells().size();
    t.interactions = space.interaction_count();
    t.block_pairs = space.block_pair_count();
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int side = 100, reps = 3;
  double jitter = 0.2;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--side"))
      side = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--reps"))
      reps = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--jitter"))
      jitter = std::atof(argv[a + 1]);
  }
  const double n = double(side) * side * side;
  for (const double neighbours : {48.0, 442.0}) {
    // H from N_H = (4 pi / 3) H^3 n (unit box).
    const double H = std::cbrt(neighbours / (4.0 / 3.0 * M_PI * n));
    const ParticleData p = jittered_lattice(side, H, jitter, 7u);
    std::printf("== %d^3 jittered periodic lattice, H for %g neighbours ==\n", side, neighbours);
    SpaceSettings reach_wide;
    reach_wide.top_fill = 0.0;
    const SpaceSettings populated;
    const Timing a1 = time_rebuild(p, reach_wide, 1, reps);
    const Timing b1 = time_rebuild(p, populated, 1, reps);
    const Timing b2 = time_rebuild(p, populated, 2, reps);
    auto row = [](const char* what, const Timing& t) {
      std::printf("%-34s %8.3f s  %8zu task cells  %10zu interactions  %11zu block pairs\n", what,
                  t.seconds, t.task_cells, t.interactions, t.block_pairs);
    };
    row("reach-wide top cells, 1 thread", a1);
    row("populated top cells, 1 thread", b1);
    row("populated top cells, 2 threads", b2);
    std::printf("ratios: rebuild %.2f (top grid), %.2f (2 threads); interactions %.2f\n",
                a1.seconds / b1.seconds, b1.seconds / b2.seconds,
                double(a1.interactions) / double(b1.interactions));
  }
  return 0;
}

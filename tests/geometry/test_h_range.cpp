// Smoothing lengths over four decades in one run (quick 2D version; the 3D one
// has the label stability): engine == brute force before and after a few steps,
// and a task graph whose size follows the physical work.
#include <gtest/gtest.h>

#include <iostream>

#include "h_range.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "kernels/kernel.hpp"

namespace sphs {
namespace {

using namespace geometry_test;

// 15 levels halving the spacing (f = 2, K = 14): s_0 / s_K = 16384, 10^2 points per
// level minus the inner hole of 4^2, 1276 particles, sphs/hoct4 (70.3 neighbours).
TEST(GeometryHRange, FourDecadesInTwoDimensionsEqualBruteForceAndStep) {
  using Scheme = SphsScheme<2, Hoct4Kernel>;
  const SchemeChoice choice = choice_of(2, "sphs", "hoct4", 5.0 / 3.0);
  const Scheme scheme(choice.sphs, choice.eos);
  NestedLattice g;
  g.dim = 2;
  g.levels = 15;
  g.per_side = 10;
  g.factor = 2.0;
  const double ngb = Hoct4Kernel::recommended_neighbours<2>();
  ParticleData ic = nested_lattice(g, scheme_fields(choice), choice.eos.gamma, ngb);
  // Small random velocities (1% of the local sound speed) so that the velocity
  // terms (viscosity, switches, div v) are exercised too.
  add_velocity_noise(ic, 2, choice.eos, ngb, 0.01, 7u);
  const Box box{2, {g.box, g.box, 1.0}, true};

  EngineSettings es;
  es.threads = 2;
  es.smoothing.neighbours = ngb;
  es.smoothing.tolerance = 1e-13;  // H to rounding: engine and brute force then agree
  es.smoothing.max_iterations = 100;
  es.space.cell_split_size = 64;  // a deep tree of many task cells
  es.space.block_size = 8;
  es.time.time_end = 1.0;
  es.time.dt_max = 1e-2;
  es.time.dt_min = 1e-14;

  auto sim = make_simulation(choice, ic, box, es);
  sim->compute_hydro();
  const ParticleData& out = sim->particles();
  const auto [h_lo, h_hi] = h_range(out);
  EXPECT_GE(h_hi / h_lo, 1e4) << "the set must span four decades in H";
  const ReferenceDifferences d = compare_with_brute_force(scheme, out, ic, box, es.smoothing);
  std::cout << "H from " << h_lo << " to " << h_hi << " (ratio " << h_hi / h_lo << "), "
            << out.size() << " particles, " << sim->space().cells().size() << " cells, "
            << sim->space().task_cells().size() << " task cells, "
            << sim->space().interaction_count() << " cell interactions for " << d.force_pairs
            << " force pairs, " << sim->graph().tasks().size() << " tasks\n"
            << "engine - brute force: " << d.describe() << "\n";
  check_reference(d);
  // The graph follows the physical work: a big-H cell interacts with every small
  // cell its particles reach, and must (the force loop reaches max(H_i, H_j)), but
  // each cell interaction still carries many particle pairs (measured 16 at
  // cell_split_size 64; bound 4), so the task count stays below the pair count.
  EXPECT_LT(4 * sim->space().interaction_count(), d.force_pairs);

  // A few steps: no NaN, no hang; the block tree prunes (distances computed per
  // interacting pair: measured 4.3; bound 10), and the engine's state after the steps
  // (individual time steps, lazy drift, rebuilds) still equals the brute force at
  // the same positions.
  sim->start(true);
  LoopCounts work;
  for (int s = 0; s < 10; ++s) work += sim->step().counts;
  const double pruning = double(work.candidates) / double(work.interactions);
  std::cout << "10 steps: " << work.candidates << " distances for " << work.interactions
            << " pairs (ratio " << pruning << ")\n";
  EXPECT_LT(pruning, 10.0);
  const ParticleData now = sim->synchronised_state(sim->time());
  ASSERT_TRUE(all_finite(now, 2));
  const auto [h_lo2, h_hi2] = h_range(now);
  EXPECT_GE(h_hi2 / h_lo2, 1e4);
  const ReferenceDifferences d2 = compare_with_brute_force(scheme, now, now, box, es.smoothing);
  std::cout << "after " << sim->steps_done() << " steps (t = " << sim->time()
            << "): engine - brute force: " << d2.describe() << "\n";
  check_reference(d2);
}

}  // namespace
}  // namespace sphs

// Long versions of the geometry-extreme tests (ctest label stability):
//  * the Gresho vortex at 64^2 to t = 0.5, as an isolated patch both 1e6 from the
//    origin of a huge periodic box AND moving at 100 sound speeds, against the
//    centred resting run;
//  * smoothing lengths over four decades in 3D (a nested lattice, 4040 particles),
//    engine == brute force before and after a few steps.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "h_range.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "kernels/kernel.hpp"
#include "offset_boost.hpp"

namespace sphs {
namespace {

using namespace geometry_test;

TEST(GeometryStability, GreshoPatchNearAMillionAtHundredSoundSpeeds) {
  constexpr int side = 64;
  constexpr double t_end = 0.5, offset = 1.0e6;
  Problem centred = gresho_problem(side, t_end);
  centred.ic.box.periodic = false;
  centred.ic.box.size = {3.0, 3.0, 1.0};
  for (std::size_t i = 0; i < centred.ic.gas.size(); ++i)
    for (int d = 0; d < 2; ++d) centred.ic.gas.at(Field::position, i, d) += 1.0;
  const double v_bulk = 100.0 * max_sound_speed(centred);
  const std::array<double, 3> v{v_bulk * std::cos(0.3), v_bulk * std::sin(0.3), 0.0};
  Problem far = centred;
  far.ic.box.periodic = true;
  far.ic.box.size = {2.0 * offset + 3.0, 2.0 * offset + 3.0, 1.0};
  for (std::size_t i = 0; i < far.ic.gas.size(); ++i)
    for (int d = 0; d < 2; ++d) {
      far.ic.gas.at(Field::position, i, d) += offset;
      far.ic.gas.at(Field::velocity, i, d) += v[d];
    }
  prepare(centred);
  prepare(far);

  RunInfo info_c, info_f;
  const ParticleData a = run_to_end(centred.choice, centred.ic, centred.settings, info_c);
  const ParticleData b = run_to_end(far.choice, far.ic, far.settings, info_f);
  ASSERT_TRUE(all_finite(a, 2));
  ASSERT_TRUE(all_finite(b, 2));
  const Differences d = compare_moved(a, b, far.ic.box, {offset, offset, 0}, v, t_end, 2,
                                      1.0 / side, /*v_scale=*/1.0);
  std::cout << "centred: " << describe(info_c) << "\nfar and boosted: " << describe(info_f)
            << "\ndifference: " << describe(d) << "\n";
  EXPECT_EQ(info_f.steps, info_c.steps);
  EXPECT_LT(d.position, 1e-4);
  EXPECT_LT(d.velocity, 1e-4);
  EXPECT_LT(d.density, 1e-4);
  EXPECT_LT(d.pressure, 1e-4);
  EXPECT_LT(d.entropy, 1e-4);
  EXPECT_LT(d.smoothing, 1e-4);
  EXPECT_LT(d.acceleration, 1e-4);
}

// 8 levels with f = 4 (s_0 / s_7 = 16384), 8^3 points per level minus the inner
// 2^3, sphs/hoct4 with 442 neighbours.
TEST(GeometryStability, FourDecadesInThreeDimensionsEqualBruteForceAndStep) {
  using Scheme = SphsScheme<3, Hoct4Kernel>;
  const SchemeChoice choice = choice_of(3, "sphs", "hoct4", 5.0 / 3.0);
  const Scheme scheme(choice.sphs, choice.eos);
  NestedLattice g;
  g.dim = 3;
  g.levels = 8;
  g.per_side = 8;
  g.factor = 4.0;
  const double ngb = Hoct4Kernel::recommended_neighbours<3>();
  ParticleData ic = nested_lattice(g, scheme_fields(choice), choice.eos.gamma, ngb);
  add_velocity_noise(ic, 3, choice.eos, ngb, 0.01, 9u);
  const Box box{3, {g.box, g.box, g.box}, true};

  EngineSettings es;
  es.threads = 2;
  es.smoothing.neighbours = ngb;
  es.smoothing.tolerance = 1e-13;
  es.smoothing.max_iterations = 100;
  es.space.cell_split_size = 64;
  es.space.block_size = 12;
  es.time.time_end = 1.0;
  es.time.dt_max = 1e-2;
  es.time.dt_min = 1e-14;

  auto sim = make_simulation(choice, ic, box, es);
  sim->compute_hydro();
  const ParticleData& out = sim->particles();
  const auto [h_lo, h_hi] = h_range(out);
  EXPECT_GE(h_hi / h_lo, 1e4);
  const ReferenceDifferences d = compare_with_brute_force(scheme, out, ic, box, es.smoothing);
  std::cout << "H from " << h_lo << " to " << h_hi << " (ratio " << h_hi / h_lo << "), "
            << out.size() << " particles, " << sim->space().cells().size() << " cells, "
            << sim->space().task_cells().size() << " task cells, "
            << sim->space().interaction_count() << " cell interactions for " << d.force_pairs
            << " force pairs, " << sim->graph().tasks().size() << " tasks\n"
            << "engine - brute force: " << d.describe() << "\n";
  check_reference(d);
  EXPECT_LT(4 * sim->space().interaction_count(), d.force_pairs);  // as in the 2D test

  sim->start(true);
  LoopCounts work;
  for (int s = 0; s < 10; ++s) work += sim->step().counts;
  const double pruning = double(work.candidates) / double(work.interactions);
  std::cout << "10 steps: " << work.candidates << " distances for " << work.interactions
            << " pairs (ratio " << pruning << ")\n";
  EXPECT_LT(pruning, 10.0);
  const ParticleData now = sim->synchronised_state(sim->time());
  ASSERT_TRUE(all_finite(now, 3));
  const auto [h_lo2, h_hi2] = h_range(now);
  EXPECT_GE(h_hi2 / h_lo2, 1e4);
  const ReferenceDifferences d2 = compare_with_brute_force(scheme, now, now, box, es.smoothing);
  std::cout << "after " << sim->steps_done() << " steps (t = " << sim->time()
            << "): engine - brute force: " << d2.describe() << "\n";
  check_reference(d2);
}

}  // namespace
}  // namespace sphs

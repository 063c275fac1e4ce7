// Canonical order and species through the whole engine.
//
// Every sum is taken in an order that depends only on the particle set and the
// parameters (space.hpp "Canonical order"): the same initial conditions in another
// particle order, and a run continued from a checkpoint taken after rebuilds, give
// bitwise the same particles and snapshots. Dark matter without gravity moves
// ballistically beside the gas, and a run without gas has no hydro tasks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "bitwise_equal.hpp"
#include "engine_test_util.hpp"
#include "memory_archive.hpp"
#include "task_graph.hpp"
#include "timeline/time_line.hpp"

namespace sphs {
namespace {

using test::Layout;

SchemeChoice choice_of(int dim, const char* scheme) {
  return test::scheme_choice(dim, scheme, "cubic");
}
EngineSettings settings_for(int threads) {
  return test::small_run_settings(threads, 30);
}

// Clustered gas with strong random velocities: several time bins, rebuilds.
ParticleData streaming_gas(const SchemeChoice& c, unsigned seed) {
  ParticleData ic =
      test::make_particles(3, 800, Layout::clustered, scheme_fields(c), true, seed, 30);
  for (std::size_t i = 0; i < ic.size(); ++i)
    for (int d = 0; d < 3; ++d) ic.at(Field::velocity, i, d) *= 10.0;
  return ic;
}

ParticleData shuffled(const ParticleData& p, unsigned seed) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  ParticleData out = p;
  out.permute(order);
  return out;
}

// n dark matter particles spread over the unit box with random velocities.
ParticleData dark_matter(std::size_t n, unsigned seed) {
  return test::random_dark_matter(n, seed, 100000);
}

void run_steps(Simulation& sim, int steps) {
  for (int s = 0; s < steps && !sim.finished(); ++s) sim.step();
}

TEST(CanonicalOrder, ShuffledInitialConditionsGiveTheSameBits) {
  for (const char* scheme : {"classic", "sphs"}) {
    const SchemeChoice c = choice_of(3, scheme);
    const Box box = test::unit_box(3, true);
    const ParticleData ic = streaming_gas(c, 99u);
    auto a = make_simulation(c, ic, box, settings_for(2));
    auto b = make_simulation(c, shuffled(ic, 7u), box, settings_for(2));
    a->start(true);
    b->start(true);
    run_steps(*a, 25);
    run_steps(*b, 25);
    ASSERT_GE(a->rebuild_count(), 3u) << scheme << ": too few rebuilds to test the order";
    EXPECT_EQ(a->rebuild_count(), b->rebuild_count()) << scheme;
    test::expect_bitwise_equal(a->particle_set(), b->particle_set(), scheme);
    // The snapshots: every field consistent at one time.
    const double t = 0.5 * (a->time() + a->next_time());
    test::expect_bitwise_equal(a->synchronised_state(t), b->synchronised_state(t), scheme);
  }
}

// The checkpoint holds the space as it stands after the last rebuild: continuing from
// it, on another thread count, is the uninterrupted run bit for bit.
TEST(CanonicalOrder, RestartAfterRebuildsContinuesBitwise) {
  const SchemeChoice c = choice_of(3, "sphs");
  const Box box = test::unit_box(3, true);
  ParticleSet ic(streaming_gas(c, 5u));
  ic.dark_matter() = dark_matter(300, 6u);
  auto first = make_simulation(c, ic, box, settings_for(1));
  first->start(true);
  while (first->rebuild_count() < 3 || first->steps_done() < 8) first->step();
  test::MemoryWriter out;
  first->save_state(out);
  const long long at = first->steps_done();
  run_steps(*first, 15);
  auto second = make_simulation(c, ic, box, settings_for(2));
  test::MemoryReader in(out.bytes);
  second->restore_state(in);
  run_steps(*second, static_cast<int>(first->steps_done() - at));
  ASSERT_EQ(second->steps_done(), first->steps_done());
  EXPECT_GT(first->rebuild_count(), 3u);
  test::expect_bitwise_equal(first->particle_set(), second->particle_set(), "restarted");
  const double t = first->time();
  test::expect_bitwise_equal(first->synchronised_state(t), second->synchronised_state(t),
                             "restarted, snapshot");
}

// x = x0 + v (t - t0) exactly as the drift computes it: one factor per drift.
void expect_ballistic(const ParticleData& dm, const ParticleData& dm0, double t, const Box& box) {
  for (std::size_t i = 0; i < dm.size(); ++i) {
    const std::size_t k = static_cast<std::size_t>(dm.id()[i] - 100000);
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(dm.at(Field::velocity, i, d), dm0.at(Field::velocity, k, d));
      const double x0 = dm0.at(Field::position, k, d);
      const double dx = box.nearest(dm.at(Field::position, i, d) - x0, d);
      EXPECT_NEAR(dx, box.nearest(dm0.at(Field::velocity, k, d) * t, d), 1e-12);
    }
  }
}

TEST(Species, DarkMatterMovesBallisticallyBesideTheGas) {
  const SchemeChoice c = choice_of(3, "classic");
  const Box box = test::unit_box(3, true);
  ParticleData gas = test::make_particles(3, 800, Layout::random, scheme_fields(c), true, 11u, 30);
  for (std::size_t i = 0; i < gas.size(); ++i)
    for (int d = 0; d < 3; ++d) gas.at(Field::velocity, i, d) *= 10.0;
  const ParticleData dm0 = dark_matter(500, 12u);
  ParticleSet ic(gas);
  ic.dark_matter() = dm0;
  // A tight H tolerance: otherwise the H iteration's stopping point, which the
  // summation order can move, differs by up to the tolerance.
  EngineSettings es = settings_for(2);
  es.smoothing.tolerance = 1e-11;
  es.smoothing.max_iterations = 200;
  auto both = make_simulation(c, ic, box, es);
  auto alone = make_simulation(c, gas, box, es);
  both->start(true);
  alone->start(true);
  while (both->steps_done() < 20) both->step();
  while (alone->time() < both->time()) alone->step();
  ASSERT_EQ(alone->time(), both->time());
  both->drift_all_to(both->time());
  expect_ballistic(both->particle_set().dark_matter(), dm0, both->time(), box);
  // The gas does not see the dark matter: the same run up to the summation order the
  // shared tree gives.
  const auto index = test::index_by_id(alone->particles());
  const ParticleData& g = both->particles();
  const ParticleData& h = alone->particles();
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::size_t k = index[static_cast<std::size_t>(g.id()[i])];
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(g.at(Field::position, i, d), h.at(Field::position, k, d), 1e-11);
    EXPECT_NEAR(g.at(Field::entropy, i), h.at(Field::entropy, k), 1e-11);
  }
}

TEST(Species, DarkMatterOnlyRunHasNoHydroTasks) {
  const SchemeChoice c = choice_of(3, "sphs");
  const Box box = test::unit_box(3, true);
  const ParticleData dm0 = dark_matter(400, 21u);
  ParticleSet ic;
  ic.dark_matter() = dm0;
  auto sim = make_simulation(c, ic, box, settings_for(2));
  sim->start(true);
  EXPECT_EQ(sim->plan_modules(), std::vector<std::string>{"dark_matter"});
  EXPECT_EQ(sim->plan_task_types(),
            (std::vector<std::string>{"drift", "kick1", "kick2", "timestep"}));
  for (const Task& t : sim->graph().tasks()) {
    const std::string type(sim->task_names().type(t.type));
    EXPECT_TRUE(type == "drift" || type == "kick1" || type == "kick2" || type == "timestep")
        << type;
  }
  run_steps(*sim, 10);
  EXPECT_NEAR(sim->time(), 10 * settings_for(1).time.dt_max, 1e-15) << "steps of dt_max";
  sim->drift_all_to(sim->time());
  expect_ballistic(sim->particle_set().dark_matter(), dm0, sim->time(), box);
}

// The time line: the one place where integer intervals become times.
TEST(TimeLine, FactorsAndBins) {
  const TimeLine tl(0.5, 1.5, 1e-2, 40);
  EXPECT_EQ(tl.step_of_bin(0), integertime_t{1} << 40);
  EXPECT_EQ(tl.time_of(0), 0.5);
  EXPECT_DOUBLE_EQ(tl.time_of(tl.end()), 1.5);
  EXPECT_EQ(tl.ti_of(tl.time_of(12345)), 12345);
  const integertime_t step = tl.step_of_bin(3);
  EXPECT_DOUBLE_EQ(tl.drift_factor(0, step), 1e-2 / 8);
  EXPECT_DOUBLE_EQ(tl.kick_first_half(0, step) + tl.kick_second_half(0, step), 1e-2 / 8);
  EXPECT_DOUBLE_EQ(tl.opening_kick_excess(0, step, step / 2), 1e-2 / 32);
  // Longest step that fits dt, starting at one of its own synchronisation points.
  EXPECT_EQ(tl.bin_for_step(1.0, 0), 0);
  EXPECT_EQ(tl.bin_for_step(0.3e-2, 0), 2);
  EXPECT_EQ(tl.bin_for_step(1.0, tl.step_of_bin(2)), 2);
  EXPECT_THROW(TimeLine(0.0, 1.0, -1.0, 40), InputError);
}

// A run that is not a whole number of dt_max ends in a cascade of shorter steps: as many as
// remainder_steps() says, counted by taking the longest allowed step from the last whole
// dt_max to the end.
TEST(TimeLine, RemainderStepsAreTheLastCascade) {
  for (const double time_end : {1.0, 1.0227, 2.0454, 0.37}) {
    const TimeLine tl(0.0, time_end, 1e-2, 40);
    integertime_t ti = tl.end() / tl.step_of_bin(0) * tl.step_of_bin(0);
    int steps = 0;
    while (ti < tl.end()) {
      ti += tl.step_of_bin(tl.bin_for_step(1e-2, ti));
      ++steps;
    }
    EXPECT_EQ(ti, tl.end());
    EXPECT_EQ(steps, tl.remainder_steps()) << "time_end " << time_end;
  }
  EXPECT_EQ(TimeLine(0.0, 1.0, 1e-2, 40).remainder_steps(), 0);
  EXPECT_GT(TimeLine(0.0, 1.0227, 1e-2, 40).remainder_steps(), 4);
}

}  // namespace
}  // namespace sphs

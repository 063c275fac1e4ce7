// Engine behaviour over several steps: determinism across thread counts,
// overlap of density and force tasks (no barrier between loops), the plan's
// task types, the Saitoh & Makino wake-up, and rebuilds exactly when the
// criterion says.
#include <gtest/gtest.h>

#include "bitwise_equal.hpp"
#include "engine_test_util.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "modules/hydro/make_engine.hpp"
#include "task_graph.hpp"
#include "task_profile.hpp"

namespace sphs {
namespace {

using test::Layout;

// The id of the task type or subtype called `name` (-1: none).
int type_named(const TaskNames& names, const char* name) {
  for (std::size_t k = 0; k < names.types.size(); ++k)
    if (names.types[k] == name) return static_cast<int>(k);
  return -1;
}
int subtype_named(const TaskNames& names, const char* name) {
  for (std::size_t k = 0; k < names.subtypes.size(); ++k)
    if (names.subtypes[k] == name) return static_cast<int>(k);
  return -1;
}

SchemeChoice choice_of(int dim, const char* scheme, const char* kernel) {
  return test::scheme_choice(dim, scheme, kernel);
}
EngineSettings settings_for(int threads, int neighbours) {
  return test::small_run_settings(threads, neighbours);
}

ParticleData run_steps(const SchemeChoice& c, int threads, int steps, const ParticleData& ic,
                       const Box& box) {
  auto sim = make_simulation(c, ic, box, settings_for(threads, 30));
  sim->start(true);
  for (int s = 0; s < steps && !sim->finished(); ++s) sim->step();
  return sim->particles();
}

TEST(EngineDeterminism, TwentyStepsOneVersusTwoThreads) {
  for (const char* scheme : {"classic", "sphs"}) {
    const SchemeChoice c = choice_of(3, scheme, "cubic");
    const Box box = test::unit_box(3, true);
    ParticleData ic =
        test::make_particles(3, 800, Layout::clustered, scheme_fields(c), true, 99u, 30);
    // Strong random velocities so that several time bins are in use.
    for (std::size_t i = 0; i < ic.size(); ++i)
      for (int d = 0; d < 3; ++d) ic.at(Field::velocity, i, d) *= 10.0;
    const ParticleData one = run_steps(c, 1, 20, ic, box);
    const ParticleData two = run_steps(c, 2, 20, ic, box);
    test::expect_bitwise_equal(one, two, "1 against 2 threads");
  }
}

TEST(EngineGraph, DensityAndForceTasksOverlap) {
  const SchemeChoice c = choice_of(3, "classic", "cubic");
  const Box box = test::unit_box(3, true);
  ParticleData ic = test::make_particles(3, 4096, Layout::uniform, scheme_fields(c), true, 5u, 40);
  EngineSettings es = settings_for(2, 40);
  es.space.cell_split_size = 32;
  auto sim = make_simulation(c, ic, box, es);
  sim->start(true);
  const TaskNames& names = sim->task_names();
  const int self = type_named(names, "self"), pair = type_named(names, "pair");
  const int density = subtype_named(names, "density");
  bool overlap = false;
  for (int attempt = 0; attempt < 6 && !overlap; ++attempt) {
    TaskProfile profile;
    sim->set_profile(&profile);
    sim->compute_hydro();
    sim->set_profile(nullptr);
    const auto records = profile.records();
    std::vector<TaskRecord> dens, force;
    for (const TaskRecord& r : records) {
      if (r.type != self && r.type != pair) continue;
      (r.subtype == density ? dens : force).push_back(r);
    }
    ASSERT_FALSE(dens.empty());
    ASSERT_FALSE(force.empty());
    // Sweep: is some force task running while a density task of another cell runs?
    for (const TaskRecord& f : force) {
      for (const TaskRecord& d : dens)
        if (d.ci != f.ci && d.start_ns < f.end_ns && f.start_ns < d.end_ns &&
            d.thread != f.thread) {
          overlap = true;
          break;
        }
      if (overlap) break;
    }
  }
  EXPECT_TRUE(overlap) << "no force task ran while a density task of another cell was running";
}

TEST(EngineGraph, PlanHoldsOnlyTheNeededTaskTypes) {
  const Box box = test::unit_box(2, true);
  for (const char* scheme : {"classic", "osph", "sphs"}) {
    const SchemeChoice c = choice_of(2, scheme, "cubic");
    ParticleData ic = test::make_particles(2, 400, Layout::random, scheme_fields(c), true, 3u, 20);
    for (bool limiter : {true, false}) {
      EngineSettings es = settings_for(1, 20);
      es.time.limiter = limiter;
      auto sim = make_simulation(c, ic, box, es);
      sim->start(true);
      const TaskNames& names = sim->task_names();
      bool has_gradient = false, has_extra = false, has_limiter = false;
      for (const Task& t : sim->graph().tasks()) {
        has_gradient |= t.subtype == subtype_named(names, "gradient");
        has_extra |= t.type == type_named(names, "extra_ghost");
        has_limiter |= t.type == type_named(names, "limiter");
      }
      const bool want_gradient = std::string(scheme) == "sphs";
      EXPECT_EQ(has_gradient, want_gradient) << scheme;
      EXPECT_EQ(has_extra, want_gradient) << scheme;
      EXPECT_EQ(has_limiter, limiter) << scheme;
      const auto plan = sim->plan_task_types();
      EXPECT_EQ(std::count(plan.begin(), plan.end(), "gradient"), want_gradient ? 1 : 0);
      EXPECT_EQ(std::count(plan.begin(), plan.end(), "limiter"), limiter ? 1 : 0);
    }
  }
}

// A classic scheme whose time steps the test controls.
template <int Dim, class K>
class ControlledScheme : public ClassicScheme<Dim, K> {
 public:
  using ClassicScheme<Dim, K>::ClassicScheme;
  static inline double base_dt = 1e-2;
  static inline std::int64_t hot_id = -1;
  static inline double hot_fraction = 1.0;
  double timestep(const ParticleData& p, std::size_t i) const {
    return p.id()[i] == hot_id ? base_dt * hot_fraction : base_dt;
  }
};
using Controlled = ControlledScheme<2, CubicKernel>;

TEST(EngineLimiter, ShortStepWakesSleepingNeighboursWithinOneStep) {
  const Box box = test::unit_box(2, true);
  const EquationOfState eos = EquationOfState::ideal_gas(5.0 / 3.0);
  Controlled scheme(ClassicParameters{}, eos);
  ParticleData ic = test::make_particles(2, 900, Layout::uniform, scheme.fields(), true, 1u, 20);
  for (std::size_t i = 0; i < ic.size(); ++i)
    for (int d = 0; d < 3; ++d) ic.at(Field::velocity, i, d) = 0.0;
  Controlled::base_dt = 1e-2;
  Controlled::hot_id = 450;
  Controlled::hot_fraction = 0.5;  // bin 1 while the others sit on bin 0
  EngineSettings es = settings_for(2, 20);
  const auto engine = make_hydro_engine(scheme, ParticleSet(ic), box, es);
  Simulation& sim = *engine;
  sim.start(true);
  // Step 1 at dt_max / 2: only the hot particle is active. Its step now drops 64-fold.
  Controlled::hot_fraction = 0.5 / 64.0;
  sim.step();
  const ParticleData& p = sim.particles();
  std::size_t hot = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id()[i] == Controlled::hot_id) hot = i;
  const int hot_bin = p.time_bin()[hot];
  EXPECT_EQ(hot_bin, 7);
  int woken = 0, neighbours = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i == hot) continue;
    double r2 = 0.0;
    for (int d = 0; d < 2; ++d) {
      const double dx = box.nearest(p.at(Field::position, i, d) - p.at(Field::position, hot, d), d);
      r2 += dx * dx;
    }
    const double reach =
        std::max(p.at(Field::smoothing_length, i), p.at(Field::smoothing_length, hot));
    if (r2 >= reach * reach) {
      EXPECT_EQ(p.time_bin()[i], 0) << "a far particle was woken";
      continue;
    }
    ++neighbours;
    // Woken: bin within 2 of the hot particle, step ends at the next multiple of it.
    EXPECT_GE(p.time_bin()[i], hot_bin - 2) << "neighbour id " << p.id()[i] << " still asleep";
    EXPECT_EQ(p.wakeup()[i], 1);
    EXPECT_LE(p.ti_end()[i] - sim.ti_current(),
              integertime_t{1} << (es.time.max_bin - (hot_bin - 2)));
    woken += p.time_bin()[i] >= hot_bin - 2;
  }
  EXPECT_GT(neighbours, 5);
  EXPECT_EQ(woken, neighbours);
  // The woken particles become active at the end of their shortened step.
  const double t_wake = sim.time() + es.time.dt_max / 32.0;
  while (sim.next_time() < t_wake - 1e-15) sim.step();
  EXPECT_NEAR(sim.next_time(), t_wake, 1e-12);
}

TEST(EngineRebuild, RebuildsExactlyWhenParticlesPassTheMargin) {
  const Box box = test::unit_box(2, true);
  const EquationOfState eos = EquationOfState::ideal_gas(5.0 / 3.0);
  Controlled scheme(ClassicParameters{}, eos);
  ParticleData ic = test::make_particles(2, 900, Layout::uniform, scheme.fields(), true, 1u, 20);
  const double v = 0.3;
  for (std::size_t i = 0; i < ic.size(); ++i) {
    ic.at(Field::velocity, i, 0) = v;  // uniform bulk flow: no forces, H constant
    ic.at(Field::velocity, i, 1) = 0.0;
    ic.at(Field::entropy, i) = 1.0;
    ic.at(Field::mass, i) = 1.0 / 900.0;
  }
  Controlled::hot_id = -1;
  Controlled::base_dt = 1e-2;
  EngineSettings es = settings_for(2, 20);
  const auto engine = make_hydro_engine(scheme, ParticleSet(ic), box, es);
  Simulation& sim = *engine;
  sim.start(true);
  const std::size_t r0 = sim.rebuild_count();
  double margin = 1e300;
  for (const Cell& c : sim.space().cells())
    if (c.is_block() && c.count() > 0) margin = std::min(margin, c.drift_margin);
  double moved = 0.0;  // displacement since the last rebuild
  for (int s = 0; s < 40; ++s) {
    const std::size_t before = sim.rebuild_count();
    moved += v * (sim.next_time() - sim.time());
    const bool expect = moved > margin * (1.0 + 1e-12);
    sim.step();
    const bool rebuilt = sim.rebuild_count() > before;
    EXPECT_EQ(rebuilt, expect) << "step " << s + 1 << ": moved " << moved << " margin " << margin;
    if (rebuilt) {
      moved = 0.0;
      margin = 1e300;
      for (const Cell& c : sim.space().cells())
        if (c.is_block() && c.count() > 0) margin = std::min(margin, c.drift_margin);
    }
  }
  EXPECT_GT(sim.rebuild_count(), r0) << "the flow must trigger at least one rebuild";
}

}  // namespace
}  // namespace sphs

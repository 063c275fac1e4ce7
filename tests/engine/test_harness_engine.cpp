// The small-box harness through the engine (the loops evaluated through the
// real code path):
// SmallBox<Scheme, EngineEvaluator> runs density (H iteration), [gradient] and
// force through space, cells, task graph and scheduler. The worked example of
// tests/README.md through the engine, and engine == brute-force evaluator on
// the same boxes (classic/cubic 2D, sphs/hoct4 3D), matched by harness index.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "eos/equation_of_state.hpp"
#include "harness/small_box.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "kernels/kernel.hpp"
#include "runner/engine_evaluator.hpp"

namespace sphs {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// --- the README worked example, through the engine ----------------------------
TEST(HarnessEngine, PressureGradientOfASineWave) {
  using Scheme = ClassicScheme<2, CubicKernel>;
  const double P0 = 1.0, eps = 0.01, k = kTwoPi;

  SmallBox<Scheme, EngineEvaluator> box(
      Scheme(ClassicParameters{}, EquationOfState::ideal_gas(5.0 / 3.0)),
      Box{2, {1.0, 1.0, 1.0}, /*periodic=*/true});
  box.lattice(32)
      .set_density([](const Vec3&) { return 1.0; })
      .set_pressure([&](const Vec3& x) { return P0 * (1.0 + eps * std::sin(k * x[0])); })
      .set_velocity([](const Vec3&) {
        return Vec3{0.0, 0.0, 0.0};
      });
  box.step();  // one engine pass: density (with the H iteration) -> force

  double worst = 0.0;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double x = box.position(i)[0];
    const double expected = -P0 * eps * k * std::cos(k * x);
    worst = std::max(worst, std::abs(box.value(Field::acceleration, i, 0) - expected));
    EXPECT_NEAR(box.value(Field::acceleration, i, 1), 0.0, 1e-12);
  }
  // Same bound as the brute-force version (measured 0.6% of the amplitude): 3%.
  EXPECT_LT(worst, 0.03 * P0 * eps * k);
  EXPECT_NEAR(box.mass_weighted_sum(Field::acceleration, 0), 0.0, 1e-15);

  // The real graph ran: one pass (gradient()/force() reused it), many task cells,
  // particles sorted into cell order (so the by-id mapping back was exercised).
  const EnginePassReport& r = box.evaluator().last_pass();
  EXPECT_EQ(r.passes, 1);
  EXPECT_GT(r.task_cells, 1u);
  EXPECT_GT(r.tasks_run, 0);
  EXPECT_TRUE(r.reordered);
  EXPECT_EQ(r.threads, 1);
}

// --- engine == brute force ---------------------------------------------------------
// Tight H tolerance: the two paths sum in different orders, and with a loose
// tolerance a particle near the threshold stops one iteration earlier on one
// path (tests/engine/brute_force_check.hpp).
template <class Box_>
void tighten(Box_& b) {
  b.smoothing_length_settings().tolerance = 1e-13;
  b.smoothing_length_settings().max_iterations = 100;
}

// |a - b| <= rel |b| + 1e-11 max|b| per particle (rounding of a sum with
// cancellation is relative to the field's scale), as brute_force_check.hpp.
template <class A, class B>
void expect_same(const A& eng, const B& ref, Field f, int comps, double rel) {
  ASSERT_EQ(eng.size(), ref.size());
  if (!ref.particles().has(f)) return;
  for (int c = 0; c < comps; ++c) {
    double scale = 0.0;
    for (std::size_t i = 0; i < ref.size(); ++i)
      scale = std::max(scale, std::abs(ref.value(f, i, c)));
    int bad = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const double a = eng.value(f, i, c), b = ref.value(f, i, c);
      if (!(std::abs(a - b) <= rel * std::abs(b) + 1e-11 * scale) && bad++ < 3)
        ADD_FAILURE() << name_of(f) << "[" << c << "] of particle " << i << " (id "
                      << ref.particles().id()[i] << "): engine " << a << " brute force " << b;
    }
    EXPECT_EQ(bad, 0) << name_of(f) << "[" << c << "] differs for " << bad << " particles";
  }
}

template <class A, class B>
void expect_engine_equals_brute_force(const A& eng, const B& ref, bool gradient_scheme) {
  constexpr int Dim = A::Dim;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ASSERT_EQ(eng.particles().id()[i], ref.particles().id()[i]) << "harness order lost";
    for (int d = 0; d < Dim; ++d)
      ASSERT_EQ(eng.value(Field::position, i, d), ref.value(Field::position, i, d));
  }
  expect_same(eng, ref, Field::smoothing_length, 1, 1e-11);
  expect_same(eng, ref, Field::density, 1, 1e-10);
  expect_same(eng, ref, Field::pressure, 1, 1e-10);
  expect_same(eng, ref, Field::sound_speed, 1, 1e-10);
  expect_same(eng, ref, Field::acceleration, Dim, 1e-10);
  expect_same(eng, ref, Field::signal_velocity, 1, 1e-10);
  // SPHS: div v from the 10x10 quadratic fit amplifies summation-order rounding,
  // and so do the switch-driven dissipation rates (brute_force_check.hpp).
  const double fit = gradient_scheme ? 1e-6 : 1e-10;
  expect_same(eng, ref, Field::velocity_divergence, 1, fit);
  expect_same(eng, ref, Field::viscosity_alpha_local, 1, fit);
  expect_same(eng, ref, Field::entropy_rate, 1, fit);
  expect_same(eng, ref, Field::mass_rate, 1, fit);
}

// A perturbed lattice with a density and pressure gradient and a compressive,
// shearing velocity field (viscosity and the switches on), all periodic.
template <class B>
void set_up_flow(B& b, int n, std::uint64_t seed) {
  b.perturbed_lattice(n, 0.2, seed)
      .set_density([](const Vec3& x) { return 1.0 + 0.2 * std::sin(kTwoPi * x[0]); })
      .set_pressure([](const Vec3& x) { return 1.0 + 0.1 * std::cos(kTwoPi * x[1]); })
      .set_velocity([](const Vec3& x) {
        return Vec3{-0.3 * std::sin(kTwoPi * x[0]) + 0.1 * std::sin(kTwoPi * x[1]),
                    0.2 * std::cos(kTwoPi * x[0]), 0.1 * std::sin(kTwoPi * x[2])};
      });
  tighten(b);
}

TEST(HarnessEngine, ClassicCubic2DEqualsBruteForce) {
  using Scheme = ClassicScheme<2, CubicKernel>;
  const Scheme scheme(ClassicParameters{}, EquationOfState::ideal_gas(5.0 / 3.0));
  const Box box{2, {1.0, 1.0, 1.0}, true};
  SpaceSettings space;
  space.cell_split_size = 48;  // a real tree (brute_force_check.hpp)
  space.block_size = 8;

  SmallBox<Scheme> ref(scheme, box);
  SmallBox<Scheme, EngineEvaluator> eng(scheme, box, EngineEvaluator(1, space));
  set_up_flow(ref, 24, 7);
  set_up_flow(eng, 24, 7);
  ref.step();
  eng.step();
  expect_engine_equals_brute_force(eng, ref, false);
  EXPECT_EQ(eng.evaluator().last_pass().passes, 1);
  EXPECT_GT(eng.evaluator().last_pass().task_cells, 4u);
  EXPECT_TRUE(eng.evaluator().last_pass().reordered);

  // force() after a change of the velocities: the data no longer match the last
  // pass, so the engine re-runs it at fixed H (density-loop fields such as
  // div v and curl v re-evaluated, then force). The brute-force equivalent is
  // density() at fixed H (an infinite tolerance accepts the current H after one
  // evaluation, as the engine's fixed-H pass does) then force(). A stale engine
  // result (the accelerations of the old flow) would fail the comparison.
  auto swirl = [](const Vec3& x) {
    return Vec3{0.4 * std::sin(kTwoPi * x[1]), -0.4 * std::sin(kTwoPi * x[0]), 0.0};
  };
  const std::vector<double> H_before = ref.field(Field::smoothing_length);
  ref.set_velocity(swirl);
  eng.set_velocity(swirl);
  ref.smoothing_length_settings().tolerance = std::numeric_limits<double>::infinity();
  ref.density();
  ref.force();
  ASSERT_EQ(ref.field(Field::smoothing_length), H_before);
  eng.force();
  EXPECT_EQ(eng.evaluator().last_pass().passes, 2);
  EXPECT_TRUE(eng.evaluator().last_pass().fixed_h);
  expect_engine_equals_brute_force(eng, ref, false);

  // Thread count does not change the result: tasks writing one cell are chained
  // in a fixed order (engine_impl.hpp), so two threads give the same bits.
  SmallBox<Scheme, EngineEvaluator> two(scheme, box, EngineEvaluator(2, space));
  set_up_flow(two, 24, 7);
  two.step();
  two.set_velocity(swirl);
  two.force();
  EXPECT_EQ(two.evaluator().last_pass().passes, 2);
  EXPECT_EQ(two.evaluator().last_pass().threads, 2);
  for (Field f :
       {Field::density, Field::smoothing_length, Field::acceleration, Field::entropy_rate})
    for (int c = 0; c < (f == Field::acceleration ? 2 : 1); ++c)
      EXPECT_EQ(two.field(f, c), eng.field(f, c)) << name_of(f) << "[" << c << "]";
}

TEST(HarnessEngine, SphsHoct43DEqualsBruteForce) {
  using Scheme = SphsScheme<3, Hoct4Kernel>;
  const Scheme scheme(SphsParameters{}, EquationOfState::ideal_gas(5.0 / 3.0));
  const Box box{3, {1.0, 1.0, 1.0}, true};

  // 12^3 particles at HOCT4's 442 neighbours: H ~ 0.4 of the box, so the engine
  // has one top cell per dimension seen through its periodic images, split
  // into a tree of task cells (default cell_split_size 400).
  SmallBox<Scheme> ref(scheme, box);
  SmallBox<Scheme, EngineEvaluator> eng(scheme, box);
  set_up_flow(ref, 12, 11);
  set_up_flow(eng, 12, 11);
  ref.step();  // density -> gradient -> force
  eng.step();  // one engine pass
  expect_engine_equals_brute_force(eng, ref, true);
  EXPECT_EQ(eng.evaluator().last_pass().passes, 1);
  EXPECT_GT(eng.evaluator().last_pass().task_cells, 1u);
  EXPECT_TRUE(eng.evaluator().last_pass().reordered);
  // The flow does exercise the dissipation: the switch is on somewhere.
  const auto alpha = ref.field(Field::viscosity_alpha_local);
  EXPECT_GT(*std::max_element(alpha.begin(), alpha.end()), 0.0);
}

}  // namespace
}  // namespace sphs

// TimeIntegration:conservative_pairs (modules/hydro/conservative_pairs.hpp): with
// particles on several time bins, total momentum (and, in a multimass SPHS box, total
// mass) is conserved to round-off with the option on; with it off the same runs drift
// by many orders of magnitude more (so the checks can fail). Multimass momentum also
// on one common step, with or without the option (the kick's momentum rate,
// kick_drift.hpp). Also: the option keeps the run independent of the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include "bitwise_equal.hpp"
#include "engine_test_util.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "memory_archive.hpp"
#include "modules/hydro/make_engine.hpp"

namespace sphs {
namespace {

using test::Layout;

constexpr double dt_max = 2e-3;

// A scheme whose time step is the shorter of its Courant step and a rule's forced step.
template <class Base, class ForcedStep>
class ForcedSteps : public Base {
 public:
  using Base::Base;
  double timestep(const ParticleData& p, std::size_t i) const {
    return std::min(ForcedStep{}(p, i), double(Base::timestep(p, i)));
  }
};

// Three bins by the particle's id: id % 3 = 0, 1, 2 on dt_max, dt_max / 2, dt_max / 4 (a
// ratio of 4 between neighbours: the limiter wakes nobody), so every pair of bins meets.
struct ThreeBins {
  double operator()(const ParticleData& p, std::size_t i) const {
    return dt_max / double(1 << (p.id()[i] % 3));
  }
};
// Every particle on dt_max / 4 (shorter than the Courant step of all of them here).
struct OneBin {
  double operator()(const ParticleData&, std::size_t) const { return dt_max / 4.0; }
};
// dt_max / 8 in the bands 0 <= x < 1/4 and 1/2 <= x < 3/4, dt_max elsewhere (a ratio of
// 8, above the limiter's factor of 4). In a gas streaming along x the bands sweep through
// it, and a particle entering a short band wakes its long-step neighbours.
struct BandBins {
  double operator()(const ParticleData& p, std::size_t i) const {
    const double x = p.at(Field::position, i, 0);
    const bool short_band = static_cast<long>(std::floor(4.0 * (x - std::floor(x)))) % 2 == 0;
    return short_band ? dt_max / 8.0 : dt_max;
  }
};
using Classic3 = ForcedSteps<ClassicScheme<2, CubicKernel>, ThreeBins>;
using Sphs3 = ForcedSteps<SphsScheme<2, CubicKernel>, ThreeBins>;
using Sphs1 = ForcedSteps<SphsScheme<2, CubicKernel>, OneBin>;
using SphsBands = ForcedSteps<SphsScheme<2, CubicKernel>, BandBins>;

EngineSettings settings(int threads, bool conservative, bool limiter = true) {
  EngineSettings es;
  es.time.limiter = limiter;
  es.threads = threads;
  es.smoothing.neighbours = 20;
  es.smoothing.tolerance = 1e-6;
  es.space.cell_split_size = 64;
  es.space.block_size = 12;
  es.time.time_end = 0.04;
  es.time.dt_max = dt_max;
  es.time.dt_min = 1e-12;
  es.time.conservative_pairs = conservative;
  return es;
}

// A 2D periodic box, random positions, velocities, entropies and masses (up to 20% apart).
ParticleData initial_conditions(const FieldSet& fields) {
  ParticleData ic = test::make_particles(2, 900, Layout::random, fields, true, 7u, 20);
  for (std::size_t i = 0; i < ic.size(); ++i)
    for (int d = 0; d < 2; ++d) ic.at(Field::velocity, i, d) *= 3.0;
  return ic;
}

// The same, streaming along x at 3 on top: the BandBins bands sweep through the gas, so
// the limiter wakes particles.
ParticleData streaming_initial_conditions(const FieldSet& fields) {
  ParticleData ic = initial_conditions(fields);
  for (std::size_t i = 0; i < ic.size(); ++i) ic.at(Field::velocity, i, 0) += 3.0;
  return ic;
}

struct Totals {
  double momentum[2] = {0.0, 0.0};
  double momentum_scale = 0.0;  // sum_i m_i |v_i|
  double mass = 0.0;
  double energy = 0.0;  // kinetic + internal (gamma = 5/3, u = A rho^(gamma-1)/(gamma-1))
};
Totals totals(const ParticleData& p) {
  Totals t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = p.at(Field::mass, i);
    double v2 = 0.0;
    for (int d = 0; d < 2; ++d) {
      t.momentum[d] += m * p.at(Field::velocity, i, d);
      v2 += p.at(Field::velocity, i, d) * p.at(Field::velocity, i, d);
    }
    t.momentum_scale += m * std::sqrt(v2);
    t.mass += m;
    t.energy += m * (0.5 * v2 +
                     1.5 * p.at(Field::entropy, i) * std::pow(p.at(Field::density, i), 2.0 / 3.0));
  }
  return t;
}

struct Drift {
  double momentum = 0.0;  // |P_end - P_0| / sum m |v| at the start
  double mass = 0.0;      // |M_end - M_0| / M_0
  double energy = 0.0;    // (E_end - E_0) / E_0
  int bins = 0;           // time bins in use at the end
  int wakeups = 0;        // particles woken by the limiter (at least; modules/time_integration)
};

// Runs to time_end (every particle synchronised there) and measures the drift.
template <class Scheme>
Drift run(const Scheme& scheme, const ParticleData& ic, bool conservative, int threads = 1,
          bool limiter = true) {
  const Box box = test::unit_box(2, true);
  const auto engine =
      make_hydro_engine(scheme, ParticleSet(ic), box, settings(threads, conservative, limiter));
  Simulation& sim = *engine;
  sim.start(true);
  const Totals t0 = totals(sim.particles());
  Drift d;
  std::vector<char> woken(ic.size() + 1, 0);  // by id (1..n): flagged after the last step
  while (!sim.finished()) {
    sim.step();
    const ParticleData& q = sim.particles();
    for (std::size_t i = 0; i < q.size(); ++i) {
      char& w = woken[static_cast<std::size_t>(q.id()[i])];
      d.wakeups += q.wakeup()[i] != 0 && !w;
      w = q.wakeup()[i] != 0;
    }
  }
  const ParticleData& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(p.ti_end()[i], sim.ti_current()) << "not synchronised at the end";
  const Totals t1 = totals(p);
  d.momentum = std::hypot(t1.momentum[0] - t0.momentum[0], t1.momentum[1] - t0.momentum[1]) /
               t0.momentum_scale;
  d.mass = std::fabs(t1.mass - t0.mass) / t0.mass;
  d.energy = (t1.energy - t0.energy) / t0.energy;
  bool used[64] = {};
  for (std::size_t i = 0; i < p.size(); ++i) used[p.time_bin()[i]] = true;
  for (bool u : used) d.bins += u;
  return d;
}

void report(const char* what, const Drift& off, const Drift& on) {
  std::printf(
      "%s: momentum drift off %.2e on %.2e, mass drift off %.2e on %.2e, energy off %+.2e on "
      "%+.2e, %d bins\n",
      what, off.momentum, on.momentum, off.mass, on.mass, off.energy, on.energy, on.bins);
}

// A conserved quantity (Drift::momentum or Drift::mass) and its bound with the option on.
struct Conserved {
  double Drift::*drift;
  double bound;
};

// The run with the option off and on: every `conserved` below its bound with it on,
// and 1e3 times that with it off (else the test could not tell).
template <class Scheme>
void expect_conserved(const char* what, const Scheme& scheme,
                      std::initializer_list<Conserved> conserved) {
  const ParticleData ic = initial_conditions(scheme.fields());
  const Drift off = run(scheme, ic, false);
  const Drift on = run(scheme, ic, true);
  report(what, off, on);
  EXPECT_GE(on.bins, 3);
  for (const Conserved& c : conserved) {
    EXPECT_LT(on.*c.drift, c.bound) << "off: " << off.*c.drift;
    EXPECT_GT(off.*c.drift, 1e3 * on.*c.drift) << "the test would not see a drift";
  }
}

TEST(ConservativePairs, ClassicMomentumOnThreeBins) {
  const Classic3 scheme(ClassicParameters{}, EquationOfState::ideal_gas(5.0 / 3.0));
  expect_conserved("classic", scheme, {{&Drift::momentum, 1e-12}});
}

TEST(ConservativePairs, SphsMomentumOnThreeBins) {
  SphsParameters params;
  params.mass_dissipation = false;  // fixed masses (see the multimass test below)
  const Sphs3 scheme(params, EquationOfState::ideal_gas(5.0 / 3.0));
  expect_conserved("sphs", scheme, {{&Drift::momentum, 1e-12}});
}

// Mass and momentum: the kicks integrate d(m v)/dt formed with the predicted m, v the
// pair terms were formed with, and the reaction's impulses are momenta of that state
// (kick_drift.hpp); with the kick state m_full a + mdot v_full instead, 1.4e-5.
TEST(ConservativePairs, SphsMultimassMassAndMomentumOnThreeBins) {
  SphsParameters params;
  params.mass_dissipation = true;  // the masses differ by up to 20%: dm/dt != 0
  const Sphs3 scheme(params, EquationOfState::ideal_gas(5.0 / 3.0));
  expect_conserved("sphs multimass", scheme, {{&Drift::mass, 1e-14}, {&Drift::momentum, 1e-15}});
}

// One common step for everybody: every pair is integrated alike without the option, so
// multimass momentum is conserved to round-off either way (the kick alone; with
// m_full a + mdot v_full in the kick instead of the force time's m a + mdot v, 1.7e-5).
TEST(ConservativePairs, SphsMultimassMomentumOnOneBin) {
  SphsParameters params;
  params.mass_dissipation = true;
  const Sphs1 scheme(params, EquationOfState::ideal_gas(5.0 / 3.0));
  const ParticleData ic = initial_conditions(scheme.fields());
  const Drift off = run(scheme, ic, false);
  const Drift on = run(scheme, ic, true);
  report("sphs multimass, one bin", off, on);
  EXPECT_EQ(on.bins, 1);
  EXPECT_LT(off.momentum, 1e-15);
  EXPECT_LT(on.momentum, 1e-15);
}

// A limiter wake-up takes back part of a sleeping particle's opening kick after its
// partners received their share of its pairs; with the option the undo is given back at
// the shortened step's close and the pairs' share taken back pair by pair
// (modules/hydro/conservative_pairs.hpp). SPHS with fixed and with exchanged masses
// streaming through bands of bins: round-off with and without the limiter (a one-sided
// undo, as without the wake-up correction, leaves 3e-5 here).
template <class Scheme>
void check_wake_ups(const char* what, const Scheme& scheme) {
  const ParticleData ic = streaming_initial_conditions(scheme.fields());
  const Drift off = run(scheme, ic, false);
  const Drift on = run(scheme, ic, true);
  const Drift no_limiter = run(scheme, ic, true, 1, false);
  char label[96];
  std::snprintf(label, sizeof label, "%s, limiter (%d wake-ups)", what, on.wakeups);
  report(label, off, on);
  std::snprintf(label, sizeof label, "%s, no limiter", what);
  report(label, no_limiter, no_limiter);
  EXPECT_GT(on.wakeups, 0) << "no wake-up: the test measures nothing";
  EXPECT_LT(on.momentum, 1e-14);
  EXPECT_LT(on.mass, 1e-14);
  EXPECT_EQ(no_limiter.wakeups, 0);
  EXPECT_LT(no_limiter.momentum, 1e-14);
  EXPECT_LT(no_limiter.mass, 1e-14);
}

TEST(ConservativePairs, SphsLimiterWakeUpsConserve) {
  SphsParameters params;
  params.mass_dissipation = false;
  check_wake_ups("sphs", SphsBands(params, EquationOfState::ideal_gas(5.0 / 3.0)));
  params.mass_dissipation = true;
  check_wake_ups("sphs multimass", SphsBands(params, EquationOfState::ideal_gas(5.0 / 3.0)));
}

// A checkpoint taken while woken particles wait for the close of their shortened steps
// (their pair corrections pending: Field::wake_excess) continues bit for bit.
TEST(ConservativePairs, CheckpointWithPendingWakeUpsContinuesBitwise) {
  SphsParameters params;
  params.mass_dissipation = true;
  const SphsBands scheme(params, EquationOfState::ideal_gas(5.0 / 3.0));
  const ParticleData ic = streaming_initial_conditions(scheme.fields());
  const Box box = test::unit_box(2, true);
  const auto first_engine = make_hydro_engine(scheme, ParticleSet(ic), box, settings(1, true));
  Simulation& first = *first_engine;
  first.start(true);
  auto pending = [](const ParticleData& p) {
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) n += p.wakeup()[i] != 0;
    return n;
  };
  while (!first.finished() && pending(first.particles()) == 0) first.step();
  ASSERT_GT(pending(first.particles()), 0) << "no wake-up: the test checks nothing";
  test::MemoryWriter out;
  first.save_state(out);
  while (!first.finished()) first.step();
  const auto second_engine = make_hydro_engine(scheme, ParticleSet(ic), box, settings(1, true));
  Simulation& second = *second_engine;
  test::MemoryReader in(out.bytes);
  second.restore_state(in);
  while (!second.finished()) second.step();
  test::expect_bitwise_equal(first.particles(), second.particles(),
                             "restarted with pending wake-ups");
}

// `steps` steps (0: to the end) with 1 and with 2 threads give the same particles.
template <class Scheme>
void expect_thread_independent(const Scheme& scheme, const ParticleData& ic, int steps,
                               const char* what) {
  const Box box = test::unit_box(2, true);
  ParticleData out[2];
  for (int threads : {1, 2}) {
    const auto engine = make_hydro_engine(scheme, ParticleSet(ic), box, settings(threads, true));
    Simulation& sim = *engine;
    sim.start(true);
    for (int s = 0; (steps == 0 || s < steps) && !sim.finished(); ++s) sim.step();
    out[threads - 1] = sim.particles();
  }
  test::expect_bitwise_equal(out[0], out[1], what);
}

TEST(ConservativePairs, OneVersusTwoThreadsBitwise) {
  const Sphs3 scheme(SphsParameters{}, EquationOfState::ideal_gas(5.0 / 3.0));
  expect_thread_independent(scheme, initial_conditions(scheme.fields()), 12,
                            "three bins, 1 against 2 threads");
  // With wake-ups and their pair corrections (multimass).
  SphsParameters params;
  params.mass_dissipation = true;
  const SphsBands bands(params, EquationOfState::ideal_gas(5.0 / 3.0));
  expect_thread_independent(bands, streaming_initial_conditions(bands.fields()), 0,
                            "wake-ups, 1 against 2 threads");
}

}  // namespace
}  // namespace sphs

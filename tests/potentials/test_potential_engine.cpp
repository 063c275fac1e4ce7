// Through the engine: dark-matter test particles (no self-gravity) on circular orbits in
// each external potential keep their radii and energies over several orbits, and a run
// on 1 and 2 threads is bitwise identical.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "../engine/bitwise_equal.hpp"
#include "../engine/engine_test_util.hpp"
#include "../engine/gravity_test_util.hpp"
#include "potentials/external_potential.hpp"

namespace sphs {
namespace {

using potentials::ExternalPotential;
using potentials::Model;

const SchemeChoice kChoice = test::scheme_choice(3, "classic", "cubic");
constexpr double kSide = 20.0;
constexpr double kCentre = 10.0;

ExternalPotential model(Model m) {
  ExternalPotential p;
  p.model = m;
  p.centre = {kCentre, kCentre, kCentre};
  p.epsilon = 0.05;
  p.timestep_mult = 0.01;
  p.vrot = 1.0;
  p.gm = m == Model::hernquist ? 3.0 : 2.0;
  p.scale_length = m == Model::hernquist ? 0.7 : 0.4;
  p.concentration = 8.0;
  return p;
}

// n particles on circular orbits (of the softened potential) at radii in [0.5, 3], in
// random planes.
ParticleData circular_orbits(const ExternalPotential& p, std::size_t n) {
  ParticleData dm(n, collisionless_fields());
  std::mt19937_64 rng(7u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 0.5 + 2.5 * u(rng);
    const double ct = 2.0 * u(rng) - 1.0, st = std::sqrt(1.0 - ct * ct);
    const double ph = 2.0 * std::numbers::pi * u(rng);
    const std::array<double, 3> e{st * std::cos(ph), st * std::sin(ph), ct};
    // A unit vector perpendicular to e.
    std::array<double, 3> w{-e[1], e[0], 0.0};
    const double wn = std::hypot(w[0], w[1]);
    for (double& c : w) c /= wn;
    const std::array<double, 3> x{r * e[0], r * e[1], r * e[2]};
    const auto a = potentials::evaluate(p, x).acceleration;
    const double v = std::sqrt(r * std::hypot(a[0], a[1], a[2]));
    for (int d = 0; d < 3; ++d) {
      dm.at(Field::position, i, d) = kCentre + x[d];
      dm.at(Field::velocity, i, d) = v * w[d];
    }
    dm.at(Field::mass, i) = 1.0 / double(n);
    dm.id()[i] = static_cast<std::int64_t>(1 + i);
  }
  return dm;
}

double period_at(const ExternalPotential& p, double r) {
  return 2.0 * std::numbers::pi * r / potentials::circular_velocity(p, r);
}

EngineSettings run_settings(const ExternalPotential& p, int threads, double orbits) {
  EngineSettings es = test::small_run_settings(threads, 30);
  es.external_potential.physics = p;
  es.external_potential.section = "test";
  es.time.time_end = orbits * period_at(p, 3.0);
  es.time.dt_max = es.time.time_end / 64.0;
  return es;
}

struct OrbitErrors {
  double radius = 0.0, energy = 0.0;
};

OrbitErrors run_orbits(Model m, std::size_t n, double orbits) {
  const ExternalPotential p = model(m);
  const ParticleData ic = circular_orbits(p, n);
  ParticleSet set;
  set.dark_matter() = ic;
  auto sim = make_simulation(kChoice, set, test::closed_box(kSide), run_settings(p, 2, orbits));
  sim->start(true);
  EXPECT_EQ(sim->plan_modules(), (std::vector<std::string>{"dark_matter", "external_potential"}));
  const auto radius = [&](const ParticleData& q, std::size_t i) {
    return std::hypot(q.at(Field::position, i, 0) - kCentre, q.at(Field::position, i, 1) - kCentre,
                      q.at(Field::position, i, 2) - kCentre);
  };
  const auto energy = [&](const ParticleData& q, std::size_t i) {
    std::array<double, 3> dx{};
    double v2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      dx[d] = q.at(Field::position, i, d) - kCentre;
      v2 += q.at(Field::velocity, i, d) * q.at(Field::velocity, i, d);
    }
    return 0.5 * v2 + potentials::evaluate(p, dx).potential;
  };
  std::vector<double> r0(n + 1), e0(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::size_t>(ic.id()[i]);
    r0[id] = radius(ic, i);
    e0[id] = energy(ic, i);
  }
  OrbitErrors out;
  while (!sim->finished()) {
    sim->step();
    const ParticleData& q = sim->particle_set().dark_matter();
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.ti_drift()[i] != sim->ti_current()) continue;
      const auto id = static_cast<std::size_t>(q.id()[i]);
      out.radius = std::max(out.radius, std::abs(radius(q, i) / r0[id] - 1.0));
    }
  }
  const ParticleData& q = sim->particle_set().dark_matter();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto id = static_cast<std::size_t>(q.id()[i]);
    out.energy = std::max(out.energy, std::abs((energy(q, i) - e0[id]) / e0[id]));
  }
  return out;
}

TEST(ExternalPotentialEngine, CircularOrbitsKeepRadiusAndEnergy) {
  for (Model m : {Model::isothermal, Model::hernquist, Model::nfw}) {
    const OrbitErrors e = run_orbits(m, 64, 3.0);
    std::printf("model %d: max |r/r0 - 1| %.3g, max |dE/E| at the end %.3g\n", int(m), e.radius,
                e.energy);
    EXPECT_LT(e.radius, 3e-3) << int(m);
    EXPECT_LT(e.energy, 1e-5) << int(m);
  }
}

TEST(ExternalPotentialEngine, OneAndTwoThreadsBitwise) {
  const ExternalPotential p = model(Model::nfw);
  ParticleSet set;
  set.dark_matter() = circular_orbits(p, 400);
  ParticleSet out[2];
  for (int threads : {1, 2}) {
    auto sim =
        make_simulation(kChoice, set, test::closed_box(kSide), run_settings(p, threads, 0.5));
    sim->start(true);
    while (!sim->finished()) sim->step();
    out[threads - 1] = sim->particle_set();
  }
  test::expect_bitwise_equal(out[0], out[1], "1 vs 2 threads");
}

}  // namespace
}  // namespace sphs

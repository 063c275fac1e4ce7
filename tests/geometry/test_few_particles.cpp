// Fewer particles than one kernel's neighbour number in a periodic box:
// the support radius H then exceeds the box length L, and a particle's sums run
// over several periodic images of every particle, its own included. The engine
// counts them all: its interaction lists take every image shift out to
// ceil(reach / L) box lengths (engine/space/space.cpp). The reference is the
// brute force on the same particles tiled m times per dimension into a periodic
// box of side m L > H (the same periodic system, physics/reference/brute_force.hpp
// needs H < box side): the engine's fields must equal those of copy 0 there.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <string>

#include "geometry_util.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "kernels/kernel.hpp"

namespace sphs {
namespace {

using namespace geometry_test;

// side^dim particles on a randomly perturbed lattice of the unit periodic box,
// with varied masses, entropies and random velocities; H guessed from the mean
// number density.
ParticleData small_set(int dim, int side, const FieldSet& fields, double neighbours,
                       unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long long n = 1;
  for (int d = 0; d < dim; ++d) n *= side;
  ParticleData p(static_cast<std::size_t>(n), fields);
  const double ball = dim == 1 ? 2.0 : dim == 2 ? std::numbers::pi : 4.0 * std::numbers::pi / 3.0;
  const double H0 = std::pow(neighbours / (ball * static_cast<double>(n)), 1.0 / dim);
  for (long long k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    long long rest = k;
    for (int d = 0; d < dim; ++d) {
      const double cell = static_cast<double>(rest % side);
      rest /= side;
      p.at(Field::position, i, d) = (cell + 0.5 + 0.2 * u(rng)) / side;
      p.at(Field::velocity, i, d) = 0.1 * u(rng);
    }
    p.at(Field::mass, i) = (1.0 + 0.1 * u(rng)) / static_cast<double>(n);
    p.at(Field::entropy, i) = 1.0 + 0.1 * u(rng);
    p.at(Field::smoothing_length, i) = H0;
    p.id()[i] = k + 1;
  }
  return p;
}

// `copies` per dimension of p (positions wrapped into the unit box first); copy 0
// keeps the ids, copy c adds c N.
ParticleData tiled(const ParticleData& p, int dim, int copies) {
  const Box unit{dim, {1.0, 1.0, 1.0}, true};
  int total = 1;
  for (int d = 0; d < dim; ++d) total *= copies;
  const std::size_t n = p.size();
  ParticleData out(n * static_cast<std::size_t>(total), p.active_fields());
  for (int c = 0; c < total; ++c) {
    std::array<int, 3> shift{0, 0, 0};
    int rest = c;
    for (int d = 0; d < dim; ++d) {
      shift[d] = rest % copies;
      rest /= copies;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(c) * n + i;
      for (std::size_t f = 0; f < field_count; ++f) {
        const Field field = static_cast<Field>(f);
        if (!p.has(field) || is_particle_major(field) || kind_of(field) != FieldKind::real)
          continue;  // scratch, and the time line (set by the engine)
        for (int m = 0; m < components_of(field); ++m) out.at(field, k, m) = p.at(field, i, m);
      }
      for (int d = 0; d < dim; ++d)
        out.at(Field::position, k, d) = unit.wrap(p.at(Field::position, i, d), d) + shift[d];
      out.id()[k] = p.id()[i] + static_cast<std::int64_t>(c) * static_cast<std::int64_t>(n);
    }
  }
  return out;
}

struct Case {
  int dim, side;
  const char* scheme;
  const char* kernel;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scheme << "/" << c.kernel << " " << c.dim << "D, " << c.side << " per side";
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::string(c.scheme) + "_" + c.kernel + "_" + std::to_string(c.dim) + "d_" +
         std::to_string(c.side) + "_per_side";
}

class GeometryFewParticles : public ::testing::TestWithParam<Case> {};

template <class S>
void run_case(const Case& c) {
  constexpr int Dim = S::dimension;
  const SchemeChoice choice = choice_of(Dim, c.scheme, c.kernel, 5.0 / 3.0);
  const S scheme = [&] {
    if constexpr (S::needs_gradient_loop)
      return S(choice.sphs, choice.eos);
    else
      return S(choice.classic, choice.eos);
  }();
  const double ngb = S::Kernel::template recommended_neighbours<Dim>();
  const ParticleData ic = small_set(Dim, c.side, scheme.fields(), ngb, 11u + c.side);
  const Box box{Dim, {1.0, 1.0, 1.0}, true};

  const EngineSettings es = converged_settings(ngb, 1e-12);
  auto sim = make_simulation(choice, ic, box, es);
  sim->compute_hydro();
  const ParticleData& out = sim->particles();
  const auto [h_lo, h_hi] = h_range(out);
  // Fewer particles than neighbours: H beyond the box (the point of the test).
  EXPECT_LT(static_cast<double>(ic.size()), ngb);
  EXPECT_GT(h_lo, 1.0) << "H should exceed the box length L = 1";
  const int copies = static_cast<int>(std::floor(h_hi)) + 1;  // m L > H
  std::cout << ic.size() << " particles, " << ngb << " neighbours: H/L in [" << h_lo << ", " << h_hi
            << "], " << sim->space().interaction_count() << " image interactions; "
            << "reference: " << copies << "^" << Dim << " copies\n";

  const Box big{Dim, {double(copies), double(copies), double(copies)}, true};
  const ReferenceDifferences d =
      compare_with_brute_force(scheme, out, tiled(ic, Dim, copies), big, es.smoothing);
  std::cout << "engine - brute force: " << d.describe() << "\n";
  check_reference(d);

  // A few steps (positions cross the box edges: rebuilds wrap them); then the
  // engine's synchronised state against the reference at the same positions.
  sim->start(true);
  for (int s = 0; s < 5; ++s) sim->step();
  const ParticleData now = sim->synchronised_state(sim->time()).gas();
  ASSERT_TRUE(all_finite(now, Dim));
  const ReferenceDifferences d2 =
      compare_with_brute_force(scheme, now, tiled(now, Dim, copies), big, es.smoothing);
  std::cout << "after " << sim->steps_done() << " steps: " << d2.describe() << "\n";
  check_reference(d2);
}

TEST_P(GeometryFewParticles, EveryPeriodicImageIsCounted) {
  const Case& c = GetParam();
  const std::string s = c.scheme, k = c.kernel;
  if (s == "sphs" && k == "hoct4") {
    if (c.dim == 1) run_case<SphsScheme<1, Hoct4Kernel>>(c);
    if (c.dim == 2) run_case<SphsScheme<2, Hoct4Kernel>>(c);
    if (c.dim == 3) run_case<SphsScheme<3, Hoct4Kernel>>(c);
  } else if (s == "classic" && k == "cubic" && c.dim == 3) {
    run_case<ClassicScheme<3, CubicKernel>>(c);
  } else {
    FAIL() << "no instantiation for this case";
  }
}

// HOCT4 wants 9.6 / 70.3 / 442 neighbours in 1D / 2D / 3D (docs/physics-decisions.md),
// cubic 48 in 3D: H/L ~ 2.4 (1D, 2 particles), 1.6 (2D, 9), 1.5 (3D, 27), 1.2 (3D, 64),
// 1.1 (cubic 3D, 8).
INSTANTIATE_TEST_SUITE_P(Geometry, GeometryFewParticles,
                         ::testing::Values(Case{1, 2, "sphs", "hoct4"}, Case{2, 3, "sphs", "hoct4"},
                                           Case{3, 3, "sphs", "hoct4"}, Case{3, 4, "sphs", "hoct4"},
                                           Case{3, 2, "classic", "cubic"}),
                         case_name);

}  // namespace
}  // namespace sphs

// "One full step of the engine equals the brute-force reference to rounding":
// density with the H iteration, [gradient], force through the task graph
// versus physics/reference/brute_force.hpp, matched by particle id.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "engine_test_util.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "hydro/osph/osph_scheme.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "kernels/kernel.hpp"
#include "reference/brute_force.hpp"

namespace sphs::test {

struct Case {
  std::string scheme, kernel;
  Layout layout;
  bool periodic;
};

inline std::string case_name(const Case& c) {
  return c.scheme + "_" + c.kernel + "_" + layout_name(c.layout) +
         (c.periodic ? "_periodic" : "_closed");
}

inline int neighbours_for(int dim) {
  return dim == 1 ? 6 : (dim == 2 ? 20 : 40);
}
inline std::size_t count_for(int dim, Layout l) {
  if (dim == 1) return 240;
  if (dim == 2) return l == Layout::uniform ? 576 : 600;
  return l == Layout::uniform ? 729 : 700;
}

template <class S>
void compare_with_brute_force(const S& scheme, const SchemeChoice& choice, const Case& c) {
  constexpr int Dim = S::dimension;
  const int ngb = neighbours_for(Dim);
  const Box box = unit_box(Dim, c.periodic);
  ParticleData p = make_particles(Dim, count_for(Dim, c.layout), c.layout, scheme.fields(),
                                  c.periodic, 1234u + Dim, ngb);
  SmoothingLengthSettings hs;
  hs.neighbours = ngb;
  hs.tolerance = 1e-13;  // H to rounding: both paths then agree to rounding
  hs.max_iterations = 100;
  ParticleData ref = p;
  brute_force_step<Dim>(scheme, ref, box, hs);

  EngineSettings es;
  es.smoothing = hs;
  es.space.cell_split_size = 48;  // a real tree even for a few hundred particles
  es.space.block_size = 8;
  es.threads = 2;
  auto sim = make_simulation(choice, p, box, es);
  sim->compute_hydro();
  const ParticleData& out = sim->particles();
  ASSERT_EQ(out.size(), ref.size());
  const auto at = index_by_id(ref);

  if (c.layout == Layout::clustered) {
    const double* H = ref.column(Field::smoothing_length);
    const auto [lo, hi] = std::minmax_element(H, H + ref.size());
    EXPECT_GT(*hi / *lo, 100.0) << "clustered set must span two decades in H";
  }
  ASSERT_GT(sim->space().task_cells().size(), 1u);

  auto check = [&](Field f, int comps, double rel) {
    if (!ref.has(f)) return;
    for (int k = 0; k < comps; ++k) {
      double scale = 0.0;
      for (std::size_t i = 0; i < ref.size(); ++i)
        scale = std::max(scale, std::abs(ref.at(f, i, k)));
      if (scale == 0.0) continue;
      int bad = 0;
      for (std::size_t i = 0; i < out.size(); ++i) {
        const std::size_t j = at[static_cast<std::size_t>(out.id()[i])];
        const double a = out.at(f, i, k), b = ref.at(f, j, k);
        // Relative to the value, plus rounding of the field's scale (sums with cancellation).
        const double tol = rel * std::abs(b) + 1e-11 * scale;
        if (!(std::abs(a - b) <= tol) && bad++ < 3)
          ADD_FAILURE() << name_of(f) << "[" << k << "] of id " << out.id()[i] << ": engine " << a
                        << " brute force " << b;
      }
      EXPECT_EQ(bad, 0) << name_of(f) << "[" << k << "] differs for " << bad << " particles";
    }
  };
  check(Field::smoothing_length, 1, 1e-11);
  check(Field::density, 1, 1e-11);
  check(Field::pressure, 1, 1e-11);
  check(Field::sound_speed, 1, 1e-11);
  check(Field::acceleration, Dim, 1e-10);
  check(Field::signal_velocity, 1, 1e-11);
  // SPHS takes div v from its quadratic fit (a 10x10 normal-equation solve,
  // physics.md 5.4), whose condition number (up to ~1e8 for random sets)
  // amplifies the summation-order rounding; so do the switch-driven entropy and
  // mass dissipation rates. Everything else agrees to rounding.
  const double fit = S::needs_gradient_loop ? 1e-6 : 1e-10;
  check(Field::velocity_divergence, 1, fit);
  check(Field::viscosity_alpha_local, 1, fit);
  check(Field::entropy_rate, 1, fit);
  check(Field::mass_rate, 1, fit);
}

template <int Dim>
void run_case(const Case& c) {
  SchemeChoice choice;
  choice.dimension = Dim;
  choice.scheme = c.scheme;
  choice.kernel = c.kernel;
  choice.eos = EquationOfState::ideal_gas(5.0 / 3.0);
  auto with_kernel = [&](auto tag) {
    using K = typename decltype(tag)::type;
    if (c.scheme == "classic")
      compare_with_brute_force(ClassicScheme<Dim, K>(choice.classic, choice.eos), choice, c);
    else if (c.scheme == "osph")
      compare_with_brute_force(OsphScheme<Dim, K>(choice.osph, choice.eos), choice, c);
    else
      compare_with_brute_force(SphsScheme<Dim, K>(choice.sphs, choice.eos), choice, c);
  };
  if (c.kernel == "cubic")
    with_kernel(std::type_identity<CubicKernel>{});
  else
    with_kernel(std::type_identity<Hoct4Kernel>{});
}

inline std::vector<Case> all_cases() {
  std::vector<Case> out;
  for (const char* s : {"classic", "osph", "sphs"})
    for (const char* k : {"cubic", "hoct4"})
      for (Layout l : {Layout::uniform, Layout::random, Layout::clustered})
        for (bool periodic : {true, false}) out.push_back({s, k, l, periodic});
  return out;
}

}  // namespace sphs::test

#define SPHS_BRUTE_FORCE_TESTS(DIM)                                                \
  class BruteForce##DIM##D : public ::testing::TestWithParam<sphs::test::Case> {}; \
  TEST_P(BruteForce##DIM##D, OneStepEqualsReference) {                             \
    sphs::test::run_case<DIM>(GetParam());                                         \
  }                                                                                \
  INSTANTIATE_TEST_SUITE_P(Engine, BruteForce##DIM##D,                             \
                           ::testing::ValuesIn(sphs::test::all_cases()),           \
                           [](const auto& info) { return sphs::test::case_name(info.param); })

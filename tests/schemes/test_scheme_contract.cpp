// The three schemes satisfy the HydroScheme contract for every kernel and
// dimension, and declare only the fields they need.
#include <gtest/gtest.h>

#include "hydro/scheme_concept.hpp"
#include "kernels/kernel_list.hpp"
#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

template <int Dim>
constexpr bool all_kernels_satisfy() {
  bool ok = true;
  for_each_kernel([&](auto tag) {
    using K = typename decltype(tag)::type;
    ok = ok && HydroScheme<ClassicScheme<Dim, K>> && HydroScheme<OsphScheme<Dim, K>> &&
         HydroScheme<SphsScheme<Dim, K>>;
  });
  return ok;
}
static_assert(HydroScheme<ClassicScheme<3, CubicKernel>>);
static_assert(HydroScheme<OsphScheme<2, Hoct4Kernel>>);
static_assert(HydroScheme<SphsScheme<1, WendlandC2Kernel>>);
static_assert(!ClassicScheme<3, CubicKernel>::needs_gradient_loop);
static_assert(!OsphScheme<3, CubicKernel>::needs_gradient_loop);
static_assert(SphsScheme<3, CubicKernel>::needs_gradient_loop);

TEST(SchemeContract, EveryKernelAndDimension) {
  EXPECT_TRUE(all_kernels_satisfy<1>());
  EXPECT_TRUE(all_kernels_satisfy<2>());
  EXPECT_TRUE(all_kernels_satisfy<3>());
  EXPECT_EQ((ClassicScheme<3, CubicKernel>::name), "classic");
}

}  // namespace
}  // namespace sphs

namespace sphs {
namespace {

TEST(SchemeContract, ClassicCarriesNoGradientFitFields) {
  const auto f = test::classic<3, CubicKernel>(true).fields();
  for (Field g : {Field::gradient_moments, Field::gradient_rhs, Field::velocity_gradient,
                  Field::grad_div_velocity})
    EXPECT_FALSE(f.contains(g)) << name_of(g);
  EXPECT_TRUE(f.contains(Field::grad_h_factor));
  const auto o = test::osph<3, CubicKernel>(true).fields();
  EXPECT_FALSE(o.contains(Field::gradient_moments));
  EXPECT_TRUE(o.contains(Field::pressure_weighted_sum));
  const auto s = test::sphs_scheme<3, Hoct4Kernel>(true).fields();
  EXPECT_TRUE(s.contains(Field::gradient_moments));
  EXPECT_TRUE(s.contains(Field::mass_rate));
  // SPHS carries grad-h fields only for the energy-consistent thermal equation (11.4).
  EXPECT_TRUE(s.contains(Field::grad_h_factor));
  SphsParameters paper;
  paper.energy_consistent = false;
  const SphsScheme<3, Hoct4Kernel> paper_scheme(paper, test::gas());
  EXPECT_FALSE(paper_scheme.fields().contains(Field::grad_h_factor));
}

}  // namespace
}  // namespace sphs

// The cell grid these tests run on (reference/cell_grid.hpp) and the
// brute-force reference (all pairs, every image) give the same loops up to
// summation order: the reference iterates H, the grid re-runs every loop at
// that H on a copy of the converged state, in the same particle order.
#include "reference/brute_force.hpp"

namespace sphs {
namespace {

template <class Scheme>
double grid_vs_brute_force(const Scheme& s, int n) {
  constexpr int Dim = Scheme::dimension;
  SmallBox<Scheme> ref(s, Box{Dim, {1.0, 1.0, 1.0}, true});  // BruteForceEvaluator
  ref.perturbed_lattice(n, 0.3, 51);
  test::randomise_state(ref.particles(), Dim, 1.0, 0.3, 1.0, 0.3, 52);
  test::set_alpha(ref.particles(), 1.0);
  ref.step();
  auto grid = test::unit_box(s);
  grid.from_particles(ref.particles());
  test::set_alpha(grid.particles(), 1.0);
  grid.density_at_fixed_h();
  grid.gradient();
  grid.force();
  double amax = 0, diff = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(grid.particles().id()[i], ref.particles().id()[i]);  // order restored
    for (int d = 0; d < Dim; ++d) {
      const double a = ref.value(Field::acceleration, i, d);
      amax = std::max(amax, std::fabs(a));
      diff = std::max(diff, std::fabs(a - grid.value(Field::acceleration, i, d)));
    }
  }
  return diff / amax;
}

TEST(SchemeContract, CellGridMatchesBruteForceReference) {
  EXPECT_LT(grid_vs_brute_force(test::classic<2, CubicKernel>(true), 20), 1e-12);
  EXPECT_LT(grid_vs_brute_force(test::sphs_scheme<2, Hoct4Kernel>(true), 24), 1e-12);
  EXPECT_LT(grid_vs_brute_force(test::osph<3, WendlandC2Kernel>(true), 10), 1e-12);
}

}  // namespace
}  // namespace sphs

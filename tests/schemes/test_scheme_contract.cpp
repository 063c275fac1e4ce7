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

// The test driver (cells + images) and the physics layer's brute-force reference
// (all pairs, every image) give the same loops up to summation order.
#include "reference/brute_force.hpp"

namespace sphs {
namespace {

template <int Dim, class Scheme>
double driver_vs_brute_force(const Scheme& s, int n) {
  test::SchemeBox tbox{Dim, 1.0, true};
  ParticleData p = tbox.lattice(s.fields(), n, 1.0, 0.3, 51);
  test::randomise_state(p, Dim, 1.0, 0.3, 1.0, 0.3, 52);
  const double NH = Scheme::Kernel::template recommended_neighbours<Dim>();
  test::set_uniform_support(p, Dim, NH, tbox.number_density(p.size()));
  test::set_alpha(p, 1.0);
  Box box;
  box.dimension = Dim;
  box.periodic = true;
  SmoothingLengthSettings settings;
  settings.neighbours = NH;
  settings.tolerance = 1e-6;
  ParticleData q = p;  // same initial state, H iterated by the reference
  brute_force_step<Dim>(s, q, box, settings);
  ParticleData r = q;  // converged H; the driver re-sorts its copy
  test::set_alpha(r, 1.0);
  test::CellDriver<Dim> driver(tbox, r);
  driver.density(s, 0.0);
  driver.gradient_and_force(s);
  std::vector<std::size_t> where(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) where[r.id()[k]] = k;
  double amax = 0, diff = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const std::size_t k = where[q.id()[i]];
    for (int d = 0; d < Dim; ++d) {
      amax = std::max(amax, std::fabs(q.at(Field::acceleration, i, d)));
      diff = std::max(diff,
                      std::fabs(q.at(Field::acceleration, i, d) - r.at(Field::acceleration, k, d)));
    }
  }
  return diff / amax;
}

TEST(SchemeContract, DriverMatchesBruteForceReference) {
  EXPECT_LT(driver_vs_brute_force<2>(test::classic<2, CubicKernel>(true), 20), 1e-12);
  EXPECT_LT(driver_vs_brute_force<2>(test::sphs_scheme<2, Hoct4Kernel>(true), 24), 1e-12);
  EXPECT_LT(driver_vs_brute_force<3>(test::osph<3, WendlandC2Kernel>(true), 10), 1e-12);
}

}  // namespace
}  // namespace sphs

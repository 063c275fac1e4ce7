// Density of a uniform lattice equals rho0 (physics.md 3.1, 3.4) for every
// scheme, every kernel and dimension, within a stated per-kernel tolerance.
//
// H is the support holding the kernel's recommended N_H at the lattice number
// density (no iteration), so the test measures the kernel's lattice sampling
// error. Tolerances (max |rho/rho0 - 1| over particles), set at ~2x the measured
// values printed by the test (table in docs/physics-decisions.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

#include "kernels/kernel_list.hpp"
#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

// Worst relative error measured by this test (printed), x ~2, per kernel and
// dimension (index Dim-1). HOCT4's linear core over-weights the self term, hence
// its larger lattice bias; the Wendland C2 bias is the one Dehnen & Aly (2012)
// correct for (physics.md 2.4).
double tolerance(std::string_view kernel, int dim) {
  struct Row {
    std::string_view name;
    double tol[3];
  };
  static constexpr Row rows[] = {
      {"cubic", {3e-4, 4e-3, 8e-3}},           {"quintic", {2e-5, 4e-5, 2e-4}},
      {"wendland_c2", {6e-3, 1.3e-2, 8e-3}},   {"wendland_c4", {1.3e-3, 2e-3, 1.3e-3}},
      {"wendland_c6", {1.3e-4, 2e-4, 1.2e-4}}, {"hoct4", {6.6e-2, 3.5e-2, 1.5e-2}},
  };
  for (const Row& r : rows)
    if (r.name == kernel) return r.tol[dim - 1];
  return 0.0;
}

template <class Scheme>
double lattice_density_error(const Scheme& scheme, int n) {
  auto box = test::unit_box(scheme);
  const double rho0 = 1.0;  // the lattice's masses: box volume / N
  box.lattice(n).set_entropy([](const Vec3&) { return 1.0; });
  box.density_at_fixed_h();  // H holds the recommended N_H at the lattice number density
  double err = 0.0;
  for (std::size_t i = 0; i < box.size(); ++i)
    err = std::max(err, std::fabs(box.value(Field::density, i) / rho0 - 1.0));
  return err;
}

template <int Dim>
void check_all(int n) {
  for_each_kernel([&](auto tag) {
    using K = typename decltype(tag)::type;
    const double e1 = lattice_density_error(test::classic<Dim, K>(true), n);
    const double e2 = lattice_density_error(test::osph<Dim, K>(true), n);
    const double e3 = lattice_density_error(test::sphs_scheme<Dim, K>(true), n);
    std::printf("lattice density %dD %-12s N_H=%6.1f  classic %.3e  osph %.3e  sphs %.3e\n", Dim,
                std::string(K::name).c_str(), K::template recommended_neighbours<Dim>(), e1, e2,
                e3);
    EXPECT_LT(e1, tolerance(K::name, Dim)) << K::name << " " << Dim << "D classic";
    EXPECT_LT(e2, tolerance(K::name, Dim)) << K::name << " " << Dim << "D osph";
    EXPECT_LT(e3, tolerance(K::name, Dim)) << K::name << " " << Dim << "D sphs";
    // The three schemes share the standard sum on a uniform-entropy lattice.
    EXPECT_NEAR(e1, e3, 1e-12);
  });
}

TEST(LatticeDensity, OneD) {
  check_all<1>(200);
}
TEST(LatticeDensity, TwoD) {
  check_all<2>(48);
}
TEST(LatticeDensity, ThreeD) {
  check_all<3>(16);
}

// OSPH weighted density (physics.md 3.4): across a contact discontinuity in
// pressure equilibrium (same lattice, mass and density 8x higher for x > 1/2,
// entropy A = P0 / rho^gamma), the weighted estimate gives a single-valued
// pressure P_i = P0 (sum_j V_j W_ij)^gamma, the standard density a pressure blip.
template <class K>
std::pair<double, double> contact_pressure_error(int n) {
  OsphParameters weighted, standard;
  standard.weighted_density = false;
  const OsphScheme<2, K> sw(weighted, test::gas()), ss(standard, test::gas());
  double err[2] = {0, 0};
  int k = 0;
  for (const auto* s : {&sw, &ss}) {
    auto box = test::unit_box(*s);
    const double P0 = 1.0, gamma = 5.0 / 3.0;
    // Two contacts in the periodic box.
    const auto dense = [](const Vec3& x) { return x[0] > 0.25 && x[0] < 0.75; };
    box.lattice(n)
        .set_density([&](const Vec3& x) { return dense(x) ? 8.0 : 1.0; })
        .set_entropy([&](const Vec3& x) { return P0 * std::pow(dense(x) ? 8.0 : 1.0, -gamma); });
    box.density_at_fixed_h();  // the recommended N_H at the lattice number density
    for (std::size_t i = 0; i < box.size(); ++i)
      err[k] = std::max(err[k], std::fabs(box.value(Field::pressure, i) / P0 - 1.0));
    ++k;
  }
  return {err[0], err[1]};
}

TEST(WeightedDensity, SingleValuedPressureAtContact) {
  for (auto [name, e] : {std::pair{"cubic", contact_pressure_error<CubicKernel>(48)},
                         std::pair{"hoct4", contact_pressure_error<Hoct4Kernel>(48)}}) {
    std::printf("contact 1:8, max |P/P0 - 1|: %s weighted %.2e, standard %.2e\n", name, e.first,
                e.second);
    EXPECT_LT(e.first, 0.06);  // ~gamma x the lattice density error of the kernel
    EXPECT_GT(e.second, 0.5);  // the blip the weighted density removes
  }
}

}  // namespace
}  // namespace sphs

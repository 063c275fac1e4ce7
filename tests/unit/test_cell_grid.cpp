// The cell-grid loops (reference/cell_grid.hpp) find exactly the brute force's
// pairs and images: periodic and closed boxes, non-cubic boxes, one or two cells
// per side, H grown past the cell side by the H iteration, particles outside a
// closed box. The density-only test scheme's "force" counts the pairs within
// max(H_i, H_j) per particle, so the two pair sets are compared exactly; sums
// differ only in summation order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>

#include "harness/small_box.hpp"
#include "kernels/kernel.hpp"
#include "particles/box.hpp"
#include "reference/brute_force.hpp"
#include "reference/cell_grid.hpp"
#include "support/density_only_scheme.hpp"
#include "support/errors.hpp"

namespace sphs {
namespace {

using testing::DensityOnlyScheme;

// N random particles in the box with random H in [h_lo, h_hi].
template <int Dim>
ParticleData random_particles(const Box& box, std::size_t N, double h_lo, double h_hi,
                              unsigned seed) {
  using Scheme = DensityOnlyScheme<Dim, CubicKernel, true>;
  SmallBox<Scheme> b(Scheme{}, box);
  b.random(N, seed);
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> u(h_lo, h_hi);
  for (std::size_t i = 0; i < N; ++i) b.particles().at(Field::smoothing_length, i) = u(rng);
  return b.particles();
}

// Force-loop pairs per particle and the loop counts, grid vs brute force.
template <int Dim>
void expect_same_pairs(ParticleData p, const Box& box) {
  const DensityOnlyScheme<Dim, CubicKernel> scheme;
  ParticleData q = p;
  const LoopCounts ref = brute_force_force<Dim>(scheme, p, box);
  const LoopCounts grid = cell_grid_force<Dim>(scheme, q, box);
  EXPECT_EQ(grid.interactions, ref.interactions);
  EXPECT_LE(grid.candidates, ref.candidates);
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(q.id()[i], p.id()[i]) << "particle order not restored";
    EXPECT_EQ(q.at(Field::signal_velocity, i), p.at(Field::signal_velocity, i)) << "particle " << i;
    for (int d = 0; d < Dim; ++d)
      scale = std::max(scale, std::abs(p.at(Field::acceleration, i, d)));
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < Dim; ++d)
      EXPECT_NEAR(q.at(Field::acceleration, i, d), p.at(Field::acceleration, i, d), 1e-12 * scale);
}

TEST(CellGrid, SamePairsAsBruteForce) {
  // Periodic 2D, H up to a quarter of the box: 5 cells per side.
  const Box sq{2, {1.0, 1.0, 1.0}, true};
  expect_same_pairs<2>(random_particles<2>(sq, 400, 0.05, 0.2, 3), sq);
  // Periodic, non-cubic 3D: 6 x 3 cells x one periodic cell (H < 0.3, side 0.5).
  const Box slab{3, {2.0, 1.0, 0.5}, true};
  expect_same_pairs<3>(random_particles<3>(slab, 600, 0.1, 0.3, 5), slab);
  // Periodic 1D with H ~ 0.4 L: two cells would fit, one is used with its images.
  const Box line{1, {1.0, 1.0, 1.0}, true};
  expect_same_pairs<1>(random_particles<1>(line, 30, 0.3, 0.45, 7), line);
  // Closed 2D box with two cells along y, and particles pushed out of the box
  // (as a drift may leave them): they sit in the edge cells.
  const Box closed{2, {1.0, 0.5, 1.0}, false};
  ParticleData p = random_particles<2>(closed, 300, 0.1, 0.25, 9);
  p.at(Field::position, 0, 0) = -0.07;
  p.at(Field::position, 1, 0) = 1.3;
  p.at(Field::position, 2, 1) = -0.2;
  p.at(Field::position, 3, 1) = 0.61;
  expect_same_pairs<2>(p, closed);
}

// Density with the H iteration from an H guess 3x too small: H grows past the
// cell side during the iteration (neighbour span 3 cells), with no re-sort.
TEST(CellGrid, DensityIterationFromASmallGuess) {
  using K = Hoct4Kernel;
  constexpr int Dim = 2;
  const DensityOnlyScheme<Dim, K, true> scheme;
  const Box box{Dim, {1.0, 1.0, 1.0}, true};
  ParticleData p = random_particles<Dim>(box, 500, 0.1, 0.1, 11);
  const double guess = smoothing_length_guess<Dim>(K::recommended_neighbours<Dim>(), 500.0);
  for (std::size_t i = 0; i < p.size(); ++i) p.at(Field::smoothing_length, i) = guess / 3.0;
  SmoothingLengthSettings s;
  s.neighbours = K::recommended_neighbours<Dim>();
  s.tolerance = 1e-10;  // both stop within ~1e-10 H of the root, whatever the rounding
  s.max_iterations = 60;
  ParticleData q = p;
  const BruteForceCounts ref = brute_force_step(scheme, p, box, s);
  const BruteForceCounts grid = [&] {
    BruteForceCounts c = cell_grid_density<Dim>(scheme, q, box, s);
    c.gradient = cell_grid_gradient<Dim>(scheme, q, box);
    c.force = cell_grid_force<Dim>(scheme, q, box);
    return c;
  }();
  EXPECT_GT(ref.density_passes, 2);                                // H really iterated
  EXPECT_LE(grid.density.candidates, ref.density.candidates / 4);  // and the grid pruned
  EXPECT_EQ(grid.force.interactions, ref.force.interactions);
  // The cells were sized for the start (side >= guess / 3); the converged H
  // spans more than two of them.
  const double side = 1.0 / std::floor(3.0 / guess);
  double h_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    h_max = std::max(h_max, p.at(Field::smoothing_length, i));
  EXPECT_GT(h_max, 2.0 * side);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(q.id()[i], p.id()[i]);
    const double H = p.at(Field::smoothing_length, i);
    EXPECT_NEAR(q.at(Field::smoothing_length, i), H, 1e-9 * H);
    EXPECT_NEAR(q.at(Field::density, i), p.at(Field::density, i), 1e-8 * p.at(Field::density, i));
    EXPECT_NEAR(q.at(Field::balsara, i), p.at(Field::balsara, i), 1e-8);  // Shepard sum ~1
  }
}

// The brute force's checks hold on the grid, and a RunError leaves the
// caller's particle order.
TEST(CellGrid, ThrowsLikeTheBruteForceAndRestoresTheOrder) {
  using K = CubicKernel;
  const Box box{2, {1.0, 1.0, 1.0}, true};
  ParticleData p = random_particles<2>(box, 4, 0.3, 0.3, 13);  // 4 particles, 15 neighbours
  const ParticleData before = p;
  SmoothingLengthSettings s;
  s.neighbours = K::recommended_neighbours<2>();
  try {
    cell_grid_density<2>(DensityOnlyScheme<2, K>{}, p, box, s);
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("needs H < L"), std::string::npos) << e.what();
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id()[i], before.id()[i]);
    EXPECT_EQ(p.at(Field::position, i, 0), before.at(Field::position, i, 0));
  }
  p.at(Field::position, 0, 0) = 1.5;  // outside the periodic box
  EXPECT_THROW(cell_grid_force<2>(DensityOnlyScheme<2, K>{}, p, box), RunError);
}

}  // namespace
}  // namespace sphs

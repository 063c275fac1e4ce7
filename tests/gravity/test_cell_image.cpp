// The periodic image of a cell pair (physics/gravity/cell_image.hpp, docs/gravity.md
// "Periodic images of cells"): the nearest image of the centres; unique exactly when
// every pair of points in the two spheres has its nearest image there; and the
// distance minus the radii bounds every pair's nearest-image distance either way.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <tuple>

#include "gravity/cell_image.hpp"

namespace sphs::gravity {
namespace {

using Point = std::array<double, 3>;

double nearest_distance(const Point& a, const Point& b, double L) {
  double d2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double dx = a[d] - b[d] - L * std::round((a[d] - b[d]) / L);
    d2 += dx * dx;
  }
  return std::sqrt(d2);
}

TEST(CellImage, NearestImageOfTheCentres) {
  const CellImage open = nearest_cell_image({0.1, 0.2, 0.3}, {0.9, 0.2, 0.3}, 0.1, 0.1, 0.0);
  EXPECT_EQ(open.shift, (Point{0.0, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(open.distance, 0.8);
  EXPECT_TRUE(open.unique);
  // In the unit box the source at x = 0.9 is seen at -0.1: shift -1.
  const CellImage near = nearest_cell_image({0.1, 0.2, 0.3}, {0.9, 0.2, 0.3}, 0.1, 0.1, 1.0);
  EXPECT_EQ(near.shift, (Point{-1.0, 0.0, 0.0}));
  EXPECT_NEAR(near.distance, 0.2, 1e-15);
  EXPECT_TRUE(near.unique);  // 0.2 + 0.1 + 0.1 < 1/2
  // Two top cells per side: a neighbour's centre at L/2, on both sides at once.
  const CellImage half = nearest_cell_image({0.25, 0.25, 0.25}, {0.75, 0.25, 0.25}, 0.1, 0.1, 1.0);
  EXPECT_NEAR(half.distance, 0.5, 1e-15);
  EXPECT_FALSE(half.unique);
  // A cell as wide as the box is its own image's neighbour.
  EXPECT_FALSE(nearest_cell_image({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 0.3, 0.3, 1.0).unique);
  EXPECT_TRUE(nearest_cell_image({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 0.2, 0.2, 1.0).unique);
}

// Random sphere pairs in the unit box, random points in them: a unique image is every
// pair's nearest (the separation through it is the nearest-image one), and
// distance - rho_a - rho_b never exceeds a pair's nearest-image distance.
TEST(CellImage, UniqueMeansEveryPairAndTheGapBoundsEveryPair) {
  std::mt19937_64 rng(11u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int unique = 0, ambiguous = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double rho_a = 0.3 * u(rng), rho_b = 0.3 * u(rng);
    const Point za{u(rng), u(rng), u(rng)}, zb{u(rng), u(rng), u(rng)};
    const CellImage image = nearest_cell_image(za, zb, rho_a, rho_b, 1.0);
    (image.unique ? unique : ambiguous)++;
    for (int k = 0; k < 20; ++k) {
      Point a, b;
      // Points on the spheres' surfaces, where the bounds are tightest.
      for (const auto& [p, z, rho] : {std::tuple{&a, &za, rho_a}, std::tuple{&b, &zb, rho_b}}) {
        Point v{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
        const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (int d = 0; d < 3; ++d) (*p)[d] = (*z)[d] + rho * v[d] / norm;
      }
      const double nearest = nearest_distance(a, b, 1.0);
      EXPECT_LE(image.distance - rho_a - rho_b, nearest + 1e-12) << trial;
      if (!image.unique) continue;
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d) d2 += std::pow(a[d] - b[d] - image.shift[d], 2);
      EXPECT_NEAR(std::sqrt(d2), nearest, 1e-12) << trial;
    }
  }
  EXPECT_GT(unique, 100);
  EXPECT_GT(ambiguous, 100);
}

}  // namespace
}  // namespace sphs::gravity

// Particle positions for the small-box harness (small_box.hpp): lattices,
// perturbed lattices and random sets inside a Box. Plain functions of the box
// (its dimension read at run time), so a test that builds boxes for many
// schemes compiles them once.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "particles/box.hpp"

namespace sphs {

using Vec3 = std::array<double, 3>;

namespace particle_sets {

// Coordinate x along d moved into the box: wrapped if periodic, else clamped
// to [0, L).
inline double place(const Box& box, double x, int d) {
  if (box.periodic) return box.wrap(x, d);
  const double L = box.size[d];
  return x < 0.0 ? 0.0 : (x >= L ? std::nextafter(L, 0.0) : x);
}

// n^dim sites of a simple cubic lattice, cell-centred (spacing L_d / n), every
// coordinate displaced by a uniform random amount in [-amplitude, +amplitude]
// x spacing (none when amplitude = 0), then placed in the box.
inline std::vector<Vec3> perturbed_lattice(const Box& box, int n, double amplitude,
                                           std::uint64_t seed) {
  std::size_t N = 1;
  for (int d = 0; d < box.dimension; ++d) N *= static_cast<std::size_t>(n);
  std::vector<Vec3> x(N, Vec3{0.0, 0.0, 0.0});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (std::size_t k = 0; k < N; ++k) {
    std::size_t code = k;
    for (int d = 0; d < box.dimension; ++d) {
      const double dx = box.size[d] / n;
      const double shift = amplitude > 0.0 ? u(rng) : 0.0;
      x[k][d] = place(box, (static_cast<double>(code % n) + 0.5 + shift) * dx, d);
      code /= n;
    }
  }
  return x;
}

// N points uniformly at random in the box.
inline std::vector<Vec3> random(const Box& box, std::size_t N, std::uint64_t seed) {
  std::vector<Vec3> x(N, Vec3{0.0, 0.0, 0.0});
  std::mt19937_64 rng(seed);
  for (std::size_t k = 0; k < N; ++k)
    for (int d = 0; d < box.dimension; ++d)
      x[k][d] = place(box, std::uniform_real_distribution<double>(0.0, box.size[d])(rng), d);
  return x;
}

}  // namespace particle_sets
}  // namespace sphs

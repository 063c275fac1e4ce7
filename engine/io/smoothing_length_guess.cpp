// Initial smoothing-length guess from a grid count of the local number density.
// The solver (physics/smoothing_length) iterates from it, so a rough value is
// enough; what matters is that it is O(1) right in dense and sparse regions.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "io/initial_conditions.hpp"

namespace sphs {
namespace {

// Volume of the unit ball in D dimensions (N_H = V_D H^D n).
double unit_ball_volume(int dim) {
  return dim == 1 ? 2.0 : dim == 2 ? std::numbers::pi : 4.0 * std::numbers::pi / 3.0;
}

}  // namespace

void guess_smoothing_lengths(ParticleData& gas, const Box& box, double target_neighbours) {
  const std::size_t n = gas.size();
  if (n == 0) return;
  gas.activate(FieldSet{Field::smoothing_length});
  double* H = gas.column(Field::smoothing_length);
  bool any_missing = false;
  for (std::size_t i = 0; i < n; ++i) any_missing = any_missing || !(H[i] > 0);
  if (!any_missing) return;

  const int dim = box.dimension;
  // The grid spans the particles' bounding box, not the whole box: an isolated
  // structure in a huge box (unit-size structure at coordinates ~1e6) would
  // otherwise fall into one grid cell, get H ~ the box size, and the first density
  // pass would be O(N^2). Along a periodic dimension where the particles span more
  // than half the side (they fill the box, or a structure wraps across its edge),
  // and along one where they all share one coordinate, the whole side is kept (and
  // wrapped if periodic) as before.
  std::array<double, 3> lo{0, 0, 0}, extent{1, 1, 1};
  std::array<bool, 3> wrap{false, false, false};
  for (int d = 0; d < dim; ++d) {
    const double* x = gas.column(Field::position, d);
    const auto [x_lo, x_hi] = std::minmax_element(x, x + n);
    const double span = *x_hi - *x_lo;
    if ((box.periodic && span > 0.5 * box.size[d]) || !(span > 0)) {
      extent[d] = box.size[d];
      wrap[d] = box.periodic;
    } else {
      lo[d] = *x_lo;
      extent[d] = span;
    }
  }
  double volume = 1.0;
  for (int d = 0; d < dim; ++d) volume *= extent[d];
  // Cells of side ~ the mean spacing times N_H^(1/D) hold ~N_H particles each, so the
  // 3^D block around a particle samples ~3^D N_H particles: a stable count.
  const double cell_target = std::pow(volume * std::max(target_neighbours, 1.0) / n, 1.0 / dim);
  std::array<long, 3> m{1, 1, 1};
  std::array<double, 3> width{1, 1, 1};
  for (int d = 0; d < dim; ++d) {
    // The tiny slack keeps exact ratios exact (lattice ICs: L / target = 40, not 39.999).
    m[d] = std::clamp<long>(static_cast<long>(extent[d] / cell_target * (1 + 1e-9)), 1, 256);
    width[d] = extent[d] / m[d];
  }
  auto cell_of = [&](std::size_t i, int d) {
    const long c =
        static_cast<long>(std::floor((gas.at(Field::position, i, d) - lo[d]) / width[d]));
    return std::clamp<long>(c, 0, m[d] - 1);
  };
  std::vector<long> count(static_cast<std::size_t>(m[0] * m[1] * m[2]), 0);
  auto flat = [&](long a, long b, long c) {
    return static_cast<std::size_t>((a * m[1] + b) * m[2] + c);
  };
  for (std::size_t i = 0; i < n; ++i) ++count[flat(cell_of(i, 0), cell_of(i, 1), cell_of(i, 2))];

  // Neighbour cell indices along one axis: c-1, c, c+1, wrapped if periodic,
  // clipped if closed, without repeats (small grids).
  auto around = [&](long c, int d) {
    std::vector<long> out;
    for (long o = -1; o <= 1; ++o) {
      if (d >= dim && o != 0) continue;
      long k = c + o;
      if (wrap[d]) k = ((k % m[d]) + m[d]) % m[d];
      if (k < 0 || k >= m[d]) continue;
      if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
    }
    return out;
  };
  const double cell_volume = volume / static_cast<double>(count.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (H[i] > 0) continue;
    long total = 0, cells = 0;
    for (long a : around(cell_of(i, 0), 0))
      for (long b : around(cell_of(i, 1), 1))
        for (long c : around(cell_of(i, 2), 2)) {
          total += count[flat(a, b, c)];
          ++cells;
        }
    const double number_density = total / (cells * cell_volume);
    H[i] = std::pow(target_neighbours / (unit_ball_volume(dim) * number_density), 1.0 / dim);
  }
}

}  // namespace sphs

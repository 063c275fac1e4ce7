// The near field: the softened (and, with a mesh, truncated) pull of a range of
// source particles on one sink, summed in source order (docs/gravity.md "Tree walk").
// The loop has no branch (the sink's pair with itself gets zero mass), so the
// compiler vectorises it over the sources.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "gravity/softening.hpp"

namespace sphs::gravity {

struct SinkSums {
  double ax = 0.0, ay = 0.0, az = 0.0, potential = 0.0;  // without G
};

// Sink at (xi, yi, zi) with softening eps_i, index `self` among the sources (or any
// index outside [begin, end)); sources [begin, end) of the columns. Periodic: nearest
// image in a cube of side L; Truncated: the short-range share for split scale r_s,
// nothing at r >= r_cut (docs/gravity.md "Periodic images of cells": a pair at
// exactly L/2 on an axis, whose nearest image is a tie, lies beyond r_cut < L/2).
template <bool Periodic, bool Truncated>
SinkSums p2p_gather(double xi, double yi, double zi, double eps_i, std::size_t self,
                    const double* x, const double* y, const double* z, const double* m,
                    const double* eps, std::size_t begin, std::size_t end, double L, double r_s,
                    double r_cut) {
  const double inv_L = 1.0 / L;
  const double r_cut2 = r_cut * r_cut;
  SinkSums s;
  double ax = 0.0, ay = 0.0, az = 0.0, pot = 0.0;
  for (std::size_t j = begin; j < end; ++j) {
    double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
    if constexpr (Periodic) {
      dx -= L * std::floor(dx * inv_L + 0.5);
      dy -= L * std::floor(dy * inv_L + 0.5);
      dz -= L * std::floor(dz * inv_L + 0.5);
    }
    const double r2 = dx * dx + dy * dy + dz * dz;
    double mj = j == self ? 0.0 : m[j];
    if constexpr (Truncated) mj = r2 < r_cut2 ? mj : 0.0;
    const double r = std::sqrt(r2 > 0.0 ? r2 : 1.0);
    PairKernel k = softened_kernel(r, softening_support_per_plummer * std::max(eps_i, eps[j]));
    if constexpr (Truncated) {
      const SplitFactors f = fast_short_range_factors(r, r_s);
      k.potential *= f.potential;
      k.force *= f.force;
    }
    ax -= mj * k.force * dx;
    ay -= mj * k.force * dy;
    az -= mj * k.force * dz;
    pot -= mj * k.potential;
  }
  s.ax = ax;
  s.ay = ay;
  s.az = az;
  s.potential = pot;
  return s;
}

}  // namespace sphs::gravity

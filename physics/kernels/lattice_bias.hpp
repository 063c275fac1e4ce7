// The density bias of a kernel on a uniform lattice, and the self-contribution
// correction that removes it (physics.md 2.3-2.4; the correction has the form of
// Dehnen & Aly 2012 eqs. 18-19, rho_corr = rho - eps m W(0, H)).
//
// Why: kernels with a large central weight over-estimate the density of an
// ordered particle set. HOCT4's linear core gives rho/rho0 - 1 = 3.3e-2 (1D,
// N_H = 9.6), 1.8e-2 (2D, 70.3), 7.5e-3 (3D, 442) on a lattice
// (docs/physics-decisions.md), so a scene set up with rho = 1, P = 1 runs with
// rho = 1.033, P = 1.055 in 1D and every state of a Riemann problem is off by
// that much, whatever the resolution. D&A fit eps on glasses for Wendland
// kernels in 3D only; here eps is computed for the actual kernel, dimension and
// neighbour number from the cubic lattice at start-up, so the lattice initial
// conditions of the tests are exact and disordered sets are corrected to the
// same first order.
#pragma once

#include <cmath>

#include "kernels/constexpr_math.hpp"
#include "kernels/kernel.hpp"

namespace sphs {

// eps such that rho - eps m W(0, H) equals m n on a cubic lattice of number
// density n = 1, with H set as the engine sets it: V_nu H^nu sum_j W(r_j, H) = N_H
// (the weighted neighbour number, physics.md 3.2a).
template <int Dim, class K>
double lattice_self_correction(double neighbours) {
  const double V = kernels::unit_ball_volume<Dim>();
  double H = std::pow(neighbours / V, 1.0 / Dim);  // unit spacing
  double sum = 1.0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const int reach = static_cast<int>(std::ceil(H));
    sum = 0.0;
    const int ny = Dim >= 2 ? reach : 0, nz = Dim >= 3 ? reach : 0;
    for (int a = -reach; a <= reach; ++a)
      for (int b = -ny; b <= ny; ++b)
        for (int c = -nz; c <= nz; ++c) {
          const double r = std::sqrt(double(a * a + b * b + c * c));
          if (r < H) sum += kernel_W<Dim, K>(r, H);
        }
    // The lattice sum is a number density estimate: N_H = V H^nu sum fixes H.
    const double H_new = std::pow(neighbours / (V * sum), 1.0 / Dim);
    if (std::abs(H_new - H) < 1e-13 * H) break;
    H = H_new;
  }
  return (sum - 1.0) / kernel_W0<Dim, K>(H);
}

}  // namespace sphs

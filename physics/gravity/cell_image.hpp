// The periodic image of a source cell seen from a sink cell in the tree walk
// (docs/gravity.md "Periodic images of cells"). The short-range force of a pair
// is its nearest image's (the tree's cut-off lies within half the box), so a cell
// pair may act through one image (M2L, M2P) only if every pair of their
// particles has its nearest image there; otherwise the walk opens the cells and
// the leaves' P2P takes each pair's own nearest image.
#pragma once

#include <array>
#include <cmath>

namespace sphs::gravity {

struct CellImage {
  std::array<double, 3> shift{};  // the source image sits at x_b + shift
  double distance = 0.0;          // between the centres, sink to source image
  bool unique = true;             // every pair's nearest image is this one
};

// Sink centre za, source centre zb, spheres of radii rho_a, rho_b about them; a
// periodic cube of side L (L = 0: open boundaries). The image is the nearest one
// of the centres, shift = n L with n = round((za - zb) / L) per axis. A pair
// separation is R + r with |r| <= rho_a + rho_b, so it is the nearest image of
// every pair when |R_d| + rho_a + rho_b < L/2 on every axis. Whatever image a
// pair's nearest is, its distance is at least |R| - rho_a - rho_b (on an axis
// where it differs, |R_d| <= L/2 becomes L - |R_d| >= |R_d|): the tree's cut-off
// test on the nearest image of the centres bounds every pair.
inline CellImage nearest_cell_image(const std::array<double, 3>& za,
                                    const std::array<double, 3>& zb, double rho_a, double rho_b,
                                    double L) {
  CellImage out;
  double d2 = 0.0;
  for (int d = 0; d < 3; ++d) {
    double dx = za[d] - zb[d];
    if (L > 0.0) {
      out.shift[d] = L * std::round(dx / L);
      dx -= out.shift[d];
      out.unique = out.unique && std::abs(dx) + rho_a + rho_b < 0.5 * L;
    }
    d2 += dx * dx;
  }
  out.distance = std::sqrt(d2);
  return out;
}

}  // namespace sphs::gravity

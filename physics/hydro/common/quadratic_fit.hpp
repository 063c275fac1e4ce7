// The SPHS high-order velocity-gradient estimator, physics.md 5.4 [S]: a
// weighted least-squares fit of a quadratic polynomial to the velocity field
// around particle i (Maron & Howes 2003 style; Read & Hayfield 2012).
//
//   basis  phi(xi) = {1, xi_a, xi_a xi_b (a <= b)},  xi = (x_j - x_i) / H_i
//          (1D: 3 terms, 2D: 6, 3D: 10; scaled by H_i so that the normal matrix
//          is dimensionless and its condition number does not depend on units)
//   weight omega_j = V_j W(r_ij, H_i),  V_j = m_j / rho_j
//   normal matrix M_pq = sum_j omega_j phi_p phi_q   (Field::gradient_moments, upper triangle)
//   rhs           b_p^c = sum_j omega_j phi_p (v_j^c - v_i^c)   (Field::gradient_rhs)
//   solve M a^c = b^c; dv^c/dx_a = a^c_a / H, d2 v^c / dx_a dx_b = (1 + [a==b]) a^c_ab / H^2.
//
// Decisions (physics.md 11.10, 5.4 [U] points):
// * V_j weights (not m_j): the fit is then a volume-weighted moving least squares,
//   independent of how mass is distributed between particles (SPHS multimass).
// * Self point included: it adds omega_i to M_00 only (phi = e_0 at xi = 0) and 0 to
//   b, which improves the conditioning of the constant term without biasing slopes.
// * Re-centred on v_i (v_j - v_i): exact Galilean invariance of the rhs (a boost of
//   100 c would otherwise cost ~2 digits in the slopes) while the constant term
//   still absorbs the offset between v_i and the local fit.
// * Exact for quadratic fields (hence grad div v exact for quadratic v) whenever M
//   is non-singular, on any particle distribution.
// * Pivoted double-precision Gaussian elimination; if the pivot ratio
//   min|pivot|/max|pivot| falls below `condition_limit` (ill-conditioned, e.g. too
//   few or coplanar neighbours), fall back to the linear fit, whose normal matrix
//   is the leading (1+Dim) block of the same M (no extra loop), and set
//   grad div v = 0; if that fails too, all gradients are zero.
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>

namespace sphs::hydro {

template <int Dim>
struct QuadraticFit {
  static_assert(Dim >= 1 && Dim <= 3);
  static constexpr int terms = 1 + Dim + Dim * (Dim + 1) / 2;  // 3, 6, 10
  static constexpr int linear_terms = 1 + Dim;
  static constexpr int moments = terms * (terms + 1) / 2;  // 6, 21, 55
  static constexpr int rhs = terms * Dim;                  // 3, 12, 30

  // Position of the upper-triangle element (p, q), p <= q, row-major.
  static constexpr int upper(int p, int q) { return p * terms - p * (p - 1) / 2 + (q - p); }

  // (a, b) of the quadratic term k (k >= linear_terms): diagonal first, then mixed.
  struct Pair {
    int a, b;
  };
  static constexpr Pair quadratic_pair(int k) {
    const int q = k - linear_terms;
    if (q < Dim) return {q, q};
    if constexpr (Dim == 2) return {0, 1};
    // 3D: xy, xz, yz
    const int m = q - Dim;
    return m == 0 ? Pair{0, 1} : (m == 1 ? Pair{0, 2} : Pair{1, 2});
  }

  // Basis at xi (physics.md 5.4 ordering: 1, x, y, z, xx, yy, zz, xy, xz, yz).
  static inline void basis(const double xi[3], double phi[terms]) {
    phi[0] = 1.0;
    for (int d = 0; d < Dim; ++d) phi[1 + d] = xi[d];
    for (int k = linear_terms; k < terms; ++k) {
      const Pair p = quadratic_pair(k);
      phi[k] = xi[p.a] * xi[p.b];
    }
  }

  // Batched accumulation of the normal matrix and right-hand sides over the
  // neighbours t of one particle (hydro/loops.hpp NeighbourList):
  //   M[upper(p, q)] += sum_t omega_t phi_p(t) phi_q(t),
  //   b[c * terms + p] += sum_t omega_t phi_p(t) dv_c(t).
  // Inputs are structure-of-arrays, phi[p * stride + t], dv[c * stride + t],
  // omega[t], zero-padded to a multiple of `lanes`. Each sum over t is kept in
  // `lanes` interleaved partial sums (one SIMD register; vectorised without
  // reassociation), added in a fixed order at the end: deterministic, and equal
  // to the pair-by-pair sum to rounding.
  static constexpr std::size_t lanes = 8;
  static void accumulate(std::size_t m_padded, std::size_t stride, const double* omega,
                         const double* phi, const double* dv, double* M, double* b) {
    for (int p = 0; p < terms; ++p) {
      double acc[terms + Dim][lanes] = {};
      const double* phi_p = phi + p * stride;
      for (std::size_t t = 0; t < m_padded; t += lanes) {
        double wp[lanes];
        for (std::size_t l = 0; l < lanes; ++l) wp[l] = omega[t + l] * phi_p[t + l];
        for (int q = p; q < terms; ++q)
          for (std::size_t l = 0; l < lanes; ++l) acc[q][l] += wp[l] * phi[q * stride + t + l];
        for (int c = 0; c < Dim; ++c)
          for (std::size_t l = 0; l < lanes; ++l)
            acc[terms + c][l] += wp[l] * dv[c * stride + t + l];
      }
      auto total = [](const double* a) {
        static_assert(lanes == 8);
        return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
      };
      for (int q = p; q < terms; ++q) M[upper(p, q)] += total(acc[q]);
      for (int c = 0; c < Dim; ++c) b[c * terms + p] += total(acc[terms + c]);
    }
  }

  struct Result {
    double gradient[3][3] = {};  // d v_c / d x_b, [c][b]
    double grad_div[3] = {};     // d(div v)/d x_a
    int order = 0;               // 2 quadratic, 1 linear fallback, 0 failed
  };

  // Gaussian elimination with partial pivoting on the leading n x n block of
  // M (full symmetric, row-major n x terms storage) for Dim right-hand sides.
  // Returns false if min|pivot| < limit * max|pivot|.
  static bool solve(int n, double M[terms][terms], double B[terms][3], double limit) {
    double max_pivot = 0.0, min_pivot = INFINITY;
    for (int k = 0; k < n; ++k) {
      int piv = k;
      for (int r = k + 1; r < n; ++r)
        if (std::fabs(M[r][k]) > std::fabs(M[piv][k])) piv = r;
      if (piv != k) {
        for (int c = 0; c < n; ++c) std::swap(M[k][c], M[piv][c]);
        for (int c = 0; c < Dim; ++c) std::swap(B[k][c], B[piv][c]);
      }
      const double p = M[k][k];
      max_pivot = std::fmax(max_pivot, std::fabs(p));
      min_pivot = std::fmin(min_pivot, std::fabs(p));
      if (!(std::fabs(p) > 0.0)) return false;
      for (int r = k + 1; r < n; ++r) {
        const double f = M[r][k] / p;
        if (f == 0.0) continue;
        for (int c = k; c < n; ++c) M[r][c] -= f * M[k][c];
        for (int c = 0; c < Dim; ++c) B[r][c] -= f * B[k][c];
      }
    }
    if (!(min_pivot >= limit * max_pivot)) return false;
    for (int k = n - 1; k >= 0; --k) {
      for (int c = 0; c < Dim; ++c) {
        double s = B[k][c];
        for (int q = k + 1; q < n; ++q) s -= M[k][q] * B[q][c];
        B[k][c] = s / M[k][k];
      }
    }
    return true;
  }

  // moments(k) / rhs(k): accessors of the stored sums of particle i.
  template <class Moments, class Rhs>
  static Result evaluate(Moments&& moment, Rhs&& rhs_of, double H, double limit) {
    Result out;
    const double inv_H = 1.0 / H;
    for (int n : {terms, linear_terms}) {
      double M[terms][terms] = {};
      double B[terms][3] = {};
      for (int p = 0; p < n; ++p) {
        for (int q = p; q < n; ++q) M[p][q] = M[q][p] = moment(upper(p, q));
        for (int c = 0; c < Dim; ++c) B[p][c] = rhs_of(c * terms + p);
      }
      if (!solve(n, M, B, limit)) continue;
      for (int c = 0; c < Dim; ++c)
        for (int b = 0; b < Dim; ++b) out.gradient[c][b] = B[1 + b][c] * inv_H;
      if (n == terms) {
        // d_a (div v) = sum_c d_a d_c v_c; the coefficient of xi_a xi_b is
        // (1/2) d2v/dx_a^2 on the diagonal and d2v/dx_a dx_b off it.
        for (int k = linear_terms; k < terms; ++k) {
          const Pair p = quadratic_pair(k);
          const double s = (p.a == p.b ? 2.0 : 1.0) * inv_H * inv_H;
          // term k contributes d_a d_b v_c s a_k^c to d_a(div) when c == b, and to d_b(div) when c
          // == a
          out.grad_div[p.a] += s * B[k][p.b];
          if (p.a != p.b) out.grad_div[p.b] += s * B[k][p.a];
        }
        out.order = 2;
      } else {
        out.order = 1;
      }
      return out;
    }
    return out;
  }
};

}  // namespace sphs::hydro

// Kernel evaluation helpers: W, dW/dr and dW/dH from a kernel's shape f(q).
// All of them take the kernel SUPPORT radius H (W = 0 for r >= H; contracts.md).
//
//   W(r, H)     = C_nu / H^nu f(q),                q = r/H         (physics.md 2.1)
//   dW/dr       = C_nu / H^(nu+1) f'(q)            (grad_i W = dW/dr r_hat_ij)
//   dW/dH       = -C_nu / H^(nu+1) [nu f(q) + q f'(q)]   (physics.md 2.1)
//
// dW/dr is the signed magnitude along r_hat_ij = x_ij / r_ij; at r = 0 the
// direction is zero by convention (contracts.md), so callers form
// grad W = dW_dr * dx / r only for r > 0. For HOCT4 dW/dr(0) = C P / H^(nu+1) != 0.
//
// Resolution: N_H = V_nu (gamma_K eta)^nu, eta = h (rho/m)^(1/nu), h = H / gamma_K
// (physics.md 1, 2.4); see neighbours_from_eta / eta_from_neighbours.
#pragma once

#include <cmath>

#include "kernels/constexpr_math.hpp"
#include "kernels/kernel_registry.hpp"

namespace sphs {

#define SPHS_USE_KERNEL(name, K) using kernels::K;
SPHS_KERNELS(SPHS_USE_KERNEL)
#undef SPHS_USE_KERNEL

// 1/H^n for n = Dim or Dim + 1, without pow().
template <int Dim>
inline double inverse_power_dim(double inv_H) {
  static_assert(Dim >= 1 && Dim <= 3);
  if constexpr (Dim == 1) return inv_H;
  if constexpr (Dim == 2) return inv_H * inv_H;
  return inv_H * inv_H * inv_H;
}

template <int Dim, class K>
inline double kernel_W(double r, double H) {
  const double inv_H = 1.0 / H;
  return K::template normalisation<Dim>() * inverse_power_dim<Dim>(inv_H) *
         K::template f<Dim>(r * inv_H);
}

template <int Dim, class K>
inline double kernel_dW_dr(double r, double H) {
  const double inv_H = 1.0 / H;
  return K::template normalisation<Dim>() * inverse_power_dim<Dim>(inv_H) * inv_H *
         K::template df_dq<Dim>(r * inv_H);
}

template <int Dim, class K>
inline double kernel_dW_dH(double r, double H) {
  const double inv_H = 1.0 / H;
  const double q = r * inv_H;
  return -K::template normalisation<Dim>() * inverse_power_dim<Dim>(inv_H) * inv_H *
         (Dim * K::template f<Dim>(q) + q * K::template df_dq<Dim>(q));
}

// All three at once for the pair loops (one division, f and f' evaluated once).
struct KernelValues {
  double W;      // C/H^nu f(q)
  double dW_dr;  // C/H^(nu+1) f'(q)
  double dW_dH;  // -C/H^(nu+1) [nu f + q f']
};
template <int Dim, class K>
inline KernelValues kernel_values(double r, double inv_H) {
  const double q = r * inv_H;
  const double f = K::template f<Dim>(q);
  const double df = K::template df_dq<Dim>(q);
  const double c = K::template normalisation<Dim>() * inverse_power_dim<Dim>(inv_H);
  return {c * f, c * inv_H * df, -c * inv_H * (Dim * f + q * df)};
}

// W(0, H) = C f(0) / H^nu (self contribution).
template <int Dim, class K>
inline double kernel_W0(double H) {
  return K::template normalisation<Dim>() * K::template f<Dim>(0.0) *
         inverse_power_dim<Dim>(1.0 / H);
}

// The self term of the weighted neighbour number, V_nu C_nu f(0): a particle
// alone already counts this many "neighbours" (smoothing_length.hpp), so any
// target N_ngb <= self_neighbours cannot be reached (H would shrink to zero).
// E.g. cubic 3D 10.67, HOCT4 3D 26.8; quintic 1D 3.30.
template <int Dim, class K>
constexpr double self_neighbours() {
  return kernels::unit_ball_volume<Dim>() * K::template normalisation<Dim>() *
         K::template f<Dim>(0.0);
}

// N_H = V_nu (gamma_K eta)^nu (physics.md 2.4).
template <int Dim, class K>
constexpr double neighbours_from_eta(double eta) {
  return kernels::unit_ball_volume<Dim>() *
         kernels::ipow(K::template support_over_h<Dim>() * eta, Dim);
}
// eta = (N_H / V_nu)^(1/nu) / gamma_K.
template <int Dim, class K>
inline double eta_from_neighbours(double neighbours) {
  return std::pow(neighbours / kernels::unit_ball_volume<Dim>(), 1.0 / Dim) /
         K::template support_over_h<Dim>();
}

// Support radius giving N_H neighbours for a number density n: V_nu H^nu n = N_H.
template <int Dim>
inline double support_for_neighbours(double neighbours, double number_density) {
  return std::pow(neighbours / (kernels::unit_ball_volume<Dim>() * number_density), 1.0 / Dim);
}

}  // namespace sphs

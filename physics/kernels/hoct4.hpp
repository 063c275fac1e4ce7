// HOCT4, the "higher-order core triangle" kernel of Read, Hayfield & Agertz
// (2010, MNRAS 405, 1513), the kernel of OSPH and SPHS. physics.md 2.3.
//
//   f(x) = P x + Q                                  0 <= x < kappa  (linear core)
//        = (1-x)^4 + A (3/4 - x)^4 + B (1/2 - x)^4  kappa <= x < 1/2
//        = (1-x)^4 + A (3/4 - x)^4                  1/2 <= x < 3/4
//        = (1-x)^4                                  3/4 <= x < 1
//        = 0                                        x >= 1
//
// Constants (physics.md 2.3, [V-calc]; exact forms here from sympy):
//   A = 16/5, B = -94/5 (B: the inner quartic has zero slope at x = 0);
//   kappa = smaller root of 14.6 k^2 - 12 k + 1.9 = 0 (f'' = 0 of the inner
//   quartic) = 30/73 - sqrt(826)/146 = 0.214108111463...;
//   P = f'(kappa), Q = f(kappa) - P kappa: the core is the tangent at the
//   inflection point, so f is C^1 at kappa and f'' = 0 on both sides (C^2).
// f'(0) = P = -2.1542... != 0: the pair force stays finite and repulsive as
// r -> 0 (anti-clumping). Callers must use r_hat = 0 at r = 0 (self term);
// kernel_dW_dr returns the (finite) magnitude and never divides by r.
#pragma once

#include <string_view>

#include "kernels/kernel_base.hpp"

namespace sphs::kernels {

namespace hoct4_detail {
inline constexpr double A = 16.0 / 5.0;
inline constexpr double B = -94.0 / 5.0;
inline constexpr double kappa = 30.0 / 73.0 - constexpr_sqrt(826.0) / 146.0;
// Inner quartic (kappa <= x < 1/2) and its slope, used to define P and Q.
constexpr double inner(double x) {
  return ipow(1.0 - x, 4) + A * ipow(0.75 - x, 4) + B * ipow(0.5 - x, 4);
}
constexpr double inner_slope(double x) {
  return -4.0 * (ipow(1.0 - x, 3) + A * ipow(0.75 - x, 3) + B * ipow(0.5 - x, 3));
}
}  // namespace hoct4_detail

struct Hoct4Kernel : KernelBase<Hoct4Kernel> {
  static constexpr std::string_view name = "hoct4";
  // SPHS uses N_H = 442 with HOCT4 (physics.md 2.3, [V-code GIZMO docs]).
  static constexpr double neighbours_3d = 442.0;

  static constexpr double A = hoct4_detail::A;
  static constexpr double B = hoct4_detail::B;
  static constexpr double kappa = hoct4_detail::kappa;
  static constexpr double P = hoct4_detail::inner_slope(kappa);  // -2.154228492776 (physics.md 2.3)
  static constexpr double Q = hoct4_detail::inner(kappa) - P * kappa;  // 0.981018558675

  // Branch-free: truncated powers for the outer three pieces, then a select for
  // the linear core (compiles to a blend).
  template <int Dim>
  static constexpr double f(double x) {
    const double a = positive_part(1.0 - x);
    const double b = positive_part(0.75 - x);
    const double c = positive_part(0.5 - x);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    const double outer = a2 * a2 + A * b2 * b2 + B * c2 * c2;
    return x < kappa ? P * x + Q : outer;
  }
  template <int Dim>
  static constexpr double df_dq(double x) {
    const double a = positive_part(1.0 - x);
    const double b = positive_part(0.75 - x);
    const double c = positive_part(0.5 - x);
    const double outer = -4.0 * (a * a * a + A * b * b * b + B * c * c * c);
    return x < kappa ? P : outer;
  }
  // N_nu = 1 / (S_nu int_0^1 f x^(nu-1) dx), closed-form integration of the
  // pieces in sympy to 18 digits; the table of physics.md 2.2 gives 2.0684349363,
  // 3.7158334191, 6.5150499306 [V-calc]. Re-checked numerically in the tests.
  template <int Dim>
  static constexpr double normalisation() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return 2.06843493626258454;
    if constexpr (Dim == 2) return 3.71583341913391635;
    return 6.51504993056487770;
  }
  // H/h from the second moment (sympy, 18 digits); the table of physics.md 2.2:
  // 2.224323, 2.192463, 2.189684.
  template <int Dim>
  static constexpr double support_over_h() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return 2.22432314301310564;
    if constexpr (Dim == 2) return 2.19246265762227377;
    return 2.18968441011743738;
  }
};

}  // namespace sphs::kernels

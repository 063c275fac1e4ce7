// Quintic M6 B-spline, support-1 form.
// Shape and constants: physics.md 2.2 [V-code SWIFT src/kernel_hydro.h, V-calc].
#pragma once

#include <string_view>

#include "kernels/kernel_base.hpp"

namespace sphs::kernels {

struct QuinticKernel : KernelBase<QuinticKernel> {
  static constexpr std::string_view name = "quintic";
  // D&A 2012 Table 2: N_H = 180 in 3D (physics.md 2.4).
  static constexpr double neighbours_3d = 180.0;

  // f(q) = (1-q)^5_+ - 6 (2/3 - q)^5_+ + 15 (1/3 - q)^5_+ (physics.md 2.2).
  template <int Dim>
  static constexpr double f(double q) {
    const double a = positive_part(1.0 - q);
    const double b = positive_part(2.0 / 3.0 - q);
    const double c = positive_part(1.0 / 3.0 - q);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    return a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c;
  }
  // f'(q) = -5 (1-q)^4_+ + 30 (2/3 - q)^4_+ - 75 (1/3 - q)^4_+ ; f'(0) = 0.
  template <int Dim>
  static constexpr double df_dq(double q) {
    const double a = positive_part(1.0 - q);
    const double b = positive_part(2.0 / 3.0 - q);
    const double c = positive_part(1.0 / 3.0 - q);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    return -5.0 * a2 * a2 + 30.0 * b2 * b2 - 75.0 * c2 * c2;
  }
  // C_nu: 243/40, 15309/(478 pi), 2187/(40 pi) (physics.md 2.2).
  template <int Dim>
  static constexpr double normalisation() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return 243.0 / 40.0;
    if constexpr (Dim == 2) return 15309.0 / (478.0 * pi);
    return 2187.0 / (40.0 * pi);
  }
  // (H/h)^2 = 9/2, 12906/2771, 135/28 exactly (sympy, second moment);
  // rounded 2.121320, 2.158130, 2.195775 in physics.md 2.2.
  template <int Dim>
  static constexpr double support_over_h() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return constexpr_sqrt(9.0 / 2.0);
    if constexpr (Dim == 2) return constexpr_sqrt(12906.0 / 2771.0);
    return constexpr_sqrt(135.0 / 28.0);
  }
};

}  // namespace sphs::kernels

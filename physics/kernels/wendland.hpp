// Wendland (1995) kernels C2, C4, C6, support-1 form.
// In 2D and 3D the functions psi_{3,1}, psi_{4,2}, psi_{5,3}; in 1D the
// lower-order psi_{2,1}, psi_{3,2}, psi_{4,3} (positive definite in 1D; Dehnen &
// Aly 2012 list them per dimension [S]). physics.md 2.2. SWIFT has no 1D C4/C6
// [V-code]; our 1D constants are [V-calc] (sympy, reproduced in physics.md).
//
// Shapes are (1-q)^n_+ times a polynomial, so f(q >= 1) = 0 without a branch.
// Derivatives are the closed forms of d/dq (checked against finite differences
// in tests/unit/test_kernels.cpp).
#pragma once

#include <string_view>

#include "kernels/kernel_base.hpp"

namespace sphs::kernels {

struct WendlandC2Kernel : KernelBase<WendlandC2Kernel> {
  static constexpr std::string_view name = "wendland_c2";
  static constexpr double neighbours_3d = 100.0;  // D&A 2012 Table 2 (physics.md 2.4)

  template <int Dim>
  static constexpr double f(double q) {
    const double t = positive_part(1.0 - q);
    if constexpr (Dim == 1) {
      return t * t * t * (1.0 + 3.0 * q);  // psi_{2,1}
    } else {
      return t * t * t * t * (1.0 + 4.0 * q);  // psi_{3,1}
    }
  }
  template <int Dim>
  static constexpr double df_dq(double q) {
    const double t = positive_part(1.0 - q);
    if constexpr (Dim == 1) {
      return -12.0 * q * t * t;  // d psi_{2,1}/dq
    } else {
      return -20.0 * q * t * t * t;  // d psi_{3,1}/dq
    }
  }
  // C_nu: 5/4 (psi_{2,1}), 7/pi, 21/(2 pi) (physics.md 2.2).
  template <int Dim>
  static constexpr double normalisation() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return 5.0 / 4.0;
    if constexpr (Dim == 2) return 7.0 / pi;
    return 21.0 / (2.0 * pi);
  }
  // (H/h)^2 = 21/8, 18/5, 15/4 (sympy); 1.620185, 1.897367, 1.936492 (physics.md 2.2).
  template <int Dim>
  static constexpr double support_over_h() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return constexpr_sqrt(21.0 / 8.0);
    if constexpr (Dim == 2) return constexpr_sqrt(18.0 / 5.0);
    return constexpr_sqrt(15.0 / 4.0);
  }
};

struct WendlandC4Kernel : KernelBase<WendlandC4Kernel> {
  static constexpr std::string_view name = "wendland_c4";
  static constexpr double neighbours_3d = 200.0;  // D&A 2012 Table 2 (physics.md 2.4)

  template <int Dim>
  static constexpr double f(double q) {
    const double t = positive_part(1.0 - q);
    const double t2 = t * t;
    if constexpr (Dim == 1) {
      return t2 * t2 * t * (1.0 + 5.0 * q + 8.0 * q * q);  // psi_{3,2}
    } else {
      return t2 * t2 * t2 * (1.0 + 6.0 * q + (35.0 / 3.0) * q * q);  // psi_{4,2}
    }
  }
  template <int Dim>
  static constexpr double df_dq(double q) {
    const double t = positive_part(1.0 - q);
    const double t2 = t * t;
    if constexpr (Dim == 1) {
      return -14.0 * q * (1.0 + 4.0 * q) * t2 * t2;  // d psi_{3,2}/dq
    } else {
      return -(56.0 / 3.0) * q * (1.0 + 5.0 * q) * t2 * t2 * t;  // d psi_{4,2}/dq
    }
  }
  // C_nu: 3/2 (psi_{3,2}), 9/pi, 495/(32 pi) (physics.md 2.2).
  template <int Dim>
  static constexpr double normalisation() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return 3.0 / 2.0;
    if constexpr (Dim == 2) return 9.0 / pi;
    return 495.0 / (32.0 * pi);
  }
  // (H/h)^2 = 15/4, 33/7, 39/8 (sympy); 1.936492, 2.171241, 2.207940 (physics.md 2.2).
  template <int Dim>
  static constexpr double support_over_h() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return constexpr_sqrt(15.0 / 4.0);
    if constexpr (Dim == 2) return constexpr_sqrt(33.0 / 7.0);
    return constexpr_sqrt(39.0 / 8.0);
  }
};

struct WendlandC6Kernel : KernelBase<WendlandC6Kernel> {
  static constexpr std::string_view name = "wendland_c6";
  static constexpr double neighbours_3d = 400.0;  // D&A 2012 Table 2 (physics.md 2.4)

  template <int Dim>
  static constexpr double f(double q) {
    const double t = positive_part(1.0 - q);
    const double t2 = t * t;
    const double t4 = t2 * t2;
    if constexpr (Dim == 1) {
      return t4 * t2 * t * (1.0 + q * (7.0 + q * (19.0 + 21.0 * q)));  // psi_{4,3}
    } else {
      return t4 * t4 * (1.0 + q * (8.0 + q * (25.0 + 32.0 * q)));  // psi_{5,3}
    }
  }
  template <int Dim>
  static constexpr double df_dq(double q) {
    const double t = positive_part(1.0 - q);
    const double t2 = t * t;
    const double t4 = t2 * t2;
    if constexpr (Dim == 1) {
      return -6.0 * q * (3.0 + q * (18.0 + 35.0 * q)) * t4 * t2;  // d psi_{4,3}/dq
    } else {
      return -22.0 * q * (1.0 + q * (7.0 + 16.0 * q)) * t4 * t2 * t;  // d psi_{5,3}/dq
    }
  }
  // C_nu: 55/32 (psi_{4,3}), 78/(7 pi), 1365/(64 pi) (physics.md 2.2).
  template <int Dim>
  static constexpr double normalisation() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return 55.0 / 32.0;
    if constexpr (Dim == 2) return 78.0 / (7.0 * pi);
    return 1365.0 / (64.0 * pi);
  }
  // (H/h)^2 = 39/8, 35/6, 6 (sympy); 2.207940, 2.415229, 2.449490 (physics.md 2.2).
  template <int Dim>
  static constexpr double support_over_h() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return constexpr_sqrt(39.0 / 8.0);
    if constexpr (Dim == 2) return constexpr_sqrt(35.0 / 6.0);
    return constexpr_sqrt(6.0);
  }
};

}  // namespace sphs::kernels

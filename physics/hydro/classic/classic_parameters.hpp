// The runtime parameters of the classic scheme (classic_scheme.hpp), apart from the
// scheme so that code choosing a scheme (the run's settings, the factory) does not
// compile the scheme itself.
#pragma once

namespace sphs {

struct ClassicParameters {
  // Viscosity alpha. Constant mode: every particle uses it. Time-dependent mode:
  // the initial value is whatever the initial conditions hold (clamped to
  // [alpha_min, alpha_max] at the first kick). Default 0.8 = SWIFT's GADGET-2
  // default (physics.md 9).
  double alpha = 0.8;
  // Morris & Monaghan (1997) time-dependent alpha (physics.md 9).
  bool time_dependent_alpha = false;
  double alpha_min = 0.1;  // SWIFT PressureEnergyMorrisMonaghanAV default (physics.md 9)
  double alpha_max = 2.0;  // idem
  // Decay length ell of tau = H / (ell c). SWIFT uses ell = 0.1 with its h = H/gamma_K;
  // with the support radius H that is ell_H = 0.1 gamma_K ~ 0.18 (cubic 3D); 0.2 rounds it.
  double alpha_decay = 0.2;
  double beta = 3.0;              // v_sig = c_i + c_j - beta mu_ij (Monaghan 1997; physics.md 9)
  bool balsara = true;            // Balsara (1995) shear limiter (physics.md 9)
  double balsara_epsilon = 1e-4;  // eps in f_B (physics.md 6.2, 9)
  // Courant factor of dt = C H / v_sig,max (physics.md 7.2; SPH:CFL_condition).
  double cfl = 0.2;
};

}  // namespace sphs

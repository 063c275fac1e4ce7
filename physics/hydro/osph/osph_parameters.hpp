// The runtime parameters of the osph scheme (osph_scheme.hpp), apart from the
// scheme so that code choosing a scheme (the run's settings, the factory) does not
// compile the scheme itself.
#pragma once

namespace sphs {

struct OsphParameters {
  // Weighted density of physics.md 3.4 (the OSPH cure of the local mixing
  // instability); false = standard density 3.1 (for comparisons).
  bool weighted_density = true;
  // Viscosity: as ClassicParameters (physics.md 9).
  double alpha = 0.8;
  bool time_dependent_alpha = false;
  double alpha_min = 0.1;
  double alpha_max = 2.0;
  double alpha_decay = 0.2;  // ell of tau = H / (ell c)
  double beta = 3.0;
  bool balsara = true;
  double balsara_epsilon = 1e-4;
  double cfl = 0.2;  // physics.md 7.2
};

}  // namespace sphs

// sphs_validate check of energy, momentum and mass conservation (every
// validation run): the statistics file of a run, not its snapshots.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "validate.hpp"

namespace sphs::validation {

// Conservation from a statistics file (engine/log/statistics.cpp: time, E_kin,
// E_int, E_pot, E_tot, momentum (3), angular momentum (3), mass per line).
// Energy: max_t |E(t) - E(0)| / |E(0)| is the asserted number (--max-drift); the
// same relative to E_kin(0) is reported as well (in a nearly static flow E is
// mostly thermal, and that ratio is the harder one). Momentum (--max-momentum-drift):
// max_t |p(t) - p(0)| / sqrt(2 M max_t E_kin), the momentum error against the
// momentum scale of the flow (the validation suite's "momentum to 1e-10 relative"; a blast or a
// vortex has p = 0). Mass (--max-mass-drift): max_t |M(t) - M(0)| / M(0).
// `energy_drift` and `conservation` are the same check.
void check_conservation(const Options& o) {
  std::FILE* f = std::fopen(o.target.c_str(), "r");
  if (!f) throw std::runtime_error(o.target + ": cannot open the statistics file");
  char line[4096];
  double t0 = NAN, E0 = NAN, K0 = NAN, M0 = NAN, t_last = NAN, drift_last = NAN, worst = 0.0;
  double p0[3] = {NAN, NAN, NAN}, worst_dp = 0.0, worst_dM = 0.0, K_max = 0.0;
  std::size_t lines = 0;
  while (std::fgets(line, sizeof line, f)) {
    if (line[0] == '#') continue;
    double t, K, U, W, E, p[3], L[3], M;
    if (std::sscanf(line, "%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &t, &K, &U, &W, &E,
                    &p[0], &p[1], &p[2], &L[0], &L[1], &L[2], &M) != 12)
      continue;
    if (lines++ == 0) {
      t0 = t;
      E0 = E;
      K0 = K;
      M0 = M;
      for (int d = 0; d < 3; ++d) p0[d] = p[d];
    }
    t_last = t;
    drift_last = E - E0;
    worst = std::max(worst, std::abs(E - E0));
    K_max = std::max(K_max, K);
    worst_dp = std::max(worst_dp, std::hypot(p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]));
    worst_dM = std::max(worst_dM, std::abs(M - M0));
  }
  std::fclose(f);
  if (lines < 2) throw std::runtime_error(o.target + ": fewer than two statistics lines");
  std::printf("lines: %zu\nt_first: %.6g\nt_last: %.6g\nE_tot_first: %.10g\nE_kin_first: %.6g\n",
              lines, t0, t_last, E0, K0);
  report("final_energy_drift", drift_last / std::abs(E0));
  report("max_energy_drift_over_E_kin", worst / std::abs(K0));
  report("max_energy_drift", worst / std::abs(E0), limit(o, "drift", NAN));
  const double momentum_scale = std::sqrt(2.0 * M0 * K_max);
  report("max_momentum_drift",
         momentum_scale > 0.0 ? worst_dp / momentum_scale : (worst_dp > 0.0 ? INFINITY : 0.0),
         limit(o, "momentum-drift", NAN));
  report("max_mass_drift", worst_dM / std::abs(M0), limit(o, "mass-drift", NAN));
}

}  // namespace sphs::validation

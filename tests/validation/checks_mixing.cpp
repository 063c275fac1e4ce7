// sphs_validate checks of the mixing problems, on every snapshot of a run: the
// Kelvin-Helmholtz mode amplitude against its linear reference (or the mixing
// measure alone) and the surviving cloud fraction of the blob test.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>
#include <vector>

#include "common/blob.hpp"
#include "common/error_norms.hpp"
#include "common/kelvin_helmholtz.hpp"
#include "common/kelvin_helmholtz_linear.hpp"
#include "validate.hpp"

namespace sv = sphs::validation;
namespace so = sphs::solutions;

namespace sphs::validation {

// McNally et al. (2012) mode amplitude M(t) against the linear
// initial-value problem of the same set-up (kelvin_helmholtz_linear.hpp):
// the worst |M / M_lin - 1| over the snapshots in [fit0, fit1] is the
// checked metric. Default window [0.3, 1]: M_lin <= 0.05 there, i.e.
// |v_y| <= 5% of the velocity jump and a displacement M / sigma <= 0.02 < L,
// so the perturbation is still linear; beyond t ~ 1.2 M_lin exceeds 0.1 and
// the roll-up saturates it (McNally et al., their Fig. 4: t ~ 1.5). For
// information: the fitted slope of ln M in the window, the incompressible
// (Rayleigh) and compressible eigenmode rates, which the slope approaches
// only once the non-modal part of the seed has dephased (t >~ 1).
void check_kelvin_helmholtz(const Options& o, bool mixing_only) {
  const auto files = snapshots(o.target);
  std::vector<double> times, amplitudes, mixing;
  std::set<double> inner_ids;
  so::McNallyKelvinHelmholtz kh;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const sv::Snapshot s = sv::read_snapshot(files[k]);
    const auto x = s.component("Coordinates", 0), y = s.component("Coordinates", 1);
    const auto vy = s.component("Velocities", 1);
    const auto& m = s.field("Masses");
    const auto& rho = s.field("Density");
    const auto& ids = s.field("ParticleIDs");
    if (k == 0) {
      kh.rho1 = s.parameter("Scene:outer_density", 1.0);
      kh.rho2 = s.parameter("Scene:inner_density", 2.0);
      kh.u1 = s.parameter("Scene:outer_velocity", 0.5);
      kh.u2 = s.parameter("Scene:inner_velocity", -0.5);
      kh.L = s.parameter("Scene:transition_length", 0.025);
      kh.pressure = s.parameter("Scene:pressure", 2.5);
      kh.seed_amplitude = s.parameter("Scene:seed_amplitude", 0.01);
      kh.gamma = s.parameter("EoS:gamma", 5.0 / 3.0);
      for (std::size_t i = 0; i < s.count; ++i)
        if (y[i] >= 0.25 && y[i] < 0.75) inner_ids.insert(ids[i]);
    }
    std::vector<double> w(s.count);
    double inner_mass = 0.0, outside = 0.0;
    for (std::size_t i = 0; i < s.count; ++i) {
      w[i] = m[i] / rho[i];
      if (inner_ids.count(ids[i])) {
        inner_mass += m[i];
        if (y[i] < 0.25 || y[i] >= 0.75) outside += m[i];
      }
    }
    times.push_back(s.time);
    amplitudes.push_back(
        so::kelvin_helmholtz_mode_amplitude(x.data(), y.data(), vy.data(), w.data(), s.count));
    mixing.push_back(inner_mass > 0.0 ? outside / inner_mass : 0.0);
  }
  if (mixing_only) {
    for (std::size_t k = 0; k < times.size(); ++k)
      std::printf("t: %.4f  amplitude: %.6g  mixing: %.6g\n", times[k], amplitudes[k], mixing[k]);
    report("mixing_growth", mixing.back() - mixing.front());
    if (!(mixing.back() > mixing.front())) {
      std::printf("the mixing measure did not grow: FAIL\n");
      failed = true;
    }
    return;
  }
  // The linear reference needs a resolved layer: L / dy >= 25 (the default
  // grid at L = 0.025); sharp interfaces (L = 0) have none.
  if (!(kh.L >= 1e-3))
    throw std::runtime_error("kelvin_helmholtz: no linear reference for transition_length < 1e-3");
  so::KelvinHelmholtzLinearGrid grid;
  while (grid.cells * kh.L < 25.0) grid.cells *= 2;
  const std::vector<double> linear = so::kelvin_helmholtz_linear_amplitude(kh, times, grid);
  double worst = 0.0;
  std::vector<double> t_fit, log_m, log_linear;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double ratio = amplitudes[k] / linear[k];
    const bool in_window = times[k] >= o.fit0 && times[k] <= o.fit1;
    std::printf("t: %.4f  amplitude: %.6g  linear: %.6g  ratio: %.4f%s  mixing: %.6g\n", times[k],
                amplitudes[k], linear[k], ratio, in_window ? " *" : "", mixing[k]);
    if (!in_window) continue;
    worst = std::max(worst, std::isfinite(ratio) ? std::abs(ratio - 1.0) : INFINITY);
    if (amplitudes[k] > 0.0) {
      t_fit.push_back(times[k]);
      log_m.push_back(std::log(amplitudes[k]));
      log_linear.push_back(std::log(linear[k]));
    }
  }
  report("mixing_growth", mixing.back() - mixing.front());
  const double sigma = kh.linear_growth_rate();
  report("sigma_linear_theory", sigma);
  report("sigma_compressible", kh.compressible_growth_rate());
  if (t_fit.size() < 2) throw std::runtime_error("fewer than 2 snapshots in the fit window");
  // Least-squares slope of ln M against t (information: the window is not
  // yet the eigenmode phase, see above, so compare it with the same fit of
  // the linear reference rather than with sigma).
  const double slope = so::least_squares_slope(t_fit, log_m);
  report("sigma_measured", slope);
  report("sigma_linear_reference_fit", so::least_squares_slope(t_fit, log_linear));
  report("growth_error", std::abs(slope / sigma - 1.0));
  // --max-growth-error: the former name of the threshold (then on the slope).
  report("linear_amplitude_error", worst,
         limit(o, "linear-amplitude-error", limit(o, "growth-error", 0.25)));
}

// physics.md 8.5: surviving cloud mass fraction against t / t_KH.
void check_blob(const Options& o) {
  const auto files = snapshots(o.target);
  so::BlobSetup blob;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const sv::Snapshot s = sv::read_snapshot(files[k]);
    if (k == 0) {
      blob.gamma = s.parameter("EoS:gamma", 5.0 / 3.0);
      blob.chi = s.parameter("Scene:density_contrast", 10.0);
      blob.cloud_radius = s.parameter("Scene:cloud_radius", 0.1);
      blob.wind_density = s.parameter("Scene:wind_density", 1.0);
      blob.wind_pressure = s.parameter("Scene:pressure", 1.0);
      blob.wind_mach = s.parameter("Scene:wind_mach", 2.7);
    }
    const double r = blob.cloud_radius;
    const double m_cloud = blob.cloud_density() * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double u_wind = blob.wind_pressure / ((blob.gamma - 1.0) * blob.wind_density);
    const double f = so::blob_surviving_mass_fraction(
        s.field("Density").data(), s.field("InternalEnergy").data(), s.field("Masses").data(),
        s.count, blob.cloud_density(), u_wind, m_cloud);
    std::printf("t/t_KH: %.4f  surviving_fraction: %.6g\n", s.time / blob.kelvin_helmholtz_time(),
                f);
  }
  report("t_KH", blob.kelvin_helmholtz_time());
}

}  // namespace sphs::validation

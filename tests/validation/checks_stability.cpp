// sphs_validate checks of the stability runs (docs/stability.md), on every
// snapshot of a run: sane values and populated time bins, pressure equilibrium,
// and particles scattered across a contact.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "validate.hpp"

namespace sv = sphs::validation;

namespace sphs::validation {

// Every snapshot of the run: every field finite, and the quantities that must be
// positive are (density, entropy A, mass, support radius). Also counts the
// populated time bins: --min-time-bins N requires some snapshot to hold
// particles on at least N different bins (individual time steps really used).
void check_sanity(const Options& o) {
  const auto files = snapshots(o.target);
  std::size_t bad_total = 0, particles = 0, most_bins = 0;
  for (const auto& file : files) {
    const sv::Snapshot s = sv::read_snapshot(file);
    std::size_t nonfinite = 0, nonpositive = 0;
    for (const auto& [name, values] : s.fields)
      for (double x : values)
        if (!std::isfinite(x)) ++nonfinite;
    for (const char* name : {"Density", "Entropy", "Masses", "SmoothingLength"})
      for (double x : s.field(name))
        if (!(x > 0.0)) ++nonpositive;
    std::set<double> bins;
    if (s.fields.count("TimeBin"))
      bins.insert(s.field("TimeBin").begin(), s.field("TimeBin").end());
    std::printf("t: %.4f  non_finite: %zu  non_positive_rho_A_m_H: %zu  time_bins: %zu\n", s.time,
                nonfinite, nonpositive, bins.size());
    bad_total += nonfinite + nonpositive;
    particles = s.count;
    most_bins = std::max(most_bins, bins.size());
  }
  std::printf("snapshots: %zu\nparticles: %zu\n", files.size(), particles);
  report("bad_values", static_cast<double>(bad_total), 0.0);
  report("most_time_bins", static_cast<double>(most_bins));
  const auto need = o.minimums.find("time-bins");
  if (need != o.minimums.end() && static_cast<double>(most_bins) < need->second) {
    std::printf("fewer than %g populated time bins: FAIL\n", need->second);
    failed = true;
  }
}

// |P_i/P0 - 1| against the uniform initial pressure Scene:pressure: the
// volume-weighted (m/rho) mean and the 99th percentile over the particles, and
// the largest Mach number |v|/c. The limits apply to every snapshot at t >=
// --from (default: the last snapshot only).
void check_pressure_equilibrium(const Options& o) {
  const auto files = snapshots(o.target);
  const double from = o.from;
  double worst_mean = 0.0, worst_p99 = 0.0, worst_mach = 0.0;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const sv::Snapshot s = sv::read_snapshot(files[k]);
    const double P0 = s.parameter("Scene:pressure", NAN);
    const double gamma = s.parameter("EoS:gamma", 5.0 / 3.0);
    if (!(P0 > 0.0)) throw std::runtime_error(s.path.string() + ": no Scene:pressure");
    const auto& m = s.field("Masses");
    const auto& rho = s.field("Density");
    const auto& P = s.field("Pressure");
    const auto& v = s.field("Velocities");
    std::vector<double> error(s.count);
    double sum = 0.0, volume = 0.0, mach = 0.0;
    for (std::size_t i = 0; i < s.count; ++i) {
      error[i] = std::abs(P[i] / P0 - 1.0);
      sum += m[i] / rho[i] * error[i];
      volume += m[i] / rho[i];
      const double speed = std::sqrt(v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] +
                                     v[3 * i + 2] * v[3 * i + 2]);
      mach = std::max(mach, speed / std::sqrt(gamma * P[i] / rho[i]));
    }
    const std::size_t at = std::min(s.count - 1, static_cast<std::size_t>(0.99 * s.count));
    std::nth_element(error.begin(), error.begin() + at, error.end());
    const double mean = sum / volume, p99 = error[at];
    std::printf("t: %.4f  mean_pressure_error: %.4g  p99_pressure_error: %.4g  max_mach: %.4g\n",
                s.time, mean, p99, mach);
    const bool judged = std::isnan(from) ? k + 1 == files.size() : s.time >= from - 1e-12;
    if (judged) {
      worst_mean = std::max(worst_mean, mean);
      worst_p99 = std::max(worst_p99, p99);
      worst_mach = std::max(worst_mach, mach);
    }
  }
  report("mean_pressure_error", worst_mean, limit(o, "mean-pressure-error", NAN));
  report("p99_pressure_error", worst_p99, limit(o, "p99-pressure-error", NAN));
  report("max_mach", worst_mach, limit(o, "mach", NAN));
}

// Particle scattering across a contact. The two phases are told apart by the
// initial entropy A (first snapshot): at a pressure-equilibrium contact of
// densities rho_1 < rho_2, A_1/A_2 = (rho_2/rho_1)^gamma, and the split is at
// the geometric mean of the extreme initial entropies (labels follow the
// particles by ParticleIDs, so mass or entropy dissipation does not relabel
// them). A particle is scattered when no other particle of its own phase lies
// within its support radius H_i (minimum periodic image): it sits more than
// one smoothing length deep inside the other phase. The limit applies to the
// scattered fraction of each phase, the worst over all snapshots.
void check_scatter(const Options& o) {
  const auto files = snapshots(o.target);
  const sv::Snapshot first = sv::read_snapshot(files.front());
  const auto& A0 = first.field("Entropy");
  const auto [lo, hi] = std::minmax_element(A0.begin(), A0.end());
  if (!(*lo > 0.0) || !(*hi > 2.0 * *lo))
    throw std::runtime_error(first.path.string() + ": no two phases in the initial entropy");
  const double split = std::sqrt(*lo * *hi);
  std::map<double, int> phase_of;  // ParticleIDs -> 0 (dense, low A) or 1 (light, high A)
  const auto& ids0 = first.field("ParticleIDs");
  std::size_t n_phase[2] = {0, 0};
  for (std::size_t i = 0; i < first.count; ++i) {
    phase_of[ids0[i]] = A0[i] > split ? 1 : 0;
    ++n_phase[A0[i] > split ? 1 : 0];
  }
  double worst[2] = {0.0, 0.0};
  for (const auto& file : files) {
    const sv::Snapshot s = sv::read_snapshot(file);
    const auto& x = s.field("Coordinates");
    const auto& H = s.field("SmoothingLength");
    const auto& ids = s.field("ParticleIDs");
    std::vector<int> phase(s.count);
    for (std::size_t i = 0; i < s.count; ++i) phase[i] = phase_of.at(ids[i]);
    std::size_t scattered[2] = {0, 0};
    for (std::size_t i = 0; i < s.count; ++i) {
      bool found = false;
      for (std::size_t j = 0; j < s.count && !found; ++j) {
        if (j == i || phase[j] != phase[i]) continue;
        double r2 = 0.0;
        for (int d = 0; d < s.dimension; ++d) {
          double dx = x[3 * i + d] - x[3 * j + d];
          dx -= s.box[d] * std::round(dx / s.box[d]);
          r2 += dx * dx;
        }
        found = r2 < H[i] * H[i];
      }
      if (!found) ++scattered[phase[i]];
    }
    const double f0 = static_cast<double>(scattered[0]) / static_cast<double>(n_phase[0]);
    const double f1 = static_cast<double>(scattered[1]) / static_cast<double>(n_phase[1]);
    std::printf("t: %.4f  scattered_dense: %zu  scattered_light: %zu\n", s.time, scattered[0],
                scattered[1]);
    worst[0] = std::max(worst[0], f0);
    worst[1] = std::max(worst[1], f1);
  }
  std::printf("dense_particles: %zu\nlight_particles: %zu\n", n_phase[0], n_phase[1]);
  report("scattered_fraction_dense", worst[0], limit(o, "fraction", NAN));
  report("scattered_fraction_light", worst[1], limit(o, "fraction", NAN));
}

}  // namespace sphs::validation

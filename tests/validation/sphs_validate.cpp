// sphs_validate: compares sphs snapshots with the analytic solutions of
// examples/common (the C++ versions, physics.md sections 8 and 10) and exits 1
// when a measured error exceeds its threshold. The checker of the validation
// runs (ValidationRuns.cmake); also usable by hand:
//
//   sphs_validate sod    SNAPSHOT|DIR [--max-l1-density 0.01]
//   sphs_validate sedov  SNAPSHOT|DIR [--max-radius-error 0.03] [--max-energy-error 0.01]
//                        [--max-l1-density-profile X]
//   sphs_validate noh    SNAPSHOT|DIR [--max-density-error 0.15]
//   sphs_validate gresho SNAPSHOT|DIR [--max-l1 X]
//   sphs_validate kelvin_helmholtz DIR [--fit T0 T1] [--max-linear-amplitude-error 0.25]
//       (issue 5: the seeded mode's amplitude M(t) against the linear
//        initial-value problem of the set-up, kelvin_helmholtz_linear.hpp, at
//        every snapshot in [T0, T1]; --max-growth-error is the old name)
//   sphs_validate mixing DIR            (the inner-stripe gas spreads: mixing grows)
//   sphs_validate blob   DIR            (surviving cloud fraction vs t / t_KH)
//   sphs_validate sanity DIR [--min-time-bins N]
//       (issue 7: every snapshot finite, rho, A, m, H > 0; N populated time bins)
//   sphs_validate pressure_equilibrium DIR [--from T] [--max-mean-pressure-error X]
//                 [--max-p99-pressure-error X] [--max-mach X]
//   sphs_validate scatter DIR [--max-fraction X]   (particles thrown across a contact)
//   sphs_validate energy_drift STATISTICS_FILE [--max-drift X] [--max-momentum-drift X]
//                 [--max-mass-drift X]      (alias: conservation)
//   CHECK1 ARGS --and CHECK2 ARGS ...   (several checks in one call, any of the forms)
//   sphs_validate compare PROBLEM METRIC FACTOR A:DIR_A B:DIR_B
//       (METRIC of run B must be >= FACTOR x that of run A: B is a documented
//        bad variant, e.g. issue 7's Sedov blast without the time-step limiter)
//   sphs_validate convergence PROBLEM METRIC MIN_ORDER N1:DIR1 N2:DIR2 ...
//       [--below N1:BDIR1 N2:BDIR2 ...]
//       (METRIC of PROBLEM at resolutions N_k; the order -d ln METRIC / d ln N
//        from a least-squares fit must be >= MIN_ORDER; e.g. issue 5's
//        "sod L1_density 0.7" and "gresho L1_vphi 0.5"; with --below, METRIC
//        must also be below that of the baseline run BDIR_k at every N_k, e.g.
//        issue 5's Gresho SPHS/HOCT4 below classic/cubic-48)
//
// A directory means its last snapshot (all of them for the time-series
// problems). Output: "name: value" lines (scripts may parse them).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/blob.hpp"
#include "common/error_norms.hpp"
#include "common/gresho.hpp"
#include "common/kelvin_helmholtz.hpp"
#include "common/kelvin_helmholtz_linear.hpp"
#include "common/noh.hpp"
#include "common/riemann.hpp"
#include "common/sedov.hpp"
#include "snapshot_reader.hpp"

namespace sv = sphs::validation;
namespace so = sphs::solutions;

namespace {

struct Options {
  std::string problem, target;
  std::map<std::string, double> limits;    // --max-xxx
  std::map<std::string, double> minimums;  // --min-xxx
  double fit0 = 0.3, fit1 = 1.0;
  double from = NAN;  // --from T: time-series limits apply to snapshots at t >= T
};

bool failed = false;
std::map<std::string, double> metrics;  // every reported value of the current check

void report(const std::string& name, double value, double limit = NAN) {
  metrics[name] = value;
  const bool bad = !std::isnan(limit) && !(value <= limit);
  std::printf("%s: %.6g%s\n", name.c_str(), value, bad ? "  (over the threshold: FAIL)" : "");
  if (bad) failed = true;
}

double limit(const Options& o, const std::string& key, double fallback) {
  const auto it = o.limits.find(key);
  return it == o.limits.end() ? fallback : it->second;
}

std::vector<std::filesystem::path> snapshots(const std::string& target) {
  if (std::filesystem::is_directory(target)) {
    auto all = sv::list_snapshots(target);
    if (all.empty()) throw std::runtime_error(target + ": no *_NNNN.hdf5 snapshot");
    return all;
  }
  return {target};
}

sv::Snapshot last(const std::string& target) {
  return sv::read_snapshot(snapshots(target).back());
}

// Distance from `centre` and the radial velocity component.
void radial(const sv::Snapshot& s, double centre, std::vector<double>& r, std::vector<double>& vr) {
  const auto& x = s.field("Coordinates");
  const auto& v = s.field("Velocities");
  r.assign(s.count, 0.0);
  vr.assign(s.count, 0.0);
  for (std::size_t i = 0; i < s.count; ++i) {
    double r2 = 0.0, xv = 0.0;
    for (int d = 0; d < s.dimension; ++d) {
      const double dx = x[3 * i + d] - centre;
      r2 += dx * dx;
      xv += dx * v[3 * i + d];
    }
    r[i] = std::sqrt(r2);
    vr[i] = r[i] > 0.0 ? xv / r[i] : 0.0;
  }
}

// physics.md 8.1 / 10.1; the tube of examples/sod_*: interfaces at x = 1 and 0 (mirrored).
void check_sod(const Options& o) {
  const sv::Snapshot s = last(o.target);
  if (!(s.time > 0.0)) throw std::runtime_error(s.path.string() + ": snapshot at t = 0");
  const double gamma = s.parameter("EoS:gamma", 5.0 / 3.0);
  const so::ExactRiemannSolver exact(
      {s.parameter("Scene:left_density", 1.0), 0.0, s.parameter("Scene:left_pressure", 1.0)},
      {s.parameter("Scene:right_density", 0.125), 0.0, s.parameter("Scene:right_pressure", 0.1)},
      gamma);
  const auto& x = s.field("Coordinates");
  const auto& v = s.field("Velocities");
  const auto& rho = s.field("Density");
  const auto& P = s.field("Pressure");
  std::vector<double> e_rho, e_v, e_p, sim_v, coordinate;
  const double L = s.box[0];
  for (std::size_t i = 0; i < s.count; ++i) {
    const double xi = std::fmod(std::fmod(x[3 * i], L) + L, L);
    double q, sign;
    if (xi >= 0.5 && xi < 1.5) {
      q = xi - 1.0;
      sign = 1.0;
    } else {
      q = xi < 0.5 ? -xi : L - xi;
      sign = -1.0;
    }
    const so::GasState w = exact.at(q, s.time);
    coordinate.push_back(q);
    e_rho.push_back(w.density);
    e_v.push_back(w.velocity);
    e_p.push_back(w.pressure);
    sim_v.push_back(sign * v[3 * i]);
  }
  std::printf("time: %.6g\nparticles: %zu\n", s.time, s.count);
  report("L1_density", so::l1_per_particle(rho.data(), e_rho.data(), s.count),
         limit(o, "l1-density", NAN));
  report("L1_velocity", so::l1_per_particle(sim_v.data(), e_v.data(), s.count),
         limit(o, "l1-velocity", NAN));
  report("L1_pressure", so::l1_per_particle(P.data(), e_p.data(), s.count),
         limit(o, "l1-pressure", NAN));
  report("L1_binned_density", so::l1_binned(coordinate.data(), rho.data(), s.count, -0.5, 0.5, 100,
                                            [&](double q) { return exact.at(q, s.time).density; }));
}

// physics.md 8.2 / 10.2; examples/sedov_*: blast at the box centre.
void check_sedov(const Options& o) {
  const sv::Snapshot s = last(o.target);
  if (!(s.time > 0.0)) throw std::runtime_error(s.path.string() + ": snapshot at t = 0");
  const double gamma = s.parameter("EoS:gamma", 5.0 / 3.0);
  const double E = s.parameter("Scene:energy", 1.0), rho0 = s.parameter("Scene:density", 1.0);
  const double P0 = s.parameter("Scene:pressure", 1e-6);
  const double L = s.box[0];
  const so::SedovSolution sedov(s.dimension, gamma);
  std::vector<double> r, vr;
  radial(s, 0.5 * L, r, vr);
  // Shock radius: the outermost radius where the binned radial velocity falls
  // through half the post-shock value v_s = 2/(gamma+1) dR/dt, dR/dt = 2R/((nu+2)t).
  // Ahead of the shock v = 0, so smoothing the jump with a symmetric kernel keeps its
  // half-height at the shock; behind it v falls only linearly, so this holds to first
  // order in H/R. The density peak instead lags by ~H/2 and, with HOCT4's large H,
  // flattens into a bump (24^3 in 3D: R/H = 1.7).
  const double R = sedov.shock_radius(E, rho0, s.time);
  const double v_half = 0.5 * 2.0 / (gamma + 1.0) * 2.0 * R / ((s.dimension + 2.0) * s.time);
  const int bins = 100;
  const double width = 0.5 * L / bins;
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  for (std::size_t i = 0; i < s.count; ++i) {
    const int b = static_cast<int>(r[i] / width);
    if (b < bins) {
      sum[b] += vr[i];
      count[b] += 1.0;
    }
  }
  auto mean = [&](int b) { return count[b] > 0 ? sum[b] / count[b] : 0.0; };
  double R_measured = 0.0;
  for (int b = bins - 1; b > 0; --b)
    if (count[b] > 0 && count[b - 1] > 0 && mean(b - 1) >= v_half && mean(b) < v_half) {
      const double x0 = (b - 0.5) * width, f0 = mean(b - 1), f1 = mean(b);
      R_measured = x0 + width * (f0 - v_half) / (f0 - f1);
      break;
    }
  // Total energy against E + the ambient thermal energy.
  const auto& m = s.field("Masses");
  const auto& u = s.field("InternalEnergy");
  const auto& v = s.field("Velocities");
  double energy = 0.0;
  for (std::size_t i = 0; i < s.count; ++i)
    energy +=
        m[i] *
        (0.5 * (v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]) +
         u[i]);
  const double expected = E + P0 / (gamma - 1.0) * std::pow(L, s.dimension);
  std::printf("time: %.6g\nparticles: %zu\nxi0: %.6f\nshock_radius: %.6g\n", s.time, s.count,
              sedov.xi0(), R);
  // L1 of the density profile (issue 6's accuracy axis for Sedov): mean of
  // |rho - rho_exact(r)| / rho0 over the particles inside 1.5 R, so that the
  // undisturbed ambient gas, whose error is zero, does not dilute the measure;
  // smoother in resolution than the shock position above.
  const auto& rho = s.field("Density");
  double l1_profile = 0.0;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < s.count; ++i) {
    if (r[i] >= 1.5 * R) continue;
    l1_profile += std::abs(rho[i] - sedov.at(r[i], s.time, E, rho0, P0).density);
    ++inside;
  }
  l1_profile = inside > 0 ? l1_profile / (rho0 * static_cast<double>(inside)) : NAN;
  report("shock_radius_measured", R_measured);
  report("L1_density_profile", l1_profile, limit(o, "l1-density-profile", NAN));
  report("shock_radius_error", std::abs(R_measured / R - 1.0), limit(o, "radius-error", 0.03));
  report("energy_error", std::abs(energy / expected - 1.0), limit(o, "energy-error", 0.01));
}

// physics.md 8.6; examples/noh_*: implosion on the box centre.
void check_noh(const Options& o) {
  const sv::Snapshot s = last(o.target);
  so::NohSolution noh;
  noh.dimension = s.dimension;
  noh.gamma = s.parameter("EoS:gamma", 5.0 / 3.0);
  noh.rho0 = s.parameter("Scene:density", 1.0);
  noh.speed = s.parameter("Scene:speed", 1.0);
  std::vector<double> r, vr;
  radial(s, 0.5 * s.box[0], r, vr);
  const auto& rho = s.field("Density");
  const double rs = noh.shock_radius(s.time);
  std::vector<double> shell;
  std::size_t nans = 0;
  for (const auto& [name, values] : s.fields)
    for (double x : values)
      if (!std::isfinite(x)) ++nans;
  for (std::size_t i = 0; i < s.count; ++i)
    if (r[i] > 0.5 * rs && r[i] < 0.9 * rs) shell.push_back(rho[i]);
  double median = NAN;
  if (!shell.empty()) {
    std::nth_element(shell.begin(), shell.begin() + shell.size() / 2, shell.end());
    median = shell[shell.size() / 2];
  }
  std::printf("time: %.6g\nparticles: %zu\nexact_post_shock_density: %.6g\n", s.time, s.count,
              noh.post_shock_density());
  report("post_shock_density", median);
  report("post_shock_density_error", std::abs(median / noh.post_shock_density() - 1.0),
         limit(o, "density-error", 0.15));
  report("nan_count", static_cast<double>(nans), 0.0);
}

// physics.md 8.3; L1(v_phi) over all particles.
void check_gresho(const Options& o) {
  const sv::Snapshot s = last(o.target);
  const so::GreshoVortex vortex;
  const auto& x = s.field("Coordinates");
  const auto& v = s.field("Velocities");
  double sum = 0.0;
  for (std::size_t i = 0; i < s.count; ++i) {
    const double dx = x[3 * i] - 0.5, dy = x[3 * i + 1] - 0.5, R = std::hypot(dx, dy);
    const double vphi = R > 0.0 ? (-dy * v[3 * i] + dx * v[3 * i + 1]) / R : 0.0;
    sum += std::abs(vphi - vortex.azimuthal_velocity(R));
  }
  std::printf("time: %.6g\nparticles: %zu\n", s.time, s.count);
  report("L1_vphi", sum / static_cast<double>(s.count), limit(o, "l1", NAN));
}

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

// ---- issue 7: stability runs ----------------------------------------------------------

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

// Conservation from a statistics file (engine/log/statistics.cpp: time, E_kin,
// E_int, E_pot, E_tot, momentum (3), angular momentum (3), mass per line).
// Energy: max_t |E(t) - E(0)| / |E(0)| is the asserted number (--max-drift); the
// same relative to E_kin(0) is reported as well (in a nearly static flow E is
// mostly thermal, and that ratio is the harder one). Momentum (--max-momentum-drift):
// max_t |p(t) - p(0)| / sqrt(2 M max_t E_kin), the momentum error against the
// momentum scale of the flow (issue 5's "momentum to 1e-10 relative"; a blast or a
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

void run_check(const Options& o);

// Runs PROBLEM on each N:DIR and fits the convergence order of METRIC.
int check_convergence(int argc, char** argv) {
  if (argc < 7) return 2;
  Options o;
  o.problem = argv[2];
  const std::string metric = argv[3];
  const double min_order = std::atof(argv[4]);
  std::vector<double> resolution, error;
  std::map<double, double> baseline;  // N -> METRIC of the --below run
  bool below = false;
  for (int i = 5; i < argc; ++i) {
    const std::string item = argv[i];
    if (item == "--below") {
      below = true;
      continue;
    }
    const auto colon = item.find(':');
    if (colon == std::string::npos) return 2;
    const std::string n = item.substr(0, colon);
    o.target = item.substr(colon + 1);
    metrics.clear();
    std::printf("--- %s %s: %s\n", below ? "baseline at resolution" : "resolution", n.c_str(),
                o.target.c_str());
    run_check(o);
    if (!metrics.count(metric)) throw std::runtime_error("metric " + metric + " not measured");
    if (below) {
      baseline[std::atof(n.c_str())] = metrics[metric];
    } else {
      resolution.push_back(std::atof(n.c_str()));
      error.push_back(metrics[metric]);
    }
  }
  failed = false;  // per-resolution thresholds do not apply here
  if (resolution.size() < 2) return 2;
  const double order = -so::log_log_slope(resolution, error);
  std::printf("convergence_order_%s: %.4g%s\n", metric.c_str(), order,
              order >= min_order ? "" : "  (below the required order: FAIL)");
  bool ok = order >= min_order;
  // --below: the same METRIC of the baseline at every resolution of the sweep.
  for (std::size_t k = 0; below && k < resolution.size(); ++k) {
    const auto it = baseline.find(resolution[k]);
    if (it == baseline.end()) {
      char text[64];
      std::snprintf(text, sizeof text, "no baseline run at %g", resolution[k]);
      throw std::runtime_error(text);
    }
    const bool lower = error[k] < it->second;
    std::printf("%s_at_%g: %.6g  baseline: %.6g  ratio: %.4g%s\n", metric.c_str(), resolution[k],
                error[k], it->second, error[k] / it->second,
                lower ? "" : "  (not below the baseline: FAIL)");
    ok = ok && lower;
  }
  return ok ? 0 : 1;
}

// Runs PROBLEM on two runs A:DIR and B:DIR and requires METRIC(B) >= FACTOR *
// METRIC(A): B is the documented bad variant (e.g. no time-step limiter) and
// the check asserts that it is measurably worse, not that it passes.
int check_compare(int argc, char** argv) {
  if (argc != 7) return 2;
  Options o;
  o.problem = argv[2];
  const std::string metric = argv[3];
  const double factor = std::atof(argv[4]);
  double value[2] = {NAN, NAN};
  std::string label[2];
  for (int k = 0; k < 2; ++k) {
    const std::string item = argv[5 + k];
    const auto colon = item.find(':');
    if (colon == std::string::npos) return 2;
    label[k] = item.substr(0, colon);
    o.target = item.substr(colon + 1);
    metrics.clear();
    std::printf("--- %s: %s\n", label[k].c_str(), o.target.c_str());
    run_check(o);
    if (!metrics.count(metric)) throw std::runtime_error("metric " + metric + " not measured");
    value[k] = metrics[metric];
  }
  failed = false;  // the per-run thresholds do not apply here
  std::printf("(the per-run FAIL marks above are informational; compare asserts the ratio)\n");
  const double ratio = value[1] / value[0];
  const bool ok = value[1] >= factor * value[0];
  std::printf("%s_ratio_%s_over_%s: %.4g%s\n", metric.c_str(), label[1].c_str(), label[0].c_str(),
              ratio, ok ? "" : "  (below the required factor: FAIL)");
  return ok ? 0 : 1;
}

int usage() {
  std::fprintf(stderr,
               "usage: sphs_validate "
               "sod|sedov|noh|gresho|kelvin_helmholtz|mixing|blob|sanity|pressure_equilibrium|"
               "scatter SNAPSHOT|DIR [--max-NAME VALUE] [--fit T0 T1] [--from T]\n"
               "       sphs_validate energy_drift|conservation STATISTICS_FILE [--max-drift X]\n"
               "                     [--max-momentum-drift X] [--max-mass-drift X]\n"
               "       CHECK1 ... --and CHECK2 ...  (several checks, worst exit status)\n"
               "       sphs_validate convergence PROBLEM METRIC MIN_ORDER N1:DIR1 N2:DIR2 ... "
               "[--below N1:BDIR1 ...]\n"
               "       sphs_validate compare PROBLEM METRIC FACTOR A:DIR_A B:DIR_B\n");
  return 2;
}

}  // namespace

namespace {
// One check: PROBLEM TARGET [options] in args[0..n).
int run_one(const std::vector<std::string>& args) {
  if (args.size() < 2) return usage();
  Options o;
  o.problem = args[0];
  o.target = args[1];
  for (std::size_t i = 2; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--max-", 0) == 0 && i + 1 < args.size()) {
      o.limits[a.substr(6)] = std::atof(args[++i].c_str());
    } else if (a.rfind("--min-", 0) == 0 && i + 1 < args.size()) {
      o.minimums[a.substr(6)] = std::atof(args[++i].c_str());
    } else if (a == "--fit" && i + 2 < args.size()) {
      o.fit0 = std::atof(args[++i].c_str());
      o.fit1 = std::atof(args[++i].c_str());
    } else if (a == "--from" && i + 1 < args.size()) {
      o.from = std::atof(args[++i].c_str());
    } else {
      return usage();
    }
  }
  const std::set<std::string> known = {"sod",
                                       "sedov",
                                       "noh",
                                       "gresho",
                                       "kelvin_helmholtz",
                                       "mixing",
                                       "blob",
                                       "sanity",
                                       "pressure_equilibrium",
                                       "scatter",
                                       "energy_drift",
                                       "conservation"};
  if (!known.count(o.problem)) return usage();
  failed = false;
  metrics.clear();
  try {
    run_check(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphs_validate: error: %s\n", e.what());
    return 1;
  }
  return failed ? 1 : 0;
}

// convergence or compare (their own argument forms) in args.
int run_multi(std::vector<std::string> args, const char* program) {
  std::vector<char*> argv{const_cast<char*>(program)};
  for (std::string& a : args) argv.push_back(a.data());
  const int argc = static_cast<int>(argv.size());
  try {
    const int rc = args[0] == "convergence" ? check_convergence(argc, argv.data())
                                            : check_compare(argc, argv.data());
    return rc == 2 ? usage() : rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphs_validate: error: %s\n", e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  // Checks separated by --and run one after the other; the exit status is the
  // worst of them (every check runs, so a log shows all the numbers).
  int rc = 0;
  std::vector<std::string> args;
  for (int i = 1; i <= argc; ++i) {
    if (i == argc || std::string(argv[i]) == "--and") {
      if (args.empty()) return usage();
      std::printf("=== %s\n", args[0].c_str());
      const bool multi = args[0] == "convergence" || args[0] == "compare";
      rc = std::max(rc, multi ? run_multi(args, argv[0]) : run_one(args));
      if (rc == 2) return rc;  // usage printed
      args.clear();
    } else {
      args.emplace_back(argv[i]);
    }
  }
  return rc;
}

namespace {
void run_check(const Options& o) {
  if (o.problem == "sod")
    check_sod(o);
  else if (o.problem == "sedov")
    check_sedov(o);
  else if (o.problem == "noh")
    check_noh(o);
  else if (o.problem == "gresho")
    check_gresho(o);
  else if (o.problem == "kelvin_helmholtz")
    check_kelvin_helmholtz(o, false);
  else if (o.problem == "mixing")
    check_kelvin_helmholtz(o, true);
  else if (o.problem == "blob")
    check_blob(o);
  else if (o.problem == "sanity")
    check_sanity(o);
  else if (o.problem == "pressure_equilibrium")
    check_pressure_equilibrium(o);
  else if (o.problem == "scatter")
    check_scatter(o);
  else if (o.problem == "energy_drift" || o.problem == "conservation")
    check_conservation(o);
  else
    throw std::runtime_error("unknown problem " + o.problem);
}
}  // namespace

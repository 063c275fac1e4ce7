// sphs_validate checks of the problems with analytic solutions (physics.md
// sections 8 and 10): the Sod shock tube, the Sedov-Taylor blast, the Noh
// implosion and the Gresho vortex, each on the last snapshot of a run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "common/error_norms.hpp"
#include "common/gresho.hpp"
#include "common/noh.hpp"
#include "common/riemann.hpp"
#include "common/sedov.hpp"
#include "validate.hpp"

namespace sv = sphs::validation;
namespace so = sphs::solutions;

namespace sphs::validation {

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
    const so::GasState w = exact.at(q, s.hydro_time);
    coordinate.push_back(q);
    e_rho.push_back(w.density);
    e_v.push_back(w.velocity);
    e_p.push_back(w.pressure);
    sim_v.push_back(sign * v[3 * i] * s.scale_factor);  // comoving: v' = a v
  }
  std::printf("time: %.6g\nparticles: %zu\n", s.hydro_time, s.count);
  report("L1_density", so::l1_per_particle(rho.data(), e_rho.data(), s.count),
         limit(o, "l1-density", NAN));
  report("L1_velocity", so::l1_per_particle(sim_v.data(), e_v.data(), s.count),
         limit(o, "l1-velocity", NAN));
  report("L1_pressure", so::l1_per_particle(P.data(), e_p.data(), s.count),
         limit(o, "l1-pressure", NAN));
  report("L1_binned_density",
         so::l1_binned(coordinate.data(), rho.data(), s.count, -0.5, 0.5, 100,
                       [&](double q) { return exact.at(q, s.hydro_time).density; }));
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
  // L1 of the density profile (the accuracy axis of docs/trade.md for Sedov): mean of
  // |rho - rho_exact(r)| / rho0 over the particles inside 1.5 R, so that the
  // undisturbed ambient gas, whose error is zero, does not dilute the measure;
  // smoother in resolution than the shock position above.
  // The same mean for v_r and P, in units of the post-shock values v_s and P_s.
  const auto& rho = s.field("Density");
  const auto& P = s.field("Pressure");
  // Strong-shock Rankine-Hugoniot values behind the front (physics.md 8.2): gas speed
  // v_s = 2 U/(gamma + 1) and P_s = 2 rho0 U^2/(gamma + 1) = (gamma + 1) rho0 v_s^2 / 2.
  const double v_shock = 2.0 * v_half, P_shock = 0.5 * (gamma + 1.0) * rho0 * v_shock * v_shock;
  double l1_profile = 0.0, l1_v = 0.0, l1_P = 0.0, kinetic = 0.0;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < s.count; ++i) {
    kinetic += 0.5 * m[i] *
               (v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]);
    if (r[i] >= 1.5 * R) continue;
    const so::GasState w = sedov.at(r[i], s.time, E, rho0, P0);
    l1_profile += std::abs(rho[i] - w.density);
    l1_v += std::abs(vr[i] - w.velocity);
    l1_P += std::abs(P[i] - w.pressure);
    ++inside;
  }
  const double n_inside = static_cast<double>(inside);
  l1_profile = inside > 0 ? l1_profile / (rho0 * n_inside) : NAN;
  report("shock_radius_measured", R_measured);
  report("shock_radius_ratio", R_measured / R);
  report("kinetic_energy_fraction", kinetic / energy);
  report("L1_density_profile", l1_profile, limit(o, "l1-density-profile", NAN));
  report("L1_velocity_profile", inside > 0 ? l1_v / (v_shock * n_inside) : NAN,
         limit(o, "l1-velocity-profile", NAN));
  report("L1_pressure_profile", inside > 0 ? l1_P / (P_shock * n_inside) : NAN,
         limit(o, "l1-pressure-profile", NAN));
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
  // L1 of rho, v_r and P over the particles inside 1.5 r_s (the region the
  // periodic box's diverging edges leave undisturbed), in units of the plateau's
  // rho, |v0| and P.
  const auto& P = s.field("Pressure");
  double l1_rho = 0.0, l1_v = 0.0, l1_P = 0.0, inside = 0.0;
  for (std::size_t i = 0; i < s.count; ++i) {
    if (r[i] > 0.5 * rs && r[i] < 0.9 * rs) shell.push_back(rho[i]);
    if (r[i] >= 1.5 * rs) continue;
    const so::GasState w = noh.at(r[i], s.time);
    l1_rho += std::abs(rho[i] - w.density);
    l1_v += std::abs(vr[i] - w.velocity);
    l1_P += std::abs(P[i] - w.pressure);
    inside += 1.0;
  }
  const double rho_s = noh.post_shock_density();
  // Noh (1987): the shocked gas is at rest with e = v0^2/2, so P_s = (gamma - 1) rho_s v0^2/2.
  const double P_s = 0.5 * (noh.gamma - 1.0) * rho_s * noh.speed * noh.speed;
  report("L1_density", l1_rho / (rho_s * inside), limit(o, "l1-density", NAN));
  report("L1_velocity", l1_v / (noh.speed * inside), limit(o, "l1-velocity", NAN));
  report("L1_pressure", l1_P / (P_s * inside), limit(o, "l1-pressure", NAN));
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

}  // namespace sphs::validation

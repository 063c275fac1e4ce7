// Coordinates near 1e6 and a bulk velocity of 100 sound speeds ("Numerical
// stability at the extremes", docs/stability.md): the same problem run centred and at
// rest, far from the origin of a huge box, and boosted, through the real engine.
// Shared by the quick tests (default run) and the long ones (label stability).
//
// Why the results can agree to rounding. Every SPH interaction depends only on
// x_i - x_j and v_i - v_j (physics.md 3-5), and the Courant condition uses the
// relative signal velocity v_sig = c_i + c_j - beta min(w_ij, 0) with
// w_ij = v_ij . x_ij / r_ij (physics.md 7.2), so neither a translation nor a
// Galilean boost changes a force, a time step or a time bin. What can differ is
// rounding:
//  * translation by 1e6: positions are held to ulp(1e6) = 2^-33 = 1.2e-10 instead of
//    ulp(1) = 2.2e-16; x_i - x_j of two nearby positions is then exact (Sterbenz), so
//    the loss is the rounding of every drift x += v dt, ~ulp(1e6)/2 per drift;
//  * boost by 100 c_s: velocities are held to ulp(100 c_s) ~ 5.7e-14 instead of
//    ~1e-16; each kick v += a dt rounds to that, and the drift moves particles by
//    v_bulk dt ~ one box length per step (positions stay in [0, L) since the space
//    wraps them at each rebuild, so their rounding is ulp(1));
//  * summation order: particles cross cells at other times, so the loops add the same
//    terms in another order (1e-16 relative per sum).
// The smoothing-length iteration stops once |Delta H| < h_tolerance H, so two runs
// whose sums differ by rounding may stop one Newton step apart and differ by up to
// h_tolerance: the comparison therefore runs at h_tolerance = 1e-13 (as the engine ==
// brute-force tests do), where H is converged to rounding.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "geometry_util.hpp"
#include "kernels/kernel.hpp"

namespace sphs::geometry_test {

struct Problem {
  SchemeChoice choice;
  EngineSettings settings;
  InitialConditions ic;
};

// A 2D built-in scene (sphs/hoct4, 70.3 neighbours) on `side`^2 particles (side a power
// of two: the lattice points (k + 1/2)/side and their sums with 1e6 are then exact
// doubles, so the translated ICs are the same set exactly), run to t_end.
inline Problem scene_problem(const std::string& scene, int side, double t_end, double dt_max = 1e-2,
                             int threads = 2) {
  Problem p;
  p.choice = choice_of(2, "sphs", "hoct4", 5.0 / 3.0);
  const double ngb = Hoct4Kernel::recommended_neighbours<2>();
  MapParameters params;
  params.set("Scene:name", scene);
  params.set("Scene:dimension", "2");
  params.set("Scene:particles_per_side", std::to_string(side));
  params.set("EoS:gamma", "1.6666666666666667");
  p.ic = generate_scene(scene, params);
  p.ic.gas.activate(scheme_fields(p.choice));
  p.settings = converged_settings(ngb, 1e-12, threads);  // see the header comment
  p.settings.time.time_end = t_end;
  p.settings.time.dt_max = dt_max;
  return p;
}

inline Problem gresho_problem(int side, double t_end) {
  return scene_problem("gresho_2d", side, t_end);
}

inline ParticleData run_to_end(const Problem& p, RunInfo& info) {
  return run_to_end(p.choice, p.ic, p.settings, info);
}

// Largest sound speed of the ICs, from the entropy column (P = A rho^gamma) or, for ICs
// with entropy_flag = false, from the internal energy it holds (c^2 = gamma (gamma - 1) u).
inline double max_sound_speed(const Problem& p) {
  const EquationOfState& eos = p.choice.eos;
  double c = 0.0;
  for (std::size_t i = 0; i < p.ic.gas.size(); ++i) {
    const double rho = p.ic.gas.at(Field::density, i);
    const double s = p.ic.gas.at(Field::entropy, i);
    const double A = p.ic.entropy_flag ? s : eos.entropy_from_internal_energy(rho, s);
    c = std::max(c, eos.sound_speed(rho, eos.pressure_from_entropy(rho, A)));
  }
  return c;
}

// `sound_speeds` times the largest initial sound speed, along a direction that is not a
// lattice axis (0.3 rad from x).
inline std::array<double, 3> bulk_velocity(const Problem& p, double sound_speeds) {
  const double v = sound_speeds * max_sound_speed(p);
  return {v * std::cos(0.3), v * std::sin(0.3), 0.0};
}

// x += dx, v += dv for every particle (2D problems).
inline void translate_and_boost(Problem& p, const std::array<double, 3>& dx,
                                const std::array<double, 3>& dv) {
  for (std::size_t i = 0; i < p.ic.gas.size(); ++i)
    for (int d = 0; d < 2; ++d) {
      p.ic.gas.at(Field::position, i, d) += dx[d];
      p.ic.gas.at(Field::velocity, i, d) += dv[d];
    }
}

// The unit-box problem as an isolated patch centred in a closed box of side 3 (patch in
// [1, 2)^2).
inline Problem isolated_patch(Problem p) {
  p.ic.box.periodic = false;
  p.ic.box.size = {3.0, 3.0, 1.0};
  translate_and_boost(p, {1.0, 1.0, 0.0}, {0.0, 0.0, 0.0});
  return p;
}

// The isolated patch `offset` further along both axes in a periodic box of side
// 2 offset + 3 (positions ~offset + 1.5; for a power-of-two lattice the shift is exact),
// moving at `velocity`. Its free surface expands into vacuum as the centred patch's does.
inline Problem far_patch(Problem centred, double offset, const std::array<double, 3>& velocity) {
  centred.ic.box.periodic = true;
  centred.ic.box.size = {2.0 * offset + 3.0, 2.0 * offset + 3.0, 1.0};
  translate_and_boost(centred, {offset, offset, 0.0}, velocity);
  return centred;
}

// Validation as `sphs run` does it (smoothing-length guess for the box the ICs are in).
inline void prepare(Problem& p) {
  p.ic.gas.activate(FieldSet{Field::smoothing_length});
  for (std::size_t i = 0; i < p.ic.gas.size(); ++i) p.ic.gas.at(Field::smoothing_length, i) = 0.0;
  validate_initial_conditions(p.ic, p.settings.smoothing.neighbours);
}

// Differences of run b (moved by `offset` + `velocity` t) from run a, per field.
struct Differences {
  double position = 0;      // max |dx| / particle spacing
  double velocity = 0;      // max |dv| / v_scale
  double density = 0;       // max relative
  double pressure = 0;      // max relative
  double entropy = 0;       // max relative
  double smoothing = 0;     // max relative
  double acceleration = 0;  // max |da| / a_scale (largest |a| of run a)
  std::size_t compared = 0;
};

// Only particles whose run-a position lies within `radius` of `centre` are compared
// (default: all); `compared` counts them.
inline Differences compare_moved(const ParticleData& a, const ParticleData& b, const Box& box_b,
                                 const std::array<double, 3>& offset,
                                 const std::array<double, 3>& velocity, double t, int dim,
                                 double spacing, double v_scale,
                                 const std::array<double, 3>& centre = {0, 0, 0},
                                 double radius = INFINITY) {
  Differences out;
  double a_scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int d = 0; d < dim; ++d)
      a_scale = std::max(a_scale, std::abs(a.at(Field::acceleration, i, d)));
  const auto at = index_of(a);
  auto worse = [](double& w, double d) {
    if (!(d <= w)) w = d;
  };
  for (std::size_t j = 0; j < b.size(); ++j) {
    const std::size_t i = at.at(b.id()[j]);
    double r2 = 0.0;
    for (int d = 0; d < dim; ++d)
      r2 += (a.at(Field::position, i, d) - centre[d]) * (a.at(Field::position, i, d) - centre[d]);
    if (!(r2 < radius * radius)) continue;
    ++out.compared;
    double dx2 = 0.0, dv2 = 0.0, da2 = 0.0;
    for (int d = 0; d < dim; ++d) {
      // Periodic boxes: b's positions are wrapped at its rebuilds, compare modulo L.
      const double dx = box_b.nearest(
          b.at(Field::position, j, d) - offset[d] - velocity[d] * t - a.at(Field::position, i, d),
          d);
      const double dv = b.at(Field::velocity, j, d) - velocity[d] - a.at(Field::velocity, i, d);
      const double da = b.at(Field::acceleration, j, d) - a.at(Field::acceleration, i, d);
      dx2 += dx * dx;
      dv2 += dv * dv;
      da2 += da * da;
    }
    worse(out.position, std::sqrt(dx2) / spacing);
    worse(out.velocity, std::sqrt(dv2) / v_scale);
    worse(out.acceleration, std::sqrt(da2) / a_scale);
    auto rel = [&](Field f) { return std::abs(b.at(f, j) / a.at(f, i) - 1.0); };
    worse(out.density, rel(Field::density));
    worse(out.pressure, rel(Field::pressure));
    worse(out.entropy, rel(Field::entropy));
    worse(out.smoothing, rel(Field::smoothing_length));
  }
  return out;
}

// Every difference below `bound` (each field's bound is the test's measured worst times
// a margin, stated where it is called).
inline void expect_below(const Differences& d, double bound) {
  EXPECT_LT(d.position, bound) << "position";
  EXPECT_LT(d.velocity, bound) << "velocity";
  EXPECT_LT(d.density, bound) << "density";
  EXPECT_LT(d.pressure, bound) << "pressure";
  EXPECT_LT(d.entropy, bound) << "entropy";
  EXPECT_LT(d.smoothing, bound) << "smoothing length";
  EXPECT_LT(d.acceleration, bound) << "acceleration";
}

inline std::string describe(const Differences& d) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "position %.2e spacing, velocity %.2e, density %.2e, pressure %.2e, entropy "
                "%.2e, H %.2e, acceleration %.2e (%zu particles)",
                d.position, d.velocity, d.density, d.pressure, d.entropy, d.smoothing,
                d.acceleration, d.compared);
  return buf;
}

inline std::string describe(const RunInfo& r) {
  return std::to_string(r.steps) + " steps, " + std::to_string(r.rebuilds) + " rebuilds, " +
         std::to_string(r.task_cells) + " task cells, " + std::to_string(r.tasks) + " tasks, " +
         std::to_string(r.seconds) + " s";
}

}  // namespace sphs::geometry_test

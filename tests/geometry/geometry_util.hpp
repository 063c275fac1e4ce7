// Shared code of the geometry-extreme tests ("Numerical stability at the
// extremes"): runs through the real engine (factory, task graph, scheduler),
// comparisons by particle id with per-particle scales.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "io/initial_conditions.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "runner/factory.hpp"
#include "runner/simulation.hpp"
#include "scene/map_parameters.hpp"
#include "scene/scene.hpp"
#include "task_graph.hpp"

namespace sphs::geometry_test {

inline SchemeChoice choice_of(int dim, const char* scheme, const char* kernel, double gamma) {
  SchemeChoice c;
  c.dimension = dim;
  c.scheme = scheme;
  c.kernel = kernel;
  c.eos = EquationOfState::ideal_gas(gamma);
  return c;
}

// A built-in scene's initial conditions, as `sphs run` makes them (generator,
// fields of the scheme, validation with the smoothing-length guess).
inline InitialConditions scene_ic(const std::string& name, int dim, int side,
                                  const SchemeChoice& choice, double neighbours,
                                  const std::map<std::string, std::string>& scene_keys = {}) {
  MapParameters p;
  p.set("Scene:name", name);
  p.set("Scene:dimension", std::to_string(dim));
  p.set("Scene:particles_per_side", std::to_string(side));
  p.set("EoS:gamma", std::to_string(choice.eos.gamma));
  for (const auto& [key, value] : scene_keys) p.set(key, value);
  InitialConditions ic = generate_scene(name, p);
  ic.gas.activate(scheme_fields(choice));
  validate_initial_conditions(ic, neighbours);
  return ic;
}

// Engine settings of the comparisons: H converged to rounding (h_tolerance 1e-13), so
// that runs whose sums differ only in order, and the brute force, stop the H iteration
// at the same H.
inline EngineSettings converged_settings(double neighbours, double dt_min, int threads = 2) {
  EngineSettings es;
  es.threads = threads;
  es.smoothing.neighbours = neighbours;
  es.smoothing.tolerance = 1e-13;
  es.smoothing.max_iterations = 100;
  es.time.time_end = 1.0;
  es.time.dt_max = 1e-2;
  es.time.dt_min = dt_min;
  return es;
}

// What a run did.
struct RunInfo {
  long long steps = 0;
  std::size_t rebuilds = 0;
  std::size_t task_cells = 0;
  std::size_t tasks = 0;
  double seconds = 0.0;
};

// start -> steps until time_end -> every particle synchronised at time_end.
inline ParticleData run_to_end(const SchemeChoice& choice, const InitialConditions& ic,
                               const EngineSettings& es, RunInfo& info) {
  const auto t0 = std::chrono::steady_clock::now();
  auto sim = make_simulation(choice, ic.gas, ic.box, es);
  sim->start(ic.thermal_column());
  while (!sim->finished()) sim->step();
  ParticleData out = sim->synchronised_state(sim->time()).gas();
  info.steps = sim->steps_done();
  info.rebuilds = sim->rebuild_count();
  info.task_cells = sim->space().task_cells().size();
  info.tasks = sim->graph().tasks().size();
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// Index by particle id.
inline std::map<std::int64_t, std::size_t> index_of(const ParticleData& p) {
  std::map<std::int64_t, std::size_t> at;
  for (std::size_t i = 0; i < p.size(); ++i) at[p.id()[i]] = i;
  return at;
}

// Largest |a_f(i) - b_f(j)| / scale over all particles (matched by id), where
// the comparison for one component may transform the a value first.
template <class Diff>
double worst_difference(const ParticleData& a, const ParticleData& b, Diff&& diff) {
  const auto at = index_of(b);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = at.find(a.id()[i]);
    if (it == at.end()) {
      ADD_FAILURE() << "id " << a.id()[i] << " missing";
      return INFINITY;
    }
    const double d = diff(i, it->second);
    if (!(d <= worst)) worst = d;  // NaN propagates as "worse"
  }
  return worst;
}

// max_i |f_a(i) - f_b(i)| / |f_b(i)| (relative, per particle).
inline double worst_relative(const ParticleData& a, const ParticleData& b, Field f, int k = 0) {
  return worst_difference(a, b, [&](std::size_t i, std::size_t j) {
    return std::abs(a.at(f, i, k) - b.at(f, j, k)) / std::abs(b.at(f, j, k));
  });
}

inline bool all_finite(const ParticleData& p, int dim) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < dim; ++d)
      if (!std::isfinite(p.at(Field::position, i, d)) ||
          !std::isfinite(p.at(Field::velocity, i, d)) ||
          !std::isfinite(p.at(Field::acceleration, i, d)))
        return false;
    if (!(p.at(Field::density, i) > 0.0) || !(p.at(Field::entropy, i) > 0.0) ||
        !(p.at(Field::smoothing_length, i) > 0.0))
      return false;
  }
  return true;
}

}  // namespace sphs::geometry_test

#include "reference/brute_force.hpp"

namespace sphs::geometry_test {

// Engine output against the brute force (physics/reference/brute_force.hpp) run on
// `input` (the state the engine started from), every difference divided by a
// per-particle scale, since the fields span many decades:
//   H, rho, P, c, v_sig: relative;  a: c_i^2 / H_i (the size of one pressure term);
//   div v, dA/dt: v_scale_i / H_i and A_i v_scale_i / H_i (v_scale_i = |v_i| + c_i).
struct ReferenceDifferences {
  double smoothing = 0, density = 0, pressure = 0, sound_speed = 0, signal_velocity = 0;
  double acceleration = 0, velocity_divergence = 0, entropy_rate = 0;
  std::size_t force_pairs = 0;  // pairs within max(H_i, H_j), all images (brute-force count)
  std::string describe() const {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "H %.1e, rho %.1e, P %.1e, c %.1e, v_sig %.1e, a %.1e, div v %.1e, dA/dt %.1e",
                  smoothing, density, pressure, sound_speed, signal_velocity, acceleration,
                  velocity_divergence, entropy_rate);
    return buf;
  }
};

// The bounds of compare_with_brute_force. Engine and brute force add the same
// terms in a different order (the engine per cell pair, the brute force per
// periodic image), so everything agrees to rounding amplified by the H iteration
// (1e-13) and by cancellation: H, rho, P, c, v_sig to 1e-10 relative; a to 1e-9 of
// c^2/H. SPHS's div v and the switch-driven dA/dt come from the quadratic fit, a
// 10x10 (3D; 6x6 in 2D) normal-equation solve whose condition number amplifies
// the rounding (physics.md 5.4; 1e-6 in tests/engine/brute_force_check.hpp too).
inline void check_reference(const ReferenceDifferences& d) {
  EXPECT_LT(d.smoothing, 1e-10);
  EXPECT_LT(d.density, 1e-10);
  EXPECT_LT(d.pressure, 1e-10);
  EXPECT_LT(d.sound_speed, 1e-10);
  EXPECT_LT(d.signal_velocity, 1e-10);
  EXPECT_LT(d.acceleration, 1e-9);
  EXPECT_LT(d.velocity_divergence, 1e-6);
  EXPECT_LT(d.entropy_rate, 1e-6);
}

// Smallest and largest H.
inline std::pair<double, double> h_range(const ParticleData& p) {
  const double* H = p.column(Field::smoothing_length);
  const auto [lo, hi] = std::minmax_element(H, H + p.size());
  return {*lo, *hi};
}

// Adds random velocities of `fraction` times the local sound speed, from the
// entropy and the density N_H m / (V_D H^D) that the H guess implies.
inline void add_velocity_noise(ParticleData& p, int dim, const EquationOfState& eos,
                               double neighbours, double fraction, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double ball = dim == 1 ? 2.0 : dim == 2 ? std::numbers::pi : 4.0 * std::numbers::pi / 3.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double rho = neighbours * p.at(Field::mass, i) /
                       (ball * std::pow(p.at(Field::smoothing_length, i), dim));
    const double P = eos.pressure_from_entropy(rho, p.at(Field::entropy, i));
    const double c = eos.sound_speed(rho, P);
    for (int d = 0; d < dim; ++d) p.at(Field::velocity, i, d) += fraction * c * u(rng);
  }
}

template <class S>
ReferenceDifferences compare_with_brute_force(const S& scheme, const ParticleData& engine,
                                              ParticleData ref, const Box& box,
                                              const SmoothingLengthSettings& hs) {
  constexpr int Dim = S::dimension;
  ref.activate(scheme.fields());
  const BruteForceCounts counts = brute_force_step<Dim>(scheme, ref, box, hs);
  const auto at = index_of(ref);
  ReferenceDifferences out;
  out.force_pairs = counts.force.interactions;
  auto worse = [](double& w, double d) {
    if (!(d <= w)) w = d;
  };
  for (std::size_t i = 0; i < engine.size(); ++i) {
    const std::size_t j = at.at(engine.id()[i]);
    auto diff = [&](Field f, int k = 0) { return std::abs(engine.at(f, i, k) - ref.at(f, j, k)); };
    auto rel = [&](Field f) { return diff(f) / std::abs(ref.at(f, j)); };
    const double H = ref.at(Field::smoothing_length, j), c = ref.at(Field::sound_speed, j);
    double v2 = 0.0, da2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      v2 += ref.at(Field::velocity, j, d) * ref.at(Field::velocity, j, d);
      da2 += diff(Field::acceleration, d) * diff(Field::acceleration, d);
    }
    const double v_scale = std::sqrt(v2) + c;
    worse(out.smoothing, rel(Field::smoothing_length));
    worse(out.density, rel(Field::density));
    worse(out.pressure, rel(Field::pressure));
    worse(out.sound_speed, rel(Field::sound_speed));
    worse(out.signal_velocity, rel(Field::signal_velocity));
    worse(out.acceleration, std::sqrt(da2) / (c * c / H));
    if (ref.has(Field::velocity_divergence))
      worse(out.velocity_divergence, diff(Field::velocity_divergence) / (v_scale / H));
    worse(out.entropy_rate, diff(Field::entropy_rate) / (ref.at(Field::entropy, j) * v_scale / H));
  }
  return out;
}

}  // namespace sphs::geometry_test

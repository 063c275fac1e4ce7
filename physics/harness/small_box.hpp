// Small-box harness for physics unit tests (documented with a worked example in
// tests/README.md).
//
//   using Scheme = SphsScheme<2, Hoct4Kernel>;
//   SmallBox<Scheme> box(Scheme(SphsParameters{}, EquationOfState::ideal_gas(5.0 / 3.0)),
//                        Box{2, {1.0, 1.0, 1.0}, true});
//   box.perturbed_lattice(32, 0.05, /*seed=*/1);      // or lattice / random / from_arrays
//   box.set_density([](const Vec3& x) { return 1.0 + 0.1 * x[0]; });
//   box.set_pressure([](const Vec3&) { return 2.5; });
//   box.set_velocity([](const Vec3& x) { return Vec3{x[1], -x[0], 0.0}; });
//   box.step();                                       // density (H iteration) -> [gradient] ->
//   force double a0 = box.value(Field::acceleration, 0, 0);
//
// Dimension, scheme and kernel are the scheme's template parameters
// (Scheme::dimension, Scheme::Kernel). Positions are generated inside the Box;
// every field the scheme needs is allocated (scheme.fields()).
//
// Density and pressure fields: set_density(rho(x)) sets the particle masses so
// that the SPH density of a uniform distribution approximates rho(x)
// (m_i = rho(x_i) V / N) and stores rho(x_i) as the initial Field::density;
// set_pressure(P(x)) sets the entropic function A_i = P(x_i) / rho(x_i)^gamma from
// that target density (EquationOfState::entropy_from_pressure); set_entropy and
// set_internal_energy set A directly. set_velocity sets velocity and velocity_full.
//
// EXTENSION POINT (engine): the loops are evaluated by an Evaluator policy, the
// second template parameter. BruteForceEvaluator (the O(N^2) reference) is the
// default. The engine's EngineEvaluator (engine/runner/engine_evaluator.hpp) runs
// the real task graph with the same three member templates (density / gradient /
// force, signatures below): SmallBox<Scheme, EngineEvaluator>
// (tests/engine/test_harness_engine.cpp compares the two).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "eos/equation_of_state.hpp"
#include "hydro/scheme_concept.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "reference/brute_force.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "timestep/kick_drift.hpp"

namespace sphs {

using Vec3 = std::array<double, 3>;

// The loop evaluator the harness uses by default: brute_force.hpp.
struct BruteForceEvaluator {
  template <int Dim, HydroScheme S>
  BruteForceCounts density(const S& scheme, ParticleData& p, const Box& box,
                           const SmoothingLengthSettings& settings) const {
    return brute_force_density<Dim>(scheme, p, box, settings);
  }
  template <int Dim, HydroScheme S>
  LoopCounts gradient(const S& scheme, ParticleData& p, const Box& box) const {
    return brute_force_gradient<Dim>(scheme, p, box);
  }
  template <int Dim, HydroScheme S>
  LoopCounts force(const S& scheme, ParticleData& p, const Box& box) const {
    return brute_force_force<Dim>(scheme, p, box);
  }
};

template <HydroScheme S, class Evaluator = BruteForceEvaluator>
class SmallBox {
 public:
  static constexpr int Dim = S::dimension;
  using Scheme = S;
  using Kernel = typename S::Kernel;

  SmallBox(S scheme, const Box& box, Evaluator evaluator = {})
      : scheme_(std::move(scheme)), box_(box), evaluator_(std::move(evaluator)) {
    if (box_.dimension != Dim)
      throw std::invalid_argument("SmallBox: box dimension " + std::to_string(box_.dimension) +
                                  " differs from the scheme dimension " + std::to_string(Dim));
    settings_.neighbours = Kernel::template recommended_neighbours<Dim>();
    settings_.tolerance = 1e-6;
    settings_.max_iterations = 50;
  }

  // ---- particle sets --------------------------------------------------------
  // n^Dim particles on a simple cubic lattice, cell-centred (spacing L_d / n).
  SmallBox& lattice(int n) { return perturbed_lattice(n, 0.0, 0); }

  // Lattice with every coordinate displaced by a uniform random amount in
  // [-amplitude, +amplitude] x spacing (wrapped in a periodic box, clamped
  // inside a closed one).
  SmallBox& perturbed_lattice(int n, double amplitude, std::uint64_t seed) {
    std::size_t N = 1;
    for (int d = 0; d < Dim; ++d) N *= static_cast<std::size_t>(n);
    std::vector<Vec3> x(N, Vec3{0.0, 0.0, 0.0});
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    for (std::size_t k = 0; k < N; ++k) {
      std::size_t code = k;
      for (int d = 0; d < Dim; ++d) {
        const double dx = box_.size[d] / n;
        const double shift = amplitude > 0.0 ? u(rng) : 0.0;
        x[k][d] = place((static_cast<double>(code % n) + 0.5 + shift) * dx, d);
        code /= n;
      }
    }
    return from_positions(x);
  }

  // N particles uniformly at random in the box.
  SmallBox& random(std::size_t N, std::uint64_t seed) {
    std::vector<Vec3> x(N, Vec3{0.0, 0.0, 0.0});
    std::mt19937_64 rng(seed);
    for (std::size_t k = 0; k < N; ++k)
      for (int d = 0; d < Dim; ++d)
        x[k][d] = place(std::uniform_real_distribution<double>(0.0, box_.size[d])(rng), d);
    return from_positions(x);
  }

  // Given positions (and optionally masses; default: equal masses, total mass = volume,
  // i.e. rho = 1). Ids are 1..N.
  SmallBox& from_arrays(const std::vector<Vec3>& positions,
                        const std::vector<double>& masses = {}) {
    from_positions(positions);
    if (!masses.empty()) {
      if (masses.size() != positions.size())
        throw std::invalid_argument("SmallBox::from_arrays: masses and positions differ in size");
      for (std::size_t i = 0; i < masses.size(); ++i) p_.at(Field::mass, i) = masses[i];
    }
    return *this;
  }

  // ---- fields ---------------------------------------------------------------
  // rho(x): masses m_i = rho(x_i) V / N (uniform particle volume V/N), Field::density = rho(x_i).
  template <class F>
  SmallBox& set_density(F&& rho) {
    const double vol_per_particle = box_.volume() / static_cast<double>(p_.size());
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const double r = rho(position(i));
      target_density_[i] = r;
      p_.at(Field::density, i) = r;
      p_.at(Field::mass, i) = r * vol_per_particle;
    }
    return *this;
  }
  // P(x) -> A_i = P / rho_target^gamma (ideal gas relation; also right for the
  // isothermal EoS's entropy bookkeeping).
  template <class F>
  SmallBox& set_pressure(F&& P) {
    const EquationOfState& eos = eos_of_scheme();
    for (std::size_t i = 0; i < p_.size(); ++i)
      set_entropy_value(i, eos.entropy_from_pressure(target_density_[i], P(position(i))));
    return *this;
  }
  template <class F>
  SmallBox& set_internal_energy(F&& u) {
    const EquationOfState& eos = eos_of_scheme();
    for (std::size_t i = 0; i < p_.size(); ++i)
      set_entropy_value(i, eos.entropy_from_internal_energy(target_density_[i], u(position(i))));
    return *this;
  }
  template <class F>
  SmallBox& set_entropy(F&& A) {
    for (std::size_t i = 0; i < p_.size(); ++i) set_entropy_value(i, A(position(i)));
    return *this;
  }
  template <class F>
  SmallBox& set_velocity(F&& v) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const Vec3 vi = v(position(i));
      for (int d = 0; d < 3; ++d) {
        const double c = d < Dim ? vi[d] : 0.0;
        p_.at(Field::velocity, i, d) = c;
        p_.at(Field::velocity_full, i, d) = c;
      }
    }
    return *this;
  }
  // Any other field, per particle and component: f(x) -> value.
  template <class F>
  SmallBox& set_field(Field field, int component, F&& f) {
    for (std::size_t i = 0; i < p_.size(); ++i) p_.at(field, i, component) = f(position(i));
    return *this;
  }

  // ---- loops ------------------------------------------------------------------
  // Density with the full H iteration (H starts from the mean number density
  // unless set_smoothing_length / keep_smoothing_lengths was used).
  BruteForceCounts density() {
    if (!h_given_) guess_smoothing_lengths();
    h_given_ = true;  // later calls start from the converged H
    last_ = evaluator_.template density<Dim>(scheme_, p_, box_, settings_);
    return last_;
  }
  LoopCounts gradient() {
    if constexpr (S::needs_gradient_loop) {
      last_.gradient = evaluator_.template gradient<Dim>(scheme_, p_, box_);
    }
    return last_.gradient;
  }
  LoopCounts force() {
    last_.force = evaluator_.template force<Dim>(scheme_, p_, box_);
    return last_.force;
  }
  // density -> [gradient] -> force.
  BruteForceCounts step() {
    density();
    gradient();
    force();
    return last_;
  }
  // One KDK step of length dt for every particle (kick dt/2, drift dt, loops,
  // kick dt/2); positions are wrapped in a periodic box.
  void kick_drift_kick(double dt) {
    for (std::size_t i = 0; i < p_.size(); ++i)
      kick<Dim>(scheme_, p_, i, 0.5 * dt, KickHalf::opening);
    for (std::size_t i = 0; i < p_.size(); ++i) {
      drift<Dim>(scheme_, p_, i, dt);
      if (box_.periodic)
        for (int d = 0; d < Dim; ++d)
          p_.at(Field::position, i, d) = box_.wrap(p_.at(Field::position, i, d), d);
    }
    step();
    for (std::size_t i = 0; i < p_.size(); ++i)
      kick<Dim>(scheme_, p_, i, 0.5 * dt, KickHalf::closing);
  }

  // ---- settings ------------------------------------------------------------------
  SmoothingLengthSettings& smoothing_length_settings() { return settings_; }
  SmallBox& set_neighbours(double n) {
    settings_.neighbours = n;
    return *this;
  }
  SmallBox& set_resolution_eta(double eta) {
    settings_.neighbours = neighbours_from_eta<Dim, Kernel>(eta);
    return *this;
  }
  // Use the given H as the starting point (instead of the number-density guess).
  template <class F>
  SmallBox& set_smoothing_length(F&& H) {
    for (std::size_t i = 0; i < p_.size(); ++i) p_.at(Field::smoothing_length, i) = H(position(i));
    h_given_ = true;
    return *this;
  }

  // ---- reading back -------------------------------------------------------------
  std::size_t size() const { return p_.size(); }
  ParticleData& particles() { return p_; }
  const ParticleData& particles() const { return p_; }
  const S& scheme() const { return scheme_; }
  const Box& box() const { return box_; }
  const BruteForceCounts& counts() const { return last_; }
  // The loop evaluator (e.g. EngineEvaluator::last_pass() says what the engine ran).
  const Evaluator& evaluator() const { return evaluator_; }
  Evaluator& evaluator() { return evaluator_; }
  double value(Field f, std::size_t i, int component = 0) const { return p_.at(f, i, component); }
  std::vector<double> field(Field f, int component = 0) const {
    const double* c = p_.column(f, component);
    return std::vector<double>(c, c + p_.size());
  }
  Vec3 position(std::size_t i) const {
    return {p_.at(Field::position, i, 0), p_.at(Field::position, i, 1),
            p_.at(Field::position, i, 2)};
  }
  // Sum over particles of m_i * field_i (component c), e.g. total momentum change.
  double mass_weighted_sum(Field f, int component = 0) const {
    double s = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) s += p_.at(Field::mass, i) * p_.at(f, i, component);
    return s;
  }

 private:
  double place(double x, int d) const {
    if (box_.periodic) return box_.wrap(x, d);
    const double L = box_.size[d];
    return x < 0.0 ? 0.0 : (x >= L ? std::nextafter(L, 0.0) : x);
  }

  SmallBox& from_positions(const std::vector<Vec3>& x) {
    p_ = ParticleData(x.size(), scheme_.fields());
    target_density_.assign(x.size(), 1.0);
    const double m = box_.volume() / static_cast<double>(x.size());  // rho = 1 by default
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (int d = 0; d < Dim; ++d) p_.at(Field::position, i, d) = place(x[i][d], d);
      p_.at(Field::mass, i) = m;
      p_.at(Field::density, i) = 1.0;
      p_.id()[i] = static_cast<std::int64_t>(i + 1);
    }
    h_given_ = false;
    return *this;
  }

  void set_entropy_value(std::size_t i, double A) {
    p_.at(Field::entropy, i) = A;
    p_.at(Field::entropy_full, i) = A;
  }

  // The scheme's EoS when it exposes eos(), else a gamma = 5/3 ideal gas.
  const EquationOfState& eos_of_scheme() const {
    if constexpr (requires { scheme_.eos(); }) {
      return scheme_.eos();
    } else {
      static const EquationOfState default_eos = EquationOfState::ideal_gas(5.0 / 3.0);
      return default_eos;
    }
  }

  void guess_smoothing_lengths() {
    const double n = static_cast<double>(p_.size()) / box_.volume();
    const double H = smoothing_length_guess<Dim>(settings_.neighbours, n);
    for (std::size_t i = 0; i < p_.size(); ++i) p_.at(Field::smoothing_length, i) = H;
  }

  S scheme_;
  Box box_;
  Evaluator evaluator_;
  SmoothingLengthSettings settings_;
  ParticleData p_;
  std::vector<double> target_density_;
  bool h_given_ = false;
  BruteForceCounts last_;
};

// Scheme, dimension and kernel as three template arguments:
//   auto box = make_small_box<ClassicScheme, 2, CubicKernel>(ClassicParameters{}, eos, Box{...});
template <template <int, class> class SchemeT, int Dim, class K>
using SmallBoxOf = SmallBox<SchemeT<Dim, K>>;

template <template <int, class> class SchemeT, int Dim, class K, class Params>
SmallBox<SchemeT<Dim, K>> make_small_box(const Params& params, const EquationOfState& eos,
                                         const Box& box) {
  return SmallBox<SchemeT<Dim, K>>(SchemeT<Dim, K>(params, eos), box);
}

}  // namespace sphs

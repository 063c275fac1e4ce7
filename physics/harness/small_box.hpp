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
// (Scheme::dimension, Scheme::Kernel). Positions are generated inside the Box
// (particle_sets.hpp); every field the scheme needs is allocated
// (scheme.fields()). What knows no scheme (particles, settings, read back) is
// SmallBoxState (small_box_state.hpp), compiled once however many schemes a
// test uses.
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
// default. CellGridEvaluator (reference/cell_grid.hpp) finds the same pairs and
// images through a grid of cells, O(N N_H), for boxes of 10^4 particles
// (tests/schemes). The engine's EngineEvaluator (engine/runner/engine_evaluator.hpp)
// runs the real task graph with the same three member templates (density /
// gradient / force, signatures below): SmallBox<Scheme, EngineEvaluator>
// (tests/engine/test_harness_engine.cpp compares the two).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "eos/equation_of_state.hpp"
#include "harness/particle_sets.hpp"
#include "harness/small_box_state.hpp"
#include "hydro/scheme_concept.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "reference/brute_force.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "timestep/kick_drift.hpp"

namespace sphs {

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
class SmallBox : public SmallBoxState {
 public:
  static constexpr int Dim = S::dimension;
  using Scheme = S;
  using Kernel = typename S::Kernel;

  SmallBox(S scheme, const Box& box, Evaluator evaluator = {})
      : SmallBoxState(box, Dim, Kernel::template recommended_neighbours<Dim>()),
        scheme_(std::move(scheme)),
        evaluator_(std::move(evaluator)) {}

  // ---- particle sets --------------------------------------------------------
  // n^Dim particles on a simple cubic lattice, cell-centred (spacing L_d / n).
  SmallBox& lattice(int n) { return perturbed_lattice(n, 0.0, 0); }

  // Lattice with every coordinate displaced by a uniform random amount in
  // [-amplitude, +amplitude] x spacing (wrapped in a periodic box, clamped
  // inside a closed one).
  SmallBox& perturbed_lattice(int n, double amplitude, std::uint64_t seed) {
    take_positions(particle_sets::perturbed_lattice(box_, n, amplitude, seed), scheme_.fields());
    return *this;
  }

  // N particles uniformly at random in the box.
  SmallBox& random(std::size_t N, std::uint64_t seed) {
    take_positions(particle_sets::random(box_, N, seed), scheme_.fields());
    return *this;
  }

  // Given positions (and optionally masses; default: equal masses, total mass = volume,
  // i.e. rho = 1). Ids are 1..N.
  SmallBox& from_arrays(const std::vector<Vec3>& positions,
                        const std::vector<double>& masses = {}) {
    take_positions(positions, scheme_.fields());
    take_masses(masses);
    return *this;
  }

  // A copy of an existing particle set, e.g. another box's state to be run by a
  // second scheme or evaluator. It must carry every field this scheme needs. Its
  // H is the start of the next H iteration when every H > 0 (else the guess);
  // its density (where > 0, else 1) is the target density of set_pressure.
  SmallBox& from_particles(const ParticleData& particles) {
    take_particles(particles, scheme_.fields());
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
    for (std::size_t i = 0; i < p_.size(); ++i) set_velocity_value(i, v(position(i)));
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
  // unless set_smoothing_length or from_particles gave one).
  BruteForceCounts density() {
    prepare_density();
    last_ = evaluator_.template density<Dim>(scheme_, p_, box_, settings_);
    return last_;
  }
  // Density loop at the current H (the guess unless given), without iterating
  // H: the lattice sampling error of a kernel at a stated H, or the density-loop
  // fields after a change at fixed H. The H iteration's convergence test with an
  // infinite tolerance accepts the first H, so every evaluator supports it.
  BruteForceCounts density_at_fixed_h() {
    prepare_density();
    last_ = evaluator_.template density<Dim>(scheme_, p_, box_, fixed_h_settings());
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

  // ---- reading back (the rest: SmallBoxState) ------------------------------------
  const S& scheme() const { return scheme_; }
  // The loop evaluator (e.g. EngineEvaluator::last_pass() says what the engine ran).
  const Evaluator& evaluator() const { return evaluator_; }
  Evaluator& evaluator() { return evaluator_; }

 private:
  // The scheme's EoS when it exposes eos(), else a gamma = 5/3 ideal gas.
  const EquationOfState& eos_of_scheme() const {
    if constexpr (requires { scheme_.eos(); }) {
      return scheme_.eos();
    } else {
      static const EquationOfState default_eos = EquationOfState::ideal_gas(5.0 / 3.0);
      return default_eos;
    }
  }

  S scheme_;
  Evaluator evaluator_;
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

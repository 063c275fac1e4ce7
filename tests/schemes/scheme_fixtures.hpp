// Shared set-ups for the scheme tests: the box they run on (SmallBox with the
// cell-grid evaluator), scheme construction with dissipation on or off, states
// (entropy, velocities, masses, alpha) and the internal energy.
#pragma once

#include <cmath>
#include <cstddef>
#include <random>
#include <utility>

#include "eos/equation_of_state.hpp"
#include "harness/small_box.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "hydro/osph/osph_scheme.hpp"
#include "hydro/scheme_concept.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "reference/cell_grid.hpp"

namespace sphs::test {

// The boxes here hold up to 128^2 particles with 442 neighbours: too many pairs
// for the O(N^2) brute force, so the loops run over a cell grid (same pairs and
// images, reference/cell_grid.hpp).
template <HydroScheme S>
using GridBox = SmallBox<S, CellGridEvaluator>;

// A box of side 1 in the scheme's dimension, periodic or closed.
template <HydroScheme S>
GridBox<S> unit_box(S scheme, bool periodic = true) {
  return GridBox<S>(std::move(scheme), Box{S::dimension, {1.0, 1.0, 1.0}, periodic});
}

inline EquationOfState gas() {
  return EquationOfState::ideal_gas(5.0 / 3.0);
}

// Schemes with every dissipation term on (strong, constant where possible) or off.
template <int Dim, class K>
ClassicScheme<Dim, K> classic(bool dissipation) {
  ClassicParameters p;
  p.alpha = dissipation ? 1.0 : 0.0;
  p.balsara = false;  // f_B = 1: the viscosity acts on every approaching pair
  return {p, gas()};
}
template <int Dim, class K>
OsphScheme<Dim, K> osph(bool dissipation) {
  OsphParameters p;
  p.alpha = dissipation ? 1.0 : 0.0;
  p.balsara = false;
  return {p, gas()};
}
template <int Dim, class K>
SphsScheme<Dim, K> sphs_scheme(bool dissipation,
                               MassDissipationFrame frame = MassDissipationFrame::donor_cell) {
  SphsParameters p;
  p.viscosity = dissipation;
  p.entropy_dissipation = dissipation;
  p.mass_dissipation = dissipation;
  p.mass_dissipation_frame = frame;
  return {p, gas()};
}

// Random velocities of amplitude v_amp, entropies spread by +-A_spread around A0,
// masses spread by +-m_spread (relative), all from one seed.
inline void randomise_state(ParticleData& p, int dim, double A0, double A_spread, double v_amp,
                            double m_spread, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.at(Field::entropy, i) = A0 * (1.0 + A_spread * u(rng));
    for (int d = 0; d < dim; ++d) p.at(Field::velocity, i, d) = v_amp * u(rng);
    p.at(Field::mass, i) *= 1.0 + m_spread * u(rng);
  }
}

// SPHS/OSPH fields in all cases: the alpha of every particle set to `alpha` (SPHS
// raises it to max(alpha, alpha_loc, alpha_min) in the gradient finish).
inline void set_alpha(ParticleData& p, double alpha) {
  if (!p.has(Field::viscosity_alpha)) return;
  for (std::size_t i = 0; i < p.size(); ++i) p.at(Field::viscosity_alpha, i) = alpha;
}

// Specific internal energy from the stored rho and P (ideal gas): u = P / ((gamma-1) rho).
inline double internal_energy(const ParticleData& p, std::size_t i, double gamma) {
  return p.at(Field::pressure, i) / ((gamma - 1.0) * p.at(Field::density, i));
}

}  // namespace sphs::test

// Smoothing lengths for a fixed weighted neighbour number (physics.md 3.2a).
//
// Target: N_i(H) = V_nu H^nu sum_j W(r_ij, H) = N_ngb, with H the kernel support
// radius (SPH:neighbours, or SPH:resolution_eta via N_ngb = V_nu (gamma_K eta)^nu).
// This is SWIFT's h^nu sum_j W = eta^nu (SW runner_ghost.c) written for H.
//
// WHAT THE DENSITY LOOP ACCUMULATES (contract with the schemes):
//   Field::weighted_neighbours    N_i    = V_nu H_i^nu sum_j W(r_ij, H_i)
//                                        = V_nu C_nu sum_j f(q_ij)          (H^nu cancels)
//   Field::weighted_neighbours_dh dN_i/dH = -(V_nu C_nu / H_i) sum_j q_ij f'(q_ij)
// including the self term j == i. neighbour_number_terms<Dim, K>(r, inv_H) below
// gives the two per-pair contributions; reset(DensityLoop) zeroes both fields.
// Derivation: d/dH [V H^nu sum W] = V H^nu sum dW/dH + nu V H^(nu-1) sum W, and
// dW/dH = -(C/H^(nu+1)) [nu f + q f'] (physics.md 2.1), so the f terms cancel.
// Because f' <= 0 for every kernel, dN/dH >= 0: N(H) is non-decreasing, which
// makes the bisection bracket below always valid.
//
// THE ITERATION (physics.md 3.2a, SWIFT runner_ghost.c):
//   Newton step  H' = H - (N - N_ngb) / (dN/dH), clamped to [H/2, 2H] and into the
//   bisection bracket (H_low, H_high) kept per particle (N(H_low) < N_ngb < N(H_high));
//   a step outside the bracket is replaced by bisection (geometric mean if the
//   bracket is closed, else the clamp). Converged when |H' - H| < tolerance * H
//   (relative on H), or when the bracket is narrower than that. The sums then
//   belong to the current H, which is kept (not H').
//   h_min / h_max bound H (support radius, not SWIFT's h): a particle that wants
//   to go below h_min (above h_max) is accepted at the bound and flagged
//   `at_limit` (SWIFT does the same at h_max).
//   More than max_iterations density evaluations without convergence: failed.
//
// USE (engine ghost, brute-force reference):
//   SmoothingLengthIteration state;            // one per particle being iterated
//   loop { density loop for i; status = update_smoothing_length(state, p, i, s);
//          converged -> scheme.finish(DensityLoop, p, i);  iterate -> re-run for i;
//          failed -> throw RunError(smoothing_length_failure_report(state, p, i, s)); }
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "kernels/kernel.hpp"
#include "particles/particle_data.hpp"

namespace sphs {

struct SmoothingLengthSettings {
  double neighbours = 48.0;  // target weighted neighbour number N_ngb inside the support H
  double tolerance = 1e-4;   // relative tolerance on H (SPH:h_tolerance)
  double h_min = 0.0;        // lower bound on H (support radius)
  double h_max = std::numeric_limits<double>::infinity();  // upper bound on H
  int max_iterations = 30;  // density evaluations per particle per step (SPH:max_ghost_iterations)
};

enum class HStatus { converged, iterate, failed };

// Per-particle state of one H iteration (reset at the start of every ghost).
struct SmoothingLengthIteration {
  static constexpr int history_size = 6;  // last (H, N) pairs kept for the failure report
  double H_low = 0.0;                     // N(H_low) < N_ngb
  double H_high = std::numeric_limits<double>::infinity();  // N(H_high) > N_ngb
  int iterations = 0;                                       // density evaluations seen so far
  bool at_limit = false;                                    // converged at h_min or h_max
  std::array<double, history_size> H_history{};
  std::array<double, history_size> N_history{};

  void reset() { *this = SmoothingLengthIteration{}; }
  // Number of valid history entries (oldest first via history_at).
  int history_count() const { return iterations < history_size ? iterations : history_size; }
  // k = 0 is the oldest kept entry.
  double H_at(int k) const { return H_history[(first() + k) % history_size]; }
  double N_at(int k) const { return N_history[(first() + k) % history_size]; }
  // Called by update_smoothing_length once per density evaluation.
  void record(double H, double N) {
    H_history[iterations % history_size] = H;
    N_history[iterations % history_size] = N;
    ++iterations;
  }

 private:
  int first() const { return iterations < history_size ? 0 : iterations % history_size; }
};

// Per-pair contributions to weighted_neighbours and weighted_neighbours_dh
// (see the header comment); q = r * inv_H, valid for r < H (zero beyond).
struct NeighbourNumberTerms {
  double N;      // V_nu C_nu f(q)
  double dN_dH;  // -V_nu C_nu q f'(q) / H
};
template <int Dim, class K>
inline NeighbourNumberTerms neighbour_number_terms(double r, double inv_H) {
  constexpr double vc = kernels::unit_ball_volume<Dim>() * K::template normalisation<Dim>();
  const double q = r * inv_H;
  return {vc * K::template f<Dim>(q), -vc * q * K::template df_dq<Dim>(q) * inv_H};
}

// One step of the iteration for particle i after a density loop at its current
// H (Field::smoothing_length). Reads weighted_neighbours(_dh); on `iterate`
// writes the new H into Field::smoothing_length; on `converged` leaves H as is;
// on `failed` leaves H as is (the caller formats the report and throws).
inline HStatus update_smoothing_length(SmoothingLengthIteration& state, ParticleData& p,
                                       std::size_t i, const SmoothingLengthSettings& s) {
  double& H = p.at(Field::smoothing_length, i);
  const double N = p.at(Field::weighted_neighbours, i);
  const double dN = p.at(Field::weighted_neighbours_dh, i);
  state.record(H, N);

  const double F = N - s.neighbours;
  if (F == 0.0) return HStatus::converged;
  // Bracket update: N is non-decreasing in H.
  if (F < 0.0) {
    state.H_low = std::max(state.H_low, H);
  } else {
    state.H_high = std::min(state.H_high, H);
  }
  // Newton step, clamped to [H/2, 2H] (SWIFT). dN == 0 (only the self term, or
  // all neighbours at q = 0) gives no slope: take the clamp in the right direction.
  double H_new = dN > 0.0 ? H - F / dN : (F < 0.0 ? 2.0 * H : 0.5 * H);
  H_new = std::clamp(H_new, 0.5 * H, 2.0 * H);
  // Keep inside the bracket; bisect when Newton leaves it.
  if (!(H_new > state.H_low && H_new < state.H_high)) {
    if (std::isfinite(state.H_high) && state.H_low > 0.0)
      H_new = std::sqrt(state.H_low * state.H_high);
    else
      H_new = 0.5 * (state.H_low + std::min(state.H_high, 2.0 * H));
  }
  // Bounds h_min, h_max: accept the bound if the solution lies beyond it (an H
  // outside the bounds, e.g. a bad initial guess, is first moved onto the bound).
  if (H_new >= s.h_max) {
    if (H == s.h_max) {
      state.at_limit = true;
      return HStatus::converged;
    }
    H_new = s.h_max;
  } else if (H_new <= s.h_min) {
    if (H == s.h_min) {
      state.at_limit = true;
      return HStatus::converged;
    }
    H_new = s.h_min;
  }
  const bool small_step = std::abs(H_new - H) < s.tolerance * H;
  const bool narrow_bracket = state.H_high - state.H_low < s.tolerance * H;
  if (small_step || narrow_bracket) return HStatus::converged;
  if (state.iterations >= s.max_iterations) return HStatus::failed;
  H = H_new;
  return HStatus::iterate;
}

// One-line report for a particle that did not converge: id, position, target
// and last neighbour numbers, the last H iterations.
// Dim: number of position components printed.
std::string smoothing_length_failure_report(const SmoothingLengthIteration& state,
                                            const ParticleData& p, std::size_t i,
                                            const SmoothingLengthSettings& s, int dimension);

// First guess for H from a number density n: V_nu H^nu n = N_ngb.
template <int Dim>
inline double smoothing_length_guess(double neighbours, double number_density) {
  return support_for_neighbours<Dim>(neighbours, number_density);
}

}  // namespace sphs

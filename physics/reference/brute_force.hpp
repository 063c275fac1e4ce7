// The O(N^2) brute-force reference for every loop of every scheme.
//
// Every particle gathers from every particle and from EVERY periodic image
// within reach (not only the minimum image): for a periodic box the j set is
// visited once per image shift s in {-L, 0, +L}^Dim (gather_range's image of j
// is x_j + s). That covers all images as long as every reach (H_i, and
// max(H_i, H_j) in the force loop) is below the box length L in each periodic
// dimension and positions lie in [0, L); the functions check H < L and throw
// RunError otherwise. A box with fewer particles than the neighbour number is
// therefore handled exactly (the test checks rho = sum over images).
//
// The loops run through gather_range (hydro/gather.hpp) with whole-range i and
// j sets, the same code path as the engine's task bodies, so brute force and
// the task graph differ only in summation order.
//
// Density includes the H iteration (smoothing_length.hpp): unconverged
// particles are re-evaluated until every particle has converged; a particle
// that fails throws RunError with the solver's report.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "hydro/gather.hpp"
#include "hydro/loops.hpp"
#include "hydro/scheme_concept.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "reference/h_iteration.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "support/errors.hpp"

namespace sphs {

// What the brute force did.
struct BruteForceCounts {
  LoopCounts density, gradient, force;
  int density_passes = 0;  // density loop evaluations (H iterations of the slowest particle)
  int particles_at_h_limit = 0;
};

namespace reference_detail {

// Image shifts of the box: {0} for a closed box, {-L, 0, L}^Dim when periodic.
template <int Dim>
std::vector<std::array<double, 3>> image_shifts(const Box& box) {
  std::vector<std::array<double, 3>> shifts;
  if (!box.periodic) {
    shifts.push_back({0.0, 0.0, 0.0});
    return shifts;
  }
  const int n = Dim == 1 ? 3 : (Dim == 2 ? 9 : 27);
  for (int k = 0; k < n; ++k) {
    std::array<double, 3> s{0.0, 0.0, 0.0};
    int code = k;
    for (int d = 0; d < Dim; ++d) {
      s[d] = (code % 3 - 1) * box.size[d];
      code /= 3;
    }
    shifts.push_back(s);
  }
  return shifts;
}

// Periodic boxes: every H must be below the box length in every dimension.
template <int Dim>
void check_reach(const ParticleData& p, const Box& box, std::string_view loop_name) {
  if (box.dimension != Dim)
    throw RunError("brute force: box dimension " + std::to_string(box.dimension) +
                   " does not match the scheme dimension " + std::to_string(Dim));
  if (!box.periodic) return;
  const double* H = p.column(Field::smoothing_length);
  for (int d = 0; d < Dim; ++d) {
    const double* x = p.column(Field::position, d);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!box.inside(x[i], d))
        throw RunError("brute force: particle id " + std::to_string(p.id()[i]) +
                       " lies outside the periodic box along dimension " + std::to_string(d) +
                       " (x = " + std::to_string(x[i]) + "); wrap positions into [0, L) first");
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < Dim; ++d)
      if (!(H[i] < box.size[d]))
        throw RunError("brute force " + std::string(loop_name) + " loop: particle id " +
                       std::to_string(p.id()[i]) +
                       " has smoothing length H = " + std::to_string(H[i]) + " >= box size " +
                       std::to_string(box.size[d]) + " along dimension " + std::to_string(d) +
                       "; the periodic reference needs H < L (use more particles or fewer "
                       "neighbours)");
}

// reset -> gather over all images -> (no finish) for the particles flagged in `active`.
template <int Dim, class S, class Loop, class IsActive>
LoopCounts gather_all_images(const S& scheme, Loop loop, ParticleData& p, const Box& box,
                             IsActive&& is_active) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (is_active(i)) scheme.reset(loop, p, i);
  LoopCounts counts;
  for (const auto& s : image_shifts<Dim>(box))
    counts += gather_range<Dim>(scheme, loop, p, 0, n, 0, n, s.data(), is_active);
  return counts;
}

}  // namespace reference_detail

// Every particle active.
struct AllActive {
  bool operator()(std::size_t) const { return true; }
};

namespace reference_detail {

// The H iteration of the density loop (smoothing_length.hpp) over any way of
// evaluating the loop: gather_pending(pending) resets and gathers, at their
// current H, the particles i with pending(i), and returns its LoopCounts. The
// brute force below and the cell grid (cell_grid.hpp) share it, so they stop
// the iteration at the same H up to the rounding of their sums. The
// bookkeeping is in HIterationSet (h_iteration.hpp).
template <int Dim, HydroScheme S, class IsActive, class GatherPending>
BruteForceCounts iterate_density(const S& scheme, ParticleData& p, const Box& box,
                                 const SmoothingLengthSettings& settings, IsActive& is_active,
                                 GatherPending&& gather_pending) {
  HIterationSet set(p, box, settings, self_neighbours<Dim, typename S::Kernel>(), S::Kernel::name);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_active(i)) set.add(i);
  BruteForceCounts out;
  while (!set.done()) {
    check_reach<Dim>(p, box, DensityLoop::name);
    out.density += gather_pending([&](std::size_t i) { return set.pending(i); });
    ++out.density_passes;
    for (std::size_t i : set.step()) scheme.finish(DensityLoop{}, p, i);
  }
  out.particles_at_h_limit = set.at_limit();
  return out;
}

}  // namespace reference_detail

// Density loop with the full H iteration; finish(DensityLoop) for each active
// particle once its H has converged. Starting H: Field::smoothing_length
// (must be > 0; see smoothing_length_guess).
template <int Dim, HydroScheme S, class IsActive = AllActive>
BruteForceCounts brute_force_density(const S& scheme, ParticleData& p, const Box& box,
                                     const SmoothingLengthSettings& settings,
                                     IsActive is_active = {}) {
  static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
  return reference_detail::iterate_density<Dim>(
      scheme, p, box, settings, is_active, [&](const auto& pending) {
        return reference_detail::gather_all_images<Dim>(scheme, DensityLoop{}, p, box, pending);
      });
}

// Density loop at the given H, without iterating H (finish called for every active particle).
template <int Dim, HydroScheme S, class IsActive = AllActive>
LoopCounts brute_force_density_fixed_h(const S& scheme, ParticleData& p, const Box& box,
                                       IsActive is_active = {}) {
  static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
  reference_detail::check_reach<Dim>(p, box, DensityLoop::name);
  const LoopCounts c =
      reference_detail::gather_all_images<Dim>(scheme, DensityLoop{}, p, box, is_active);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_active(i)) scheme.finish(DensityLoop{}, p, i);
  return c;
}

template <int Dim, HydroScheme S, class IsActive = AllActive>
LoopCounts brute_force_gradient(const S& scheme, ParticleData& p, const Box& box,
                                IsActive is_active = {}) {
  static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
  static_assert(S::needs_gradient_loop, "this scheme has no gradient loop");
  reference_detail::check_reach<Dim>(p, box, GradientLoop::name);
  const LoopCounts c =
      reference_detail::gather_all_images<Dim>(scheme, GradientLoop{}, p, box, is_active);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_active(i)) scheme.finish(GradientLoop{}, p, i);
  return c;
}

template <int Dim, HydroScheme S, class IsActive = AllActive>
LoopCounts brute_force_force(const S& scheme, ParticleData& p, const Box& box,
                             IsActive is_active = {}) {
  static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
  reference_detail::check_reach<Dim>(p, box, ForceLoop::name);
  const LoopCounts c =
      reference_detail::gather_all_images<Dim>(scheme, ForceLoop{}, p, box, is_active);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_active(i)) scheme.finish(ForceLoop{}, p, i);
  return c;
}

// density (with H iteration) -> [gradient if S::needs_gradient_loop] -> force.
// Note: with a partial active set, inactive particles keep their stored values
// (their density/gradient results from earlier), as in the engine.
template <int Dim, HydroScheme S, class IsActive = AllActive>
BruteForceCounts brute_force_step(const S& scheme, ParticleData& p, const Box& box,
                                  const SmoothingLengthSettings& settings,
                                  IsActive is_active = {}) {
  static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
  BruteForceCounts out = brute_force_density<Dim>(scheme, p, box, settings, is_active);
  if constexpr (S::needs_gradient_loop)
    out.gradient = brute_force_gradient<Dim>(scheme, p, box, is_active);
  out.force = brute_force_force<Dim>(scheme, p, box, is_active);
  return out;
}

// The same with the dimension taken from the scheme (contracts.md form):
//   brute_force_step(scheme, particles, box, settings);
template <HydroScheme S, class IsActive = AllActive>
BruteForceCounts brute_force_step(const S& scheme, ParticleData& p, const Box& box,
                                  const SmoothingLengthSettings& settings,
                                  IsActive is_active = {}) {
  return brute_force_step<S::dimension>(scheme, p, box, settings, is_active);
}

}  // namespace sphs

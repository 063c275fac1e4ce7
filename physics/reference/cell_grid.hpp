// The loops of brute_force.hpp over a grid of cells: the same pairs and the
// same periodic images, found in O(N N_H) instead of O(N^2), for physics tests
// on boxes of 10^4 particles and hundreds of neighbours (SmallBox with
// CellGridEvaluator). No engine code: cells, pairs and images are laid out here
// and every pair runs through gather_range (hydro/gather.hpp), as in the
// brute force and the engine's task bodies.
//
// CELLS. When a loop starts, the particles are sorted (stably, so the caller's
// order is kept inside a cell) into cells whose side is at least the largest H,
// at most 64 per side (many empty cells cost more than they prune); a
// periodic side with fewer than 3 cells is one cell seen through its images.
// The caller's order is restored when the loop returns (also on a RunError), so
// particle index i means the same before and after.
//
// NEIGHBOUR CELLS. Cell c gathers from cells c + k, |k_d| <= span_d =
// ceil(reach / side_d), with reach the largest H of its active particles at
// the time of that gather (force loop: also of every particle, as the reach is
// max(H_i, H_j)): the H iteration may grow H past the side without a re-sort,
// and its later passes visit only the cells of unconverged particles. In a periodic
// box "cell c + k" beyond an edge is cell (c + k) mod n seen through the image
// shift floor((c + k) / n) L. Distinct offsets give distinct (cell, image)
// pairs, so every image within reach is visited once, however few cells there
// are: the pair set is exactly the brute force's. The checks (positions inside
// a periodic box, H < L) and the H iteration are the brute force's too, so the
// two differ only in summation order (tests/unit/test_cell_grid.cpp).
//
// All particles are active (the harness's use); brute_force.hpp has the
// partial active sets.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

#include "hydro/gather.hpp"
#include "hydro/loops.hpp"
#include "hydro/scheme_concept.hpp"
#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "reference/brute_force.hpp"
#include "smoothing_length/smoothing_length.hpp"

namespace sphs {

namespace cell_grid_detail {

template <int Dim>
class CellGrid {
 public:
  static constexpr int max_cells_per_side = 64;

  // Sorts p into cells sized for its current H (see the header comment).
  CellGrid(ParticleData& p, const Box& box) : p_(p), box_(box) {
    const std::size_t n = p.size();
    const double* H = p.column(Field::smoothing_length);
    double h_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) h_max = std::max(h_max, H[i]);
    std::size_t cells = 1;
    for (int d = 0; d < Dim; ++d) {
      const double fit = h_max > 0.0 ? std::floor(box.size[d] / h_max) : 1.0;
      int c = static_cast<int>(std::clamp(fit, 1.0, static_cast<double>(max_cells_per_side)));
      if (box.periodic && c < 3) c = 1;
      cells_[d] = c;
      side_[d] = box.size[d] / c;
      cells *= static_cast<std::size_t>(c);
    }
    std::vector<std::size_t> cell(n);
    for (std::size_t i = 0; i < n; ++i) cell[i] = cell_of(i);
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    std::stable_sort(order_.begin(), order_.end(),
                     [&](std::size_t a, std::size_t b) { return cell[a] < cell[b]; });
    p.permute(order_);
    start_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++start_[cell[i] + 1];
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  }

  // Puts the caller's particle order back.
  void restore() {
    std::vector<std::size_t> inverse(order_.size());
    for (std::size_t k = 0; k < order_.size(); ++k) inverse[order_[k]] = k;
    p_.permute(inverse);
  }

  // reset -> gather over every cell and its neighbour cells (no finish) for
  // the particles with is_active(i), at their current H. Kept out of line:
  // inlined into the H iteration it made the scheme tests' largest units
  // compile ~1.5x longer, for no run-time gain (one call per pass).
  template <class S, class Loop, class IsActive>
  [[gnu::noinline]] LoopCounts gather(const S& scheme, Loop loop, IsActive&& is_active) {
    const std::size_t n = p_.size();
    for (std::size_t i = 0; i < n; ++i)
      if (is_active(i)) scheme.reset(loop, p_, i);
    const double* H = p_.column(Field::smoothing_length);
    double h_all = 0.0;  // the force loop's reach max(H_i, H_j) involves every H_j
    if constexpr (Loop::reach_of_both)
      for (std::size_t i = 0; i < n; ++i) h_all = std::max(h_all, H[i]);
    const std::size_t cells = start_.size() - 1;
    reach_.assign(cells, -1.0);  // no active particle: nothing to gather
    for (std::size_t c = 0; c < cells; ++c)
      for (std::size_t i = start_[c]; i < start_[c + 1]; ++i)
        if (is_active(i)) reach_[c] = std::max(reach_[c], std::max(H[i], h_all));
    list_pairs();
    LoopCounts counts;
    for (const CellPair& c : pairs_)
      counts += gather_range<Dim>(scheme, loop, p_, c.i_begin, c.i_end, c.j_begin, c.j_end, c.shift,
                                  is_active);
    return counts;
  }

 private:
  // One gather_range call: the particles of one cell from one image of another.
  struct CellPair {
    std::size_t i_begin, i_end, j_begin, j_end;
    double shift[3];
  };

  // pairs_ from reach_ (see NEIGHBOUR CELLS in the header comment), in a fixed
  // order: cells in storage order, offsets with d = 0 varying fastest.
  void list_pairs() {
    pairs_.clear();
    for (std::size_t ci = 0; ci + 1 < start_.size(); ++ci) {
      if (reach_[ci] < 0.0) continue;
      int span[3] = {0, 0, 0}, width[3] = {1, 1, 1}, offsets = 1;
      for (int d = 0; d < Dim; ++d) {
        span[d] = static_cast<int>(std::ceil(reach_[ci] / side_[d]));
        if (!box_.periodic) span[d] = std::min(span[d], cells_[d] - 1);  // beyond: no cell
        width[d] = 2 * span[d] + 1;
        offsets *= width[d];
      }
      int c[3] = {0, 0, 0};
      decode(ci, c);
      for (int k = 0; k < offsets; ++k) {
        int rest = k, cj[3] = {0, 0, 0};
        CellPair pair{start_[ci], start_[ci + 1], 0, 0, {0.0, 0.0, 0.0}};
        bool outside = false;
        for (int d = 0; d < Dim; ++d) {
          const int v = c[d] + rest % width[d] - span[d];
          rest /= width[d];
          const int wraps = v >= 0 ? v / cells_[d] : -((cells_[d] - 1 - v) / cells_[d]);
          if (wraps != 0 && !box_.periodic) outside = true;
          cj[d] = v - wraps * cells_[d];
          pair.shift[d] = wraps * box_.size[d];
        }
        if (outside) continue;
        const std::size_t j = encode(cj);
        if (start_[j] == start_[j + 1]) continue;
        pair.j_begin = start_[j];
        pair.j_end = start_[j + 1];
        pairs_.push_back(pair);
      }
    }
  }

  // Positions outside a closed box go to its edge cells: that only brings them
  // closer, in cells, to everything in reach.
  std::size_t cell_of(std::size_t i) const {
    int c[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) {
      const double x = p_.at(Field::position, i, d) / side_[d];
      c[d] = static_cast<int>(std::clamp(std::floor(x), 0.0, static_cast<double>(cells_[d] - 1)));
    }
    return encode(c);
  }
  std::size_t encode(const int c[3]) const {
    std::size_t k = 0;
    for (int d = Dim - 1; d >= 0; --d) k = k * static_cast<std::size_t>(cells_[d]) + c[d];
    return k;
  }
  void decode(std::size_t k, int c[3]) const {
    for (int d = 0; d < Dim; ++d) {
      c[d] = static_cast<int>(k % static_cast<std::size_t>(cells_[d]));
      k /= static_cast<std::size_t>(cells_[d]);
    }
  }

  ParticleData& p_;
  Box box_;
  int cells_[3] = {1, 1, 1};
  double side_[3] = {1.0, 1.0, 1.0};
  std::vector<std::size_t> order_;  // sorted index k holds the caller's index order_[k]
  std::vector<std::size_t> start_;  // particles of cell c: [start_[c], start_[c + 1])
  std::vector<double> reach_;       // per cell: largest reach of its active particles, or -1
  std::vector<CellPair> pairs_;
};

// Runs f(grid) on p sorted into cells, then restores the caller's order.
template <int Dim, class F>
auto on_cell_grid(ParticleData& p, const Box& box, F&& f) {
  CellGrid<Dim> grid(p, box);
  try {
    auto result = f(grid);
    grid.restore();
    return result;
  } catch (...) {
    grid.restore();
    throw;
  }
}

// One loop other than density: gather, then finish for every particle.
template <int Dim, HydroScheme S, class Loop>
LoopCounts cell_grid_loop(const S& scheme, Loop loop, ParticleData& p, const Box& box) {
  static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
  reference_detail::check_reach<Dim>(p, box, Loop::name);
  return on_cell_grid<Dim>(p, box, [&](CellGrid<Dim>& grid) {
    const LoopCounts c = grid.gather(scheme, loop, AllActive{});
    for (std::size_t i = 0; i < p.size(); ++i) scheme.finish(loop, p, i);
    return c;
  });
}

}  // namespace cell_grid_detail

// Density loop with the full H iteration (as brute_force_density).
template <int Dim, HydroScheme S>
BruteForceCounts cell_grid_density(const S& scheme, ParticleData& p, const Box& box,
                                   const SmoothingLengthSettings& settings) {
  static_assert(S::dimension == Dim, "scheme dimension differs from Dim");
  using Grid = cell_grid_detail::CellGrid<Dim>;
  return cell_grid_detail::on_cell_grid<Dim>(p, box, [&](Grid& grid) {
    AllActive all;
    return reference_detail::iterate_density<Dim>(
        scheme, p, box, settings, all,
        [&](const auto& pending) { return grid.gather(scheme, DensityLoop{}, pending); });
  });
}

template <int Dim, HydroScheme S>
LoopCounts cell_grid_gradient(const S& scheme, ParticleData& p, const Box& box) {
  static_assert(S::needs_gradient_loop, "this scheme has no gradient loop");
  return cell_grid_detail::cell_grid_loop<Dim>(scheme, GradientLoop{}, p, box);
}

template <int Dim, HydroScheme S>
LoopCounts cell_grid_force(const S& scheme, ParticleData& p, const Box& box) {
  return cell_grid_detail::cell_grid_loop<Dim>(scheme, ForceLoop{}, p, box);
}

// The harness's Evaluator (harness/small_box.hpp) over the cell grid:
//   SmallBox<Scheme, CellGridEvaluator> box(scheme, Box{...});
struct CellGridEvaluator {
  template <int Dim, HydroScheme S>
  BruteForceCounts density(const S& scheme, ParticleData& p, const Box& box,
                           const SmoothingLengthSettings& settings) const {
    return cell_grid_density<Dim>(scheme, p, box, settings);
  }
  template <int Dim, HydroScheme S>
  LoopCounts gradient(const S& scheme, ParticleData& p, const Box& box) const {
    return cell_grid_gradient<Dim>(scheme, p, box);
  }
  template <int Dim, HydroScheme S>
  LoopCounts force(const S& scheme, ParticleData& p, const Box& box) const {
    return cell_grid_force<Dim>(scheme, p, box);
  }
};

}  // namespace sphs

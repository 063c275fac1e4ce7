// Smoothing lengths spanning four decades in one run: a nested lattice
// whose spacing shrinks by a factor f from one level to the next, equal masses,
// uniform pressure, at rest; checked against the O(N^2) brute force and run a few
// steps. Shared by the quick 2D test and the long 3D one.
//
// Level k (k = 0..K) is the square (cube) of side n s_k centred in the box,
// s_k = s_0 f^-k, minus the centred square of level k+1 (side n s_k / f); the last
// level is full. H ~ s, so H_max/H_min ~ f^K; with equal masses rho ~ s^-D and the
// entropy A = P / rho^gamma keeps P uniform (no pressure force in the continuum;
// SPH's errors at the level interfaces drive a small flow).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "geometry_util.hpp"
#include "reference/brute_force.hpp"

namespace sphs::geometry_test {

struct NestedLattice {
  int dim = 2;
  int levels = 15;        // K + 1
  int per_side = 8;       // n: lattice points per side of every level
  double factor = 2.0;    // f
  double box = 1.0;       // periodic box side L = n s_0
  double pressure = 1.0;  // uniform P
};

// The particles, with a first H from the level's spacing for `neighbours`
// (N_H = V_D (H/s)^D) and the entropy that gives P at the level's lattice density.
inline ParticleData nested_lattice(const NestedLattice& g, const FieldSet& fields, double gamma,
                                   double neighbours) {
  struct Site {
    std::array<double, 3> x;
    double spacing;
  };
  std::vector<Site> sites;
  const double c = 0.5 * g.box;
  double s = g.box / g.per_side;
  for (int k = 0; k < g.levels; ++k, s /= g.factor) {
    const double hole = k + 1 < g.levels ? 0.5 * g.per_side * s / g.factor : 0.0;
    long long total = 1;
    for (int d = 0; d < g.dim; ++d) total *= g.per_side;
    for (long long m = 0; m < total; ++m) {
      Site site{{0, 0, 0}, s};
      long long rest = m;
      bool in_hole = hole > 0.0;
      for (int d = 0; d < g.dim; ++d) {
        site.x[d] = c + (static_cast<double>(rest % g.per_side) + 0.5 - 0.5 * g.per_side) * s;
        rest /= g.per_side;
        in_hole = in_hole && std::abs(site.x[d] - c) < hole;
      }
      if (!in_hole) sites.push_back(site);
    }
  }
  const double ball = g.dim == 1   ? 2.0
                      : g.dim == 2 ? std::numbers::pi
                                   : 4.0 * std::numbers::pi / 3.0;
  const double h_over_s = std::pow(neighbours / ball, 1.0 / g.dim);
  ParticleData out(sites.size(), fields);
  const double m = 1.0 / static_cast<double>(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    for (int d = 0; d < 3; ++d) out.at(Field::position, i, d) = sites[i].x[d];
    out.at(Field::mass, i) = m;
    out.id()[i] = static_cast<std::int64_t>(i + 1);
    out.at(Field::smoothing_length, i) = h_over_s * sites[i].spacing;
    const double rho = m / std::pow(sites[i].spacing, g.dim);
    out.at(Field::entropy, i) = g.pressure / std::pow(rho, gamma);
  }
  return out;
}

// What the nested-lattice tests bound (each measured in the test that sets it).
struct NestedLatticeBounds {
  // Cell interactions per force pair: the graph follows the physical work.
  double cell_interactions_per_pair;
  // Distances computed per interacting pair over the steps: the block tree prunes.
  double distances_per_pair;
};

// The nested lattice with small random velocities (1% of the local sound speed, so the
// velocity terms, viscosity, switches and div v, are exercised too) in a periodic box:
// engine == brute force, then 10 steps (individual time steps, lazy drift, rebuilds)
// without NaN or hang, and engine == brute force again at the positions reached.
template <class Scheme>
void check_nested_lattice(const SchemeChoice& choice, const NestedLattice& g, unsigned seed,
                          int block_size, const NestedLatticeBounds& bound) {
  constexpr int Dim = Scheme::dimension;
  const Scheme scheme(choice.sphs, choice.eos);
  const double ngb = Scheme::Kernel::template recommended_neighbours<Dim>();
  ParticleData ic = nested_lattice(g, scheme_fields(choice), choice.eos.gamma, ngb);
  add_velocity_noise(ic, Dim, choice.eos, ngb, 0.01, seed);
  const Box box{Dim, {g.box, g.box, Dim == 3 ? g.box : 1.0}, true};

  EngineSettings es = converged_settings(ngb, 1e-14);
  es.space.cell_split_size = 64;  // a deep tree of many task cells
  es.space.block_size = block_size;

  auto sim = make_simulation(choice, ic, box, es);
  sim->compute_hydro();
  const ParticleData& out = sim->particles();
  const auto [h_lo, h_hi] = h_range(out);
  EXPECT_GE(h_hi / h_lo, 1e4) << "the set must span four decades in H";
  const ReferenceDifferences d = compare_with_brute_force(scheme, out, ic, box, es.smoothing);
  std::cout << "H from " << h_lo << " to " << h_hi << " (ratio " << h_hi / h_lo << "), "
            << out.size() << " particles, " << sim->space().cells().size() << " cells, "
            << sim->space().task_cells().size() << " task cells, "
            << sim->space().interaction_count() << " cell interactions for " << d.force_pairs
            << " force pairs, " << sim->graph().tasks().size() << " tasks\n"
            << "engine - brute force: " << d.describe() << "\n";
  check_reference(d);
  EXPECT_LT(static_cast<double>(sim->space().interaction_count()),
            bound.cell_interactions_per_pair * static_cast<double>(d.force_pairs));

  sim->start(true);
  LoopCounts work;
  for (int s = 0; s < 10; ++s) work += sim->step().counts;
  const double pruning = double(work.candidates) / double(work.interactions);
  std::cout << "10 steps: " << work.candidates << " distances for " << work.interactions
            << " pairs (ratio " << pruning << ")\n";
  EXPECT_LT(pruning, bound.distances_per_pair);
  const ParticleData now = sim->synchronised_state(sim->time()).gas();
  ASSERT_TRUE(all_finite(now, Dim));
  const auto [h_lo2, h_hi2] = h_range(now);
  EXPECT_GE(h_hi2 / h_lo2, 1e4);
  const ReferenceDifferences d2 = compare_with_brute_force(scheme, now, now, box, es.smoothing);
  std::cout << "after " << sim->steps_done() << " steps (t = " << sim->time()
            << "): engine - brute force: " << d2.describe() << "\n";
  check_reference(d2);
}

}  // namespace sphs::geometry_test

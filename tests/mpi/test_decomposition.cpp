// The domain decomposition without MPI (engine/mpi/decomposition.hpp): the Hilbert
// curve, the cell graph, and for every method that the assignment covers every top
// cell exactly once, gives every rank a cell, is the same on every call and thread
// count, balances the weights within the tolerances below, and that METIS cuts less
// interaction cost than the curve on a clustered case.
//
// Tolerances on the imbalance (max/mean of the ranks' weights):
//   sfc, equal weights: the optimum of any split into whole cells, ceil(C/N) N / C;
//   sfc, clustered:     1 + 2 w_max / mean (no piece exceeds the mean by more than the
//                       heaviest cell it could not split, twice for the two ends);
//   METIS, equal:       1.05 (METIS's default tolerance is 1.03 on its scaled weights);
//   METIS, clustered:   1.10 while the heaviest cell is under a tenth of the mean.
#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

#include "core/error.hpp"
#include "mpi/cell_graph.hpp"
#include "mpi/decomposition.hpp"
#include "space/space.hpp"

namespace sphs::mpi {
namespace {

using Method = DecompositionMethod;
// The methods this build has (METIS's only with SPHS_ENABLE_METIS).
const std::vector<Method> all_methods =
    metis_available()
        ? std::vector<Method>{Method::sfc, Method::metis, Method::region, Method::memory}
        : std::vector<Method>{Method::sfc};

// A grid whose cell c holds count(x, y, z) particles, costs n + n^2 (its own pairs)
// plus its share of the pairs with each of its (up to 26) neighbours, the edges
// costing n_a n_b / 8 across a face, / 32 across an edge, / 128 across a corner;
// periodic: every cell has 26 neighbours.
template <class Count>
CellGraph grid_graph(int side, bool periodic, Count count) {
  const std::array<int, 3> dims{side, side, side};
  const int n = side * side * side;
  std::vector<std::int64_t> particles(static_cast<std::size_t>(n)), cost(particles.size());
  auto id = [&](int x, int y, int z) { return x + side * (y + side * z); };
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) particles[std::size_t(id(x, y, z))] = count(x, y, z);
  std::vector<std::tuple<int, int, std::int64_t>> edges;
  for (int c = 0; c < n; ++c) {
    const std::int64_t nc = particles[std::size_t(c)];
    cost[std::size_t(c)] = nc + nc * nc;
    const int x = c % side, y = (c / side) % side, z = c / (side * side);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int X = x + dx, Y = y + dy, Z = z + dz;
          if (periodic) {
            X = (X + side) % side;
            Y = (Y + side) % side;
            Z = (Z + side) % side;
          }
          const int order = std::abs(dx) + std::abs(dy) + std::abs(dz);
          if (order == 0 || X < 0 || Y < 0 || Z < 0 || X >= side || Y >= side || Z >= side)
            continue;
          const std::int64_t w = nc * particles[std::size_t(id(X, Y, Z))] >> (2 * order + 1);
          cost[std::size_t(c)] += w;
          if (w > 0) edges.emplace_back(c, id(X, Y, Z), w);  // both ways: summed
        }
  }
  return CellGraph::from_edges(dims, 3, std::move(particles), std::move(cost), std::move(edges));
}

CellGraph uniform_graph() {
  return grid_graph(8, true, [](int, int, int) { return 200; });
}

// A halo off the centre of a 16^3 grid: 20 particles per cell far out, ~1000 at its
// centre (the cost, ~n^2, varies 2500-fold).
CellGraph clustered_graph() {
  return grid_graph(16, false, [](int x, int y, int z) {
    const double r2 = (x - 5.6) * (x - 5.6) + (y - 8.96) * (y - 8.96) + (z - 6.88) * (z - 6.88);
    return static_cast<std::int64_t>(20 + 1000 / (1 + r2 / 6.0));
  });
}

void expect_complete(const std::vector<int>& rank_of_cell, int cells, int ranks) {
  ASSERT_EQ(static_cast<int>(rank_of_cell.size()), cells);
  std::vector<int> owned(static_cast<std::size_t>(ranks), 0);
  for (int r : rank_of_cell) {
    ASSERT_GE(r, 0);
    ASSERT_LT(r, ranks);
    ++owned[static_cast<std::size_t>(r)];
  }
  for (int r = 0; r < ranks; ++r) EXPECT_GT(owned[std::size_t(r)], 0) << "rank " << r;
}

TEST(Hilbert, ConsecutiveCellsAreFaceNeighbours) {
  for (int D = 1; D <= 3; ++D) {
    const int bits = 3, side = 1 << bits;
    const int n = D == 1 ? side : D == 2 ? side * side : side * side * side;
    std::vector<std::array<int, 3>> at(static_cast<std::size_t>(n), {-1, -1, -1});
    for (int c = 0; c < n; ++c) {
      const std::array<std::uint32_t, 3> x{std::uint32_t(c % side),
                                           std::uint32_t(D > 1 ? (c / side) % side : 0),
                                           std::uint32_t(D > 2 ? c / (side * side) : 0)};
      const std::uint64_t h = hilbert_index(x, D, bits);
      ASSERT_LT(h, std::uint64_t(n));
      ASSERT_EQ(at[h][0], -1) << "index " << h << " twice";
      at[h] = {int(x[0]), int(x[1]), int(x[2])};
    }
    for (int k = 1; k < n; ++k) {
      int step = 0;
      for (int d = 0; d < 3; ++d)
        step += std::abs(at[std::size_t(k)][d] - at[std::size_t(k - 1)][d]);
      EXPECT_EQ(step, 1) << D << "D, index " << k;
    }
  }
}

TEST(Hilbert, OrderOfAnyGridIsAPermutation) {
  const std::vector<int> order = hilbert_order({5, 3, 2}, 3);
  std::set<int> seen(order.begin(), order.end());
  EXPECT_EQ(order.size(), 30u);
  EXPECT_EQ(seen.size(), 30u);
  EXPECT_EQ(*seen.begin(), 0);
  EXPECT_EQ(*seen.rbegin(), 29);
}

TEST(CellGraph, EdgesSymmetricSummedWithoutSelfLoops) {
  const CellGraph g = CellGraph::from_edges({3, 1, 1}, 1, {1, 2, 3}, {1, 2, 3},
                                            {{0, 1, 5}, {1, 0, 2}, {2, 2, 9}, {1, 2, 4}});
  ASSERT_EQ(g.edge_count(), 2);
  EXPECT_EQ(g.offsets, (std::vector<std::int64_t>{0, 1, 3, 4}));
  EXPECT_EQ(g.neighbours, (std::vector<int>{1, 0, 2, 1}));
  EXPECT_EQ(g.edge_cost, (std::vector<std::int64_t>{7, 7, 4, 4}));
}

TEST(Decomposition, EveryCellExactlyOnceEveryRankACell) {
  for (const CellGraph& g : {uniform_graph(), clustered_graph()})
    for (Method m : all_methods)
      for (int ranks : {1, 2, 3, 5, 8, 64}) {
        SCOPED_TRACE(std::string(method_name(m)) + ", " + std::to_string(ranks) + " ranks");
        expect_complete(decompose(g, ranks, m), g.cells(), ranks);
      }
}

TEST(Decomposition, SameInputSameAssignment) {
  const CellGraph g = clustered_graph();
  for (Method m : all_methods) {
    const std::vector<int> first = decompose(g, 6, m);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(decompose(g, 6, m), first) << method_name(m);
  }
}

TEST(Decomposition, RefusesMoreRanksThanCells) {
  const CellGraph g = uniform_graph();  // 512 cells
  for (Method m : all_methods) {
    try {
      decompose(g, 513, m);
      ADD_FAILURE() << "513 ranks on 512 cells accepted by " << method_name(m);
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("513 ranks"), std::string::npos) << what;
      EXPECT_NE(what.find("has 512"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  EXPECT_NO_THROW(decompose(g, 512, Method::sfc));
}

TEST(Decomposition, UniformWeightsBalance) {
  if (!metis_available()) GTEST_SKIP() << "built without METIS";
  const CellGraph g = uniform_graph();
  for (int ranks : {2, 3, 4, 7, 16}) {
    const double optimum = std::ceil(double(g.cells()) / ranks) * ranks / g.cells();
    const auto sfc = summarise(g, decompose(g, ranks, Method::sfc), ranks);
    EXPECT_LE(sfc.cost_imbalance, optimum + 1e-12) << ranks << " ranks";
    const auto metis = summarise(g, decompose(g, ranks, Method::metis), ranks);
    EXPECT_LE(metis.cost_imbalance, 1.05) << ranks << " ranks";
    std::cout << "uniform 8^3, " << ranks << " ranks: imbalance sfc " << sfc.cost_imbalance
              << ", metis " << metis.cost_imbalance << "; cut cost sfc " << sfc.cut_cost
              << ", metis " << metis.cut_cost << " of " << sfc.edge_cost << "\n";
  }
}

TEST(Decomposition, ClusteredWeightsBalanceAndMetisCutsLess) {
  if (!metis_available()) GTEST_SKIP() << "built without METIS";
  const CellGraph g = clustered_graph();
  const std::int64_t total = std::accumulate(g.cost.begin(), g.cost.end(), std::int64_t(0));
  const std::int64_t heaviest = *std::max_element(g.cost.begin(), g.cost.end());
  for (int ranks : {2, 3, 4, 6, 8}) {
    const double mean = double(total) / ranks;
    ASSERT_LT(heaviest, mean / 10) << "the METIS tolerance assumes light cells";
    const auto sfc = summarise(g, decompose(g, ranks, Method::sfc), ranks);
    const auto metis = summarise(g, decompose(g, ranks, Method::metis), ranks);
    EXPECT_LE(sfc.cost_imbalance, 1 + 2 * heaviest / mean) << ranks << " ranks";
    EXPECT_LE(metis.cost_imbalance, 1.10) << ranks << " ranks";
    EXPECT_LT(metis.cut_cost, sfc.cut_cost) << ranks << " ranks";
    std::cout << "clustered 16^3, " << ranks << " ranks: imbalance sfc " << sfc.cost_imbalance
              << ", metis " << metis.cost_imbalance << "; cut cost sfc " << sfc.cut_cost
              << ", metis " << metis.cut_cost << " of " << sfc.edge_cost << " ("
              << 100.0 * double(metis.cut_cost) / double(sfc.cut_cost) << "% of sfc's)\n";
  }
}

TEST(Decomposition, OneCellOutweighsEveryRanksShare) {
  // METIS leaves parts empty here; they take the lightest cells of the fullest rank.
  std::vector<std::int64_t> cost(64, 1);
  cost[21] = 1000000;
  std::vector<std::tuple<int, int, std::int64_t>> edges;
  for (int c = 0; c + 1 < 64; ++c) edges.emplace_back(c, c + 1, 1);
  const CellGraph g = CellGraph::from_edges({4, 4, 4}, 3, cost, cost, edges);
  for (Method m : all_methods)
    for (int ranks : {2, 5, 16, 63}) {
      SCOPED_TRACE(std::string(method_name(m)) + ", " + std::to_string(ranks) + " ranks");
      const std::vector<int> a = decompose(g, ranks, m);
      expect_complete(a, g.cells(), ranks);
      // From 3 ranks on, the curve's optimal cut leaves the heavy cell alone on its rank
      // (with 2, one side of the curve must join it).
      if (m == Method::sfc && ranks >= 3) {
        EXPECT_EQ(std::count(a.begin(), a.end(), a[21]), 1);
        const auto s = summarise(g, a, ranks);
        EXPECT_DOUBLE_EQ(s.cost_imbalance, s.imbalance_bound) << "the bound is reached";
      }
    }
}

TEST(Decomposition, WithoutMetisTheMetisMethodsAreOneLine) {
  if (metis_available()) GTEST_SKIP() << "built with METIS";
  try {
    decompose(uniform_graph(), 2, Method::metis);
    ADD_FAILURE() << "metis accepted without METIS";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("built without it"), std::string::npos) << e.what();
  }
}

TEST(Decomposition, GraphWithoutEdges) {
  // A space without gas has no interactions: the vertex weights alone decide.
  CellGraph g = CellGraph::from_edges({4, 4, 1}, 2, std::vector<std::int64_t>(16, 10),
                                      std::vector<std::int64_t>(16, 10), {});
  for (Method m : all_methods) {
    const auto s = summarise(g, decompose(g, 4, m), 4);
    EXPECT_LE(s.cost_imbalance, 1.0 + 1e-12) << method_name(m);
  }
}

// A clustered gas set as the space sees it: the graph of its interaction lists.
ParticleSet clustered_gas(std::size_t n) {
  ParticleData p(n);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool clump = i % 3 == 0;
    for (int d = 0; d < 3; ++d)
      p.at(Field::position, i, d) =
          clump ? std::clamp(0.3 + 0.05 * gauss(rng), 0.0, 0.999) : u(rng);
    p.at(Field::smoothing_length, i) = clump ? 0.02 : 0.06;
    p.at(Field::mass, i) = 1.0;
    p.id()[i] = static_cast<std::int64_t>(i + 1);
  }
  return ParticleSet(std::move(p));
}

CellGraph space_graph(int threads) {
  tbb::task_arena arena(threads);
  CellGraph g;
  arena.execute([&] {
    ParticleSet set = clustered_gas(20000);
    Box box;
    box.dimension = 3;
    box.periodic = true;
    Space space;
    space.rebuild(set, box, SpaceSettings{});
    g = cell_graph(space);
  });
  return g;
}

TEST(Decomposition, SpaceGraphSameOnOneAndTwoThreads) {
  const CellGraph one = space_graph(1), two = space_graph(2);
  ASSERT_GT(one.cells(), 8);
  EXPECT_EQ(one.particles, two.particles);
  EXPECT_EQ(one.cost, two.cost);
  EXPECT_EQ(one.neighbours, two.neighbours);
  EXPECT_EQ(one.edge_cost, two.edge_cost);
  EXPECT_EQ(std::accumulate(one.particles.begin(), one.particles.end(), std::int64_t(0)), 20000);
  for (Method m : all_methods) {
    const std::vector<int> a = decompose(one, 4, m);
    EXPECT_EQ(a, decompose(two, 4, m)) << method_name(m);
    const auto s = summarise(one, a, 4);
    std::cout << "space graph " << one.dims[0] << "^3, 20000 clustered particles, 4 ranks, "
              << method_name(m) << ": imbalance " << s.cost_imbalance << ", cut " << s.cut_edges
              << " of " << s.edges << " edges, cost "
              << 100.0 * double(s.cut_cost) / double(s.edge_cost) << "%\n";
  }
}

}  // namespace
}  // namespace sphs::mpi

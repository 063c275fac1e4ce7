// The domain decomposition: which rank owns each top-level cell (docs/mpi.md
// "Decomposition"). A pure function of the cell graph, the number of ranks and the
// method, so that it is computed once (on rank 0 of a distributed run), broadcast, and
// tested without MPI.
//
// The cell graph. One vertex per top-level cell (also the empty ones: a top cell's id
// is its grid index, space.hpp), weighted by its particle count and by the estimated
// cost of the work its owner does for it; one edge between two top cells whose task
// cells interact (the space's interaction lists), weighted by the estimated cost of
// those interactions. A cut edge is work whose data crosses between ranks.
//
// The methods (DomainDecomposition:initial_type):
//   sfc     the top cells in Hilbert order, cut into N contiguous pieces whose largest
//           estimated cost is as small as a contiguous cut allows;
//   metis   METIS_PartGraphKway on the graph (the best of 4 cuts): vertex weights the
//           estimated costs, edge weights the interaction costs;
//   region  METIS without weights (SWIFT's "region": pieces of equal cell counts);
//   memory  METIS with the particle counts as vertex weights (SWIFT's "memory").
// Every METIS call uses the same fixed seed, and METIS is serial, so every method
// gives the same assignment for the same graph on any machine, run or thread count.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace sphs::mpi {

struct CellGraph {
  std::array<int, 3> dims{1, 1, 1};  // the top grid; cell id = x + dims[0] (y + dims[1] z)
  int dimension = 3;
  std::vector<std::int64_t> particles;  // per top cell, every species
  std::vector<std::int64_t> cost;       // estimated work per top cell (>= 0)
  // Symmetric adjacency in compressed rows: the neighbours of cell c are
  // neighbours[offsets[c] .. offsets[c + 1]), increasing, never c itself.
  std::vector<std::int64_t> offsets{0};
  std::vector<int> neighbours;
  std::vector<std::int64_t> edge_cost;  // > 0, the same both ways

  int cells() const { return static_cast<int>(particles.size()); }
  std::int64_t edge_count() const { return static_cast<std::int64_t>(neighbours.size()) / 2; }
  // The graph of a grid from per-cell values and (a, b, cost) edges in any order and
  // either direction; duplicates are summed, self-edges (a == b) dropped.
  static CellGraph from_edges(std::array<int, 3> dims, int dimension,
                              std::vector<std::int64_t> particles, std::vector<std::int64_t> cost,
                              std::vector<std::tuple<int, int, std::int64_t>> edges);
};

enum class DecompositionMethod { sfc, metis, region, memory };

// The methods' names, in enumerator order (the DomainDecomposition:initial_type values,
// engine/params/schema_decomposition.cpp, and those of `sphs decompose --method`).
inline constexpr std::array<std::string_view, 4> method_names{"sfc", "metis", "region", "memory"};

std::string_view method_name(DecompositionMethod method);
DecompositionMethod method_from_name(std::string_view name);  // std::invalid_argument if unknown
bool metis_available();  // sphs was built with METIS (SPHS_ENABLE_METIS)

// The rank of every top cell, each in [0, ranks), every rank owning at least one cell
// (a rank METIS leaves empty takes the lightest cell of the rank with the most cells).
// InputError (one line naming the counts) when ranks > cells, and for a METIS method
// in a build without METIS.
std::vector<int> decompose(const CellGraph& graph, int ranks, DecompositionMethod method);

// The Hilbert index of a cell of a grid of 2^bits cells per side in `dimension`
// (1 to 3) dimensions (Skilling 2004): consecutive indices are face neighbours.
std::uint64_t hilbert_index(std::array<std::uint32_t, 3> x, int dimension, int bits);
// The top cells in Hilbert order of their grid positions.
std::vector<int> hilbert_order(std::array<int, 3> dims, int dimension);

struct RankLoad {
  int cells = 0;
  std::int64_t particles = 0;
  std::int64_t cost = 0;
  int boundary_cells = 0;  // owned cells with an edge to a cell of another rank
};

struct DecompositionSummary {
  std::vector<RankLoad> ranks;
  double cost_imbalance = 1.0;      // max / mean of the ranks' cost
  double imbalance_bound = 1.0;     // no assignment of whole top cells does better:
                                    // max(1, the heaviest cell / the mean)
  double particle_imbalance = 1.0;  // max / mean of the ranks' particles
  std::int64_t edges = 0, cut_edges = 0;
  std::int64_t edge_cost = 0, cut_cost = 0;  // summed over all / over cut edges
};

DecompositionSummary summarise(const CellGraph& graph, const std::vector<int>& rank_of_cell,
                               int ranks);

}  // namespace sphs::mpi

// METIS_PartGraphKway on the cell graph (metis_partition.hpp). METIS keeps the best of
// metis_cuts partitionings (METIS_OPTION_NCUTS): on the clustered 16^3 grid of
// tests/mpi/test_decomposition.cpp one cut loses to the Hilbert curve at 4 ranks
// (101% of its cut cost), the best of 4 beats it at 2 to 12 ranks (67-96%). METIS's integers are
// 32 bits wide on Debian (IDXTYPEWIDTH), and it sums weights in them: the weights are
// scaled so that each total stays below 2^29, every weight at least 1 (zero weights
// make METIS's target fractions undefined). The scaling is a fixed function of the
// graph, so the assignment stays deterministic.
#include "mpi/metis_partition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "core/error.hpp"

#if defined(SPHS_WITH_METIS)
#include <metis.h>
#endif

namespace sphs::mpi {

bool metis_available() {
#if defined(SPHS_WITH_METIS)
  return true;
#else
  return false;
#endif
}

#if defined(SPHS_WITH_METIS)

namespace {

std::vector<idx_t> scaled_weights(const std::vector<std::int64_t>& w) {
  constexpr double limit = double(std::int64_t(1) << 29);
  const double total = double(std::accumulate(w.begin(), w.end(), std::int64_t(0)));
  const double scale = total > limit ? limit / total : 1.0;
  std::vector<idx_t> out(w.size());
  for (std::size_t k = 0; k < w.size(); ++k)
    out[k] = static_cast<idx_t>(std::max(1.0, std::floor(double(w[k]) * scale)));
  return out;
}

std::string metis_status(int status) {
  switch (status) {
    case METIS_ERROR_INPUT:
      return "METIS_ERROR_INPUT";
    case METIS_ERROR_MEMORY:
      return "METIS_ERROR_MEMORY";
    default:
      return "METIS_ERROR " + std::to_string(status);
  }
}

}  // namespace

std::vector<int> metis_partition(const CellGraph& g, int ranks, DecompositionMethod method) {
  idx_t nvtxs = g.cells();
  idx_t ncon = 1;
  idx_t nparts = ranks;
  std::vector<idx_t> xadj(g.offsets.begin(), g.offsets.end());
  std::vector<idx_t> adjncy(g.neighbours.begin(), g.neighbours.end());
  // region: no weights; memory: particle counts; metis: costs of cells and interactions.
  std::vector<idx_t> vwgt, adjwgt;
  if (method == DecompositionMethod::memory) vwgt = scaled_weights(g.particles);
  if (method == DecompositionMethod::metis) {
    vwgt = scaled_weights(g.cost);
    adjwgt = scaled_weights(g.edge_cost);
  }
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = metis_seed;
  options[METIS_OPTION_NUMBERING] = 0;
  options[METIS_OPTION_NCUTS] = metis_cuts;
  idx_t edgecut = 0;
  std::vector<idx_t> part(static_cast<std::size_t>(nvtxs), 0);
  // METIS's k-way refinement wants at least one edge; a graph without any (a space
  // without gas interactions) is partitioned by its vertex weights alone.
  idx_t* adjacency = adjncy.empty() ? nullptr : adjncy.data();
  const int status = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjacency,
                                         vwgt.empty() ? nullptr : vwgt.data(), nullptr,
                                         adjwgt.empty() ? nullptr : adjwgt.data(), &nparts, nullptr,
                                         nullptr, options, &edgecut, part.data());
  if (status != METIS_OK)
    throw RunError("METIS_PartGraphKway failed (" + metis_status(status) + ") on " +
                   std::to_string(nvtxs) + " top-level cells and " + std::to_string(ranks) +
                   " ranks");
  return std::vector<int>(part.begin(), part.end());
}

#else

std::vector<int> metis_partition(const CellGraph&, int, DecompositionMethod method) {
  throw InputError("DomainDecomposition:initial_type " + std::string(method_name(method)) +
                   " needs METIS, and this sphs was built without it (install libmetis-dev and "
                   "reconfigure, or use initial_type sfc)");
}

#endif

}  // namespace sphs::mpi

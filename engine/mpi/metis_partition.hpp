// The METIS methods of the decomposition (decomposition.hpp): the cell graph with the
// method's weights handed to METIS_PartGraphKway with a fixed seed.
#pragma once

#include <vector>

#include "mpi/decomposition.hpp"

namespace sphs::mpi {

// The seed of every METIS call (METIS_OPTION_SEED): the same assignment on every run.
inline constexpr int metis_seed = 0;
// Partitionings METIS computes, keeping the one of the smallest cut (METIS_OPTION_NCUTS).
inline constexpr int metis_cuts = 4;

// The rank of every cell for a METIS method (2 <= ranks <= cells). InputError when sphs
// was built without METIS; RunError when METIS fails.
std::vector<int> metis_partition(const CellGraph& graph, int ranks, DecompositionMethod method);

}  // namespace sphs::mpi

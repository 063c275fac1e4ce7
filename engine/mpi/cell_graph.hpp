// The cell graph of a built space (decomposition.hpp): its top cells, their particles,
// and the estimated costs of the work on them (docs/mpi.md "Decomposition", "The cell graph").
#pragma once

#include "mpi/decomposition.hpp"

namespace sphs {
class Space;
}

namespace sphs::mpi {

// Estimated costs, in particle pairs whose distance a neighbour loop computes: a task
// cell's interaction with task cell cj costs the sum over its block pairs of
// n_gas(a) n_gas(b). A top cell's cost is that of every interaction of its task cells
// (a gather: the work of its owner) plus one per particle of any species (drifts and
// kicks); the edge between two top cells costs the interactions between their task
// cells, both ways. Self-gravity is not in the estimate.
CellGraph cell_graph(const Space& space);

}  // namespace sphs::mpi

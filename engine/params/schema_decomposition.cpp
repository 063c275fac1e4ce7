// The DomainDecomposition section of the parameter table: SWIFT's keys and meanings
// where sphs has them (docs/mpi.md "Decomposition"). Optional, as in SWIFT: `sphs
// decompose` and distributed runs read it, at its defaults when absent.
#include "params/schema.hpp"

namespace sphs {

std::vector<ParameterSpec> decomposition_parameters() {
  const std::string D = "DomainDecomposition";
  return {
      string_key(D, "initial_type", "metis",
                 "the first assignment of top-level cells to ranks: sfc (the Hilbert curve "
                 "through the top cells cut into pieces of equal estimated cost), metis (METIS "
                 "on the cell graph, weighted by the estimated costs of cells and "
                 "interactions), region (SWIFT's: METIS without weights, equal cell counts), "
                 "memory (SWIFT's: METIS balancing the particle counts)")
          // mpi::method_names (engine/mpi/decomposition.hpp); params sits below mpi.
          .one_of({"sfc", "metis", "region", "memory"}),
      string_key(D, "repartition_type", "fullcosts",
                 "how a distributed run decomposes again: none, fullcosts (SWIFT's: METIS with "
                 "the measured task costs of cells and interactions) or memory (particle "
                 "counts)")
          .one_of({"none", "fullcosts", "memory"}),
      real_key(D, "trigger", 0.05, "",
               "below 1: decompose again when the ranks' measured step times differ by more "
               "than this fraction; 2 or more: every this many steps (SWIFT's meaning)")
          .greater_than(0),
      real_key(D, "minfrac", 0.95, "",
               "a time-based decision is taken only after steps that updated at least this "
               "fraction of the particles")
          .greater_than(0.5)
          .at_most(1),
  };
}

}  // namespace sphs

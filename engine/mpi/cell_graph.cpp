// The cell graph of a built space (cell_graph.hpp).
#include "mpi/cell_graph.hpp"

#include "space/space.hpp"

namespace sphs::mpi {

CellGraph cell_graph(const Space& space) {
  const int tops = space.top_count();
  std::vector<std::int64_t> particles(static_cast<std::size_t>(tops), 0);
  for (int c = 0; c < tops; ++c)
    particles[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(space.cell(c).count());
  std::vector<std::int64_t> cost = particles;  // one per particle (drifts, kicks), then the pairs
  std::vector<std::tuple<int, int, std::int64_t>> edges;
  const std::vector<int>& task_cells = space.task_cells();
  for (std::size_t t = 0; t < task_cells.size(); ++t) {
    const int top = space.cell(task_cells[t]).top;
    for (const Interaction& in : space.interactions(static_cast<int>(t))) {
      std::int64_t pairs = 0;
      for (const BlockPair& bp : space.block_pairs(in))
        pairs += static_cast<std::int64_t>(space.cell(static_cast<int>(bp.a)).gas().count()) *
                 static_cast<std::int64_t>(space.cell(static_cast<int>(bp.b)).gas().count());
      cost[static_cast<std::size_t>(top)] += pairs;
      const int other = space.cell(in.cj).top;
      if (other != top && pairs > 0) edges.emplace_back(top, other, pairs);
    }
  }
  return CellGraph::from_edges(space.top_dims(), space.box().dimension, std::move(particles),
                               std::move(cost), std::move(edges));
}

}  // namespace sphs::mpi

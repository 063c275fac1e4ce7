// The decomposition of the top cells to ranks (decomposition.hpp; docs/mpi.md
// "Decomposition"): the cell graph, the Hilbert-curve cut, the summary. The METIS
// methods are in metis_partition.cpp.
#include "mpi/decomposition.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "core/error.hpp"
#include "mpi/metis_partition.hpp"

namespace sphs::mpi {

CellGraph CellGraph::from_edges(std::array<int, 3> dims, int dimension,
                                std::vector<std::int64_t> particles, std::vector<std::int64_t> cost,
                                std::vector<std::tuple<int, int, std::int64_t>> edges) {
  CellGraph g;
  g.dims = dims;
  g.dimension = dimension;
  g.particles = std::move(particles);
  g.cost = std::move(cost);
  const int n = g.cells();
  if (static_cast<int>(g.cost.size()) != n || dims[0] * dims[1] * dims[2] != n)
    throw std::invalid_argument("CellGraph: per-cell values do not match the grid");
  // Both directions of every undirected edge, sorted, duplicates summed.
  std::vector<std::tuple<int, int, std::int64_t>> both;
  both.reserve(2 * edges.size());
  for (const auto& [a, b, w] : edges) {
    if (a < 0 || b < 0 || a >= n || b >= n)
      throw std::invalid_argument("CellGraph: edge outside the grid");
    if (a == b) continue;
    both.emplace_back(a, b, w);
    both.emplace_back(b, a, w);
  }
  std::sort(both.begin(), both.end());
  g.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t k = 0; k < both.size();) {
    const int a = std::get<0>(both[k]), b = std::get<1>(both[k]);
    std::int64_t w = 0;
    for (; k < both.size() && std::get<0>(both[k]) == a && std::get<1>(both[k]) == b; ++k)
      w += std::get<2>(both[k]);
    g.neighbours.push_back(b);
    g.edge_cost.push_back(w);
    ++g.offsets[static_cast<std::size_t>(a) + 1];
  }
  for (int c = 0; c < n; ++c)
    g.offsets[static_cast<std::size_t>(c) + 1] += g.offsets[static_cast<std::size_t>(c)];
  return g;
}

static_assert(method_names.size() == static_cast<std::size_t>(DecompositionMethod::memory) + 1,
              "one name per method");

std::string_view method_name(DecompositionMethod method) {
  return method_names[static_cast<std::size_t>(method)];
}

DecompositionMethod method_from_name(std::string_view name) {
  for (std::size_t m = 0; m < method_names.size(); ++m)
    if (method_names[m] == name) return static_cast<DecompositionMethod>(m);
  throw std::invalid_argument("unknown decomposition method '" + std::string(name) + "'");
}

// Skilling, "Programming the Hilbert curve", AIP Conf. Proc. 707 (2004) 381: the
// coordinates are turned into the curve's "transpose" in place, whose bits, read
// from the top, interleaved over the axes, are the index.
std::uint64_t hilbert_index(std::array<std::uint32_t, 3> x, int dimension, int bits) {
  const int D = dimension;
  const std::uint32_t top = std::uint32_t(1) << (bits - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {  // inverse undo
    const std::uint32_t p = q - 1;
    for (int i = 0; i < D; ++i) {
      if (x[i] & q) {
        x[0] ^= p;
      } else {
        const std::uint32_t t = (x[0] ^ x[i]) & p;
        x[0] ^= t;
        x[i] ^= t;
      }
    }
  }
  for (int i = 1; i < D; ++i) x[i] ^= x[i - 1];  // Gray encode
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (x[D - 1] & q) t ^= q - 1;
  for (int i = 0; i < D; ++i) x[i] ^= t;
  std::uint64_t h = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < D; ++i) h = (h << 1) | ((x[i] >> b) & 1u);
  return h;
}

std::vector<int> hilbert_order(std::array<int, 3> dims, int dimension) {
  int bits = 1;
  while ((1 << bits) < std::max({dims[0], dims[1], dims[2]})) ++bits;
  const int n = dims[0] * dims[1] * dims[2];
  std::vector<std::pair<std::uint64_t, int>> keyed(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    const std::array<std::uint32_t, 3> x{std::uint32_t(c % dims[0]),
                                         std::uint32_t((c / dims[0]) % dims[1]),
                                         std::uint32_t(c / (dims[0] * dims[1]))};
    keyed[static_cast<std::size_t>(c)] = {hilbert_index(x, dimension, bits), c};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = keyed[k].second;
  return order;
}

namespace {

// Cuts `order` into exactly `ranks` non-empty contiguous pieces none heavier than
// `bound`, filling each piece as far as it goes (but leaving a cell for every piece
// still to come). False if that is impossible.
bool cut_curve(const std::vector<int>& order, const std::vector<std::int64_t>& w, int ranks,
               std::int64_t bound, std::vector<int>& rank_of_cell) {
  const int n = static_cast<int>(order.size());
  int piece = 0, in_piece = 0;
  std::int64_t sum = 0;
  for (int k = 0; k < n; ++k) {
    const int c = order[static_cast<std::size_t>(k)];
    const std::int64_t wc = w[static_cast<std::size_t>(c)];
    if (wc > bound) return false;
    if (in_piece > 0 && (sum + wc > bound || n - k <= ranks - 1 - piece)) {
      if (++piece >= ranks) return false;
      sum = 0;
      in_piece = 0;
    }
    sum += wc;
    ++in_piece;
    rank_of_cell[static_cast<std::size_t>(c)] = piece;
  }
  return piece == ranks - 1;
}

// The contiguous cut of the Hilbert order with the smallest largest piece (bisection
// on that bound; the greedy cut is feasible exactly above the optimum). `hi` stays
// feasible (the total is), so the last cut succeeds and every rank has a cell.
std::vector<int> sfc_partition(const CellGraph& g, int ranks) {
  const std::vector<int> order = hilbert_order(g.dims, g.dimension);
  const std::vector<std::int64_t>& w = g.cost;
  const std::int64_t total = std::accumulate(w.begin(), w.end(), std::int64_t(0));
  std::int64_t lo = std::max(*std::max_element(w.begin(), w.end()), (total + ranks - 1) / ranks);
  std::int64_t hi = std::max(total, lo);
  std::vector<int> rank_of_cell(w.size(), 0);
  while (lo < hi) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (cut_curve(order, w, ranks, mid, rank_of_cell))
      hi = mid;
    else
      lo = mid + 1;
  }
  cut_curve(order, w, ranks, lo, rank_of_cell);
  return rank_of_cell;
}

// METIS may leave a part empty when a cell outweighs a rank's share of the weight.
// Each empty rank (in increasing order) then takes the lightest cell (the lowest id
// among equals) of the rank owning the most cells (the lowest such rank): with at least
// as many cells as ranks, every rank ends up with a cell.
void fill_empty_ranks(const CellGraph& g, int ranks, std::vector<int>& rank_of_cell) {
  std::vector<int> owned(static_cast<std::size_t>(ranks), 0);
  for (int r : rank_of_cell) ++owned[static_cast<std::size_t>(r)];
  for (int empty = 0; empty < ranks; ++empty) {
    if (owned[static_cast<std::size_t>(empty)] > 0) continue;
    const int donor =
        static_cast<int>(std::max_element(owned.begin(), owned.end()) - owned.begin());
    int lightest = -1;
    for (int c = 0; c < g.cells(); ++c)
      if (rank_of_cell[static_cast<std::size_t>(c)] == donor &&
          (lightest < 0 ||
           g.cost[static_cast<std::size_t>(c)] < g.cost[static_cast<std::size_t>(lightest)]))
        lightest = c;
    rank_of_cell[static_cast<std::size_t>(lightest)] = empty;
    --owned[static_cast<std::size_t>(donor)];
    ++owned[static_cast<std::size_t>(empty)];
  }
}

}  // namespace

std::vector<int> decompose(const CellGraph& graph, int ranks, DecompositionMethod method) {
  const int cells = graph.cells();
  if (ranks < 1) throw InputError("the number of ranks must be at least 1");
  if (ranks > cells)
    throw InputError("cannot give each of " + std::to_string(ranks) +
                     " ranks a top-level cell: the space has " + std::to_string(cells) + " (" +
                     std::to_string(graph.dims[0]) + " x " + std::to_string(graph.dims[1]) + " x " +
                     std::to_string(graph.dims[2]) + "); use at most " + std::to_string(cells) +
                     " ranks");
  if (ranks == 1) return std::vector<int>(static_cast<std::size_t>(cells), 0);
  // The curve's cut gives every rank a cell (sfc_partition); METIS may leave one empty.
  if (method == DecompositionMethod::sfc) return sfc_partition(graph, ranks);
  std::vector<int> rank_of_cell = metis_partition(graph, ranks, method);
  fill_empty_ranks(graph, ranks, rank_of_cell);
  return rank_of_cell;
}

DecompositionSummary summarise(const CellGraph& g, const std::vector<int>& rank_of_cell,
                               int ranks) {
  DecompositionSummary s;
  s.ranks.assign(static_cast<std::size_t>(ranks), RankLoad{});
  for (int c = 0; c < g.cells(); ++c) {
    const std::size_t i = static_cast<std::size_t>(c);
    RankLoad& r = s.ranks[static_cast<std::size_t>(rank_of_cell[i])];
    ++r.cells;
    r.particles += g.particles[i];
    r.cost += g.cost[i];
    bool boundary = false;
    for (std::int64_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      const int nb = g.neighbours[static_cast<std::size_t>(e)];
      const bool cut = rank_of_cell[static_cast<std::size_t>(nb)] != rank_of_cell[i];
      boundary = boundary || cut;
      if (nb < c) continue;  // each edge once
      ++s.edges;
      s.edge_cost += g.edge_cost[static_cast<std::size_t>(e)];
      if (cut) {
        ++s.cut_edges;
        s.cut_cost += g.edge_cost[static_cast<std::size_t>(e)];
      }
    }
    if (boundary) ++r.boundary_cells;
  }
  auto imbalance = [&](auto member) {
    std::int64_t total = 0, largest = 0;
    for (const RankLoad& r : s.ranks) {
      total += r.*member;
      largest = std::max(largest, r.*member);
    }
    return total > 0 ? double(largest) * ranks / double(total) : 1.0;
  };
  s.cost_imbalance = imbalance(&RankLoad::cost);
  const std::int64_t total = std::accumulate(g.cost.begin(), g.cost.end(), std::int64_t(0));
  const std::int64_t heaviest =
      g.cost.empty() ? 0 : *std::max_element(g.cost.begin(), g.cost.end());
  if (total > 0) s.imbalance_bound = std::max(1.0, double(heaviest) * ranks / double(total));
  s.particle_imbalance = imbalance(&RankLoad::particles);
  return s;
}

}  // namespace sphs::mpi

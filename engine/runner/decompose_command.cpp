// sphs decompose (commands.hpp; docs/mpi.md "sphs decompose"): the assignment of the
// top-level cells to N ranks, computed on rank 0 and broadcast to every process.
#include <fmt/format.h>
#include <oneapi/tbb/task_arena.h>

#include <cstring>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "io/safe_file.hpp"
#include "mpi/cell_graph.hpp"
#include "mpi/communicator.hpp"
#include "mpi/decomposition.hpp"
#include "mpi/metis_partition.hpp"
#include "params/parameters.hpp"
#include "runner/commands.hpp"
#include "runner/run_setup.hpp"
#include "settings/run_settings.hpp"
#include "space/space.hpp"

namespace sphs {

namespace {

// A row of the printed per-rank table, and its header: rank cells particles weight boundary.
constexpr std::string_view row_format = "{:>6} {:>8} {:>12} {:>16} {:>10}";

struct Report {
  std::vector<std::string> lines;  // the printed report
  std::string table;               // the -o file
};

std::string method_text(mpi::DecompositionMethod m) {
  using mpi::DecompositionMethod;
  const std::string seed = "METIS_PartGraphKway, seed " + std::to_string(mpi::metis_seed);
  switch (m) {
    case DecompositionMethod::sfc:
      return "sfc (Hilbert curve, contiguous pieces of equal weight)";
    case DecompositionMethod::metis:
      return "metis (" + seed + ", weighted by cell and interaction costs)";
    case DecompositionMethod::region:
      return "region (" + seed + ", unweighted)";
    case DecompositionMethod::memory:
      return "memory (" + seed + ", weighted by particle counts)";
  }
  return "";
}

Report make_report(const Parameters& params, const mpi::CellGraph& g, int ranks,
                   mpi::DecompositionMethod method, const std::vector<int>& rank_of_cell) {
  const mpi::DecompositionSummary s = mpi::summarise(g, rank_of_cell, ranks);
  std::int64_t particles = 0, populated = 0;
  for (std::int64_t n : g.particles) {
    particles += n;
    populated += n > 0 ? 1 : 0;
  }
  const std::string grid = fmt::format("{} x {} x {}", g.dims[0], g.dims[1], g.dims[2]);
  const double cut_share = s.edge_cost > 0 ? 100.0 * double(s.cut_cost) / double(s.edge_cost) : 0;
  Report r;
  r.lines.push_back("ranks: " + std::to_string(ranks));
  r.lines.push_back("method: " + method_text(method));
  r.lines.push_back(
      fmt::format("top cells: {} = {} ({} with particles)", grid, g.cells(), populated));
  r.lines.push_back("particles: " + std::to_string(particles));
  r.lines.push_back(
      "weight: particle pairs one neighbour loop examines, plus one per particle (estimated)");
  r.lines.push_back(fmt::format(row_format, "rank", "cells", "particles", "weight", "boundary"));
  r.table = fmt::format(
      "# sphs decompose {}: {} ranks, initial_type {}, top cells {}\n"
      "# imbalance (max/mean) {:.4f} weight (bound {:.4f}), {:.4f} particles; edge cut {} of {} "
      "edges, weight {} of {}\n"
      "# rank cells particles weight boundary_cells\n",
      params.file().string(), ranks, mpi::method_name(method), grid, s.cost_imbalance,
      s.imbalance_bound, s.particle_imbalance, s.cut_edges, s.edges, s.cut_cost, s.edge_cost);
  for (int k = 0; k < ranks; ++k) {
    const mpi::RankLoad& l = s.ranks[static_cast<std::size_t>(k)];
    r.lines.push_back(fmt::format(row_format, k, l.cells, l.particles, l.cost, l.boundary_cells));
    r.table += fmt::format("{} {} {} {} {}\n", k, l.cells, l.particles, l.cost, l.boundary_cells);
  }
  r.lines.push_back(fmt::format(
      "imbalance: {:.4f} (max/mean weight; whole top cells allow no less than {:.4f}), {:.4f} "
      "(max/mean particles)",
      s.cost_imbalance, s.imbalance_bound, s.particle_imbalance));
  r.lines.push_back(fmt::format("edge cut: {} of {} edges, weight {} of {} ({:.2f}%)", s.cut_edges,
                                s.edges, s.cut_cost, s.edge_cost, cut_share));
  return r;
}

void write_table(const std::filesystem::path& path, const std::string& table) {
  io::ensure_writable_folder(std::filesystem::absolute(path).parent_path());
  io::write_text_file(path, table);
}

// Rank 0's part: everything but the broadcast. Returns the assignment.
std::vector<int> decompose_on_root(const std::filesystem::path& params_file,
                                   const DecomposeOptions& options, int ranks) {
  const Parameters params = Parameters::load(params_file, options.run.overrides);
  const RunSettings settings = read_run_settings(params, options.run);
  const std::string name =
      options.method.empty() ? settings.decomposition.initial_type : options.method;
  const mpi::DecompositionMethod method = mpi::method_from_name(name);
  RunSetup s = make_run_setup(settings);
  ParticleSet particles = s.ic.particles();
  Space space;
  mpi::CellGraph graph;
  // The space is built on the run's threads; the graph does not depend on their number.
  const int threads = s.settings.threads > 0 ? s.settings.threads : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    space.rebuild(particles, s.ic.box, s.settings.space);
    graph = mpi::cell_graph(space);
  });
  const std::vector<int> rank_of_cell = mpi::decompose(graph, ranks, method);
  const Report report = make_report(params, graph, ranks, method, rank_of_cell);
  if (!options.output_file.empty()) write_table(options.output_file, report.table);
  for (const std::string& line : report.lines) std::cout << line << "\n";
  if (!options.output_file.empty()) std::cout << "table: " << options.output_file << "\n";
  std::cout.flush();
  return rank_of_cell;
}

}  // namespace

int command_decompose(const std::filesystem::path& params_file, const DecomposeOptions& options,
                      const mpi::Communicator& world) {
  const int ranks = options.ranks > 0 ? options.ranks : world.size();
  std::vector<int> rank_of_cell;
  std::string error;
  if (world.is_root()) {
    try {
      rank_of_cell = decompose_on_root(params_file, options, ranks);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  // Every rank learns of a failure on rank 0 before the broadcast could wait for it.
  if (const std::string first = world.first_error(error); !first.empty()) throw InputError(first);
  std::vector<std::byte> bytes(rank_of_cell.size() * sizeof(int));
  if (!bytes.empty()) std::memcpy(bytes.data(), rank_of_cell.data(), bytes.size());
  world.broadcast(bytes);
  rank_of_cell.resize(bytes.size() / sizeof(int));
  if (!bytes.empty()) std::memcpy(rank_of_cell.data(), bytes.data(), bytes.size());
  world.barrier();
  if (world.distributed() && world.is_root())
    std::cout << "broadcast: the assignment of " << rank_of_cell.size() << " cells reached "
              << world.size() << " processes\n";
  return 0;
}

}  // namespace sphs

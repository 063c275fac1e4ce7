// One node of the space's cell tree (docs/architecture.md "The space and canonical order").
//
// Every cell owns one contiguous particle range of each species in that
// species' sorted ParticleData. Three levels matter:
//   top cells   the uniform grid (depth 0), at least as wide as the largest reach;
//   task cells  ("leaves" of the task level): split while a species holds more than
//               cell_split_size particles; they own the tasks of the graph;
//   blocks      cells below a task cell, split further while they hold more than
//               block_size gas particles; they never own tasks, they only prune the
//               particle pairs a hydro task hands to gather_range (a cell-level
//               Verlet list). Inside a block every species is sorted by id.
// A cell with no children is a block; a task cell may itself be a block.
//
// key: the cell's global name, (top-cell index << 32) | (rank of the cell in the
// pre-order walk of its top cell's subtree, children in octant order). It depends
// only on the particle positions and the settings, never on the order in which
// particles arrived, and it orders cells as their particles are ordered.
//
// The geometry (bounding box of the gas, H_max, the margins) is frozen at the
// rebuild; the rebuild criterion (space.hpp) guarantees that it stays valid.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "particles/particle_data.hpp"
#include "particles/species.hpp"

namespace sphs {

struct ParticleRange {
  std::size_t begin = 0, end = 0;
  std::size_t count() const { return end - begin; }
  bool empty() const { return end == begin; }
};

// Time-line summary of a cell's particles of one species, maintained by the
// time-integration tasks (kick1) and at every rebuild.
struct CellTimes {
  integertime_t ti_end_min = std::numeric_limits<integertime_t>::max();  // earliest step end
  integertime_t ti_end_max = 0;
  time_bin_t bin_min = 0;  // smallest and largest time bin (dt = dt_max / 2^bin)
  time_bin_t bin_max = 0;
};

struct Cell {
  std::array<ParticleRange, species_count> parts{};  // the particles of each species
  std::uint64_t key = 0;          // global name and canonical order (header comment)
  std::array<double, 3> loc{};    // lower corner of the cell's region
  std::array<double, 3> width{};  // extent of the region
  // Geometry of the gas at the rebuild (the hydro interaction lists and criterion).
  std::array<double, 3> bmin{};  // bounding box
  std::array<double, 3> bmax{};
  double h_max = 0.0;         // largest support radius H
  double h_limit = 0.0;       // h_max * (1 + h_margin): an H beyond forces a rebuild
  double drift_margin = 0.0;  // a particle may move this far from its rebuild position
  int depth = 0;
  int parent = -1;
  int top = -1;  // the top cell of this branch
  int child_count = 0;
  std::array<int, 8> children{-1, -1, -1, -1, -1, -1, -1, -1};  // non-empty children only
  bool task_cell = false;  // owns tasks (exactly one per branch from the top)
  int task_cell_id = -1;   // index into Space::task_cells() for task cells
  std::array<CellTimes, species_count> times{};

  const ParticleRange& range(Species s) const { return parts[index_of(s)]; }
  const ParticleRange& gas() const { return range(Species::gas); }
  // Particles of every species.
  std::size_t count() const {
    std::size_t n = 0;
    for (const ParticleRange& r : parts) n += r.count();
    return n;
  }
  // Earliest step end over every species.
  integertime_t ti_end_min() const {
    integertime_t t = std::numeric_limits<integertime_t>::max();
    for (const CellTimes& c : times) t = c.ti_end_min < t ? c.ti_end_min : t;
    return t;
  }
  bool is_block() const { return child_count == 0; }
};

}  // namespace sphs

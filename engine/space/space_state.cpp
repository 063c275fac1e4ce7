// Space::save_state / restore_state (space.hpp): the space of a checkpoint.
//
// The space is stored as it is rather than rebuilt on restart: a rebuild from
// the current positions would give other cells and lists than the ones the
// interrupted run keeps using until its next rebuild (the tree is canonical for
// the positions it was built from, which are those of the last rebuild, not the
// current ones), hence sums in another
// order and results that differ in the last bits.
#include <string>
#include <type_traits>
#include <utility>

#include "core/state_archive.hpp"
#include "space/box_state.hpp"
#include "space/space.hpp"

namespace sphs {

namespace {

// Every stored member of a Cell / Interaction, one accessor each, in file order.
// One list serves writing and reading, so the two cannot get out of step.
template <class F>
void cell_fields(F&& f) {
  for (std::size_t s = 0; s < species_count; ++s) {
    f([s](Cell & c) -> auto& { return c.parts[s].begin; });
    f([s](Cell & c) -> auto& { return c.parts[s].end; });
  }
  f([](Cell & c) -> auto& { return c.key; });
  for (int d = 0; d < 3; ++d) {
    f([d](Cell & c) -> auto& { return c.loc[static_cast<std::size_t>(d)]; });
    f([d](Cell & c) -> auto& { return c.width[static_cast<std::size_t>(d)]; });
    f([d](Cell & c) -> auto& { return c.bmin[static_cast<std::size_t>(d)]; });
    f([d](Cell & c) -> auto& { return c.bmax[static_cast<std::size_t>(d)]; });
  }
  f([](Cell & c) -> auto& { return c.h_max; });
  f([](Cell & c) -> auto& { return c.h_limit; });
  f([](Cell & c) -> auto& { return c.drift_margin; });
  f([](Cell & c) -> auto& { return c.depth; });
  f([](Cell & c) -> auto& { return c.parent; });
  f([](Cell & c) -> auto& { return c.top; });
  f([](Cell & c) -> auto& { return c.child_count; });
  for (int k = 0; k < 8; ++k)
    f([k](Cell & c) -> auto& { return c.children[static_cast<std::size_t>(k)]; });
  f([](Cell & c) -> auto& { return c.task_cell; });
  f([](Cell & c) -> auto& { return c.task_cell_id; });
  for (std::size_t s = 0; s < species_count; ++s) {
    f([s](Cell & c) -> auto& { return c.times[s].ti_end_min; });
    f([s](Cell & c) -> auto& { return c.times[s].ti_end_max; });
    f([s](Cell & c) -> auto& { return c.times[s].bin_min; });
    f([s](Cell & c) -> auto& { return c.times[s].bin_max; });
  }
}

template <class F>
void interaction_fields(F&& f) {
  f([](Interaction & in) -> auto& { return in.cj; });
  for (int d = 0; d < 3; ++d)
    f([d](Interaction & in) -> auto& { return in.shift[static_cast<std::size_t>(d)]; });
  f([](Interaction & in) -> auto& { return in.pairs_begin; });
  f([](Interaction & in) -> auto& { return in.pairs_end; });
}

template <class F>
void block_pair_fields(F&& f) {
  f([](BlockPair & p) -> auto& { return p.a; });
  f([](BlockPair & p) -> auto& { return p.b; });
}

// Column element type of a member (std::vector<bool> has no data()).
template <class Member>
using stored_t = std::conditional_t<std::is_same_v<Member, bool>, std::uint8_t, Member>;

// Struct arrays are stored column by column: no padding bytes in the file.
template <class S, class Fields>
void write_columns(StateWriter& out, const std::vector<S>& items, Fields fields) {
  out.value<std::uint64_t>(items.size());
  fields([&](auto get) {
    using T = stored_t<std::remove_reference_t<decltype(get(std::declval<S&>()))>>;
    std::vector<T> column(items.size());
    for (std::size_t k = 0; k < items.size(); ++k)
      column[k] = static_cast<T>(get(const_cast<S&>(items[k])));
    out.vector(column);
  });
}

template <class S, class Fields>
void read_columns(StateReader& in, std::vector<S>& items, Fields fields) {
  const auto n = in.value<std::uint64_t>();
  if (n > in.remaining()) in.fail("restart data is cut short (truncated file?)");
  items.assign(static_cast<std::size_t>(n), S{});
  fields([&](auto get) {
    using Member = std::remove_reference_t<decltype(get(std::declval<S&>()))>;
    const std::vector<stored_t<Member>> column = in.vector<stored_t<Member>>(n);
    for (std::size_t k = 0; k < items.size(); ++k) get(items[k]) = static_cast<Member>(column[k]);
  });
}

template <class T, class Limit>
void check_indices(const StateReader& in, const std::vector<T>& v, Limit limit, const char* what) {
  for (const T x : v)
    if (x < 0 || static_cast<std::uint64_t>(x) >= static_cast<std::uint64_t>(limit))
      in.fail(std::string("inconsistent space in the restart data (") + what + ")");
}

template <class T>
void check_offsets(const StateReader& in, const std::vector<T>& offsets, std::size_t lists,
                   std::size_t total, const char* what) {
  bool ok = offsets.size() == lists + 1 && offsets.front() == 0 && offsets.back() == total;
  for (std::size_t k = 1; ok && k < offsets.size(); ++k) ok = offsets[k - 1] <= offsets[k];
  if (!ok) in.fail(std::string("inconsistent space in the restart data (") + what + ")");
}

}  // namespace

void Space::save_state(StateWriter& out) const {
  out.tag("space");
  write_box(out, box_);
  out.value(settings_.cell_split_size);
  out.value(settings_.block_size);
  out.value(settings_.h_margin);
  out.value(settings_.drift_fraction);
  out.value(settings_.max_top_cells);
  out.value(settings_.max_depth);
  for (int d : top_dims_) out.value(d);
  out.value(top_count_);
  out.value(h_max_);
  write_columns(out, cells_, [](auto f) { cell_fields(f); });
  out.vector(task_cells_);
  write_columns(out, interactions_, [](auto f) { interaction_fields(f); });
  out.vector(interaction_offsets_);
  write_columns(out, block_pairs_, [](auto f) { block_pair_fields(f); });
  out.vector(blocks_);
  out.vector(block_offsets_);
}

void Space::restore_state(StateReader& in, const ParticleSet& particles) {
  in.expect_tag("space");
  box_ = read_box(in);
  settings_.cell_split_size = in.value<int>();
  settings_.block_size = in.value<int>();
  settings_.h_margin = in.value<double>();
  settings_.drift_fraction = in.value<double>();
  settings_.max_top_cells = in.value<int>();
  settings_.max_depth = in.value<int>();
  for (int& d : top_dims_) d = in.value<int>();
  top_count_ = in.value<int>();
  h_max_ = in.value<double>();
  read_columns(in, cells_, [](auto f) { cell_fields(f); });
  task_cells_ = in.vector<int>();
  read_columns(in, interactions_, [](auto f) { interaction_fields(f); });
  interaction_offsets_ = in.vector<std::uint32_t>();
  read_columns(in, block_pairs_, [](auto f) { block_pair_fields(f); });
  blocks_ = in.vector<int>();
  block_offsets_ = in.vector<std::uint32_t>();

  // The checksum has passed by now; these checks keep a file written by
  // inconsistent code from turning into out-of-bounds reads.
  if (top_count_ < 0 || static_cast<std::size_t>(top_count_) > cells_.size())
    in.fail("inconsistent space in the restart data (top grid)");
  const std::size_t nc = cells_.size();
  for (const Cell& c : cells_) {
    bool ok = c.child_count >= 0 && c.child_count <= 8 && c.parent < static_cast<int>(nc) &&
              c.task_cell_id < static_cast<int>(nc);
    for (Species s : all_species())
      ok = ok && c.range(s).begin <= c.range(s).end && c.range(s).end <= particles.size(s);
    for (int k = 0; ok && k < c.child_count; ++k)
      ok = c.children[static_cast<std::size_t>(k)] >= 0 &&
           c.children[static_cast<std::size_t>(k)] < static_cast<int>(nc);
    if (!ok) in.fail("inconsistent space in the restart data (cells)");
  }
  check_indices(in, task_cells_, nc, "task cells");
  check_indices(in, blocks_, nc, "blocks");
  check_offsets(in, interaction_offsets_, task_cells_.size(), interactions_.size(), "lists");
  check_offsets(in, block_offsets_, task_cells_.size(), blocks_.size(), "blocks");
  for (const Interaction& i : interactions_)
    if (i.cj < 0 || static_cast<std::size_t>(i.cj) >= nc || i.pairs_begin > i.pairs_end ||
        i.pairs_end > block_pairs_.size())
      in.fail("inconsistent space in the restart data (interactions)");
  for (const BlockPair& p : block_pairs_)
    if (p.a >= nc || p.b >= nc) in.fail("inconsistent space in the restart data (block pairs)");
}

}  // namespace sphs

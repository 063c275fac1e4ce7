// One interaction of a task cell's list through gather_ranges (physics/hydro/
// gather.hpp): the gas of the target blocks gathers from the gas of the source
// blocks, one gather call per target block with all its source blocks (adjacent
// ones merged), so each particle adds its sums once per interaction instead of
// once per block pair, and gather_ranges packs the sources once for all targets
// of the block. Block pairs come grouped by target block (Space::walk_blocks
// descends the target first). Ops: a scheme, or any type with the same loop
// functions (the limiter's bin gather, the conservative-pairs reaction).
#pragma once

#include <vector>

#include "hydro/gather.hpp"
#include "space/space.hpp"

namespace sphs {

template <int Dim, class Ops, class Loop, class IsActive>
LoopCounts gather_interaction(const Space& space, const Ops& ops, Loop loop, ParticleData& gas,
                              const Interaction& in, IsActive&& active) {
  thread_local std::vector<SourceRange> sources;
  LoopCounts counts;
  const auto pairs = space.block_pairs(in);
  for (std::size_t k = 0; k < pairs.size();) {
    const ParticleRange a = space.cell(static_cast<int>(pairs[k].a)).gas();
    sources.clear();
    for (; k < pairs.size() && space.cell(static_cast<int>(pairs[k].a)).gas().begin == a.begin;
         ++k) {
      const ParticleRange b = space.cell(static_cast<int>(pairs[k].b)).gas();
      if (!sources.empty() && sources.back().end == b.begin)
        sources.back().end = b.end;
      else
        sources.push_back({b.begin, b.end});
    }
    counts += gather_ranges<Dim>(ops, loop, gas, a.begin, a.end, sources.data(), sources.size(),
                                 in.shift.data(), active);
  }
  return counts;
}

}  // namespace sphs

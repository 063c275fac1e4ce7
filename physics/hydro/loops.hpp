// The three neighbour loops of an SPH step and the geometry of one pair.
//
// A loop is a tag type. Every scheme implements, for each loop it uses,
//   reset / zero_sums / interact / add / finish
// (see scheme_concept.hpp). The engine's task bodies and the brute-force
// reference drive the same functions through gather_range() below, so the
// task graph and the O(N^2) reference differ only in summation order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sphs {

// Density loop: i gathers from every j with r_ij < H_i (self term included).
struct DensityLoop {
  static constexpr std::string_view name = "density";
  static constexpr bool reach_of_both = false;
};
// Gradient loop (SPHS, OSPH): i gathers from every j with r_ij < H_i.
struct GradientLoop {
  static constexpr std::string_view name = "gradient";
  static constexpr bool reach_of_both = false;
};
// Force loop: i gathers from every j with r_ij < max(H_i, H_j), because the
// symmetrised kernel gradient 0.5[grad W(H_i) + grad W(H_j)] (physics.md 3.5)
// is non-zero as long as either support covers the pair.
struct ForceLoop {
  static constexpr std::string_view name = "force";
  static constexpr bool reach_of_both = true;
};

// Separation of particle i from (the periodic image of) particle j.
struct PairGeometry {
  double dx[3];  // x_i - x_j (components beyond the dimension are zero)
  double r2;     // |dx|^2; exactly 0 for i == j
};

// The neighbours of one target particle i found by one gather call, in source
// order, for schemes that take them in one batch: a scheme may provide
//   interact_batch(loop, view, i, const NeighbourList&, sums)
// next to interact(); gather_ranges then calls it once per target and call
// instead of interact() once per pair (SPHS's gradient loop: its 85 fit sums
// are accumulated across neighbours in SIMD lanes). Entry t is particle j(t)
// at x_i - x_j(image) = (dx[0][t], dx[1][t], dx[2][t]) (zero beyond the
// dimension), r^2 = r2[t]; the arrays stay valid during the call only.
struct NeighbourList {
  std::size_t count = 0;
  const std::uint32_t* near = nullptr;  // packed entry of neighbour t
  const std::size_t* index = nullptr;   // particle index of packed entry k
  const double* r2 = nullptr;
  const double* dx[3] = {nullptr, nullptr, nullptr};
  std::size_t j(std::size_t t) const { return index[near[t]]; }
};

// What one call of gather_range did, for cost accounting (the run's `cost:` line).
struct LoopCounts {
  std::size_t candidates = 0;    // pairs whose distance was computed
  std::size_t interactions = 0;  // pairs within reach, passed to the scheme
  LoopCounts& operator+=(const LoopCounts& o) {
    candidates += o.candidates;
    interactions += o.interactions;
    return *this;
  }
};

}  // namespace sphs

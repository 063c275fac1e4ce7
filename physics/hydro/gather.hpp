// The one neighbour traversal of sphs: active particles of an index range
// [i_begin, i_end) gather from the particles of [j_begin, j_end), the latter
// displaced by a periodic shift. It knows nothing of cells or tasks: the
// engine calls it with the ranges of two cells, the brute-force reference with
// the whole particle set and every periodic image.
//
// Determinism: sums for particle i are accumulated in a fixed order inside one
// call (j order, or the fixed lane order of a scheme's interact_batch) and
// added to the stored sums once at the end (scheme.add), so the result depends
// only on the order of calls, which the engine fixes.
//
// Speed. Most candidate pairs are out of reach (several candidates
// per interaction remain after the engine's block pruning), and on a
// disordered particle distribution a branch per candidate is mispredicted
// often. So gather_ranges packs the source positions of one call into
// contiguous arrays, then per target particle i
//   1. computes r_ij^2 for every candidate and selects those within reach
//      (density/gradient r < H_i; force r < max(H_i, H_j)) into a compact
//      neighbour list (packed index, r^2, dx), eight candidates at a time with
//      AVX-512 compress instructions where available, branch-free otherwise;
//   2. calls scheme.interact over that list, in source order, so the sums are
//      those of a plain loop over all sources (or the scheme's interact_batch
//      once with the whole list, loops.hpp NeighbourList).
// r^2 is computed the same way for every candidate (dx^2 first, then fused
// multiply-adds), and the r^2 that decides "within reach" is the one passed to
// the scheme, whatever the position of j in its range.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define SPHS_GATHER_AVX512 1
#endif

#include "hydro/loops.hpp"
#include "particles/particle_data.hpp"

namespace sphs {

// A contiguous range of source particles [begin, end).
struct SourceRange {
  std::size_t begin, end;
};

namespace gather_detail {

// Candidates are processed in groups of this many (one AVX-512 register of
// doubles); the packed arrays are padded to a multiple of it with particles
// at infinity, which are never within reach.
inline constexpr std::size_t lanes = 8;

// Per-thread buffers of gather_ranges, grown on demand and never shrunk, so a
// task body allocates nothing once the first steps have run.
struct Scratch {
  std::vector<double> x[3];         // packed source positions (not shifted)
  std::vector<double> H2;           // packed H_j^2 (loops whose reach involves H_j)
  std::vector<std::size_t> index;   // particle index of packed entry k
  std::vector<std::uint32_t> near;  // packed entries within reach of the current i, ascending
  std::vector<double> near_r2;      // their r_ij^2
  std::vector<double> near_dx[3];   // their x_i - x_j(image)
  void fit(std::size_t n) {
    if (index.size() >= n) return;
    for (auto& c : x) c.resize(n);
    H2.resize(n);
    index.resize(n);
    // The compress stores write a whole group past the last neighbour.
    near.resize(n + lanes);
    near_r2.resize(n + lanes);
    for (auto& c : near_dx) c.resize(n + lanes);
  }
};

inline Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Selection of the packed candidates [0, n) (n a multiple of lanes) within
// reach of a target at xi: fills near / near_r2 / near_dx, returns the count.
template <int Dim, bool ReachOfBoth>
std::size_t select_neighbours(Scratch& buf, std::size_t n, const double xi[3], double Hi2) {
  const double* __restrict px = buf.x[0].data();
  const double* __restrict py = buf.x[1].data();
  const double* __restrict pz = buf.x[2].data();
  const double* __restrict H2 = buf.H2.data();
  std::uint32_t* __restrict near = buf.near.data();
  double* __restrict near_r2 = buf.near_r2.data();
  double* __restrict ndx = buf.near_dx[0].data();
  double* __restrict ndy = buf.near_dx[1].data();
  double* __restrict ndz = buf.near_dx[2].data();
  std::size_t m = 0;
#if SPHS_GATHER_AVX512
  const __m512d xi0 = _mm512_set1_pd(xi[0]);
  const __m512d xi1 = _mm512_set1_pd(xi[1]);
  const __m512d xi2 = _mm512_set1_pd(xi[2]);
  const __m512d hi2 = _mm512_set1_pd(Hi2);
  const __m256i lane_id = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::size_t k = 0; k < n; k += lanes) {
    const __m512d dx = _mm512_sub_pd(xi0, _mm512_loadu_pd(px + k));
    __m512d r2 = _mm512_mul_pd(dx, dx);
    __m512d dy = _mm512_setzero_pd(), dz = _mm512_setzero_pd();
    if constexpr (Dim >= 2) {
      dy = _mm512_sub_pd(xi1, _mm512_loadu_pd(py + k));
      r2 = _mm512_fmadd_pd(dy, dy, r2);
    }
    if constexpr (Dim == 3) {
      dz = _mm512_sub_pd(xi2, _mm512_loadu_pd(pz + k));
      r2 = _mm512_fmadd_pd(dz, dz, r2);
    }
    __m512d reach2 = hi2;
    // (The masked form: the plain _mm512_max_pd trips GCC 12's -Wmaybe-uninitialized.)
    if constexpr (ReachOfBoth) reach2 = _mm512_mask_max_pd(hi2, 0xFF, hi2, _mm512_loadu_pd(H2 + k));
    const __mmask8 in = _mm512_cmp_pd_mask(r2, reach2, _CMP_LT_OQ);
    if (in == 0) continue;
    const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), lane_id);
    // Register-destination compress and a plain store: the memory-destination
    // form is microcoded and slow on AMD Zen 4.
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(near + m), _mm256_maskz_compress_epi32(in, idx));
    _mm512_storeu_pd(near_r2 + m, _mm512_maskz_compress_pd(in, r2));
    _mm512_storeu_pd(ndx + m, _mm512_maskz_compress_pd(in, dx));
    if constexpr (Dim >= 2) _mm512_storeu_pd(ndy + m, _mm512_maskz_compress_pd(in, dy));
    if constexpr (Dim == 3) _mm512_storeu_pd(ndz + m, _mm512_maskz_compress_pd(in, dz));
    m += static_cast<std::size_t>(__builtin_popcount(in));
  }
#else
  // Written unconditionally, counted conditionally: no branch per candidate.
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = xi[0] - px[k];
    double r2 = dx * dx, dy = 0.0, dz = 0.0;
    if constexpr (Dim >= 2) {
      dy = xi[1] - py[k];
      r2 = std::fma(dy, dy, r2);
    }
    if constexpr (Dim == 3) {
      dz = xi[2] - pz[k];
      r2 = std::fma(dz, dz, r2);
    }
    double reach2 = Hi2;
    if constexpr (ReachOfBoth) reach2 = std::max(Hi2, H2[k]);
    near[m] = static_cast<std::uint32_t>(k);
    near_r2[m] = r2;
    ndx[m] = dx;
    ndy[m] = dy;
    ndz[m] = dz;
    m += r2 < reach2 ? 1 : 0;
  }
#endif
  return m;
}

}  // namespace gather_detail

// IsActive: callable bool(std::size_t i), resolved at compile time.
// The active particles of [i_begin, i_end) gather from every source range in
// `sources` (in the given order) and add their sums ONCE per call: the stored
// sums of a scheme may be wide (SPHS keeps 85 fit moments per particle), so
// the engine hands all pruned blocks of one cell pair to a single call.
template <int Dim, class Scheme, class Loop, class IsActive>
LoopCounts gather_ranges(const Scheme& scheme, Loop loop, ParticleData& particles,
                         std::size_t i_begin, std::size_t i_end, const SourceRange* sources,
                         std::size_t source_count, const double shift[3], IsActive&& is_active) {
  static_assert(Dim >= 1 && Dim <= 3);
  using gather_detail::lanes;
  LoopCounts counts;
  const double* x[3] = {particles.column(Field::position, 0), particles.column(Field::position, 1),
                        particles.column(Field::position, 2)};
  const double* H = particles.column(Field::smoothing_length);

  std::size_t n = 0;
  for (std::size_t s = 0; s < source_count; ++s) n += sources[s].end - sources[s].begin;
  if (n == 0) return counts;
  const std::size_t n_padded = (n + lanes - 1) / lanes * lanes;
  gather_detail::Scratch& buf = gather_detail::scratch();
  bool packed = false;  // packed lazily: a call may have no active target
  auto view = scheme.view(particles);

  for (std::size_t i = i_begin; i < i_end; ++i) {
    if (!is_active(i)) continue;
    if (!packed) {
      buf.fit(n_padded);
      std::size_t k = 0;
      for (std::size_t s = 0; s < source_count; ++s)
        for (std::size_t j = sources[s].begin; j < sources[s].end; ++j, ++k) {
          for (int d = 0; d < 3; ++d) buf.x[d][k] = d < Dim ? x[d][j] : 0.0;
          if constexpr (Loop::reach_of_both) buf.H2[k] = H[j] * H[j];
          buf.index[k] = j;
        }
      for (; k < n_padded; ++k) {
        for (int d = 0; d < 3; ++d) buf.x[d][k] = std::numeric_limits<double>::infinity();
        buf.H2[k] = 0.0;
        buf.index[k] = 0;
      }
      packed = true;
    }
    double xi[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < Dim; ++d) xi[d] = x[d][i] - shift[d];
    const std::size_t m =
        gather_detail::select_neighbours<Dim, Loop::reach_of_both>(buf, n_padded, xi, H[i] * H[i]);

    auto sums = scheme.zero_sums(loop);
    if constexpr (requires(const NeighbourList& list) {
                    scheme.interact_batch(loop, view, i, list, sums);
                  }) {
      // Components beyond the dimension hold stale values: zero them (the
      // scheme may read all three).
      for (int d = Dim; d < 3; ++d) std::fill_n(buf.near_dx[d].data(), m, 0.0);
      const NeighbourList list{
          m,
          buf.near.data(),
          buf.index.data(),
          buf.near_r2.data(),
          {buf.near_dx[0].data(), buf.near_dx[1].data(), buf.near_dx[2].data()}};
      scheme.interact_batch(loop, view, i, list, sums);
    } else {
      for (std::size_t t = 0; t < m; ++t) {
        PairGeometry g{{0.0, 0.0, 0.0}, buf.near_r2[t]};
        for (int d = 0; d < Dim; ++d) g.dx[d] = buf.near_dx[d][t];
        scheme.interact(loop, view, i, buf.index[buf.near[t]], g, sums);
      }
    }
    scheme.add(loop, view, i, sums);
    counts.candidates += n;
    counts.interactions += m;
  }
  return counts;
}

// One source range: the form the brute-force reference uses.
template <int Dim, class Scheme, class Loop, class IsActive>
LoopCounts gather_range(const Scheme& scheme, Loop loop, ParticleData& particles,
                        std::size_t i_begin, std::size_t i_end, std::size_t j_begin,
                        std::size_t j_end, const double shift[3], IsActive&& is_active) {
  const SourceRange source{j_begin, j_end};
  return gather_ranges<Dim>(scheme, loop, particles, i_begin, i_end, &source, 1, shift,
                            std::forward<IsActive>(is_active));
}

}  // namespace sphs

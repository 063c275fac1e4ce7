// Neighbour-loop micro-benchmark: the density, [gradient] and force
// loops of a periodic uniform lattice through the engine's space (blocks,
// interaction lists) and gather_ranges, without the task graph. Reports the
// thread CPU time per loop and per interaction (CPU time, not wall time: the
// development machine is shared), the minimum over repetitions, and the
// candidates per interaction. `--naive` times the plain one-pass traversal of
// gather_detail::gather_ranges_naive in the same process for an A/B ratio that
// the machine's noise cannot fake.
//
//   bench_gather_ab [--side N] [--reps R] [--only classic|sphs] [--block B] [--split S] [--naive]
//               [--jitter J] (random displacements of J lattice spacings)
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "eos/equation_of_state.hpp"
#include "hydro/classic/classic_scheme.hpp"
#include "hydro/gather.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "kernels/kernel.hpp"
#include "particles/box.hpp"
#include "space/space.hpp"

namespace {

using namespace sphs;

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The original single-pass traversal (before the speed work), kept as the A/B baseline.
template <int Dim, class Scheme, class Loop>
LoopCounts gather_ranges_naive(const Scheme& scheme, Loop loop, ParticleData& particles,
                               std::size_t i_begin, std::size_t i_end, const SourceRange* sources,
                               std::size_t source_count, const double shift[3]) {
  LoopCounts counts;
  const double* x[3] = {particles.column(Field::position, 0), particles.column(Field::position, 1),
                        particles.column(Field::position, 2)};
  const double* H = particles.column(Field::smoothing_length);
  auto view = scheme.view(particles);
  for (std::size_t i = i_begin; i < i_end; ++i) {
    auto sums = scheme.zero_sums(loop);
    const double Hi2 = H[i] * H[i];
    double xi[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < Dim; ++d) xi[d] = x[d][i] - shift[d];
    for (std::size_t s = 0; s < source_count; ++s) {
      for (std::size_t j = sources[s].begin; j < sources[s].end; ++j) {
        PairGeometry g{{0.0, 0.0, 0.0}, 0.0};
        for (int d = 0; d < Dim; ++d) {
          g.dx[d] = xi[d] - x[d][j];
          g.r2 += g.dx[d] * g.dx[d];
        }
        double reach2 = Hi2;
        if constexpr (Loop::reach_of_both) reach2 = std::max(Hi2, H[j] * H[j]);
        if (g.r2 < reach2) {
          scheme.interact(loop, view, i, j, g, sums);
          ++counts.interactions;
        }
      }
      counts.candidates += sources[s].end - sources[s].begin;
    }
    scheme.add(loop, view, i, sums);
  }
  return counts;
}

bool g_naive = false;
bool g_naive_only = false;  // profiling: the naive traversal alone
double g_jitter = 0.0;      // random displacement of the lattice points, in lattice spacings

// One loop over every interaction of every task cell, grouped by target block
// as the engine's gather_interaction does.
template <class Scheme, class Loop>
LoopCounts run_loop(const Scheme& scheme, Loop loop, ParticleData& p, const Space& space,
                    bool naive) {
  constexpr int Dim = Scheme::dimension;
  LoopCounts counts;
  std::vector<SourceRange> ranges;
  auto all = [](std::size_t) { return true; };
  for (std::size_t t = 0; t < space.task_cells().size(); ++t) {
    for (const Interaction& in : space.interactions(static_cast<int>(t))) {
      const auto pairs = space.block_pairs(in);
      for (std::size_t k = 0; k < pairs.size();) {
        const ParticleRange a = space.cell(static_cast<int>(pairs[k].a)).gas();
        ranges.clear();
        for (; k < pairs.size() && space.cell(static_cast<int>(pairs[k].a)).gas().begin == a.begin;
             ++k) {
          const ParticleRange b = space.cell(static_cast<int>(pairs[k].b)).gas();
          if (!ranges.empty() && ranges.back().end == b.begin)
            ranges.back().end = b.end;
          else
            ranges.push_back({b.begin, b.end});
        }
        if (naive)
          counts += gather_ranges_naive<Dim>(scheme, loop, p, a.begin, a.end, ranges.data(),
                                             ranges.size(), in.shift.data());
        else
          counts += gather_ranges<Dim>(scheme, loop, p, a.begin, a.end, ranges.data(),
                                       ranges.size(), in.shift.data(), all);
      }
    }
  }
  return counts;
}

struct Timing {
  double best = 1e300;
  LoopCounts counts;
};

template <class Scheme, class Loop>
void time_loop(const Scheme& scheme, Loop loop, ParticleData& p, const Space& space, int reps,
               Timing& fast, Timing& naive) {
  for (int r = 0; r < reps; ++r) {
    for (int variant = g_naive_only ? 1 : 0; variant < (g_naive ? 2 : 1); ++variant) {
      const bool nv = variant == 1;
      for (std::size_t i = 0; i < p.size(); ++i) scheme.reset(loop, p, i);
      const double t0 = thread_seconds();
      const LoopCounts c = run_loop(scheme, loop, p, space, nv);
      const double dt = thread_seconds() - t0;
      Timing& tm = nv ? naive : fast;
      tm.best = std::min(tm.best, dt);
      tm.counts = c;
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) scheme.finish(loop, p, i);
}

void report(const char* name, const Timing& fast, const Timing& naive, std::size_t n) {
  const double inter = double(fast.counts.interactions);
  std::printf(
      "  %-9s %8.4f s  %6.3f us/particle  %6.2f ns/interaction  %.2f candidates/interaction", name,
      fast.best, 1e6 * fast.best / double(n), 1e9 * fast.best / inter,
      double(fast.counts.candidates) / inter);
  if (g_naive)
    std::printf("  | naive %8.4f s  ratio naive/new %.3f", naive.best, naive.best / fast.best);
  std::printf("\n");
}

template <class Scheme>
void bench(const Scheme& scheme, double neighbours, int side, int reps, const SpaceSettings& ss) {
  constexpr int Dim = Scheme::dimension;
  const std::size_t n = std::size_t(side) * side * side;
  ParticleData p(n, scheme.fields());
  std::size_t k = 0;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b)
      for (int c = 0; c < side; ++c, ++k) {
        const int idx[3] = {a, b, c};
        for (int d = 0; d < 3; ++d) {
          // A fixed hash as the random source, so that runs are reproducible.
          const std::uint64_t h = (k * 3 + std::uint64_t(d) + 1) * 0x9E3779B97F4A7C15ull;
          const double u =
              double(((h >> 11) ^ (h >> 37)) & ((1ull << 53) - 1)) / double(1ull << 53);
          const double x = (idx[d] + 0.5 + g_jitter * (u - 0.5)) / side;
          p.at(Field::position, k, d) = x - std::floor(x);
        }
        p.at(Field::mass, k) = 1.0 / double(n);
        p.at(Field::entropy, k) = 1.0;
        // A small velocity field, so that the viscosity and the fit do real work.
        p.at(Field::velocity, k, 0) = 0.01 * std::sin(6.283185307179586 * (idx[1] + 0.5) / side);
        p.at(Field::velocity, k, 1) = 0.01 * std::cos(6.283185307179586 * (idx[2] + 0.5) / side);
        p.id()[k] = static_cast<std::int64_t>(k + 1);
      }
  const double H = std::cbrt(neighbours / (4.0 / 3.0 * M_PI * double(n)));
  for (std::size_t i = 0; i < n; ++i) p.at(Field::smoothing_length, i) = H;
  Box box;
  box.dimension = Dim;
  box.periodic = true;
  Space space;
  {
    ParticleSet set(std::move(p));
    space.rebuild(set, box, ss);
    p = std::move(set.gas());
  }
  std::printf("== %s / %s / %g neighbours, %d^3 lattice, %zu task cells, %zu block pairs ==\n",
              std::string(Scheme::name).c_str(), std::string(Scheme::Kernel::name).c_str(),
              neighbours, side, space.task_cells().size(), space.block_pair_count());
  Timing fd, nd, fg, ng, ff, nf;
  time_loop(scheme, DensityLoop{}, p, space, reps, fd, nd);
  report("density", fd, nd, n);
  if constexpr (Scheme::needs_gradient_loop) {
    time_loop(scheme, GradientLoop{}, p, space, reps, fg, ng);
    report("gradient", fg, ng, n);
  }
  time_loop(scheme, ForceLoop{}, p, space, reps, ff, nf);
  report("force", ff, nf, n);
  const double total = fd.best + (Scheme::needs_gradient_loop ? fg.best : 0.0) + ff.best;
  std::printf("  all loops %.4f s = %.3f us/particle", total, 1e6 * total / double(n));
  if (g_naive) {
    const double tn = nd.best + (Scheme::needs_gradient_loop ? ng.best : 0.0) + nf.best;
    std::printf("  | naive %.3f us/particle  ratio naive/new %.3f", 1e6 * tn / double(n),
                tn / total);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int side = 48, reps = 3;
  std::string only;
  SpaceSettings ss;
  for (int a = 1; a < argc; ++a) {
    const bool has_value = a + 1 < argc;
    if (!std::strcmp(argv[a], "--naive")) {
      g_naive = true;
    } else if (!std::strcmp(argv[a], "--naive-only")) {
      g_naive = g_naive_only = true;
    } else if (has_value && !std::strcmp(argv[a], "--jitter")) {
      g_jitter = std::atof(argv[++a]);
    } else if (has_value && !std::strcmp(argv[a], "--side")) {
      side = std::atoi(argv[++a]);
    } else if (has_value && !std::strcmp(argv[a], "--reps")) {
      reps = std::atoi(argv[++a]);
    } else if (has_value && !std::strcmp(argv[a], "--only")) {
      only = argv[++a];
    } else if (has_value && !std::strcmp(argv[a], "--block")) {
      ss.block_size = std::atoi(argv[++a]);
    } else if (has_value && !std::strcmp(argv[a], "--split")) {
      ss.cell_split_size = std::atoi(argv[++a]);
    }
  }
  const EquationOfState eos = EquationOfState::ideal_gas(5.0 / 3.0);
  if (only.empty() || only == "classic")
    bench(ClassicScheme<3, CubicKernel>(ClassicParameters{}, eos), 48.0, side, reps, ss);
  if (only.empty() || only == "sphs")
    bench(SphsScheme<3, Hoct4Kernel>(SphsParameters{}, eos), 442.0, side, reps, ss);
  return 0;
}

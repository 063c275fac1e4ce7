// Particle sets for the engine tests: uniform lattice, random, strongly
// clustered (smoothing lengths over more than two decades), in 1D/2D/3D.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "particles/box.hpp"
#include "particles/particle_data.hpp"
#include "runner/factory.hpp"
#include "runner/simulation.hpp"

namespace sphs::test {

enum class Layout { uniform, random, clustered };

inline const char* layout_name(Layout l) {
  return l == Layout::uniform ? "uniform" : l == Layout::random ? "random" : "clustered";
}

// H_i = 1.2 x distance to the k-th nearest particle (all images), brute force.
inline void guess_h(ParticleData& p, const Box& box, int k) {
  const std::size_t n = p.size();
  std::vector<double> d2(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      double s = 0.0;
      for (int d = 0; d < box.dimension; ++d) {
        const double dx = box.nearest(p.at(Field::position, i, d) - p.at(Field::position, j, d), d);
        s += dx * dx;
      }
      d2[j] = s;
    }
    const std::size_t kk = std::min<std::size_t>(static_cast<std::size_t>(k), n - 1);
    std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(kk), d2.end());
    p.at(Field::smoothing_length, i) = 1.2 * std::sqrt(d2[kk]);
  }
}

// n particles (uniform: the nearest lattice n_side^D) in the unit box.
inline ParticleData make_particles(int dim, std::size_t n, Layout layout, const FieldSet& fields,
                                   bool periodic, unsigned seed, int neighbours) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<std::array<double, 3>> x;
  if (layout == Layout::uniform) {
    const int side = std::max(2, static_cast<int>(std::lround(std::pow(double(n), 1.0 / dim))));
    const int nz = dim > 2 ? side : 1, ny = dim > 1 ? side : 1;
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < ny; ++b)
        for (int c = 0; c < nz; ++c)
          x.push_back({(a + 0.5) / side, (b + 0.5) / side, (c + 0.5) / side});
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, 3> p{0.5, 0.5, 0.5};
      const bool clump = layout == Layout::clustered && i % 2 == 0;
      // Clump: Gaussian of width 0.2 / 100^(... ) so that H spans > 2 decades.
      const double width = dim == 1 ? 1.5e-3 : (dim == 2 ? 2e-3 : 2e-3);
      for (int d = 0; d < dim; ++d) {
        if (clump) {
          p[d] = 0.37 + width * gauss(rng);
        } else {
          p[d] = u01(rng);
        }
      }
      x.push_back(p);
    }
  }
  ParticleData out(x.size(), fields);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      out.at(Field::position, i, d) = d < dim ? x[i][d] : 0.0;
      out.at(Field::velocity, i, d) = d < dim ? 0.1 * gauss(rng) : 0.0;
    }
    if (!periodic)
      for (int d = 0; d < dim; ++d)
        out.at(Field::position, i, d) = std::clamp(out.at(Field::position, i, d), 1e-9, 1.0 - 1e-9);
    out.at(Field::mass, i) = 1.0 / double(x.size()) * (1.0 + 0.2 * u01(rng));
    out.at(Field::entropy, i) = 1.0 + 0.1 * u01(rng);
    out.id()[i] = static_cast<std::int64_t>(i + 1);
  }
  Box box;
  box.dimension = dim;
  box.periodic = periodic;
  guess_h(out, box, neighbours);
  return out;
}

// An ideal-gas (gamma 5/3) run of `scheme`/`kernel` in `dim` dimensions.
inline SchemeChoice scheme_choice(int dim, const char* scheme, const char* kernel) {
  SchemeChoice c;
  c.dimension = dim;
  c.scheme = scheme;
  c.kernel = kernel;
  c.eos = EquationOfState::ideal_gas(5.0 / 3.0);
  return c;
}

// n dark-matter particles of mass 1/n spread at random over the unit box, velocities
// uniform in [-1/2, 1/2); ids first_id, first_id + 1, ...
inline ParticleData random_dark_matter(std::size_t n, unsigned seed, std::int64_t first_id) {
  ParticleData dm(n, collisionless_fields());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      dm.at(Field::position, i, d) = u(rng);
      dm.at(Field::velocity, i, d) = u(rng) - 0.5;
    }
    dm.at(Field::mass, i) = 1.0 / double(n);
    dm.id()[i] = first_id + static_cast<std::int64_t>(i);
  }
  return dm;
}

// Settings for the small engine runs: small task cells (many of them), t in [0, 1]
// with dt_max 1e-2.
inline EngineSettings small_run_settings(int threads, int neighbours) {
  EngineSettings es;
  es.threads = threads;
  es.smoothing.neighbours = neighbours;
  es.smoothing.tolerance = 1e-6;
  es.space.cell_split_size = 64;
  es.space.block_size = 12;
  es.time.time_end = 1.0;
  es.time.dt_max = 1e-2;
  es.time.dt_min = 1e-12;
  return es;
}

inline Box unit_box(int dim, bool periodic) {
  Box b;
  b.dimension = dim;
  b.periodic = periodic;
  b.size = {1.0, 1.0, 1.0};
  return b;
}

// Index of each id (ids are 1..n).
inline std::vector<std::size_t> index_by_id(const ParticleData& p) {
  std::vector<std::size_t> at(p.size() + 1, 0);
  for (std::size_t i = 0; i < p.size(); ++i) at[static_cast<std::size_t>(p.id()[i])] = i;
  return at;
}

}  // namespace sphs::test

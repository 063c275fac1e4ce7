// Periodic self-gravity in boxes of few particles, where the top-level cells are
// as wide as a third, a half or all of the box and a cell is its neighbour's on
// both sides (docs/gravity.md "Periodic images of cells"): a perfect lattice
// feels no force, and random particles feel the Ewald force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "bitwise_equal.hpp"
#include "gravity/ewald.hpp"
#include "gravity_test_util.hpp"

namespace sphs {
namespace {

const SchemeChoice kChoice = test::scheme_choice(3, "classic", "cubic");

// n^3 equal masses (total 1) on the lattice (i + 1/2 + offset) / n of the unit box.
ParticleData lattice(int n, double offset) {
  ParticleData dm(static_cast<std::size_t>(n * n * n), collisionless_fields());
  std::size_t k = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c, ++k) {
        const int ijk[3] = {a, b, c};
        for (int d = 0; d < 3; ++d) dm.at(Field::position, k, d) = (ijk[d] + 0.5 + offset) / n;
        dm.at(Field::mass, k) = 1.0 / double(dm.size());
        dm.id()[k] = static_cast<std::int64_t>(k + 1);
      }
  return dm;
}

// The default split (a_smooth 1.25, r_cut_max 4.5), which an 8-cell mesh cannot
// hold (2 a_smooth r_cut_max < N_mesh): there r_cut_max 3.
EngineSettings small_box_settings(int threads, int mesh) {
  EngineSettings es = test::gravity_run_settings(threads, 1e-3);
  es.gravity.mesh_side_length = mesh;
  if (mesh == 8) es.gravity.r_cut_max = 3.0;
  es.space.cell_split_size = 400;  // as a run's default: 1, 2 and 3 top cells per side
  return es;
}

// Largest |a| in units of G rho d (= 1/n): of the total (tree + mesh) after the
// start-up pass (geometric criterion) and after the adaptive one that follows, and
// of the adaptive pass's tree share alone.
struct LatticeForce {
  double geometric = 0.0, adaptive = 0.0, adaptive_tree = 0.0;
};
double largest(const ParticleData& p, int n, bool with_mesh) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double a2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double ad = with_mesh ? test::total_gravity_acceleration(p, i, d)
                                  : p.at(Field::gravity_acceleration, i, d);
      a2 += ad * ad;
    }
    a = std::max(a, std::sqrt(a2) * n);
  }
  return a;
}
LatticeForce lattice_force(int n, int mesh, double offset) {
  const EngineSettings es = small_box_settings(1, mesh);
  ParticleSet ic;
  ic.dark_matter() = lattice(n, offset);
  auto sim = make_simulation(kChoice, ic, test::unit_box(3, true), es);
  LatticeForce out;
  sim->compute_hydro();
  out.geometric = largest(sim->particle_set().dark_matter(), n, true);
  sim->compute_hydro();
  out.adaptive = largest(sim->particle_set().dark_matter(), n, true);
  out.adaptive_tree = largest(sim->particle_set().dark_matter(), n, false);
  return out;
}

// 1, 1, 2 and 3 top cells per side. By symmetry the exact force is zero; the tree's
// share is zero to rounding (its P2P pairs end at r_cut exactly, a sphere), and so is
// the mesh's where the lattice is commensurate with it. Measured: tree < 3e-14, mesh
// 0 to 2e-14 commensurate; 6^3 (on no mesh commensurate) the PM's CIC error, 0.03 to
// 0.11 on meshes of 8 and 16, 0.002 to 0.008 on 32 and 64 (docs/gravity.md "Particle
// mesh", accuracy). The start-up pass's geometric criterion (theta_cr 0.7) leaves
// M2L errors up to 0.63 (16^3, mesh 32). With the wrong images of cells the adaptive
// pass gave up to 5.6 (8^3, mesh 8) and the geometric one 5.9.
TEST(GravitySmallBox, LatticeFeelsNoForce) {
  for (int n : {4, 6, 8, 16})
    for (int mesh : {8, 16, 32, 64})
      for (double offset : {0.0, 0.37}) {
        const LatticeForce f = lattice_force(n, mesh, offset);
        std::printf(
            "lattice %d^3, mesh %d, offset %.2f: max |a| / (G rho d) %.3g geometric pass, "
            "%.3g adaptive (tree %.3g)\n",
            n, mesh, offset, f.geometric, f.adaptive, f.adaptive_tree);
        const bool commensurate = mesh % n == 0 || n % mesh == 0;
        const double mesh_error = commensurate ? 0.0 : (mesh <= 16 ? 0.15 : 0.01);
        EXPECT_LT(f.adaptive_tree, 1e-12) << n << "^3, mesh " << mesh << ", offset " << offset;
        EXPECT_LT(f.adaptive, 1e-12 + mesh_error) << n << "^3, mesh " << mesh;
        EXPECT_LT(f.geometric, 0.7) << n << "^3, mesh " << mesh << ", offset " << offset;
      }
}

// Random particles (three sets of 216 and of 512) against the exact Ewald sum, every
// sink. Measured, median / 99th percentile of |a - a_Ewald| / |a_Ewald|: mesh 8
// (r_cut_max 3) at most 0.023 / 0.13, meshes 16 to 64 at most 0.010 / 0.067. With the
// wrong images of cells: 99th percentiles 0.14 to 2.6 (216: one set of three, 0.16 to
// 0.55), medians up to 0.23. 1 and 2 threads give the same bits.
TEST(GravitySmallBox, RandomParticlesAgainstEwald) {
  for (std::size_t n : {216u, 512u})
    for (unsigned seed : {5u, 6u, 7u}) {
      ParticleSet ic;
      ic.dark_matter() = test::random_dark_matter(n, seed, 1);
      gravity::GravityField exact;  // in the engine's (canonical) order, the same for every mesh
      std::vector<std::int64_t> order;
      for (int mesh : {8, 16, 32, 64}) {
        const EngineSettings es = small_box_settings(1, mesh);
        auto sim = make_simulation(kChoice, ic, test::unit_box(3, true), es);
        sim->compute_hydro();
        sim->compute_hydro();
        const ParticleData& p = sim->particle_set().dark_matter();
        if (order.empty()) {
          const test::PointColumns c = test::point_columns(sim->particle_set(), es.gravity);
          std::vector<std::size_t> sinks(n);
          for (std::size_t i = 0; i < n; ++i) sinks[i] = i;
          exact = gravity::periodic_direct_summation(c.points(), 1.0, 1.0, sinks);
          order.assign(p.id(), p.id() + n);
        }
        ASSERT_TRUE(std::equal(order.begin(), order.end(), p.id()));
        const std::vector<double> e = test::relative_errors(sim->particle_set(), exact);
        const double median = test::percentile(e, 0.5), p99 = test::percentile(e, 0.99);
        std::printf("random %zu seed %u, mesh %d: median %.3g, 99th percentile %.3g\n", n, seed,
                    mesh, median, p99);
        EXPECT_LT(median, mesh == 8 ? 0.03 : 0.012) << n << " particles, mesh " << mesh;
        EXPECT_LT(p99, mesh == 8 ? 0.15 : 0.08) << n << " particles, mesh " << mesh;
        if (mesh != 16) continue;
        auto two =
            make_simulation(kChoice, ic, test::unit_box(3, true), small_box_settings(2, mesh));
        two->compute_hydro();
        two->compute_hydro();
        test::expect_bitwise_equal(sim->particle_set(), two->particle_set(), "1 vs 2 threads");
      }
    }
}

}  // namespace
}  // namespace sphs

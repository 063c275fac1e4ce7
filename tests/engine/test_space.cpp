// Space: cells own contiguous ranges of every species, task cells respect
// cell_split_size, the interaction lists hold every pair within reach (all periodic
// images, each (cj, shift) once, symmetric) and do not depend on the number of
// threads, the top grid stays populated for small supports, the rebuild criterion is
// exact, and the order is canonical (independent of the input order).
#include <gtest/gtest.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "space/space.hpp"

namespace sphs {
namespace {

ParticleData clustered(int dim, std::size_t n, unsigned seed, double h_bg, double h_clump) {
  ParticleData p(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool clump = i % 3 == 0;
    for (int d = 0; d < dim; ++d)
      p.at(Field::position, i, d) = clump ? std::clamp(0.3 + 0.003 * g(rng), 0.0, 0.999) : u(rng);
    p.at(Field::smoothing_length, i) =
        clump ? h_clump * (1 + 0.5 * u(rng)) : h_bg * (1 + 0.5 * u(rng));
    p.at(Field::mass, i) = 1.0;
    p.id()[i] = static_cast<std::int64_t>(i + 1);
  }
  return p;
}

// The space's rebuild of a gas-only set, in place.
void rebuild_gas(Space& space, ParticleData& p, const Box& box, const SpaceSettings& s) {
  ParticleSet set(std::move(p));
  space.rebuild(set, box, s);
  p = std::move(set.gas());
}

Box box_of(int dim, bool periodic) {
  Box b;
  b.dimension = dim;
  b.periodic = periodic;
  return b;
}

struct Located {
  int task = -1, block = -1;
};

std::vector<Located> locate(const Space& s, std::size_t n) {
  std::vector<Located> at(n);
  for (std::size_t t = 0; t < s.task_cells().size(); ++t)
    for (int b : s.blocks(static_cast<int>(t))) {
      const Cell& c = s.cell(b);
      for (std::size_t i = c.gas().begin; i < c.gas().end; ++i) at[i] = {static_cast<int>(t), b};
    }
  return at;
}

void check_structure(const Space& s, std::size_t n, int split) {
  const auto at = locate(s, n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_GE(at[i].task, 0) << "particle " << i << " is in no task cell";
    EXPECT_GE(at[i].block, 0);
  }
  for (std::size_t k = 0; k < s.cells().size(); ++k) {
    const Cell& c = s.cells()[k];
    if (c.child_count == 0) continue;
    for (Species sp : all_species()) {
      std::size_t next = c.range(sp).begin;
      for (int ch = 0; ch < c.child_count; ++ch) {
        const Cell& child = s.cell(c.children[ch]);
        EXPECT_EQ(child.range(sp).begin, next) << "children must tile the parent's range";
        EXPECT_EQ(child.parent, static_cast<int>(k));
        next = child.range(sp).end;
      }
      EXPECT_EQ(next, c.range(sp).end);
    }
  }
  for (int t : s.task_cells())
    for (Species sp : all_species())
      EXPECT_LE(s.cell(t).range(sp).count(), static_cast<std::size_t>(split));
}

// Every pair (i, j, image) with r < max(H_i, H_j) must be in the lists.
void check_complete(const Space& s, const ParticleData& p, const Box& box) {
  const int D = box.dimension;
  const auto at = locate(s, p.size());
  std::map<std::tuple<int, int, long, long, long>, std::set<std::pair<int, int>>> pairs;
  std::set<std::tuple<int, int, long, long, long>> seen;
  auto key = [&](int t, int cj, const std::array<double, 3>& sh) {
    return std::make_tuple(t, cj, std::lround(sh[0] * 1e6), std::lround(sh[1] * 1e6),
                           std::lround(sh[2] * 1e6));
  };
  for (std::size_t t = 0; t < s.task_cells().size(); ++t) {
    const auto list = s.interactions(static_cast<int>(t));
    ASSERT_EQ(list.empty(), s.cell(s.task_cells()[t]).gas().empty()) << "lists are the gas's";
    if (list.empty()) continue;
    EXPECT_TRUE(s.is_self(static_cast<int>(t), list[0])) << "self first";
    for (const Interaction& in : list) {
      const auto k = key(static_cast<int>(t), in.cj, in.shift);
      EXPECT_TRUE(seen.insert(k).second) << "(cj, shift) listed twice";
      for (const BlockPair& bp : s.block_pairs(in)) pairs[k].insert({int(bp.a), int(bp.b)});
    }
  }
  // Symmetry: (ci <- cj, s) implies (cj <- ci, -s).
  for (const auto& k : seen) {
    const int ti = std::get<0>(k), cj = std::get<1>(k);
    const int tj = s.cell(cj).task_cell_id;
    const auto back = std::make_tuple(tj, s.task_cells()[static_cast<std::size_t>(ti)],
                                      -std::get<2>(k), -std::get<3>(k), -std::get<4>(k));
    EXPECT_TRUE(seen.count(back)) << "interaction lists must be symmetric";
  }
  const int nimg = box.periodic ? 1 : 0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      for (int ox = -nimg; ox <= nimg; ++ox)
        for (int oy = D > 1 ? -nimg : 0; oy <= (D > 1 ? nimg : 0); ++oy)
          for (int oz = D > 2 ? -nimg : 0; oz <= (D > 2 ? nimg : 0); ++oz) {
            const std::array<double, 3> sh{double(ox), double(oy), double(oz)};
            double r2 = 0.0;
            for (int d = 0; d < D; ++d) {
              const double dx = p.at(Field::position, i, d) - (p.at(Field::position, j, d) + sh[d]);
              r2 += dx * dx;
            }
            const double reach =
                std::max(p.at(Field::smoothing_length, i), p.at(Field::smoothing_length, j));
            if (r2 >= reach * reach) continue;
            ++checked;
            const auto k =
                key(at[i].task, s.task_cells()[static_cast<std::size_t>(at[j].task)], sh);
            auto it = pairs.find(k);
            ASSERT_TRUE(it != pairs.end()) << "pair " << i << "," << j << " missing its cell entry";
            ASSERT_TRUE(it->second.count({at[i].block, at[j].block}))
                << "pair " << i << "," << j << " missing its block pair";
          }
  EXPECT_GT(checked, p.size());
}

class SpaceGeometry : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(SpaceGeometry, ListsHoldEveryPairWithinReach) {
  const auto [dim, periodic] = GetParam();
  const std::size_t n = dim == 1 ? 300 : 600;
  ParticleData p = clustered(dim, n, 7u + dim, dim == 1 ? 0.02 : 0.15, dim == 1 ? 1e-4 : 1e-3);
  SpaceSettings s;
  s.cell_split_size = 40;
  s.block_size = 6;
  Space space;
  const Box box = box_of(dim, periodic);
  rebuild_gas(space, p, box, s);
  check_structure(space, n, s.cell_split_size);
  check_complete(space, p, box);
}

TEST_P(SpaceGeometry, FewTopCellsGiveDistinctImages) {
  const auto [dim, periodic] = GetParam();
  // H close to the box size: one or two top cells per dimension.
  ParticleData p = clustered(dim, 120, 3u, 0.45, 0.2);
  SpaceSettings s;
  s.cell_split_size = 30;
  s.block_size = 5;
  Space space;
  const Box box = box_of(dim, periodic);
  rebuild_gas(space, p, box, s);
  EXPECT_LE(space.top_dims()[0], 2);
  check_structure(space, p.size(), s.cell_split_size);
  check_complete(space, p, box);
}

INSTANTIATE_TEST_SUITE_P(Space, SpaceGeometry,
                         ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Bool()));

TEST(SpaceRebuild, CriterionIsExact) {
  ParticleData p = clustered(3, 500, 11u, 0.12, 0.01);
  SpaceSettings s;
  s.cell_split_size = 50;
  s.block_size = 8;
  Space space;
  const Box box = box_of(3, true);
  rebuild_gas(space, p, box, s);
  EXPECT_FALSE(space.needs_rebuild(p));
  const auto at = locate(space, p.size());
  for (std::size_t i : {std::size_t{0}, std::size_t{17}, p.size() - 1}) {
    const Cell& b = space.cell(at[i].block);
    double& x = p.at(Field::position, i, 1);
    const double x0 = x;
    x = x0 + 0.999 * b.drift_margin;
    EXPECT_FALSE(space.needs_rebuild(p)) << "moved just inside the margin";
    x = x0 - 1.001 * b.drift_margin;
    EXPECT_TRUE(space.needs_rebuild(p)) << "moved just past the margin";
    x = x0;
    double& H = p.at(Field::smoothing_length, i);
    const double H0 = H;
    H = 0.999 * b.h_limit;
    EXPECT_FALSE(space.needs_rebuild(p)) << "H just below the limit";
    H = 1.001 * b.h_limit;
    EXPECT_TRUE(space.needs_rebuild(p)) << "H just above the limit";
    H = H0;
    EXPECT_FALSE(space.needs_rebuild(p));
  }
  // A diagonal move: the criterion is on the distance, not per axis.
  const Cell& b = space.cell(at[5].block);
  const double step = 0.8 * b.drift_margin;  // per axis < margin, |dx| = 0.8 sqrt(3) > margin
  for (int d = 0; d < 3; ++d) p.at(Field::position, 5, d) += step;
  EXPECT_TRUE(space.needs_rebuild(p));
}

// Small supports on a uniform lattice: reach-wide top cells would hold a few
// particles each (and with them the task cells and their tasks); the top grid
// stays no finer than cells of cell_split_size particles on average.
TEST(SpaceRebuild, SmallSupportsStillGivePopulatedTaskCells) {
  const int side = 16;
  ParticleData p(static_cast<std::size_t>(side * side * side));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t ix[3] = {i % side, i / side % side, i / (side * side)};
    for (int d = 0; d < 3; ++d) p.at(Field::position, i, d) = (double(ix[d]) + 0.5) / side;
    p.at(Field::smoothing_length, i) = 2.0 / side;  // ~34 neighbours
    p.at(Field::mass, i) = 1.0;
    p.id()[i] = static_cast<std::int64_t>(i + 1);
  }
  SpaceSettings s;  // cell_split_size 400
  Space space;
  const Box box = box_of(3, true);
  rebuild_gas(space, p, box, s);
  check_structure(space, p.size(), s.cell_split_size);
  // Reach-wide cells would be 6 per side (~19 particles each).
  const double mean = double(p.size()) / double(space.task_cells().size());
  EXPECT_GE(mean, s.cell_split_size / 8.0) << space.task_cells().size() << " task cells";
  EXPECT_LE(space.top_dims()[0], 3);
  check_complete(space, p, box);
}

// The lists' walk runs on the arena's threads; the lists (and so every sum's
// order) must not depend on how many there are.
TEST(SpaceRebuild, ListsDoNotDependOnThreads) {
  ParticleData p = clustered(3, 3000, 13u, 0.08, 0.004);
  SpaceSettings s;
  s.cell_split_size = 40;
  s.block_size = 6;
  const Box box = box_of(3, true);
  Space one, two;
  ParticleData p1 = p, p2 = p;
  tbb::task_arena(1).execute([&] { rebuild_gas(one, p1, box, s); });
  tbb::task_arena(2).execute([&] { rebuild_gas(two, p2, box, s); });
  ASSERT_GT(one.task_cells().size(), 8u);
  ASSERT_EQ(one.task_cells(), two.task_cells());
  ASSERT_EQ(one.interaction_count(), two.interaction_count());
  ASSERT_EQ(one.block_pair_count(), two.block_pair_count());
  for (std::size_t t = 0; t < one.task_cells().size(); ++t) {
    const auto a = one.interactions(static_cast<int>(t));
    const auto b = two.interactions(static_cast<int>(t));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].cj, b[k].cj);
      EXPECT_EQ(a[k].shift, b[k].shift);
      const auto pa = one.block_pairs(a[k]);
      const auto pb = two.block_pairs(b[k]);
      ASSERT_EQ(pa.size(), pb.size());
      for (std::size_t q = 0; q < pa.size(); ++q) {
        EXPECT_EQ(pa[q].a, pb[q].a);
        EXPECT_EQ(pa[q].b, pb[q].b);
      }
    }
  }
}

// Canonical order: the tree depends on the positions only, and inside a block the
// particles are sorted by id, so a shuffled copy of the same particles gives the same
// order, the same cells (keys) and the same lists.
TEST(SpaceRebuild, OrderIsCanonical) {
  ParticleData p = clustered(2, 400, 5u, 0.1, 0.01);
  ParticleData shuffled = p;
  std::vector<std::size_t> perm(p.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = k;
  std::shuffle(perm.begin(), perm.end(), std::mt19937_64(3u));
  shuffled.permute(perm);
  SpaceSettings s;
  s.cell_split_size = 30;
  Space one, two;
  rebuild_gas(one, p, box_of(2, false), s);
  rebuild_gas(two, shuffled, box_of(2, false), s);
  std::vector<int> seen(p.size() + 1, 0);
  for (std::size_t k = 0; k < p.size(); ++k) ++seen[static_cast<std::size_t>(p.id()[k])];
  for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_EQ(seen[k], 1) << "id " << k;
  for (std::size_t k = 0; k < p.size(); ++k)
    ASSERT_EQ(p.id()[k], shuffled.id()[k]) << "particle order depends on the input order";
  for (std::size_t t = 0; t < one.task_cells().size(); ++t)
    for (int b : one.blocks(static_cast<int>(t))) {
      const Cell& c = one.cell(b);
      for (std::size_t i = c.gas().begin + 1; i < c.gas().end; ++i)
        EXPECT_LT(p.id()[i - 1], p.id()[i]) << "a block is not sorted by id";
    }
  ASSERT_EQ(one.cells().size(), two.cells().size());
  for (std::size_t k = 0; k < one.cells().size(); ++k)
    EXPECT_EQ(one.cells()[k].key, two.cells()[k].key);
  ASSERT_EQ(one.interaction_count(), two.interaction_count());
  ASSERT_EQ(one.block_pair_count(), two.block_pair_count());
  // Lists in key order: self first, then ascending keys of cj.
  for (std::size_t t = 0; t < one.task_cells().size(); ++t) {
    const auto list = one.interactions(static_cast<int>(t));
    for (std::size_t k = 2; k < list.size(); ++k)
      EXPECT_LE(one.cell(list[k - 1].cj).key, one.cell(list[k].cj).key);
  }
}

// Gas and dark matter share one tree: every cell holds a range of each species, the
// ranges tile, every particle is in exactly one block, task cells split on the count
// of any one species, and the hydro lists see the gas only.
TEST(SpaceRebuild, SpeciesShareOneTree) {
  ParticleSet set(clustered(3, 600, 17u, 0.12, 0.01));
  ParticleData dm = clustered(3, 900, 19u, 0.1, 0.01);
  for (std::size_t i = 0; i < dm.size(); ++i) dm.id()[i] += 10000;
  set.dark_matter() = dm;
  SpaceSettings s;
  s.cell_split_size = 50;
  s.block_size = 8;
  Space space;
  const Box box = box_of(3, true);
  space.rebuild(set, box, s);
  check_structure(space, set.gas().size(), s.cell_split_size);
  for (int t : space.task_cells())
    EXPECT_LE(space.cell(t).range(Species::dark_matter).count(),
              static_cast<std::size_t>(s.cell_split_size));
  std::vector<int> dm_in(set.dark_matter().size(), 0);
  for (std::size_t t = 0; t < space.task_cells().size(); ++t)
    for (int b : space.blocks(static_cast<int>(t))) {
      const ParticleRange r = space.cell(b).range(Species::dark_matter);
      for (std::size_t i = r.begin; i < r.end; ++i) {
        ++dm_in[i];
        for (int d = 0; d < 3; ++d) {  // inside the block's region
          const double x = set.dark_matter().at(Field::position, i, d);
          EXPECT_GE(x, space.cell(b).loc[d]);
          EXPECT_LE(x, space.cell(b).loc[d] + space.cell(b).width[d]);
        }
        if (i > r.begin) {
          EXPECT_LT(set.dark_matter().id()[i - 1], set.dark_matter().id()[i]);
        }
      }
    }
  for (int v : dm_in) EXPECT_EQ(v, 1);
  check_complete(space, set.gas(), box);
}

}  // namespace
}  // namespace sphs

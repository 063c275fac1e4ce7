// The fast multipole method of one expansion order P on the space's tree
// (docs/gravity.md "Tree walk"): the bodies of the gravity tasks.
//
// Each walk starts at its task cell A and every top cell B and recurses; every
// cell pair (a, b) is seen through b's nearest image from a (in a periodic box,
// gravity/cell_image.hpp, docs/gravity.md "Periodic images of cells"):
//   accept(a, b) (MAC, separated by more than the softening)  -> M2L into a;
//   a a leaf, b a leaf                                         -> P2P into a's particles;
//   a a leaf, b accepted for M2P                               -> M2P into a's particles;
//   otherwise split a (if not a leaf and at least as large as b) or b.
// M2L and M2P need an image that is every particle pair's nearest; P2P takes each
// pair's own. Pairs beyond the tree's cut-off (r_cut_max r_s) are the mesh's alone.
// The far- and near-field tasks run the same walk, each doing its own kind of
// interaction. A walk writes only into A's cells and slots, in the tree's
// canonical order.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "gravity/cell_image.hpp"
#include "gravity/mac.hpp"
#include "gravity/multipole.hpp"
#include "gravity/p2p.hpp"
#include "gravity/pm_mesh.hpp"
#include "gravity/softening.hpp"
#include "modules/gravity/gravity_solver.hpp"

namespace sphs {

template <int P>
class FmmSolver final : public GravitySolver {
 public:
  FmmSolver(EngineCore& core, GravityState& state);
  void after_rebuild() override;
  void up(std::size_t t) override;
  void top() override;
  void far_field(std::size_t t) override { walk_from(t, Kind::far); }
  void near_field(std::size_t t) override { walk_from(t, Kind::near); }
  void down(std::size_t t) override;
  void mesh() override;
  double mesh_max_acceleration() const override { return mesh_->max_acceleration(); }

 private:
  enum class Kind { far, near };
  using Vector3 = gravity::Vector3;

  struct CellGravity {
    gravity::Multipole<P> multipole;
    std::array<double, P + 1> power{};
    double rho = 0.0;    // r_max about the centre of mass
    double H_max = 0.0;  // largest softening support of the cell's particles
    double min_old_acceleration = 0.0;
    std::uint32_t active = 0;  // active particles (sinks only)
    std::int64_t far_count = 0;
  };

  void upward(int cell);
  void combine(int cell);
  void prepare_sinks(int cell);
  void walk_from(std::size_t t, Kind kind);
  void visit(int a, int b, Kind kind);
  bool accept_m2l(const CellGravity& a, const CellGravity& b, double distance) const;
  bool accept_m2p(const CellGravity& a, const CellGravity& b, double distance) const;
  void p2p(int a, int b, const gravity::CellImage& image);
  template <bool Periodic, bool Truncated>
  void p2p_pairs(int a, int b, const Vector3& shift);
  void m2p(int a, int b, const Vector3& shift);
  void downward(int cell, int parent);
  gravity::PointMasses slots(const SlotRange& r) const;
  gravity::PairPotential far_potential() const { return {0.0, state_.r_s}; }

  EngineCore& core_;
  GravityState& state_;
  std::vector<CellGravity> cells_;
  std::vector<gravity::FieldTensor<P>> fields_;
  std::vector<char> slot_active_;
  std::unique_ptr<gravity::ParticleMesh> mesh_;
  double G_ = 1.0;
  double r_cut_ = 0.0;  // r_cut_max r_s (0: no cut-off)
};

}  // namespace sphs

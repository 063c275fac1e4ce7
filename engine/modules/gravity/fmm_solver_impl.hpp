// Definitions of FmmSolver<P> (fmm_solver.hpp), included by fmm_orders.cpp only.
#pragma once

#include <algorithm>
#include <limits>
#include <numbers>

#include "modules/gravity/fmm_solver.hpp"

namespace sphs {

template <int P>
FmmSolver<P>::FmmSolver(EngineCore& core, GravityState& state) : core_(core), state_(state) {
  const GravitySettings& g = core.settings.gravity;
  G_ = g.newton_G;
  if (state.r_s > 0.0) {
    r_cut_ = g.r_cut_max * state.r_s;
    mesh_ =
        std::make_unique<gravity::ParticleMesh>(core.box.size[0], g.mesh_side_length, g.a_smooth);
  }
}

template <int P>
void FmmSolver<P>::after_rebuild() {
  cells_.assign(core_.space.cells().size(), CellGravity{});
  fields_.assign(core_.space.cells().size(), gravity::FieldTensor<P>{});
  slot_active_.assign(state_.layout.size(), 0);
}

template <int P>
gravity::PointMasses FmmSolver<P>::slots(const SlotRange& r) const {
  const std::size_t b = r.begin, n = r.count();
  return {{state_.x.data() + b, n},
          {state_.y.data() + b, n},
          {state_.z.data() + b, n},
          {state_.mass.data() + b, n},
          {state_.softening.data() + b, n}};
}

// ---- up-pass ---------------------------------------------------------------------------------
template <int P>
void FmmSolver<P>::up(std::size_t t) {
  const int cell = core_.space.task_cells()[t];
  const SlotRange r = state_.layout.range(cell);
  const PassState& pass = core_.pass;
  for (std::size_t k = r.begin; k < r.end; ++k) {
    const Species s = state_.layout.species(k);
    const std::size_t i = state_.layout.particle(k);
    const ParticleData& p = (*pass.particles)[s];
    state_.x[k] = p.at(Field::position, i, 0);
    state_.y[k] = p.at(Field::position, i, 1);
    state_.z[k] = p.at(Field::position, i, 2);
    state_.mass[k] = p.at(Field::mass, i);
    state_.softening[k] = s == Species::gas ? state_.gas_softening : state_.dm_softening;
    slot_active_[k] = pass.is_active(p, i) ? 1 : 0;
    state_.near_ax[k] = state_.near_ay[k] = state_.near_az[k] = state_.near_potential[k] = 0.0;
    state_.near_count[k] = 0;
  }
  upward(cell);
}

// P2M at the leaves, M2M above; the sinks' scalars on the way.
template <int P>
void FmmSolver<P>::upward(int cell) {
  const Cell& c = core_.space.cell(cell);
  if (!c.is_block())
    for (int k = 0; k < c.child_count; ++k) upward(c.children[static_cast<std::size_t>(k)]);
  CellGravity& me = cells_[static_cast<std::size_t>(cell)];
  const SlotRange r = state_.layout.range(cell);
  if (c.is_block()) {
    const gravity::PointMasses points = slots(r);
    me.multipole = gravity::p2m<P>(points);
    me.rho = gravity::r_max(points, me.multipole.centre_of_mass);
    me.H_max = 0.0;
    for (std::size_t k = r.begin; k < r.end; ++k)
      me.H_max = std::max(me.H_max, gravity::softening_support_per_plummer * state_.softening[k]);
  } else {
    combine(cell);
  }
  me.power = gravity::multipole_power<P>(me.multipole);
  prepare_sinks(cell);
}

// M2M of the children about their joint centre of mass; rho bounds the children's spheres.
template <int P>
void FmmSolver<P>::combine(int cell) {
  const Cell& c = core_.space.cell(cell);
  CellGravity& me = cells_[static_cast<std::size_t>(cell)];
  double mass = 0.0;
  Vector3 sum{};
  for (int k = 0; k < c.child_count; ++k) {
    const CellGravity& child = cells_[static_cast<std::size_t>(c.children[std::size_t(k)])];
    mass += child.multipole.mass;
    for (int d = 0; d < 3; ++d) sum[d] += child.multipole.mass * child.multipole.centre_of_mass[d];
  }
  me.multipole = gravity::Multipole<P>{};
  if (mass > 0.0) me.multipole.centre_of_mass = {sum[0] / mass, sum[1] / mass, sum[2] / mass};
  me.rho = 0.0;
  me.H_max = 0.0;
  for (int k = 0; k < c.child_count; ++k) {
    const CellGravity& child = cells_[static_cast<std::size_t>(c.children[std::size_t(k)])];
    gravity::m2m<P>(child.multipole, me.multipole);
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double dx = child.multipole.centre_of_mass[d] - me.multipole.centre_of_mass[d];
      d2 += dx * dx;
    }
    me.rho = std::max(me.rho, std::sqrt(d2) + child.rho);
    me.H_max = std::max(me.H_max, child.H_max);
  }
}

// Zero the field tensor about the centre of mass; count the active particles and
// find the smallest acceleration of the previous step (the adaptive MAC's).
template <int P>
void FmmSolver<P>::prepare_sinks(int cell) {
  CellGravity& me = cells_[static_cast<std::size_t>(cell)];
  gravity::FieldTensor<P>& f = fields_[static_cast<std::size_t>(cell)];
  f = gravity::FieldTensor<P>{};
  f.centre = me.multipole.centre_of_mass;
  me.far_count = 0;
  const Cell& c = core_.space.cell(cell);
  if (!c.is_block()) {
    me.active = 0;
    me.min_old_acceleration = std::numeric_limits<double>::infinity();
    for (int k = 0; k < c.child_count; ++k) {
      const CellGravity& child = cells_[static_cast<std::size_t>(c.children[std::size_t(k)])];
      me.active += child.active;
      me.min_old_acceleration = std::min(me.min_old_acceleration, child.min_old_acceleration);
    }
    return;
  }
  const SlotRange r = state_.layout.range(cell);
  const ParticleSet& particles = *core_.pass.particles;
  me.active = 0;
  me.min_old_acceleration = std::numeric_limits<double>::infinity();
  const bool split = mesh_ != nullptr;  // the total of the last step: tree and mesh
  for (std::size_t k = r.begin; k < r.end; ++k) {
    me.active += slot_active_[k] ? 1u : 0u;
    const ParticleData& p = particles[state_.layout.species(k)];
    const std::size_t i = state_.layout.particle(k);
    double a2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double a = p.at(Field::gravity_acceleration, i, d) +
                       (split ? p.at(Field::mesh_acceleration, i, d) : 0.0);
      a2 += a * a;
    }
    me.min_old_acceleration = std::min(me.min_old_acceleration, std::sqrt(a2));
  }
}

template <int P>
void FmmSolver<P>::top() {
  for (int cell : state_.layout.upper_cells()) {
    combine(cell);
    CellGravity& me = cells_[static_cast<std::size_t>(cell)];
    me.power = gravity::multipole_power<P>(me.multipole);
  }
}

template <int P>
void FmmSolver<P>::mesh() {
  mesh_->compute(slots({0, static_cast<std::uint32_t>(state_.layout.size())}), G_);
}

// ---- walks ------------------------------------------------------------------------------------
template <int P>
void FmmSolver<P>::walk_from(std::size_t t, Kind kind) {
  const int A = core_.space.task_cells()[t];
  if (cells_[static_cast<std::size_t>(A)].active == 0) return;
  for (int B = 0; B < core_.space.top_count(); ++B)
    if (state_.layout.range(B).count() > 0) visit(A, B, kind);
}

template <int P>
bool FmmSolver<P>::accept_m2l(const CellGravity& a, const CellGravity& b, double distance) const {
  const double gap = distance - a.rho - b.rho;
  if (!(gap > std::max(a.H_max, b.H_max))) return false;  // every pair beyond the softening
  const GravitySettings& g = core_.settings.gravity;
  const bool adaptive = g.mac == MultipoleAcceptance::adaptive && a.min_old_acceleration > 0.0;
  if (!adaptive) return gravity::geometric_mac(a.rho, b.rho, distance, g.theta_cr);
  return gravity::adaptive_mac(b.power, a.rho, b.rho, distance, G_, g.epsilon_fmm,
                               a.min_old_acceleration);
}

template <int P>
bool FmmSolver<P>::accept_m2p(const CellGravity& a, const CellGravity& b, double distance) const {
  const double nearest = distance - a.rho;  // the closest particle of a
  if (!(nearest - b.rho > std::max(a.H_max, b.H_max))) return false;
  const GravitySettings& g = core_.settings.gravity;
  const bool adaptive = g.mac == MultipoleAcceptance::adaptive && a.min_old_acceleration > 0.0;
  if (!adaptive) return b.rho < g.theta_cr * nearest;
  return gravity::adaptive_m2p_mac(gravity::m2p_estimator_power(b.power, b.rho), b.rho, nearest, G_,
                                   g.epsilon_fmm, a.min_old_acceleration);
}

// Each pair of cells is seen through its own nearest image (docs/gravity.md "Periodic
// images of cells"): the cut-off bounds every pair's nearest-image distance, M2L and
// M2P need the image to be every pair's nearest, P2P finds each pair's own.
template <int P>
void FmmSolver<P>::visit(int a, int b, Kind kind) {
  CellGravity& ca = cells_[static_cast<std::size_t>(a)];
  const CellGravity& cb = cells_[static_cast<std::size_t>(b)];
  if (ca.active == 0 || cb.multipole.mass == 0.0) return;
  const gravity::CellImage image =
      gravity::nearest_cell_image(ca.multipole.centre_of_mass, cb.multipole.centre_of_mass, ca.rho,
                                  cb.rho, core_.box.periodic ? core_.box.size[0] : 0.0);
  const double distance = image.distance;
  const std::int64_t sources = state_.layout.range(b).count();
  if (r_cut_ > 0.0 && distance - ca.rho - cb.rho > r_cut_) {
    if (kind == Kind::far) ca.far_count += sources;  // the mesh's alone
    return;
  }
  if (image.unique && accept_m2l(ca, cb, distance)) {
    if (kind == Kind::far) {
      gravity::Multipole<P> source = cb.multipole;
      for (int d = 0; d < 3; ++d) source.centre_of_mass[d] += image.shift[d];
      gravity::m2l<P>(source, far_potential(), G_, fields_[static_cast<std::size_t>(a)]);
      ca.far_count += sources;
    }
    return;
  }
  const Cell& cell_a = core_.space.cell(a);
  const Cell& cell_b = core_.space.cell(b);
  if (cell_a.is_block()) {
    if (cell_b.is_block()) {
      if (kind == Kind::near) p2p(a, b, image);
      return;
    }
    if (image.unique && accept_m2p(ca, cb, distance)) {
      if (kind == Kind::near) m2p(a, b, image.shift);
      return;
    }
  }
  if (!cell_a.is_block() && (cell_b.is_block() || ca.rho >= cb.rho)) {
    for (int k = 0; k < cell_a.child_count; ++k)
      visit(cell_a.children[static_cast<std::size_t>(k)], b, kind);
  } else {
    for (int k = 0; k < cell_b.child_count; ++k)
      visit(a, cell_b.children[static_cast<std::size_t>(k)], kind);
  }
}

// Softened (and, with a mesh, truncated) pairs; the larger softening of the two. A
// periodic box always has the mesh (check_mesh), an open one a unique image of zero
// shift. Through a unique image every pair's separation is already its nearest
// image's and the per-pair wrap is skipped; otherwise each pair finds its own.
template <int P>
void FmmSolver<P>::p2p(int a, int b, const gravity::CellImage& image) {
  if (!mesh_) return p2p_pairs<false, false>(a, b, image.shift);
  if (image.unique) return p2p_pairs<false, true>(a, b, image.shift);
  return p2p_pairs<true, true>(a, b, image.shift);
}

template <int P>
template <bool Periodic, bool Truncated>
void FmmSolver<P>::p2p_pairs(int a, int b, const Vector3& shift) {
  const SlotRange ra = state_.layout.range(a), rb = state_.layout.range(b);
  const double L = core_.box.size[0];
  for (std::size_t i = ra.begin; i < ra.end; ++i) {
    if (!slot_active_[i]) continue;
    const gravity::SinkSums s = gravity::p2p_gather<Periodic, Truncated>(
        state_.x[i] - shift[0], state_.y[i] - shift[1], state_.z[i] - shift[2], state_.softening[i],
        i, state_.x.data(), state_.y.data(), state_.z.data(), state_.mass.data(),
        state_.softening.data(), rb.begin, rb.end, L, state_.r_s, r_cut_);
    state_.near_ax[i] += G_ * s.ax;
    state_.near_ay[i] += G_ * s.ay;
    state_.near_az[i] += G_ * s.az;
    state_.near_potential[i] += G_ * s.potential;
    const bool self = i >= rb.begin && i < rb.end;
    state_.near_count[i] += std::int64_t(rb.count()) - (self ? 1 : 0);
  }
}

template <int P>
void FmmSolver<P>::m2p(int a, int b, const Vector3& shift) {
  const SlotRange ra = state_.layout.range(a);
  gravity::Multipole<P> image = cells_[static_cast<std::size_t>(b)].multipole;
  for (int d = 0; d < 3; ++d) image.centre_of_mass[d] += shift[d];
  const std::int64_t sources = state_.layout.range(b).count();
  for (std::size_t i = ra.begin; i < ra.end; ++i) {
    if (!slot_active_[i]) continue;
    gravity::PointField f;
    gravity::m2p<P>(image, {state_.x[i], state_.y[i], state_.z[i]}, far_potential(), G_, f);
    state_.near_ax[i] += f.ax;
    state_.near_ay[i] += f.ay;
    state_.near_az[i] += f.az;
    state_.near_potential[i] += f.potential;
    state_.near_count[i] += sources;
  }
}

// ---- down-pass ----------------------------------------------------------------------------
template <int P>
void FmmSolver<P>::down(std::size_t t) {
  const int A = core_.space.task_cells()[t];
  if (cells_[static_cast<std::size_t>(A)].active == 0) return;
  downward(A, -1);
}

template <int P>
void FmmSolver<P>::downward(int cell, int parent) {
  CellGravity& me = cells_[static_cast<std::size_t>(cell)];
  if (me.active == 0) return;
  gravity::FieldTensor<P>& f = fields_[static_cast<std::size_t>(cell)];
  if (parent >= 0) {
    gravity::l2l<P>(fields_[static_cast<std::size_t>(parent)], f);
    me.far_count += cells_[static_cast<std::size_t>(parent)].far_count;
  }
  const Cell& c = core_.space.cell(cell);
  if (!c.is_block()) {
    for (int k = 0; k < c.child_count; ++k) downward(c.children[static_cast<std::size_t>(k)], cell);
    return;
  }
  const SlotRange r = state_.layout.range(cell);
  const bool with_mesh = mesh_ && state_.mesh_pass;
  gravity::GravityField mesh_field(with_mesh ? r.count() : 0);
  if (with_mesh) mesh_->interpolate(slots(r), mesh_field);
  ParticleSet& particles = *core_.pass.particles;
  const bool counting = core_.settings.gravity.count_interactions;
  long long updated = 0;
  for (std::size_t k = r.begin; k < r.end; ++k) {
    if (!slot_active_[k]) continue;
    gravity::PointField far;
    gravity::l2p<P>(f, {state_.x[k], state_.y[k], state_.z[k]}, far);
    ParticleData& p = particles[state_.layout.species(k)];
    const std::size_t i = state_.layout.particle(k);
    p.at(Field::gravity_acceleration, i, 0) = far.ax + state_.near_ax[k];
    p.at(Field::gravity_acceleration, i, 1) = far.ay + state_.near_ay[k];
    p.at(Field::gravity_acceleration, i, 2) = far.az + state_.near_az[k];
    double pot = far.potential + state_.near_potential[k];
    if (mesh_) {
      if (with_mesh) {
        const std::size_t j = k - r.begin;
        p.at(Field::mesh_acceleration, i, 0) = mesh_field.ax[j];
        p.at(Field::mesh_acceleration, i, 1) = mesh_field.ay[j];
        p.at(Field::mesh_acceleration, i, 2) = mesh_field.az[j];
        // Without the particle's own long-range potential, -G m / (sqrt(pi) r_s).
        p.at(Field::mesh_potential, i) =
            mesh_field.potential[j] +
            G_ * state_.mass[k] / (std::sqrt(std::numbers::pi) * state_.r_s);
      }
      pot += p.at(Field::mesh_potential, i);  // of the last mesh step
    }
    p.at(Field::potential, i) = pot;
    if (counting) {
      // Pairs beyond the tree's cut-off are counted with the M2L ones (the mesh's alone).
      p.ints(Field::gravity_interactions)[i] = state_.near_count[k] + me.far_count;
    }
    ++updated;
  }
  if (core_.pass.on_run_particles) state_.updates.fetch_add(updated);
}

}  // namespace sphs

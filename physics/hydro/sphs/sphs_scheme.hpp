// SPHS (Read & Hayfield 2012, MNRAS 422, 3037): a high-order dissipation switch and
// conservative dissipation in every advected quantity (entropy, and mass for
// unequal-mass particles), with the density-consistent grad-h pressure force by
// default or the OSPH force. physics.md 4.1, 4.2, 5.4, 6.
//
// Loops (physics.md 6.7):
//   density   rho_i = sum_j m_j W(r_ij, H_i) (3.1; decision 11.1: standard density by
//             default, OSPH's weighted density 3.4 on request), P_i, c_i.
//   gradient  quadratic least-squares fit of v (5.4) -> grad v, div v, curl v,
//             grad(div v); Balsara f_B (6.2, eq. 32); alpha_loc (6.1, eq. 21); instant
//             rise alpha_i = max(alpha_i, alpha_loc, alpha_min f_B) (6.3, eq. 22;
//             the floor scaled by f_B, decision 11.17).
//   force     dv_i/dt = -sum_j m_j [f_ij P_i/rho_i^2 grad_i W(H_i) + f_ji P_j/rho_j^2 grad_i
//   W(H_j)]
//                       - sum_j m_j pi_ij grad_i Wbar_ij  (4.2, 6.4; decision "SPHS pressure
//                       force"), or with SPH:pressure_force osph the pressure part
//                       -sum_j m_j (P_i + P_j)/(rho_i rho_j) grad_i Wbar_ij (4.1)
//             dA_i/dt = (gamma-1)/(2 rho_i^(gamma-1)) sum_j m_j pi_ij v_ij . grad_i Wbar_ij (6.4)
//                     + sum_j (m_j/rho_ij) alpha_ij v^p_ij L_ij [A_i - A_j
//                     (rho_j/rho_i)^(gamma-1)] K_ij
//                       (6.5, eqs. 33-35)
//             dm_i/dt = sum_j (m_ij/rho_ij) alphaD_ij v^p_ij L_ij (m_i - m_j) K_ij  (6.6, eq. 36)
//             (alphaD_ij: the mean of max(alpha, alpha_min), the unscaled floor, 11.17)
//             plus the momentum and entropy terms of the mass exchange (6.6: donor cell,
//             decision 11.16, by default; or the pair-mean form, 11.12; or eqs. 39-40).
//   kick      alpha decays towards max(alpha_loc, alpha_min f_B) with tau = H/(ell v_max) (6.3);
//             m += dm/dt dt with v and A, in kick_core (physics.md 7.1, kick_drift.hpp),
//             which integrates m v with the momentum rate the force finish stores.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <vector>

#include "eos/equation_of_state.hpp"
#include "hydro/common/density_sums.hpp"
#include "hydro/common/dissipation.hpp"
#include "hydro/common/expansion.hpp"
#include "hydro/common/hydro_view.hpp"
#include "hydro/common/quadratic_fit.hpp"
#include "hydro/common/weighted_density.hpp"
#include "hydro/loops.hpp"
#include "hydro/sphs/sphs_parameters.hpp"
#include "kernels/kernel.hpp"
#include "kernels/lattice_bias.hpp"
#include "particles/particle_data.hpp"
#include "timestep/kick_drift.hpp"
#include "timestep/timestep.hpp"

namespace sphs {

template <int Dim, class K>
class SphsScheme : public hydro::ComovingExpansion {
 public:
  static constexpr std::string_view name = "sphs";
  static constexpr int dimension = Dim;
  static constexpr bool needs_gradient_loop = true;
  using Kernel = K;
  using View = hydro::HydroView;
  using Parameters = SphsParameters;
  using Fit = hydro::QuadraticFit<Dim>;

  SphsScheme(const SphsParameters& params, const EquationOfState& eos)
      : params_(params),
        eos_(eos),
        inv_gamma_(hydro::weighted_density_exponent(eos)),
        force_(params.weighted_density ? PressureForce::osph
               : params.pressure_force == PressureForce::automatic
                   ? (Dim == 1 ? PressureForce::blended : PressureForce::osph)
                   : params.pressure_force),
        self_correction_(params.density_self_correction && !params.weighted_density &&
                                 params.neighbours > 0.0
                             ? lattice_self_correction<Dim, K>(params.neighbours)
                             : 0.0) {}

  const SphsParameters& parameters() const { return params_; }
  double self_correction() const { return self_correction_; }
  const EquationOfState& eos() const { return eos_; }

  FieldSet fields() const {
    FieldSet f = core_fields();
    f.add({Field::velocity_divergence, Field::velocity_curl, Field::balsara,
           Field::velocity_gradient, Field::grad_div_velocity, Field::gradient_moments,
           Field::gradient_rhs, Field::viscosity_alpha, Field::viscosity_alpha_local});
    if (params_.mass_dissipation)
      f.add({Field::mass_rate, Field::mass_full, Field::density_mass_rate, Field::kicked_mass_rate,
             Field::momentum_rate});
    if (params_.weighted_density) f.add(Field::pressure_weighted_sum);
    if (needs_density_dh()) f.add({Field::density_dh, Field::grad_h_factor});
    return f;
  }
  View view(ParticleData& p) const { return hydro::make_hydro_view(p); }

  // ---- density loop -------------------------------------------------------
  using Standard = hydro::DensityPair<Dim, K, false, false, false>;
  using Weighted = hydro::DensityPair<Dim, K, false, true, false>;
  // The grad-h force and energy_consistent need d rho/dH (3.3).
  using StandardGradH = hydro::DensityPair<Dim, K, false, false, true>;
  void reset(DensityLoop, ParticleData& p, std::size_t i) const {
    if (params_.weighted_density)
      Weighted::reset(p, i);
    else if (needs_density_dh())
      StandardGradH::reset(p, i);
    else
      Standard::reset(p, i);
  }
  hydro::DensitySums zero_sums(DensityLoop) const { return {}; }
  void interact(DensityLoop, View& v, std::size_t i, std::size_t j, const PairGeometry& g,
                hydro::DensitySums& s) const {
    if (params_.weighted_density)
      Weighted::interact(v, i, j, g, inv_gamma_, s);
    else if (needs_density_dh())
      StandardGradH::interact(v, i, j, g, inv_gamma_, s);
    else
      Standard::interact(v, i, j, g, inv_gamma_, s);
  }
  void add(DensityLoop, View& v, std::size_t i, const hydro::DensitySums& s) const {
    if (params_.weighted_density)
      Weighted::add(v, i, s);
    else if (needs_density_dh())
      StandardGradH::add(v, i, s);
    else
      Standard::add(v, i, s);
  }
  void finish(DensityLoop, ParticleData& p, std::size_t i) const {
    const double A = p.at(Field::entropy, i);
    const double H = p.at(Field::smoothing_length, i);
    double rho = p.at(Field::density, i);
    if (params_.weighted_density)
      rho = hydro::weighted_density(rho, p.at(Field::pressure_weighted_sum, i), A, eos_);
    if (self_correction_ != 0.0) {
      // rho - eps m W(0, H); its H derivative gains + eps m nu W(0, H)/H (W0 ~ H^-nu).
      const double self = self_correction_ * p.at(Field::mass, i) * kernel_W0<Dim, K>(H);
      rho -= self;
      if (needs_density_dh()) p.at(Field::density_dh, i) += Dim * self / H;
    }
    p.at(Field::density, i) = rho;
    if (force_ == PressureForce::grad_h) {
      // psi_i of f_ij = 1 - psi_i/m_j (3.3, 4.2), from d rho/dH with the self correction's
      // share: the force's work is then the adiabatic compression of this density.
      p.at(Field::grad_h_factor, i) = hydro::grad_h_psi<Dim>(H, p.at(Field::weighted_neighbours, i),
                                                             p.at(Field::weighted_neighbours_dh, i),
                                                             p.at(Field::density_dh, i));
    } else if (needs_density_dh() && !params_.weighted_density) {
      // f = 1/Omega (3.3): at fixed neighbour number d rho_i/dt = f_i sum_j m_j v_ij . grad W.
      // The Omega -> 0 guard is SWIFT's (a particle alone in its kernel: f = 1).
      const double term = rho > 0.0 ? H * p.at(Field::density_dh, i) / (Dim * rho) : 0.0;
      p.at(Field::grad_h_factor, i) = term > -0.9999 ? 1.0 / (1.0 + term) : 1.0;
    }
    const double P = eos_.pressure_from_entropy(rho, A);
    p.at(Field::pressure, i) = P;
    p.at(Field::sound_speed, i) = rho > 0.0 ? eos_.sound_speed(rho, P) : 0.0;
  }

  // ---- gradient loop (physics.md 5.4) ----------------------------------------
  struct GradientSums {
    double M[Fit::moments] = {};
    double b[Fit::rhs] = {};
    double rho_m = 0.0;  // sum_j (dm_j/dt) W(r_ij, H_i) (mass dissipation; force finish)
  };
  static constexpr std::size_t moment_stride = components_of(Field::gradient_moments);
  static constexpr std::size_t rhs_stride = components_of(Field::gradient_rhs);
  void reset(GradientLoop, ParticleData& p, std::size_t i) const {
    double* M = p.block(Field::gradient_moments) + i * moment_stride;  // particle-major
    double* b = p.block(Field::gradient_rhs) + i * rhs_stride;
    for (int k = 0; k < Fit::moments; ++k) M[k] = 0.0;
    for (int k = 0; k < Fit::rhs; ++k) b[k] = 0.0;
    if (params_.mass_dissipation) p.at(Field::density_mass_rate, i) = 0.0;
  }
  GradientSums zero_sums(GradientLoop) const { return {}; }
  void interact(GradientLoop, View& v, std::size_t i, std::size_t j, const PairGeometry& g,
                GradientSums& s) const {
    const double Hi = v.H[i];
    const double inv_H = 1.0 / Hi;
    const double Wij = kernel_W<Dim, K>(std::sqrt(g.r2), Hi);
    const double omega = v.m[j] / v.rho[j] * Wij;
    if (params_.mass_dissipation) s.rho_m += v.kicked_mass_rate[j] * Wij;
    double xi[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < Dim; ++d) xi[d] = -g.dx[d] * inv_H;  // (x_j - x_i)/H_i
    double phi[Fit::terms];
    Fit::basis(xi, phi);
    for (int p = 0; p < Fit::terms; ++p) {
      const double wp = omega * phi[p];
      for (int q = p; q < Fit::terms; ++q) s.M[Fit::upper(p, q)] += wp * phi[q];
      for (int c = 0; c < Dim; ++c) s.b[c * Fit::terms + p] += wp * (v.v[c][j] - v.v[c][i]);
    }
  }
  // The same sums as interact(GradientLoop) over all neighbours of one gather
  // call at once (hydro/loops.hpp NeighbourList): weights and basis first, then
  // Fit::accumulate sums every moment across neighbours in SIMD lanes instead
  // of updating 85 sums pair by pair (for speed).
  static constexpr std::size_t batch_minimum = 32;
  void interact_batch(GradientLoop, View& v, std::size_t i, const NeighbourList& nb,
                      GradientSums& s) const {
    constexpr std::size_t L = Fit::lanes;
    const std::size_t m = nb.count, stride = (m + L - 1) / L * L;
    // Few neighbours (a corner of a cell pair): the lane sums' set-up and
    // final reduction would cost more than they save.
    if (m < batch_minimum) {
      for (std::size_t t = 0; t < m; ++t) {
        const PairGeometry g{{nb.dx[0][t], nb.dx[1][t], nb.dx[2][t]}, nb.r2[t]};
        interact(GradientLoop{}, v, i, nb.j(t), g, s);
      }
      return;
    }
    thread_local std::vector<double> buffer;
    if (buffer.size() < stride * (1 + Fit::terms + Dim))
      buffer.resize(stride * (1 + Fit::terms + Dim));
    double* omega = buffer.data();
    double* phi = omega + stride;
    double* dv = phi + stride * Fit::terms;
    const double Hi = v.H[i];
    const double inv_H = 1.0 / Hi;
    for (std::size_t t = 0; t < m; ++t) {
      const std::size_t j = nb.j(t);
      const double Wij = kernel_W<Dim, K>(std::sqrt(nb.r2[t]), Hi);
      omega[t] = v.m[j] / v.rho[j] * Wij;
      if (params_.mass_dissipation) s.rho_m += v.kicked_mass_rate[j] * Wij;
      double xi[3] = {0.0, 0.0, 0.0};
      for (int d = 0; d < Dim; ++d) xi[d] = -nb.dx[d][t] * inv_H;  // (x_j - x_i)/H_i
      double ph[Fit::terms];
      Fit::basis(xi, ph);
      for (int p = 0; p < Fit::terms; ++p) phi[p * stride + t] = ph[p];
      for (int c = 0; c < Dim; ++c) dv[c * stride + t] = v.v[c][j] - v.v[c][i];
    }
    for (std::size_t t = m; t < stride; ++t) {  // padding: zero weight
      omega[t] = 0.0;
      for (int p = 0; p < Fit::terms; ++p) phi[p * stride + t] = 0.0;
      for (int c = 0; c < Dim; ++c) dv[c * stride + t] = 0.0;
    }
    Fit::accumulate(stride, stride, omega, phi, dv, s.M, s.b);
  }
  void add(GradientLoop, View& v, std::size_t i, const GradientSums& s) const {
    double* M = v.moments_block + i * moment_stride;
    double* b = v.rhs_block + i * rhs_stride;
    for (int k = 0; k < Fit::moments; ++k) M[k] += s.M[k];
    for (int k = 0; k < Fit::rhs; ++k) b[k] += s.b[k];
    if (params_.mass_dissipation) v.density_mass_rate[i] += s.rho_m;
  }
  void finish(GradientLoop, ParticleData& p, std::size_t i) const {
    const double H = p.at(Field::smoothing_length, i);
    const double* M = p.block(Field::gradient_moments) + i * moment_stride;
    const double* b = p.block(Field::gradient_rhs) + i * rhs_stride;
    const auto fit = Fit::evaluate([&](int k) { return M[k]; }, [&](int k) { return b[k]; }, H,
                                   params_.fit_condition_limit);
    double div = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) p.at(Field::velocity_gradient, i, 3 * a + b) = fit.gradient[a][b];
    for (int d = 0; d < Dim; ++d) div += fit.gradient[d][d];
    const auto& G = fit.gradient;
    const double curl[3] = {G[2][1] - G[1][2], G[0][2] - G[2][0], G[1][0] - G[0][1]};
    double curl2 = 0.0, gd2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      p.at(Field::velocity_curl, i, d) = curl[d];
      p.at(Field::grad_div_velocity, i, d) = fit.grad_div[d];
      curl2 += curl[d] * curl[d];
      gd2 += fit.grad_div[d] * fit.grad_div[d];
    }
    div = physical_divergence<Dim>(div);  // comoving: with the Hubble flow
    p.at(Field::velocity_divergence, i) = div;
    if (params_.mass_dissipation && self_correction_ != 0.0)  // the density's self correction
      p.at(Field::density_mass_rate, i) -=
          self_correction_ * p.at(Field::kicked_mass_rate, i) * kernel_W0<Dim, K>(H);
    const double c = p.at(Field::sound_speed, i);
    const double fB = params_.balsara ? hydro::balsara_factor(div, std::sqrt(curl2), c, H,
                                                              params_.balsara_epsilon)
                                      : 1.0;
    p.at(Field::balsara, i) = fB;
    const double alpha_loc =
        hydro::sphs_alpha_local(div, std::sqrt(gd2), c, H, fB, params_.alpha_max, params_.noise);
    p.at(Field::viscosity_alpha_local, i) = alpha_loc;
    // Instant rise (6.3, eq. 22); the decay is integrated in kick_extra.
    double& alpha = p.at(Field::viscosity_alpha, i);
    alpha = std::max(alpha, std::max(alpha_loc, alpha_floor(fB)));
  }

  // ---- force loop ---------------------------------------------------------
  struct ForceSums {
    double a[3] = {0.0, 0.0, 0.0};
    double A_rate = 0.0;  // rho_i^(gamma-1) dA_i/dt (the common factor is applied in finish)
    double m_rate = 0.0;  // dm_i/dt
    double v_sig = 0.0;   // max_j v_sig,ij
  };
  void reset(ForceLoop, ParticleData& p, std::size_t i) const {
    for (int d = 0; d < 3; ++d) p.at(Field::acceleration, i, d) = 0.0;
    p.at(Field::entropy_rate, i) = 0.0;
    p.at(Field::signal_velocity, i) = 0.0;
    if (params_.mass_dissipation) p.at(Field::mass_rate, i) = 0.0;
  }
  ForceSums zero_sums(ForceLoop) const { return {}; }
  void interact(ForceLoop, View& v, std::size_t i, std::size_t j, const PairGeometry& g,
                ForceSums& s) const {
    const double ci = v.c[i], cj = v.c[j];
    if (g.r2 == 0.0) {  // no direction at r = 0 (HOCT4: f'(0) != 0); contracts.md
      s.v_sig = std::fmax(s.v_sig, ci + cj);
      return;
    }
    const double r = std::sqrt(g.r2);
    const double inv_r = 1.0 / r;
    const double Hi = v.H[i], Hj = v.H[j];
    // K_ij = r_hat . grad_i Wbar_ij = (dW/dr(H_i) + dW/dr(H_j))/2 < 0, symmetric (3.5, 6.5).
    const double dWi = r < Hi ? kernel_dW_dr<Dim, K>(r, Hi) : 0.0;
    const double dWj = r < Hj ? kernel_dW_dr<Dim, K>(r, Hj) : 0.0;
    const double K_ij = 0.5 * (dWi + dWj);
    double vij[3] = {0.0, 0.0, 0.0};
    double w = 0.0, v2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      vij[d] = v.v[d][i] - v.v[d][j];
      w += vij[d] * g.dx[d];
      v2 += vij[d] * vij[d];
    }
    w *= inv_r;  // w_ij = v_ij . r_hat_ij
    // What the dissipation sees: the pair's physical approach (comoving: with the
    // Hubble flow; the adiabatic terms below keep the peculiar w).
    const double w_flow = approach_speed(w, r);
    const double mj = v.m[j];
    const double rhoi = v.rho[i], rhoj = v.rho[j];
    const double Pi = v.P[i], Pj = v.P[j];
    const double rho_ij = 0.5 * (rhoi + rhoj);
    const double alpha_ij = 0.5 * (v.alpha[i] + v.alpha[j]);
    const double gm1 = eos_.gamma - 1.0;

    // Artificial viscosity, 6.4 (eqs. 29-31): only for approaching pairs; no 1/2
    // (decision 11.9, as transcribed [S]).
    double pi_ij = 0.0;
    if (params_.viscosity && w_flow < 0.0)
      pi_ij = -alpha_ij * (ci + cj - params_.beta * w_flow) * w_flow / rho_ij;
    // Pressure plus viscosity along grad_i Wbar_ij = K_ij r_hat (decision "SPHS pressure
    // force"): the OSPH force (4.1), normalised by f = 1/Omega (3.3) or not; the grad-h
    // force (4.2); or both, blended by the pressure jump of the pair.
    const double Psum = Pi + Pj;
    const double L = Psum > 0.0 ? std::fabs(Pi - Pj) / Psum : 0.0;  // pressure limiter (eq. 35)
    double pressure = 0.0, osph_share = 1.0, K_osph = K_ij;
    if (force_ == PressureForce::osph_normalised || force_ == PressureForce::blended) {
      K_osph = 0.5 * (v.f_gradh[i] + v.f_gradh[j]) * K_ij;
      pressure = (Pi + Pj) / (rhoi * rhoj) * K_osph;
    }
    if (force_ == PressureForce::grad_h || force_ == PressureForce::blended) {
      // f_ij: number-based (grad_h, 1 - psi_i/m_j) or f_i = 1/Omega_i (blended); either
      // way the work on i is the adiabatic compression of the density rho_i.
      const bool psi = force_ == PressureForce::grad_h;
      const double fij = psi ? 1.0 - v.f_gradh[i] / mj : v.f_gradh[i];
      const double fji = psi ? 1.0 - v.f_gradh[j] / v.m[i] : v.f_gradh[j];
      const double grad_h = fij * Pi / (rhoi * rhoi) * dWi + fji * Pj / (rhoj * rhoj) * dWj;
      osph_share = psi ? 0.0 : 1.0 - std::min(1.0, L / blend_pressure_jump);
      pressure = osph_share * pressure + (1.0 - osph_share) * grad_h;
    }
    const double coeff = force_ == PressureForce::osph
                             ? mj * ((Pi + Pj) / (rhoi * rhoj) + pi_ij) * K_ij * inv_r
                             : mj * (pressure + pi_ij * K_ij) * inv_r;
    for (int d = 0; d < Dim; ++d) s.a[d] -= coeff * g.dx[d];
    // Viscous heating in energy-consistent form (6.4, [derived]): (gamma-1)/2 * ...
    double rate = 0.5 * gm1 * mj * pi_ij * K_ij * w_flow;
    if (params_.energy_consistent && osph_share > 0.0) {
      // (gamma-1) [du_i/dt of the OSPH force - (P_i/rho_i^2) d rho_i/dt]: the force
      // does the work sum_j m_j P_i/(rho_i rho_j) v_ij . grad_i Wbar_ij on i (physics.md
      // 4.1, the energy-consistent companion), while constant A heats i by
      // (P_i/rho_i^2) sum_j m_j v_ij . grad_i W(H_i) (the standard density's rate, 3.1).
      // Only the OSPH share of the force needs it.
      rate += osph_share * gm1 * mj * (Pi / rhoi) * (K_osph / rhoj - v.f_gradh[i] * dWi / rhoi) * w;
    }

    // Conservative dissipation (6.5, 6.6): D_ij = alpha_ij v^p L_ij K_ij / rho_ij.
    const double vp = std::max(ci + cj - params_.beta * w_flow, 0.0);  // v^p_sig,ij (6.5)
    const double D_per_alpha = vp * L * K_ij / rho_ij;
    const double D = alpha_ij * D_per_alpha;
    // [A_i - A_j (rho_j/rho_i)^(gamma-1)] rho_i^(gamma-1) = P_i/rho_i - P_j/rho_j = (gamma-1)(u_i -
    // u_j): no pow per pair, and pairwise-antisymmetric in u, so sum_i m_i du_i/dt = 0 exactly.
    const double Pi_rho = Pi / rhoi, Pj_rho = Pj / rhoj;
    if (params_.entropy_dissipation) rate += mj * D * (Pi_rho - Pj_rho);
    if (params_.mass_dissipation) {
      const double mi = v.m[i];
      // The mass dissipation keeps the unscaled floor alpha_min (decision 11.17): it acts
      // only between unequal masses, i.e. at the contacts of a multimass set-up, and
      // needs the floor there (1:100 shear layer: energy -2.9% in the first 0.03 with
      // the scaled floor). With alpha_min_balsara false, alpha >= alpha_min already and
      // alphaD_ij is alpha_ij.
      const double alphaD_ij =
          0.5 * (std::max(v.alpha[i], params_.alpha_min) + std::max(v.alpha[j], params_.alpha_min));
      const double mdot_ij =
          0.5 * (mi + mj) * alphaD_ij * D_per_alpha * (mi - mj);  // eq. 36, antisymmetric
      s.m_rate += mdot_ij;
      if (params_.mass_dissipation_frame == MassDissipationFrame::donor_cell) {
        // i receives (mdot_ij > 0) from the donor j: m_i dv_i/dt = mdot_ij (v_j - v_i),
        // rho^(gamma-1) dA/dt = (gamma-1) du/dt
        //   = mdot_ij/m_i [(gamma-1)(u_j - u_i) + (gamma-1) |v_ij|^2/2];
        // as the donor (mdot_ij < 0) i keeps its v and u (decision 11.16).
        if (mdot_ij > 0.0) {
          const double inv_mi = 1.0 / mi;
          for (int d = 0; d < Dim; ++d) s.a[d] -= mdot_ij * vij[d] * inv_mi;
          rate += mdot_ij * inv_mi * (0.5 * gm1 * v2 + (Pj_rho - Pi_rho));
        }
      } else if (params_.mass_dissipation_frame == MassDissipationFrame::pair_mean) {
        const double inv_mi = 1.0 / mi;
        for (int d = 0; d < Dim; ++d) s.a[d] -= 0.5 * mdot_ij * vij[d] * inv_mi;
        // rho^(gamma-1) dA/dt = (gamma-1) du/dt = (gamma-1)/m_i mdot_ij [v_ij^2/4 + (u_j - u_i)/2]
        rate += mdot_ij * inv_mi * (0.25 * gm1 * v2 + 0.5 * (Pj_rho - Pi_rho));
      }
    }
    s.A_rate += rate;
    s.v_sig = std::fmax(s.v_sig, hydro::signal_velocity(ci, cj, w_flow, params_.beta));
  }
  void add(ForceLoop, View& v, std::size_t i, const ForceSums& s) const {
    for (int d = 0; d < Dim; ++d) v.a[d][i] += s.a[d];
    v.A_rate[i] += s.A_rate;
    if (params_.mass_dissipation) v.mass_rate[i] += s.m_rate;
    v.v_sig[i] = std::fmax(v.v_sig[i], s.v_sig);
  }
  void finish(ForceLoop, ParticleData& p, std::size_t i) const {
    double& rate = p.at(Field::entropy_rate, i);
    const double rho = p.at(Field::density, i);
    const bool isothermal = eos_.kind == EquationOfState::Kind::isothermal;
    const double inv_rho_gm1 = rho > 0.0 ? std::pow(rho, 1.0 - eos_.gamma) : 0.0;
    rate *= inv_rho_gm1;
    if (params_.mass_dissipation &&
        params_.mass_dissipation_frame == MassDissipationFrame::particle) {
      // Eqs. 39-40 [S]: the particle keeps its momentum and its total energy.
      const double m = p.at(Field::mass, i);
      const double mdot_over_m = p.at(Field::mass_rate, i) / m;
      double v2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double vd = p.at(Field::velocity, i, d);
        p.at(Field::acceleration, i, d) -= mdot_over_m * vd;
        v2 += vd * vd;
      }
      rate += 0.5 * (eos_.gamma - 1.0) * mdot_over_m * v2 * inv_rho_gm1 -
              mdot_over_m * p.at(Field::entropy, i);
    }
    if (params_.mass_dissipation && params_.energy_consistent && rho > 0.0) {
      // Mass dissipation changes rho_i = sum_j m_j W_ij at fixed positions by
      // sum_j (dm_j/dt) W_ij (less the self correction's eps dm_i/dt W(0, H_i)); at
      // fixed A that would heat or cool i adiabatically with no work done on it. Keep
      // u_i instead: dA_i/dt -= (gamma-1) (A_i/rho_i) d rho_i/dt|_m (decision 11.16, the
      // energy-consistent companion of 11.4). d rho/dt|_m uses the dm_j/dt of the
      // particles' last kicks (Field::kicked_mass_rate, set in kick_extra): the rate at
      // which the masses are changing while the step runs. Not Field::mass_rate: a
      // neighbour's force task may reset or rewrite it while this gradient loop runs.
      rate -=
          (eos_.gamma - 1.0) * p.at(Field::entropy, i) / rho * p.at(Field::density_mass_rate, i);
    }
    if (isothermal) rate = 0.0;  // no entropy equation for the isothermal EoS
    // The kick integrates d(m v)/dt = m a + mdot v formed now, with the predicted m and
    // v the pairs were evaluated with: only these cancel pair by pair (kick_drift.hpp).
    if (params_.mass_dissipation) store_momentum_rate<Dim>(p, i);
  }

  // ---- time integration ----------------------------------------------------
  double timestep(const ParticleData& p, std::size_t i) const {
    // physics.md 7.2 via the shared time-step criterion (timestep/timestep.hpp).
    double dt = courant_timestep(p.at(Field::smoothing_length, i), p.at(Field::signal_velocity, i),
                                 params_.cfl);
    // Mass change (decision 11.16): dt <= max_mass_change m / |dm/dt|, so no particle
    // changes its mass by more than that fraction in one step. Donors stay positive;
    // receivers are mixed exactly by the kick whatever the step (kick_drift.hpp), but
    // d rho/dt|_m (force finish) lags one step behind dm/dt and is only as good as the
    // mass change per step is small (measured: the 1:100 shear layer's first-step
    // energy jump is 6% without the criterion, 0.8% with 0.1).
    if (params_.mass_dissipation && params_.max_mass_change > 0.0) {
      const double mdot = std::fabs(p.at(Field::mass_rate, i));
      if (mdot > 0.0) dt = std::min(dt, params_.max_mass_change * p.at(Field::mass, i) / mdot);
    }
    return dt;
  }
  // alpha decay (6.3, eqs. 23-25; exact exponential, decision 11.13).
  void kick_extra(ParticleData& p, std::size_t i, double dt) const {
    double& alpha = p.at(Field::viscosity_alpha, i);
    const double target =
        std::max(p.at(Field::viscosity_alpha_local, i), alpha_floor(p.at(Field::balsara, i)));
    alpha = std::min(hydro::sphs_alpha_decay(alpha, target, p.at(Field::smoothing_length, i),
                                             p.at(Field::signal_velocity, i), dt, params_.decay),
                     std::max(params_.alpha_max, params_.alpha_min));
    // The mass is kicked (m_full) and predicted (m) with v and A by kick_core /
    // drift_core (kick_drift.hpp, Field::mass_full); the rate it is kicked with is
    // what the next gradient loop's d rho/dt|_m reads (decision 11.16).
    if (params_.mass_dissipation) p.at(Field::kicked_mass_rate, i) = p.at(Field::mass_rate, i);
  }
  void drift_extra(ParticleData&, std::size_t, double) const {}

  // The floor alpha_min, or alpha_min f_B (SphsParameters::alpha_min_balsara, decision 11.17).
  double alpha_floor(double balsara_factor) const {
    return params_.alpha_min_balsara ? params_.alpha_min * balsara_factor : params_.alpha_min;
  }
  PressureForce pressure_force() const { return force_; }

 private:
  SphsParameters params_;
  EquationOfState eos_;
  double inv_gamma_;
  PressureForce force_;     // resolved: never automatic; osph with the weighted density
  double self_correction_;  // eps of lattice_self_correction (0 = off)
  // Pressure jump L_ij (eq. 35) above which the blended force is the grad-h one alone.
  static constexpr double blend_pressure_jump = 0.2;
  bool needs_density_dh() const {
    return force_ != PressureForce::osph || params_.energy_consistent;
  }
};

}  // namespace sphs

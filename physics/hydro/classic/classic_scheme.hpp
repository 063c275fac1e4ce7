// Classic density-entropy SPH: Springel & Hernquist (2002) / GADGET-2, the
// cheap baseline of sphs (physics.md 9).
//
//   density   rho_i = sum_j m_j W(r_ij, H_i)                          (physics.md 3.1)
//   grad-h    f_i = 1/Omega_i, Omega_i = 1 + H_i/(nu rho_i) d rho_i/dH_i  (3.3)
//   force     dv_i/dt = -sum_j m_j [f_i P_i/rho_i^2 grad_i W(H_i) + f_j P_j/rho_j^2 grad_i W(H_j)]
//                       - sum_j m_j Pi_ij grad_i Wbar_ij                  (4.2, 9)
//   entropy   dA_i/dt = (1/2)(gamma-1)/rho_i^(gamma-1) sum_j m_j Pi_ij v_ij . grad_i Wbar_ij  (9)
//   viscosity Monaghan (1997) signal velocity, Balsara (1995) limiter, constant alpha
//             or Morris & Monaghan (1997) time-dependent alpha (9).
// No gradient loop: div v and curl v (for Balsara and the alpha source) come
// from the density loop by the standard SPH estimate (5.1).
#pragma once

#include <cmath>
#include <cstddef>
#include <string_view>

#include "eos/equation_of_state.hpp"
#include "hydro/classic/classic_parameters.hpp"
#include "hydro/common/density_sums.hpp"
#include "hydro/common/dissipation.hpp"
#include "hydro/common/expansion.hpp"
#include "hydro/common/hydro_view.hpp"
#include "hydro/common/monaghan_viscosity.hpp"
#include "hydro/loops.hpp"
#include "kernels/constexpr_math.hpp"
#include "kernels/kernel.hpp"
#include "particles/particle_data.hpp"
#include "timestep/timestep.hpp"

namespace sphs {

template <int Dim, class K>
class ClassicScheme : public hydro::ComovingExpansion {
 public:
  static constexpr std::string_view name = "classic";
  static constexpr int dimension = Dim;
  static constexpr bool needs_gradient_loop = false;
  using Kernel = K;
  using View = hydro::HydroView;
  using Parameters = ClassicParameters;

  ClassicScheme(const ClassicParameters& params, const EquationOfState& eos)
      : params_(params), eos_(eos) {}

  const ClassicParameters& parameters() const { return params_; }
  const EquationOfState& eos() const { return eos_; }

  FieldSet fields() const {
    FieldSet f = core_fields();
    f.add({Field::density_dh, Field::grad_h_factor, Field::velocity_divergence,
           Field::velocity_curl, Field::balsara, Field::viscosity_alpha});
    return f;
  }
  View view(ParticleData& p) const { return hydro::make_hydro_view(p); }

  // ---- density loop -------------------------------------------------------
  using Density = hydro::DensityPair<Dim, K, true, false, true>;
  void reset(DensityLoop, ParticleData& p, std::size_t i) const { Density::reset(p, i); }
  hydro::DensitySums zero_sums(DensityLoop) const { return {}; }
  void interact(DensityLoop, View& v, std::size_t i, std::size_t j, const PairGeometry& g,
                hydro::DensitySums& s) const {
    Density::interact(v, i, j, g, 0.0, s);
  }
  void add(DensityLoop, View& v, std::size_t i, const hydro::DensitySums& s) const {
    Density::add(v, i, s);
  }
  // After H has converged: rho, Omega (3.3), P, c, div/curl (5.1), Balsara (9).
  void finish(DensityLoop, ParticleData& p, std::size_t i) const {
    const double rho = p.at(Field::density, i);
    const double H = p.at(Field::smoothing_length, i);
    // Grad-h term for H fixed by the weighted neighbour NUMBER N_i (decision 11.11),
    // not by the mass in the kernel: varying x_k moves H_i by dH_i = -(H_i/(nu n_i))
    // dn_i / (1 + (H_i/(nu n_i)) dn_i/dH_i) with n_i = sum_j W_ij, so
    //   d rho_i / dx = sum_j (m_j - psi_i) grad W_ij(H_i),  psi_i = V_nu H^nu rho_dh / (dN/dH)
    // and the Lagrangian force has f_ij = 1 - psi_i/m_j (Hopkins 2013, MNRAS 428, 2840,
    // eqs. 7-8 with number weights). The column grad_h_factor holds psi_i. For equal
    // masses 1 - psi/m = 1/(1 + H rho_dh/(nu rho)) = 1/Omega (physics.md 3.3, SWIFT's
    // Gadget2 f); with the mass-based f, unequal masses do not conserve energy (1:10
    // contact: -2% in t = 0.5 at a fixed small step; docs/stability.md). The term is
    // dropped (psi = 0, f = 1) where Omega approaches 0, SWIFT's guard for a particle
    // alone in its kernel: H dN/dH / (nu N) = Omega for equal masses.
    p.at(Field::grad_h_factor, i) =
        hydro::grad_h_psi<Dim>(H, p.at(Field::weighted_neighbours, i),
                               p.at(Field::weighted_neighbours_dh, i), p.at(Field::density_dh, i));
    const double P = eos_.pressure_from_entropy(rho, p.at(Field::entropy, i));
    p.at(Field::pressure, i) = P;
    p.at(Field::sound_speed, i) = rho > 0.0 ? eos_.sound_speed(rho, P) : 0.0;
    hydro::finish_standard_velocity_derivatives(p, i, rho);
    // comoving: the divergence with the Hubble flow (the switches' input)
    p.at(Field::velocity_divergence, i) =
        physical_divergence<Dim>(p.at(Field::velocity_divergence, i));
    const double div = p.at(Field::velocity_divergence, i);
    double curl2 = 0.0;
    for (int d = 0; d < 3; ++d)
      curl2 += p.at(Field::velocity_curl, i, d) * p.at(Field::velocity_curl, i, d);
    p.at(Field::balsara, i) =
        params_.balsara ? hydro::balsara_factor(div, std::sqrt(curl2), p.at(Field::sound_speed, i),
                                                H, params_.balsara_epsilon)
                        : 1.0;
    if (!params_.time_dependent_alpha) p.at(Field::viscosity_alpha, i) = params_.alpha;
  }

  // ---- force loop ---------------------------------------------------------
  struct ForceSums {
    double a[3] = {0.0, 0.0, 0.0};
    double heat = 0.0;   // sum_j m_j Pi_ij v_ij . grad_i Wbar_ij
    double v_sig = 0.0;  // max_j v_sig,ij
  };
  void reset(ForceLoop, ParticleData& p, std::size_t i) const {
    for (int d = 0; d < 3; ++d) p.at(Field::acceleration, i, d) = 0.0;
    p.at(Field::entropy_rate, i) = 0.0;
    p.at(Field::signal_velocity, i) = 0.0;
  }
  ForceSums zero_sums(ForceLoop) const { return {}; }
  void interact(ForceLoop, View& v, std::size_t i, std::size_t j, const PairGeometry& g,
                ForceSums& s) const {
    // r = 0 (self term, coincident images): no direction, no force (contracts.md);
    // the self pair still bounds the signal velocity from below by 2 c_i.
    if (g.r2 == 0.0) {
      s.v_sig = std::fmax(s.v_sig, v.c[i] + v.c[j]);
      return;
    }
    const double r = std::sqrt(g.r2);
    const double inv_r = 1.0 / r;
    const double Hi = v.H[i], Hj = v.H[j];
    const double dWi = r < Hi ? kernel_dW_dr<Dim, K>(r, Hi) : 0.0;
    const double dWj = r < Hj ? kernel_dW_dr<Dim, K>(r, Hj) : 0.0;
    const double dWbar = 0.5 * (dWi + dWj);  // physics.md 3.5
    double w = 0.0;
    for (int d = 0; d < Dim; ++d) w += (v.v[d][i] - v.v[d][j]) * g.dx[d];
    w *= inv_r;                // w_ij = v_ij . r_hat_ij
    w = approach_speed(w, r);  // the physical approach (comoving: with the Hubble flow)
    const double mj = v.m[j];
    const double rhoi = v.rho[i], rhoj = v.rho[j];
    // physics.md 4.2 (Springel & Hernquist 2002 eq. 13 form) with the number-based
    // grad-h factors f_ij = 1 - psi_i/m_j, f_ji = 1 - psi_j/m_i (see the density finish).
    const double fij = 1.0 - v.f_gradh[i] / mj, fji = 1.0 - v.f_gradh[j] / v.m[i];
    const double pressure = fij * v.P[i] / (rhoi * rhoi) * dWi + fji * v.P[j] / (rhoj * rhoj) * dWj;
    const double Pi = hydro::MonaghanViscosity::pi_ij(v, i, j, w, params_.beta);
    const double coeff = mj * (pressure + Pi * dWbar) * inv_r;
    for (int d = 0; d < Dim; ++d) s.a[d] -= coeff * g.dx[d];
    s.heat += mj * Pi * dWbar * w;
    s.v_sig = std::fmax(s.v_sig, hydro::signal_velocity(v.c[i], v.c[j], w, params_.beta));
  }
  void add(ForceLoop, View& v, std::size_t i, const ForceSums& s) const {
    hydro::MonaghanViscosity::add_force_sums<Dim>(v, i, s);
  }
  void finish(ForceLoop, ParticleData& p, std::size_t i) const {
    hydro::MonaghanViscosity::heating_to_entropy_rate(p, i, eos_);
  }

  // ---- time integration ----------------------------------------------------
  double timestep(const ParticleData& p, std::size_t i) const {
    // physics.md 7.2 via the shared time-step criterion (timestep/timestep.hpp).
    return courant_timestep(p.at(Field::smoothing_length, i), p.at(Field::signal_velocity, i),
                            params_.cfl);
  }
  void kick_extra(ParticleData& p, std::size_t i, double dt) const {
    hydro::MonaghanViscosity::kick_alpha(p, i, dt, params_);
  }
  void drift_extra(ParticleData&, std::size_t, double) const {}

 private:
  ClassicParameters params_;
  EquationOfState eos_;
};

}  // namespace sphs

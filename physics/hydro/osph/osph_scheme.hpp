// OSPH (Read, Hayfield & Agertz 2010, MNRAS 405, 1513): the weighted density
// estimate and the (P_i + P_j)/(rho_i rho_j) force, designed for the HOCT4 kernel
// with many neighbours; dissipation as in the classic scheme.
//
//   density  rho_i = A_i^(-1/gamma) sum_j m_j A_j^(1/gamma) W(r_ij, H_i)   (physics.md 3.4)
//   force    dv_i/dt = -sum_j m_j (P_i + P_j)/(rho_i rho_j) grad_i Wbar_ij  (4.1)
//                      - sum_j m_j Pi_ij grad_i Wbar_ij                     (9)
//   entropy  dA_i/dt = (1/2)(gamma-1)/rho_i^(gamma-1) sum_j m_j Pi_ij v_ij . grad_i Wbar_ij
// Decisions (docs/physics-decisions.md):
// * No gradient loop (needs_gradient_loop = false): OSPH itself has no
//   high-order gradient; its viscosity needs only div v and curl v for the
//   Balsara factor and the Morris-Monaghan source, which the density loop gives
//   (physics.md 5.1); a gradient loop would cost a full pass for nothing this
//   scheme uses (decision "OSPH loop").
// * No grad-h (Omega) factors in the force (physics.md 11.3): 4.1 is not derived
//   from a Lagrangian, so there is no natural Omega term.
// * A is evolved (physics.md 11.4): entropy is conserved exactly away from the
//   viscosity; total energy to truncation error.
// * Viscosity: the GADGET-2 Monaghan form (physics.md 9) [U for RHA10's exact choice].
#pragma once

#include <cmath>
#include <cstddef>
#include <string_view>

#include "eos/equation_of_state.hpp"
#include "hydro/common/density_sums.hpp"
#include "hydro/common/dissipation.hpp"
#include "hydro/common/expansion.hpp"
#include "hydro/common/hydro_view.hpp"
#include "hydro/common/monaghan_viscosity.hpp"
#include "hydro/common/weighted_density.hpp"
#include "hydro/loops.hpp"
#include "hydro/osph/osph_parameters.hpp"
#include "kernels/kernel.hpp"
#include "particles/particle_data.hpp"
#include "timestep/timestep.hpp"

namespace sphs {

template <int Dim, class K>
class OsphScheme : public hydro::ComovingExpansion {
 public:
  static constexpr std::string_view name = "osph";
  static constexpr int dimension = Dim;
  static constexpr bool needs_gradient_loop = false;
  using Kernel = K;
  using View = hydro::HydroView;
  using Parameters = OsphParameters;

  OsphScheme(const OsphParameters& params, const EquationOfState& eos)
      : params_(params), eos_(eos), inv_gamma_(hydro::weighted_density_exponent(eos)) {}

  const OsphParameters& parameters() const { return params_; }
  const EquationOfState& eos() const { return eos_; }

  FieldSet fields() const {
    FieldSet f = core_fields();
    f.add({Field::pressure_weighted_sum, Field::velocity_divergence, Field::velocity_curl,
           Field::balsara, Field::viscosity_alpha});
    return f;
  }
  View view(ParticleData& p) const { return hydro::make_hydro_view(p); }

  // ---- density loop -------------------------------------------------------
  using Density = hydro::DensityPair<Dim, K, true, true, false>;
  void reset(DensityLoop, ParticleData& p, std::size_t i) const { Density::reset(p, i); }
  hydro::DensitySums zero_sums(DensityLoop) const { return {}; }
  void interact(DensityLoop, View& v, std::size_t i, std::size_t j, const PairGeometry& g,
                hydro::DensitySums& s) const {
    Density::interact(v, i, j, g, inv_gamma_, s);
  }
  void add(DensityLoop, View& v, std::size_t i, const hydro::DensitySums& s) const {
    Density::add(v, i, s);
  }
  void finish(DensityLoop, ParticleData& p, std::size_t i) const {
    const double rho_std = p.at(Field::density, i);
    const double H = p.at(Field::smoothing_length, i);
    // div v, curl v with the standard (mass) density of 5.1, before rho is replaced.
    hydro::finish_standard_velocity_derivatives(p, i, rho_std);
    // comoving: the divergence with the Hubble flow (the switches' input)
    p.at(Field::velocity_divergence, i) =
        physical_divergence<Dim>(p.at(Field::velocity_divergence, i));
    const double A = p.at(Field::entropy, i);
    const double rho =
        params_.weighted_density
            ? hydro::weighted_density(rho_std, p.at(Field::pressure_weighted_sum, i), A, eos_)
            : rho_std;
    p.at(Field::density, i) = rho;
    const double P = eos_.pressure_from_entropy(rho, A);
    p.at(Field::pressure, i) = P;
    const double c = rho > 0.0 ? eos_.sound_speed(rho, P) : 0.0;
    p.at(Field::sound_speed, i) = c;
    const double div = p.at(Field::velocity_divergence, i);
    double curl2 = 0.0;
    for (int d = 0; d < 3; ++d)
      curl2 += p.at(Field::velocity_curl, i, d) * p.at(Field::velocity_curl, i, d);
    p.at(Field::balsara, i) = params_.balsara ? hydro::balsara_factor(div, std::sqrt(curl2), c, H,
                                                                      params_.balsara_epsilon)
                                              : 1.0;
    if (!params_.time_dependent_alpha) p.at(Field::viscosity_alpha, i) = params_.alpha;
  }

  // ---- force loop ---------------------------------------------------------
  struct ForceSums {
    double a[3] = {0.0, 0.0, 0.0};
    double heat = 0.0;
    double v_sig = 0.0;
  };
  void reset(ForceLoop, ParticleData& p, std::size_t i) const {
    for (int d = 0; d < 3; ++d) p.at(Field::acceleration, i, d) = 0.0;
    p.at(Field::entropy_rate, i) = 0.0;
    p.at(Field::signal_velocity, i) = 0.0;
  }
  ForceSums zero_sums(ForceLoop) const { return {}; }
  void interact(ForceLoop, View& v, std::size_t i, std::size_t j, const PairGeometry& g,
                ForceSums& s) const {
    if (g.r2 == 0.0) {  // no direction at r = 0 (HOCT4: f'(0) != 0); contracts.md
      s.v_sig = std::fmax(s.v_sig, v.c[i] + v.c[j]);
      return;
    }
    const double r = std::sqrt(g.r2);
    const double inv_r = 1.0 / r;
    const double Hi = v.H[i], Hj = v.H[j];
    const double dWbar = 0.5 * ((r < Hi ? kernel_dW_dr<Dim, K>(r, Hi) : 0.0) +
                                (r < Hj ? kernel_dW_dr<Dim, K>(r, Hj) : 0.0));  // 3.5
    double w = 0.0;
    for (int d = 0; d < Dim; ++d) w += (v.v[d][i] - v.v[d][j]) * g.dx[d];
    w *= inv_r;
    w = approach_speed(w, r);  // the physical approach (comoving: with the Hubble flow)
    const double mj = v.m[j];
    const double pressure = (v.P[i] + v.P[j]) / (v.rho[i] * v.rho[j]);  // physics.md 4.1
    const double Pi = hydro::MonaghanViscosity::pi_ij(v, i, j, w, params_.beta);
    const double coeff = mj * (pressure + Pi) * dWbar * inv_r;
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
  OsphParameters params_;
  EquationOfState eos_;
  double inv_gamma_;
};

}  // namespace sphs

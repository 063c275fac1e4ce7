// The linear initial-value problem of the McNally, Lyra & Passy (2012, ApJS
// 201, 18) Kelvin-Helmholtz set-up: the amplitude M(t) that a converged code
// reproduces while the perturbation is small, the reference of the validation
// suite's "seeded mode's amplitude in the linear phase within 25%".
//
// Why not the eigenmode: the seed v_y = A sin(kx), uniform in y, is not the
// unstable eigenfunction (which decays like e^{-k |y - 1/4|} away from the
// layer). Far from the layers the seed is simply advected with U = +-0.5, so
// the parts on either side of a layer dephase (their sum in M falls while
// the growing mode builds up from the projection of the seed): M grows from
// t ~ 0.45 and follows e^{sigma t} only from t ~ 1 (local slope of ln M within
// 10% of the compressible rate from t ~ 0.85, sphs_analysis.kh_linear_amplitude
// at 512 cells). A fit of ln M over t in [0.3, 1] against
// the eigenmode rate sigma therefore compares the wrong things; this solver
// integrates exactly the initial conditions of the simulation instead.
//
// Equations: compressible Euler for an ideal gas, linearised about the
// McNally background rho0(y), U(y) (their eqs. 1-3), uniform P0, adiabatic
// perturbations (u', v', p') e^{ikx}: continuity, Euler's equation and
// Dp/Dt = -gamma p div v, each to first order (the background has no
// pressure gradient, so no v' dP0/dy term; rho0' enters only rho'):
//   du'/dt = -ik U u' - U' v' - ik p' / rho0
//   dv'/dt = -ik U v' - (dp'/dy) / rho0
//   dp'/dt = -ik U p' - gamma P0 (ik u' + dv'/dy)
// (rho' does not feed back on u', v', p', so it is not integrated). Initial
// conditions: v' = -i A (so that Re(v' e^{ikx}) = A sin kx), u' = p' = 0,
// exactly the scene's. Numerics: periodic y in [0, 1) on a uniform
// cell-centred grid, fourth-order centred differences for d/dy, classical
// RK4 in time with the acoustic time-step bound. Both shear layers are on
// the grid. Convergence: second order in the grid (U'' jumps at the
// interfaces), |M/M_converged - 1| = 4e-4 at t = 1 with 1024 cells.
//
// Amplitude: the continuum form of kelvin_helmholtz_mode_amplitude (McNally
// et al. 2012, eqs. 10-13). With v_y = Re(v'(y) e^{ikx}) the x-averages are
// <v_y sin kx> = -Im v'/2 and <v_y cos kx> = Re v'/2, so
//   M(t) = |int v'(y, t) d(y) dy| / int d(y) dy,
// d(y) = exp(-4 pi |y - 1/4|) (y < 1/2), exp(-4 pi |(1 - y) - 1/4|) otherwise;
// M(0) = A.
#pragma once

#include <vector>

#include "kelvin_helmholtz.hpp"

namespace sphs::solutions {

struct KelvinHelmholtzLinearGrid {
  int cells = 1024;      // grid points in y over [0, 1); L / dy = 26 at the default
  double courant = 0.7;  // dt = courant * 2.8 / (max |eigenvalue| of the semi-discrete system)
};

// M_lin(t) of the linear initial-value problem above at each of `times`
// (t >= 0, any order). Uses kh's profiles, P0, gamma, seed amplitude and
// wavenumber. Cost ~ cells^2 * t_max.
std::vector<double> kelvin_helmholtz_linear_amplitude(const McNallyKelvinHelmholtz& kh,
                                                      const std::vector<double>& times,
                                                      const KelvinHelmholtzLinearGrid& grid = {});

}  // namespace sphs::solutions

// A gas halo in hydrostatic equilibrium inside a static NFW halo (docs/cooling-halo.md):
// the gas follows the dark matter, rho_g = f_b rho_NFW (Kaufmann et al. 2007, MNRAS 375, 53,
// section 2; Hobbs et al. 2013, MNRAS 434, 1849), and its pressure holds the weight of the gas
// above it, P(r) = int_r^inf rho_g(r') |g(r')| dr', with g the potential's own (softened)
// acceleration, so that the particles start in the equilibrium of the force they feel.
// The NFW halo is defined by M_200 and c as SWIFT's NFWPotential: R_200 from
// M_200 = 100 H_0^2 R_200^3 / G (200 times the critical density), r_s = R_200 / c.
#pragma once

#include <cmath>
#include <vector>

#include "potentials/external_potential.hpp"

namespace sphs::potentials {

// The NFW potential of a halo of mass M_200 (internal units; G and H_0 in them too).
ExternalPotential nfw_halo(double G, double H0, double M200, double concentration, double epsilon);

// R_200 and V_200 = sqrt(G M_200 / R_200) of an NFW potential made by nfw_halo.
inline double virial_radius(const ExternalPotential& nfw) {
  return nfw.scale_length * nfw.concentration;
}
inline double virial_velocity(const ExternalPotential& nfw) {
  return std::sqrt(nfw.gm / virial_radius(nfw));
}

class HydrostaticGasHalo {
 public:
  // gas_fraction f_b of the NFW density, G in internal units.
  HydrostaticGasHalo(const ExternalPotential& nfw, double G, double gas_fraction);

  // rho_g(r) = f_b M_200 / (4 pi f(c) r (r + r_s)^2) (NFW 1997, eq. 1, normalised by M_200).
  double density(double r) const;
  // M_g(<r) = f_b M_200 m(r / r_s) / f(c), m(x) = ln(1 + x) - x / (1 + x).
  double enclosed_mass(double r) const;
  // The radius holding gas mass M (the inverse of enclosed_mass, by bisection).
  double radius_enclosing(double M) const;
  // P at each of the given radii (any order): the quadrature of rho_g |g| from each radius to
  // the next larger one, and from the largest to infinity (GSL QAG/QAGIU, relative accuracy
  // 1e-10), summed outside in, so N radii cost N short integrals.
  std::vector<double> pressure(const std::vector<double>& radii) const;
  // |g(r)|: the potential's acceleration, softened as the run's.
  double gravity(double r) const;

 private:
  ExternalPotential nfw_;
  double M200_, gas_fraction_;
};

}  // namespace sphs::potentials

// The Hubble flow a comoving run's dissipation sees (docs/cosmology.md "Comoving
// hydrodynamics"). In the primed variables (x' comoving, v' = a^2 dx'/dt) a gas with
// gamma = 5/3 obeys the ordinary SPH equations in the time integral dt/a^2, except
// that the physical velocity of j relative to i is (v'_ij + a^2 H x'_ij)/a: the
// viscosity, the signal velocity and the switches must see the Hubble flow (SWIFT's
// dvdr_Hubble; Read & Hayfield 2012 switch on the physical divergence). A scheme
// holds one of these; the engine sets the rate a^2 H before each pass (0 otherwise).
#pragma once

namespace sphs::hydro {

class ComovingExpansion {
 public:
  void set_hubble_flow(double rate) { hubble_flow_ = rate; }
  double hubble_flow() const { return hubble_flow_; }

 protected:
  // v_ij . r_hat_ij with the Hubble flow: w + a^2 H r.
  double approach_speed(double w, double r) const { return w + hubble_flow_ * r; }
  // div v' with the Hubble flow's Dim a^2 H (SWIFT's hydro_dimension H term).
  template <int Dim>
  double physical_divergence(double div) const {
    return div + Dim * hubble_flow_;
  }

 private:
  double hubble_flow_ = 0.0;
};

}  // namespace sphs::hydro

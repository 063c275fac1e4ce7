// The settings of radiative cooling (section Cooling; docs/cooling.md). A run cools
// exactly when its parameter file has the section with a model other than none.
#pragma once

#include "cooling/cooling_model.hpp"
#include "units/physical_constants_cgs.hpp"

namespace sphs {

// The constants of the cooling physics, from engine/units (CODATA 2018).
inline cooling::CgsConstants cooling_cgs_constants() {
  return {cgs::boltzmann_k,    cgs::proton_mass,           cgs::electron_mass,
          cgs::speed_of_light, cgs::thomson_cross_section, cgs::stefan_boltzmann};
}

struct CoolingSettings {
  // The model and its parameters in cgs (physics/cooling/cooling_model.hpp); model
  // none: no cooling module.
  cooling::CoolingParameters physics;
  // Internal units in cgs: density, specific energy, time and entropy A = P / rho^gamma.
  double density_in_cgs = 1.0;
  double specific_energy_in_cgs = 1.0;
  double time_in_cgs = 1.0;
  double entropy_in_cgs = 1.0;
  // dt <= cooling_tstep_mult u / |du/dt| (SWIFT's LambdaCooling:cooling_tstep_mult);
  // 0: no limit (SWIFT's default).
  double cooling_tstep_mult = 0.0;

  bool enabled() const { return physics.model != cooling::Model::none; }
};

}  // namespace sphs

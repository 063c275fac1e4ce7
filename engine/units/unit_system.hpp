// The internal unit system (InternalUnitSystem section, SWIFT convention):
// five base units given as cgs factors; time = length / velocity and every
// other unit is derived from those. A quantity q in internal units is
// q * <unit>() in cgs. read_run_settings (engine/settings) fills it from the file.
#pragma once

namespace sphs {

struct UnitSystem {
  double mass_in_cgs = 1;         // g
  double length_in_cgs = 1;       // cm
  double velocity_in_cgs = 1;     // cm/s
  double current_in_cgs = 1;      // A (SWIFT's UnitCurrent_in_cgs)
  double temperature_in_cgs = 1;  // K

  double mass() const { return mass_in_cgs; }
  double length() const { return length_in_cgs; }
  double velocity() const { return velocity_in_cgs; }
  double current() const { return current_in_cgs; }
  double temperature() const { return temperature_in_cgs; }
  double time() const { return length_in_cgs / velocity_in_cgs; }                    // s
  double acceleration() const { return velocity_in_cgs / time(); }                   // cm/s^2
  double energy() const { return mass_in_cgs * velocity_in_cgs * velocity_in_cgs; }  // erg
  double specific_energy() const { return velocity_in_cgs * velocity_in_cgs; }       // erg/g
  double power() const { return energy() / time(); }                                 // erg/s
  double density() const {                                                           // g/cm^3
    return mass_in_cgs / (length_in_cgs * length_in_cgs * length_in_cgs);
  }
  double pressure() const { return density() * velocity_in_cgs * velocity_in_cgs; }  // Ba
  double momentum() const { return mass_in_cgs * velocity_in_cgs; }                  // g cm/s
  double angular_momentum() const { return momentum() * length_in_cgs; }             // g cm^2/s
  // A = P / rho^gamma depends on gamma: cgs factor of the entropic function.
  double entropy(double gamma) const;
  // Hz: the unit of rates (dA/dt / A, div v, ...).
  double frequency() const { return 1.0 / time(); }
};

}  // namespace sphs

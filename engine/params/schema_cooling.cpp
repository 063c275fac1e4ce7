// The Cooling section of the parameter table (docs/cooling.md): the model, and the keys
// of SWIFT's constant-Lambda cooling (LambdaCooling:lambda_nH2_cgs, cooling_tstep_mult)
// with SWIFT's meanings. The section is optional: a run cools exactly when its file has
// it with a model other than none.
#include "params/schema.hpp"

namespace sphs {

std::vector<ParameterSpec> cooling_parameters() {
  const std::string C = "Cooling";
  return {
      required_key(C, "model", ParameterType::string, "",
                   "none, constant_lambda (Lambda / n_H^2 = lambda_nH2_cgs, SWIFT's model) or "
                   "primordial_cie (H/He in collisional ionisation equilibrium, the rates of "
                   "Katz, Weinberg & Hernquist 1996)")
          .one_of({"none", "constant_lambda", "primordial_cie"}),
      real_key(C, "H_mass_fraction", 0.76, "", "hydrogen mass fraction X (the rest is helium)")
          .greater_than(0)
          .at_most(1),
      real_key(C, "minimum_temperature", 100.0, "K",
               "the gas does not cool below this temperature (gas below it is not heated)")
          .at_least(0),
      real_key(C, "lambda_nH2_cgs", 0.0, "erg cm^3 s^-1",
               "constant_lambda: the cooling rate divided by n_H^2 (required there, unused by the "
               "other models)")
          .at_least(0),
      real_key(C, "cooling_tstep_mult", 0.0, "",
               "time-step limit dt <= cooling_tstep_mult u / |du/dt| of the cooling; 0: no "
               "limit (the update is exact for any step)")
          .at_least(0),
  };
}

}  // namespace sphs

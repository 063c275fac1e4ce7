// The static external potentials (docs/external-potentials.md): SWIFT's sections
// IsothermalPotential, HernquistPotential and NFWPotential with SWIFT's keys and meanings.
// Each section is optional; a run has an external potential exactly when one is present.
#include "params/schema.hpp"

namespace sphs {
namespace {

void add_common(std::vector<ParameterSpec>& out, const std::string& S, bool mult_required) {
  out.push_back(
      int_key(S, "useabspos", 0, "1: position is absolute; 0: relative to the centre of the box")
          .at_least(0)
          .at_most(1));
  out.push_back(reals_key(S, "position", {0.0, 0.0, 0.0}, "internal length",
                          "centre of the potential (see useabspos)")
                    .items(3, 3));
  out.push_back(required_key(S, "epsilon", ParameterType::real, "internal length",
                             "softening length of the potential")
                    .at_least(0));
  if (mult_required)
    out.push_back(required_key(S, "timestep_mult", ParameterType::real, "",
                               "dt <= timestep_mult x the circular period at the particle's "
                               "(softened) radius")
                      .greater_than(0));
  else
    out.push_back(real_key(S, "timestep_mult", 0.0, "",
                           "dt <= timestep_mult |a| / |da/dt| along the orbit; 0: no limit")
                      .at_least(0));
}

}  // namespace

std::vector<SectionSpec> potential_sections() {
  return {
      {"IsothermalPotential",
       "A static singular isothermal sphere, softened (SWIFT's keys; "
       "docs/external-potentials.md)",
       true},
      {"HernquistPotential",
       "A static Hernquist halo, phi = -G M / (r + a) (SWIFT's keys; "
       "docs/external-potentials.md)",
       true},
      {"NFWPotential",
       "A static NFW halo given by M_200, the concentration and h (SWIFT's keys; "
       "docs/external-potentials.md)",
       true},
  };
}

std::vector<ParameterSpec> potential_parameters() {
  std::vector<ParameterSpec> out;
  const std::string I = "IsothermalPotential", H = "HernquistPotential", N = "NFWPotential";
  add_common(out, I, false);
  out.push_back(required_key(I, "vrot", ParameterType::real, "internal velocity",
                             "the circular velocity of the sphere")
                    .greater_than(0));

  add_common(out, H, true);
  out.push_back(int_key(H, "idealizeddisk", 0,
                        "0: mass and scalelength; 1: the halo of SWIFT's idealised disk, "
                        "from one of M200, V200, R200 with concentration and h")
                    .at_least(0)
                    .at_most(1));
  out.push_back(
      real_key(H, "mass", 0.0, "internal mass", "idealizeddisk 0: the total mass").at_least(0));
  out.push_back(
      real_key(H, "scalelength", 0.0, "internal length", "idealizeddisk 0: the scale length a")
          .at_least(0));
  out.push_back(real_key(H, "M200", 0.0, "internal mass", "idealizeddisk 1: M_200 (or V200, R200)")
                    .at_least(0));
  out.push_back(
      real_key(H, "V200", 0.0, "internal velocity", "idealizeddisk 1: V_200").at_least(0));
  out.push_back(real_key(H, "R200", 0.0, "internal length", "idealizeddisk 1: R_200").at_least(0));
  out.push_back(real_key(H, "h", 0.0, "", "idealizeddisk 1: H_0 / (100 km/s/Mpc)").at_least(0));
  out.push_back(
      real_key(H, "concentration", 0.0, "", "idealizeddisk 1: the NFW concentration").at_least(0));
  out.push_back(real_key(H, "diskfraction", 0.0, "",
                         "idealizeddisk 1: share of M_200 in the disk (not in the halo)")
                    .at_least(0)
                    .less_than(1));
  out.push_back(real_key(H, "bulgefraction", 0.0, "",
                         "idealizeddisk 1: share of M_200 in the bulge (not in the halo)")
                    .at_least(0)
                    .less_than(1));

  add_common(out, N, true);
  out.push_back(required_key(N, "M_200", ParameterType::real, "internal mass",
                             "mass within R_200 (mean density 200 times critical)")
                    .greater_than(0));
  out.push_back(
      required_key(N, "concentration", ParameterType::real, "", "c = R_200 / r_s").greater_than(0));
  out.push_back(
      required_key(N, "h", ParameterType::real, "", "H_0 / (100 km/s/Mpc) of the critical density")
          .greater_than(0));
  out.push_back(real_key(N, "bulgefraction", 0.0, "", "SWIFT's; only 0 (see the docs)")
                    .at_least(0)
                    .at_most(0));
  out.push_back(real_key(N, "diskfraction", 0.0, "", "SWIFT's; only 0 (see the docs)")
                    .at_least(0)
                    .at_most(0));
  return out;
}

}  // namespace sphs

// The code's cooling function and abundances of primordial gas on a grid of
// temperatures, as CSV for kwh96_reference.py (which evaluates KWH96 independently):
//   cooling_table X n_H z log10_T_min log10_T_max points
// Columns: T, the abundances per n_H, u (erg/g), Lambda / n_H^2 by process and in total
// from the rates (erg cm^3 s^-1), and the total of the model's table at u (the curve the
// thermal update integrates).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cooling_test_support.hpp"

int main(int argc, char** argv) {
  using namespace sphs::cooling;
  if (argc != 7) {
    std::fprintf(stderr, "usage: cooling_table X n_H z log10_T_min log10_T_max points\n");
    return 2;
  }
  const double X = std::atof(argv[1]), n_H = std::atof(argv[2]), z = std::atof(argv[3]);
  const double lo = std::atof(argv[4]), hi = std::atof(argv[5]);
  const int n = std::atoi(argv[6]);
  CoolingModel model(test::parameters(Model::primordial_cie, 10.0, 0.0, X));
  if (z > 0.0) model.set_redshift(z);  // z = 0: no Compton cooling (not comoving)
  const CoolingParameters& p = model.parameters();
  const PrimordialGas gas{X, p.gamma, p.constants};
  const double T_cmb = p.cmb_temperature_today * (1.0 + z);
  const double C = z > 0.0 ? compton_coefficient(T_cmb, p.constants) : 0.0;
  std::printf(
      "T,H0,H_plus,He0,He_plus,He_plus_plus,electrons,u,excitation,ionisation,recombination,"
      "free_free,compton,total,table\n");
  for (int k = 0; k < n; ++k) {
    const double T = std::pow(10.0, lo + (hi - lo) * k / std::max(1, n - 1));
    const Abundances a = ionisation_equilibrium(T, gas.helium_ratio());
    const double u = gas.internal_energy(T, a);
    const CoolingTerms t = cooling_terms(T, n_H, a, C, T_cmb);
    std::printf(
        "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
        "%.17g,%.17g\n",
        T, a.H0, a.H_plus, a.He0, a.He_plus, a.He_plus_plus, a.electrons, u, t.excitation,
        t.ionisation, t.recombination, t.free_free, t.compton, t.total(), model.lambda(u, n_H));
  }
  return 0;
}

#include "potentials/hydrostatic_halo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "cosmology/quadrature.hpp"

namespace sphs::potentials {

ExternalPotential nfw_halo(double G, double H0, double M200, double concentration, double epsilon) {
  ExternalPotential m;
  m.model = Model::nfw;
  m.gm = G * M200;
  m.concentration = concentration;
  m.scale_length = std::cbrt(G * M200 / (100.0 * H0 * H0)) / concentration;  // R_200 / c
  m.epsilon = epsilon;
  return m;
}

HydrostaticGasHalo::HydrostaticGasHalo(const ExternalPotential& nfw, double G, double gas_fraction)
    : nfw_(nfw), M200_(nfw.gm / G), gas_fraction_(gas_fraction) {
  if (nfw.model != Model::nfw) throw std::invalid_argument("HydrostaticGasHalo: an NFW potential");
}

double HydrostaticGasHalo::density(double r) const {
  const double rs = nfw_.scale_length;
  return gas_fraction_ * M200_ /
         (4.0 * std::numbers::pi * nfw_.nfw_mass_term() * r * (r + rs) * (r + rs));
}

double HydrostaticGasHalo::enclosed_mass(double r) const {
  return gas_fraction_ * M200_ * nfw_mass_profile(r / nfw_.scale_length) / nfw_.nfw_mass_term();
}

double HydrostaticGasHalo::radius_enclosing(double M) const {
  double lo = 0.0, hi = nfw_.scale_length;
  while (enclosed_mass(hi) < M) hi *= 2.0;
  // 200 halvings reach the double next to the root from any bracket.
  for (int k = 0; k < 200 && hi - lo > 0.0; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (enclosed_mass(mid) < M ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double HydrostaticGasHalo::gravity(double r) const {
  return -evaluate(nfw_, {r, 0.0, 0.0}).acceleration[0];
}

std::vector<double> HydrostaticGasHalo::pressure(const std::vector<double>& radii) const {
  std::vector<double> P(radii.size());
  if (radii.empty()) return P;
  // Ascending radii; ties in index order, so the sums do not depend on the sort.
  std::vector<std::size_t> order(radii.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return radii[a] < radii[b] || (radii[a] == radii[b] && a < b);
  });
  cosmology::use_gsl_status_codes();
  cosmology::Quadrature quad("the hydrostatic pressure of the gas halo", 1e-10);
  const auto weight = [&](double r) { return density(r) * gravity(r); };
  double sum = quad.to_infinity(weight, radii[order.back()]);
  P[order.back()] = sum;
  for (std::size_t k = order.size() - 1; k-- > 0;) {
    const double lo = radii[order[k]], hi = radii[order[k + 1]];
    if (lo < hi) sum += quad.smooth(weight, lo, hi);
    P[order[k]] = sum;
  }
  return P;
}

}  // namespace sphs::potentials

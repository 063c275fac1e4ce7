// The gas halo of physics/potentials/hydrostatic_halo.hpp and the cooling_halo scene: the NFW
// halo's R_200 at 200 times the critical density, the gas mass profile against a quadrature of
// its density, the inverse of the mass profile, hydrostatic equilibrium dP/dr = -rho_g g by
// central differences and against the closed form of Lokas & Mamon (2001), and the scene's
// particles: their mass profile, pressures and spin.
#include <gsl/gsl_sf_dilog.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "cosmology/background.hpp"
#include "cosmology/quadrature.hpp"
#include "potentials/hydrostatic_halo.hpp"
#include "scene/map_parameters.hpp"
#include "scene/scene.hpp"
#include "units/physical_constants_cgs.hpp"

namespace sphs {
namespace {

using potentials::HydrostaticGasHalo;

// Galaxy units (kpc, km/s, 1e10 Msun) as the scene's parameters below: G and H_0 in them.
constexpr double unit_mass = 1.98841e43, unit_length = 3.0856775814913673e21, unit_velocity = 1e5;
const double G = cgs::newton_G * unit_mass / (unit_length * unit_velocity * unit_velocity);
const double H0 = cosmology::hubble_constant(0.704, 1e6 * cgs::parsec, unit_length / unit_velocity);
constexpr double M200 = 100.0, c = 10.0, eps = 1.0, f_b = 0.1;

TEST(HydrostaticHalo, VirialRadiusEnclosesTwoHundredCriticalDensities) {
  const auto nfw = potentials::nfw_halo(G, H0, M200, c, eps);
  const double R = potentials::virial_radius(nfw);
  const double mean = M200 / (4.0 / 3.0 * std::numbers::pi * R * R * R);
  const double critical = 3.0 * H0 * H0 / (8.0 * std::numbers::pi * G);
  EXPECT_NEAR(mean / (200.0 * critical), 1.0, 1e-12);
  EXPECT_NEAR(potentials::enclosed_gm(nfw, R) / (G * M200), 1.0, 1e-12);
  EXPECT_NEAR(potentials::virial_velocity(nfw), std::sqrt(G * M200 / R), 1e-12);
}

TEST(HydrostaticHalo, MassProfileIsTheIntegralOfTheDensity) {
  const auto nfw = potentials::nfw_halo(G, H0, M200, c, eps);
  const HydrostaticGasHalo halo(nfw, G, f_b);
  cosmology::use_gsl_status_codes();
  cosmology::Quadrature quad("gas mass", 1e-12);
  const double R = potentials::virial_radius(nfw);
  for (double x : {0.01, 0.1, 0.5, 1.0, 3.0}) {
    const double r = x * R;
    const double integral = quad.singular(
        [&](double s) { return 4.0 * std::numbers::pi * s * s * halo.density(s); }, 0.0, r);
    EXPECT_NEAR(halo.enclosed_mass(r) / integral, 1.0, 1e-10) << "r = " << r;
    EXPECT_NEAR(halo.radius_enclosing(halo.enclosed_mass(r)) / r, 1.0, 1e-12) << "r = " << r;
  }
  // All of it at R_200 is f_b M_200.
  EXPECT_NEAR(halo.enclosed_mass(R) / (f_b * M200), 1.0, 1e-12);
}

TEST(HydrostaticHalo, PressureGradientHoldsTheGas) {
  const auto nfw = potentials::nfw_halo(G, H0, M200, c, eps);
  const HydrostaticGasHalo halo(nfw, G, f_b);
  const double R = potentials::virial_radius(nfw);
  for (double x : {0.002, 0.02, 0.2, 1.0, 2.0}) {
    const double r = x * R, dr = 1e-4 * r;
    const std::vector<double> P = halo.pressure({r - dr, r, r + dr});
    const double gradient = (P[2] - P[0]) / (2.0 * dr);
    EXPECT_NEAR(gradient / (-halo.density(r) * halo.gravity(r)), 1.0, 1e-6) << "r = " << r;
    // The accumulated pieces against one integral to infinity from r.
    EXPECT_NEAR(P[1] / halo.pressure({r})[0], 1.0, 1e-9) << "r = " << r;
  }
  // The gravity is the potential's softened one: G M(<r) / r^2 well outside epsilon.
  EXPECT_NEAR(halo.gravity(R) / (potentials::enclosed_gm(nfw, R) / (R * R)), 1.0, 1e-4);
}

// Unsoftened, P / rho_g is the radial velocity dispersion of an isotropic NFW halo in its own
// potential, in closed form (Lokas & Mamon 2001, MNRAS 321, 155, eq. 14 with beta = 0):
// an independent check of the quadrature.
double lokas_mamon_dispersion(double s, double c) {
  const double cs = c * s, g = 1.0 / (std::log1p(c) - c / (1.0 + c)), l = std::log1p(cs);
  return 0.5 * c * c * g * s * (1.0 + cs) * (1.0 + cs) *
         (std::numbers::pi * std::numbers::pi - std::log(cs) - 1.0 / cs -
          1.0 / ((1.0 + cs) * (1.0 + cs)) - 6.0 / (1.0 + cs) +
          (1.0 + 1.0 / (cs * cs) - 4.0 / cs - 2.0 / (1.0 + cs)) * l + 3.0 * l * l +
          6.0 * gsl_sf_dilog(-cs));
}

TEST(HydrostaticHalo, PressureIsTheIsotropicNfwDispersion) {
  const auto nfw = potentials::nfw_halo(G, H0, M200, c, 0.0);
  const HydrostaticGasHalo halo(nfw, G, f_b);
  const double R = potentials::virial_radius(nfw), V2 = G * M200 / R;
  for (double s : {0.01, 0.1, 0.5, 1.0, 3.0}) {
    const double sigma2 = halo.pressure({s * R})[0] / halo.density(s * R);
    EXPECT_NEAR(sigma2 / (V2 * lokas_mamon_dispersion(s, c)), 1.0, 1e-8) << "s = " << s;
  }
}

InitialConditions make_halo(std::map<std::string, std::string> extra = {}) {
  MapParameters p({{"Scene:name", "cooling_halo"},
                   {"EoS:gamma", "1.6666666666666667"},
                   {"InternalUnitSystem:UnitMass_in_cgs", "1.98841e43"},
                   {"InternalUnitSystem:UnitLength_in_cgs", "3.0856775814913673e21"},
                   {"InternalUnitSystem:UnitVelocity_in_cgs", "1e5"},
                   {"NFWPotential:M_200", "100"},
                   {"NFWPotential:concentration", "10"},
                   {"NFWPotential:h", "0.704"},
                   {"NFWPotential:epsilon", "1"},
                   {"Scene:particles", "20000"},
                   {"Scene:gas_radius", "1"}});
  for (const auto& [k, v] : extra) p.set(k, v);
  return generate_scene("cooling_halo", p);
}

TEST(CoolingHaloScene, ParticlesFollowTheHydrostaticHalo) {
  ASSERT_NE(find_scene("cooling_halo"), nullptr);
  const InitialConditions ic = make_halo();
  const ParticleData& gas = ic.gas;
  ASSERT_NEAR(static_cast<double>(gas.size()) / 20000.0, 1.0, 0.05);
  // The scene's G and H_0 from its units: the same halo as here.
  const auto nfw = potentials::nfw_halo(G, H0, M200, c, eps);
  const HydrostaticGasHalo halo(nfw, G, f_b);
  const double R = potentials::virial_radius(nfw);
  std::vector<double> r(gas.size());
  double mass = 0.0, J = 0.0, M_in = 0.0;
  for (std::size_t i = 0; i < gas.size(); ++i) {
    double dx[3], r2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      dx[d] = gas.at(Field::position, i, d) - 0.5 * ic.box.size[d];
      r2 += dx[d] * dx[d];
    }
    r[i] = std::sqrt(r2);
    const double m = gas.at(Field::mass, i);
    mass += m;
    if (r[i] < R) {
      J += m * (dx[0] * gas.at(Field::velocity, i, 1) - dx[1] * gas.at(Field::velocity, i, 0));
      M_in += m;
    }
  }
  EXPECT_NEAR(mass / halo.enclosed_mass(R), 1.0, 1e-12);
  // The lattice's counts follow M_g(<r) to its surface noise (7% at 4000 particles, 1% here).
  for (double x : {0.05, 0.2, 0.5, 0.8}) {
    const double inside =
        static_cast<double>(std::count_if(r.begin(), r.end(), [&](double q) { return q < x * R; }));
    EXPECT_NEAR(inside / static_cast<double>(gas.size()) /
                    (halo.enclosed_mass(x * R) / halo.enclosed_mass(R)),
                1.0, 0.02)
        << "x = " << x;
  }
  // Bullock et al. (2001) eq. 5 with the gas's own J and mass inside R_200.
  const double lambda = J / (std::numbers::sqrt2 * M_in * potentials::virial_velocity(nfw) * R);
  EXPECT_NEAR(lambda / 0.04, 1.0, 1e-12);
  // The pressure (gamma - 1) rho u of the analytic density is the hydrostatic one at each
  // radius (the column holds u: entropy_flag false).
  ASSERT_FALSE(ic.entropy_flag);
  const double gamma = 5.0 / 3.0;
  for (std::size_t i = 0; i < gas.size(); i += 1997) {
    const double P = (gamma - 1.0) * halo.density(r[i]) * gas.at(Field::entropy, i);
    EXPECT_NEAR(P / halo.pressure({r[i]})[0], 1.0, 1e-9) << "particle " << i;
  }
}

TEST(CoolingHaloScene, RefusesAHaloItCannotCentre) {
  ASSERT_NE(find_scene("cooling_halo"), nullptr);
  EXPECT_THROW(make_halo({{"NFWPotential:useabspos", "1"}}), InputError);
  EXPECT_THROW(make_halo({{"NFWPotential:position", "[0, 5, 0]"}}), InputError);
  EXPECT_NO_THROW(make_halo({{"NFWPotential:position", "[0, 0, 0]"}, {"Scene:particles", "1000"}}));
  MapParameters bare({{"Scene:name", "cooling_halo"}, {"Scene:particles", "1000"}});
  try {
    generate_scene("cooling_halo", bare);
    FAIL() << "no NFWPotential accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NFWPotential"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sphs

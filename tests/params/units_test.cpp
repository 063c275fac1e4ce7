// InternalUnitSystem -> cgs conversion and constants in internal units.
#include <gtest/gtest.h>

#include <cmath>

#include "runner/commands.hpp"
#include "settings/run_settings.hpp"
#include "units/physical_constants.hpp"
#include "units/physical_constants_cgs.hpp"
#include "yaml_files.hpp"

namespace sphs::test {
namespace {

TEST(Units, CgsDefaultsGiveCgsConstants) {
  TempFolder folder;
  const Parameters p = Parameters::load(folder.write("params.yml", minimal_yaml), {});
  const UnitSystem u = read_run_settings(p, RunOptions{}).units;
  EXPECT_EQ(u.time(), 1.0);
  const PhysicalConstants c = PhysicalConstants::in_units(u);
  EXPECT_EQ(c.newton_G, cgs::newton_G);
  EXPECT_EQ(c.boltzmann_k, cgs::boltzmann_k);
  EXPECT_NEAR(c.solar_mass / 1.98841e33, 1.0, 1e-5);  // IAU nominal solar mass
  EXPECT_NEAR(c.parsec / 3.0856775814913673e18, 1.0, 1e-15);
}

TEST(Units, AstrophysicalUnitsConvert) {
  // SWIFT's "galactic" units: 1e10 M_sun, 1 kpc, 1 km/s.
  TempFolder folder;
  const Parameters p = Parameters::load(
      folder.write("params.yml", std::string(minimal_yaml) +
                                     "InternalUnitSystem: {UnitMass_in_cgs: 1.98841e43, "
                                     "UnitLength_in_cgs: 3.08567758149e21, "
                                     "UnitVelocity_in_cgs: 1e5, UnitCurrent_in_cgs: 1, "
                                     "UnitTemp_in_cgs: 1}\n"),
      {});
  const UnitSystem u = read_run_settings(p, RunOptions{}).units;
  EXPECT_NEAR(u.time(), 3.08567758149e16, 1e3);  // kpc / (km/s) ~ 0.978 Gyr
  EXPECT_NEAR(u.energy(), 1.98841e53, 1e40);
  EXPECT_NEAR(u.density(), 1.98841e43 / std::pow(3.08567758149e21, 3), 1e-40);
  EXPECT_NEAR(u.pressure() / (u.density() * 1e10), 1.0, 1e-12);
  const PhysicalConstants c = PhysicalConstants::in_units(u);
  // G in kpc (km/s)^2 / (1e10 M_sun): 43009.1 (the familiar 4.30091e-6 kpc km^2 s^-2 / M_sun).
  EXPECT_NEAR(c.newton_G / 43009.1, 1.0, 1e-4);
  EXPECT_NEAR(c.speed_of_light, 299792.458, 1e-6);
  EXPECT_NEAR(c.solar_mass, 1e-10, 1e-15);
  // k_B T / m_p for T = 1e4 K is (9.09 km/s)^2 in these units.
  EXPECT_NEAR(c.boltzmann_k * 1e4 / c.proton_mass, std::pow(9.0853, 2), 1e-2);
}

}  // namespace
}  // namespace sphs::test

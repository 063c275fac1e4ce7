// Initial conditions that give pressures (ThermalColumn::pressure, io/initial_conditions.hpp):
// the engine's start-up sets each entropy so that the scheme's own pressure equals the
// scene's. Checked on the 1:1000 contact (examples/contact_2d, Scene:scheme_equilibrium):
// with the standard density the phase entropies A = P / rho_phase^gamma put the light
// gas within a kernel of the square far above P (the reason for the option), while the
// pressure start leaves every particle at P to rounding, with the light particles at the
// interface colder than the light gas far from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>

#include "geometry_util.hpp"
#include "kernels/kernel_list.hpp"

namespace sphs {
namespace {

using namespace geometry_test;

struct StartPressure {
  double worst = 0.0;          // max_i |P_i / P - 1| after start()
  double light_A_min = 1e300;  // smallest entropy among the light (outer) particles
  double light_A_max = 0.0;
};

StartPressure start_contact(const char* scheme, const char* kernel, bool scheme_equilibrium) {
  const SchemeChoice choice = choice_of(2, scheme, kernel, 5.0 / 3.0);
  const double neighbours = find_kernel(kernel)->recommended_neighbours_in(2);
  const InitialConditions ic =
      scene_ic("contact_2d", 2, 24, choice, neighbours,
               {{"Scene:scheme_equilibrium", scheme_equilibrium ? "true" : "false"}});
  EngineSettings es = converged_settings(neighbours, 1e-12);
  auto sim = make_simulation(choice, ic.gas, ic.box, es);
  sim->start(ic.thermal_column());
  const ParticleData& p = sim->particles();
  StartPressure s;
  const double m_light = ic.gas.at(Field::mass, 0);  // the outer gas comes first
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.worst = std::max(s.worst, std::abs(p.at(Field::pressure, i) - 1.0));  // P = 1
    if (p.at(Field::mass, i) == m_light) {
      s.light_A_min = std::min(s.light_A_min, p.at(Field::entropy, i));
      s.light_A_max = std::max(s.light_A_max, p.at(Field::entropy, i));
    }
  }
  return s;
}

TEST(PressureStart, SchemePressureIsTheScenesAtStepZero) {
  for (const auto& [scheme, kernel] : {std::pair{"sphs", "hoct4"}, std::pair{"classic", "cubic"}}) {
    SCOPED_TRACE(scheme);
    const StartPressure sharp = start_contact(scheme, kernel, false);
    const StartPressure equilibrium = start_contact(scheme, kernel, true);
    std::cout << scheme << ": max |P/P0 - 1| at step 0, phase entropies " << sharp.worst
              << ", scheme equilibrium " << equilibrium.worst << "; light-gas A "
              << equilibrium.light_A_min << " .. " << equilibrium.light_A_max << "\n";
    EXPECT_GT(sharp.worst, 10.0);  // the sharp contact, as a standard density sees it
    EXPECT_LT(equilibrium.worst, 1e-10);
    // Far from the square the light gas keeps A = P / rho^gamma = 1 (to the density
    // estimate's lattice error); next to it, it is colder by the heavy neighbours' density.
    EXPECT_NEAR(equilibrium.light_A_max, 1.0, 0.1);
    EXPECT_LT(equilibrium.light_A_min, 0.1);
  }
}

}  // namespace
}  // namespace sphs

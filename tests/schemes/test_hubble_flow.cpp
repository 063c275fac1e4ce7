// Comoving runs (docs/cosmology.md "Comoving hydrodynamics"): the dissipation sees the
// physical velocity (v' + a^2 H x')/a. A gas contracting in comoving coordinates at
// v' = -a^2 H x' is physically at rest: with the scheme's Hubble flow set to a^2 H
// the viscosity, the conduction, the heating and the switches' divergence vanish;
// without it the same velocities are a compression that the dissipation heats. Central particles
// only (their kernels do not reach the closed box's walls).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scheme_fixtures.hpp"

namespace sphs {
namespace {

struct Response {
  double heating = 0.0;     // max |dA/dt| of the central particles
  double divergence = 0.0;  // max |div v| (the switches' input)
};

template <class Scheme>
Response respond(Scheme s, double flow, double rate) {
  s.set_hubble_flow(flow);
  auto box = test::unit_box(s, false);
  box.lattice(30);
  box.set_density([](const Vec3&) { return 1.0; });
  box.set_pressure([](const Vec3&) { return 1.0; });
  box.set_velocity([&](const Vec3& x) {
    return Vec3{-rate * (x[0] - 0.5), -rate * (x[1] - 0.5), 0.0};
  });
  test::set_alpha(box.particles(), 1.0);
  box.step();
  Response out;
  const ParticleData& p = box.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto x = box.position(i);
    if (std::hypot(x[0] - 0.5, x[1] - 0.5) > 0.12) continue;
    out.heating = std::max(out.heating, std::fabs(p.at(Field::entropy_rate, i)));
    out.divergence = std::max(out.divergence, std::fabs(p.at(Field::velocity_divergence, i)));
  }
  return out;
}

template <class Scheme>
void check(const char* name, const Scheme& s) {
  const double rate = 0.3;  // a^2 H; sound speed ~1.3: a gentle compression
  const Response at_rest = respond(s, rate, rate), compressed = respond(s, 0.0, rate);
  std::printf("%s: heating %.2e (with the Hubble flow) vs %.2e; |div v| %.2e vs %.2e\n", name,
              at_rest.heating, compressed.heating, at_rest.divergence, compressed.divergence);
  // Compressed: div v = -2 rate (2D) to the estimate's accuracy, and the gas heats.
  EXPECT_NEAR(compressed.divergence, 2.0 * rate, 0.05 * rate);
  EXPECT_GT(compressed.heating, 1e-5);
  // At rest: w_ij + a^2 H r_ij = 0 pair by pair up to rounding, so no heating; the
  // divergence is the estimate's error for a linear field: SPHS's fit is exact for it,
  // the standard SPH estimate (classic) is off by ~0.4% on this lattice.
  EXPECT_LT(at_rest.heating, 1e-10 * compressed.heating);
  EXPECT_LT(at_rest.divergence, 0.01 * rate);
}

TEST(HubbleFlow, ClassicSeesThePhysicalVelocity) {
  check("classic/cubic", test::classic<2, CubicKernel>(true));
}

TEST(HubbleFlow, SphsSeesThePhysicalVelocity) {
  // Without the energy-consistent term: it is the adiabatic work of the comoving
  // compression (the primed equations' own, Hubble flow or not), not dissipation.
  SphsScheme<2, Hoct4Kernel> s = test::sphs_scheme<2, Hoct4Kernel>(true);
  SphsParameters p = s.parameters();
  p.energy_consistent = false;
  check("sphs/hoct4", SphsScheme<2, Hoct4Kernel>(p, test::gas()));
}

}  // namespace
}  // namespace sphs

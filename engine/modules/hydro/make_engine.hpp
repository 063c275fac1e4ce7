// A driver whose hydro module is HydroModule<Scheme> for a scheme given directly
// (tests and benchmarks that hold one instantiation; runs go through the factory).
#pragma once

#include <memory>
#include <utility>

#include "driver/driver.hpp"
#include "modules/hydro/hydro_bodies.hpp"

namespace sphs {

template <HydroScheme Scheme>
std::unique_ptr<Driver> make_hydro_engine(const Scheme& scheme, ParticleSet particles,
                                          const Box& box, const EngineSettings& settings) {
  return std::make_unique<Driver>(std::move(particles), box, settings, [&scheme](EngineCore& core) {
    return std::make_unique<HydroModule<Scheme>>(core, scheme);
  });
}

}  // namespace sphs

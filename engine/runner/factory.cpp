#include "runner/factory.hpp"

#include <utility>

#include "core/error.hpp"
#include "driver/driver.hpp"
#include "kernels/kernel_list.hpp"

namespace sphs {
namespace {

void check_names(const SchemeChoice& choice) {
  if (choice.dimension < 1 || choice.dimension > 3)
    throw InputError("dimension must be 1, 2 or 3 (got " + std::to_string(choice.dimension) + ")");
  bool known = false;
  for (const char* name : scheme_names) known = known || choice.scheme == name;
  if (!known)
    throw InputError("SPH:scheme: unknown scheme '" + choice.scheme + "' (one of " + scheme_list() +
                     ")");
  if (!find_kernel(choice.kernel))
    throw InputError("SPH:kernel: unknown kernel '" + choice.kernel + "' (one of " +
                     kernel_names() + ")");
}

const detail::HydroEntry& find_entry(const SchemeChoice& choice) {
  check_names(choice);
  for (const detail::HydroEntry& e : detail::hydro_table())
    if (e.dimension == choice.dimension && choice.scheme == e.scheme && choice.kernel == e.kernel)
      return e;
  throw InputError("SPH:kernel: " + choice.scheme + "/" + choice.kernel + " in " +
                   std::to_string(choice.dimension) +
                   "D is not compiled into this build (CMake option SPHS_ENGINE_KERNELS)");
}

}  // namespace

std::unique_ptr<Simulation> make_simulation(const SchemeChoice& choice, ParticleSet particles,
                                            const Box& box, const EngineSettings& settings) {
  if (box.dimension != choice.dimension)
    throw InputError("dimension " + std::to_string(choice.dimension) +
                     " differs from the box dimension " + std::to_string(box.dimension));
  check_names(choice);
  detail::HydroMaker make = nullptr;
  if (particles.size(Species::gas) > 0) make = find_entry(choice).make;
  return std::make_unique<Driver>(std::move(particles), box, settings,
                                  [make, &choice](EngineCore& core) { return make(core, choice); });
}

std::unique_ptr<Simulation> make_simulation(const SchemeChoice& choice, ParticleData gas,
                                            const Box& box, const EngineSettings& settings) {
  return make_simulation(choice, ParticleSet(std::move(gas)), box, settings);
}

FieldSet scheme_fields(const SchemeChoice& c) {
  // fields() depends on the parameters, not on the kernel or dimension.
  for (const detail::HydroEntry& e : detail::hydro_table())
    if (c.scheme == e.scheme) return e.fields(c);
  check_names(c);
  throw InputError("SPH:scheme: " + c.scheme + " is not compiled into this build");
}

bool scheme_needs_gradient_loop(const std::string& scheme) {
  for (const detail::HydroEntry& e : detail::hydro_table())
    if (scheme == e.scheme) return e.gradient_loop();
  return false;
}

}  // namespace sphs

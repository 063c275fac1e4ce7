// The factory: the run's particles and settings -> the driver with its modules
// (time integration; hydro for the gas, in the instantiation of the chosen
// (dimension, scheme, kernel); dark matter), behind the Simulation interface.
// Each of the 3 x 6 x 3 = 54 hydro instantiations lives in its own generated
// translation unit (modules/hydro/hydro_instance.cpp.in), which includes only its
// own scheme, so a clean build parallelises and editing one scheme rebuilds only
// its units.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "particles/box.hpp"
#include "particles/particle_set.hpp"
#include "runner/scheme_choice.hpp"
#include "runner/simulation.hpp"

namespace sphs {

struct EngineCore;
class Module;

// Throws InputError for an unknown scheme or kernel name, a dimension outside 1..3,
// or a combination this build does not hold (only when the run has gas).
std::unique_ptr<Simulation> make_simulation(const SchemeChoice& choice, ParticleSet particles,
                                            const Box& box, const EngineSettings& settings);
// The same for a gas-only particle set.
std::unique_ptr<Simulation> make_simulation(const SchemeChoice& choice, ParticleData gas,
                                            const Box& box, const EngineSettings& settings);

// The fields a scheme carries (to read ICs with the right fields activated).
FieldSet scheme_fields(const SchemeChoice& choice);
// Whether the scheme runs a gradient loop (plan output).
bool scheme_needs_gradient_loop(const std::string& scheme);

namespace detail {
using HydroMaker = std::unique_ptr<Module> (*)(EngineCore&, const SchemeChoice&);
using FieldsOf = FieldSet (*)(const SchemeChoice&);
using Flag = bool (*)();
struct HydroEntry {
  int dimension;
  const char* scheme;
  const char* kernel;
  HydroMaker make;
  FieldsOf fields;
  Flag gradient_loop;
};
// Generated (hydro_table.cpp.in): every instantiation compiled into this build.
const std::vector<HydroEntry>& hydro_table();
}  // namespace detail

}  // namespace sphs

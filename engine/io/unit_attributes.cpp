#include "io/unit_attributes.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "io/hdf5_util.hpp"

namespace sphs::io {

UnitDimensions unit_dimensions(const std::string& dataset, double gamma) {
  using D = UnitDimensions;
  const float g = static_cast<float>(gamma);
  //                                  M  L  t  I  T     a
  if (dataset == "Coordinates")
    return D{{0, 1, 0, 0, 0}, 1, "Co-moving positions of the particles"};
  if (dataset == "Velocities")
    return D{{0, 1, -1, 0, 0}, 0, "Peculiar velocities of the particles"};
  if (dataset == "Masses") return D{{1, 0, 0, 0, 0}, 0, "Masses of the particles"};
  if (dataset == "ParticleIDs") return D{{0, 0, 0, 0, 0}, 0, "Unique IDs of the particles"};
  if (dataset == "SmoothingLength")
    return D{{0, 1, 0, 0, 0}, 1, "Kernel support radii H of the particles (W = 0 for r >= H)"};
  if (dataset == "SmoothingLengths")
    return D{{0, 1, 0, 0, 0}, 1, "Smoothing lengths h = H / gamma_K of the particles (SWIFT's h)"};
  if (dataset == "InternalEnergy")
    return D{{0, 2, -2, 0, 0},
             static_cast<float>(-3.0 * (gamma - 1.0)),
             "Specific internal energies of the particles"};
  if (dataset == "Density") return D{{1, -3, 0, 0, 0}, -3, "Densities of the particles"};
  if (dataset == "Pressure")
    return D{{1, -1, -2, 0, 0}, static_cast<float>(-3.0 * gamma), "Pressures of the particles"};
  // A = P / rho^gamma: M^(1-gamma) L^(3 gamma - 1) t^-2 (SWIFT's UNIT_CONV_ENTROPY).
  if (dataset == "Entropy")
    return D{{1 - g, 3 * g - 1, -2, 0, 0}, 0, "Entropic functions A = P / rho^gamma"};
  if (dataset == "Acceleration")
    return D{{0, 1, -2, 0, 0}, 0, "Hydrodynamic accelerations of the particles"};
  if (dataset == "GravitationalAcceleration")
    return D{{0, 1, -2, 0, 0}, 0, "Gravitational accelerations of the particles"};
  if (dataset == "Potential")
    return D{{0, 2, -2, 0, 0}, -1, "Gravitational potentials of the particles"};
  if (dataset == "ViscosityAlpha")
    return D{{0, 0, 0, 0, 0}, 0, "Artificial viscosity coefficients alpha of the particles"};
  if (dataset == "RadiatedEnergies")
    return D{{1, 2, -2, 0, 0}, 0, "Energies the particles have radiated since the start"};
  if (dataset == "TimeBin")
    return D{{0, 0, 0, 0, 0}, 0, "Time bins (the step is the longest step / 2^bin)"};
  return D{};
}

namespace {

// SWIFT's "Expression for physical CGS units", e.g. "U_M U_L^-3 [ g cm^-3 ]".
std::string expression(const UnitDimensions& dims) {
  static const char* symbol[5] = {"U_M", "U_L", "U_t", "U_I", "U_T"};
  static const char* cgs[5] = {"g", "cm", "s", "A", "K"};
  std::string units, base;
  if (dims.a_scale != 0) units += "a^" + std::to_string(static_cast<int>(dims.a_scale)) + " ";
  for (int k = 0; k < 5; ++k) {
    const float e = dims.exponent[k];
    if (e == 0) continue;
    char power[32] = "";
    if (e != 1) std::snprintf(power, sizeof power, "^%g", static_cast<double>(e));
    units += std::string(symbol[k]) + power + " ";
    base += std::string(cgs[k]) + power + " ";
  }
  if (units.empty()) return "[ - ] ";
  return units + "[ " + base + "]";
}

}  // namespace

bool write_unit_attributes(hid_t dataset, const UnitDimensions& dims, const UnitFactors& units,
                           double scale_factor, bool comoving) {
  const double base[5] = {units.mass, units.length, units.time, units.current, units.temperature};
  static const char* names[5] = {"U_M exponent", "U_L exponent", "U_t exponent", "U_I exponent",
                                 "U_T exponent"};
  double factor = 1;
  bool ok = true;
  for (int k = 0; k < 5; ++k) {
    factor *= std::pow(base[k], static_cast<double>(dims.exponent[k]));
    // SWIFT writes these as 1-element float arrays (swiftsimio reads attrs[...][0]).
    ok = ok && write_attribute_float_array(dataset, names[k], dims.exponent[k]);
  }
  ok = ok && write_attribute_float_array(dataset, "h-scale exponent", 0.f);
  ok = ok && write_attribute_float_array(dataset, "a-scale exponent", dims.a_scale);
  ok = ok && write_attribute(dataset, "Expression for physical CGS units", expression(dims));
  // Comoving runs store comoving values (physical = value a^exponent, SWIFT's meaning);
  // otherwise a = 1 and both factors agree.
  const double a_power = comoving ? std::pow(scale_factor, static_cast<double>(dims.a_scale)) : 1.0;
  ok = ok &&
       write_attribute(dataset, "Conversion factor to CGS (not including cosmological corrections)",
                       std::vector<double>{factor});
  ok = ok && write_attribute(dataset,
                             "Conversion factor to physical CGS (including cosmological "
                             "corrections)",
                             std::vector<double>{factor * a_power});
  ok = ok && write_attribute_int32_array(dataset, "Value stored as physical", comoving ? 0 : 1);
  ok = ok && write_attribute_int32_array(dataset, "Property can be converted to comoving",
                                         comoving ? 1 : 0);
  ok = ok && write_attribute(dataset, "Description", std::string(dims.description));
  return ok;
}

}  // namespace sphs::io

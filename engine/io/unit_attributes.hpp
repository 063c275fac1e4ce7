// Per-dataset unit metadata in the form SWIFT writes it (common_io.c / single_io.c
// writeArray). With the groups and names of swift_groups.hpp, SWIFT's h5py analysis
// scripts read our snapshots (tests/io/swift_scripts.py).
#pragma once

#include <hdf5.h>

#include <array>
#include <string>

#include "io/snapshot.hpp"

namespace sphs::io {

struct UnitDimensions {
  // Exponents of U_M, U_L, U_t, U_I, U_T.
  std::array<float, 5> exponent{0, 0, 0, 0, 0};
  float a_scale = 0;  // comoving-to-physical power of a (a = 1: non-cosmological runs)
  const char* description = "";
};

// The unit description of each snapshot dataset; gamma enters Entropy's units.
UnitDimensions unit_dimensions(const std::string& dataset, double gamma);

// Writes "U_M exponent" ... "Conversion factor to physical CGS (including
// cosmological corrections)" and "Description" on an open dataset.
// Comoving runs (comoving = true): values are comoving, the physical factor includes
// scale_factor^(a-scale exponent).
bool write_unit_attributes(hid_t dataset, const UnitDimensions& dims, const UnitFactors& units,
                           double scale_factor = 1.0, bool comoving = false);

}  // namespace sphs::io

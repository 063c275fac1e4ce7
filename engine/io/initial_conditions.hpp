// Initial conditions: what a file (GADGET/SWIFT HDF5) or a built-in scene
// hands to the engine before step 0, plus the reader and the validator.
#pragma once

#include <filesystem>
#include <string>

#include "particles/box.hpp"
#include "particles/particle_set.hpp"

namespace sphs {

// What the gas's `entropy` column holds before step 0.
//   internal_energy: u (GADGET's Flag_Entropy_ICs = 0): the engine converts u to A with
//     the EoS once the first density loop has given rho.
//   entropy: the entropic function A = P / rho^gamma (Flag_Entropy_ICs = 1).
//   pressure: P (built-in scenes only, no file format carries it): the engine sets A so
//     that the scheme's own pressure at step 0 is P. At a contact between particles of
//     very unequal mass the scheme's density within a kernel of the interface differs
//     from either phase's, and A = P / rho_phase^gamma is then not in pressure
//     equilibrium as the scheme sees it (1000x P0 at 1:1000 with the standard density).
enum class ThermalColumn { internal_energy, entropy, pressure };

struct InitialConditions {
  // Gas particles (PartType0); the `entropy` column holds thermal_column() (above).
  ParticleData gas;
  // Dark matter (PartType1): position, velocity, mass, id.
  ParticleData dark_matter;
  Box box;
  double time = 0;
  bool entropy_flag = false;            // Header/Flag_Entropy_ICs (scenes may set A directly)
  bool pressure_given = false;          // scenes only: the column holds P (overrides the flag)
  bool smoothing_length_given = false;  // every particle had a SmoothingLength > 0
  std::string source;                   // file path or "scene <name>", for error messages

  // Every species, as the engine takes them (a copy).
  ParticleSet particles() const {
    ParticleSet set(gas);
    set.dark_matter() = dark_matter;
    return set;
  }
  std::size_t total() const { return gas.size() + dark_matter.size(); }

  ThermalColumn thermal_column() const {
    if (pressure_given) return ThermalColumn::pressure;
    return entropy_flag ? ThermalColumn::entropy : ThermalColumn::internal_energy;
  }
  // The dataset name of the column for messages: Entropy, InternalEnergy or Pressure.
  const char* thermal_dataset() const {
    switch (thermal_column()) {
      case ThermalColumn::entropy:
        return "Entropy";
      case ThermalColumn::pressure:
        return "Pressure";
      default:
        return "InternalEnergy";
    }
  }
};

// Reads /Header, /PartType0 (gas) and /PartType1 (dark matter: Coordinates,
// Velocities, ParticleIDs, Masses or Header/MassTable[1]) of a single-file
// GADGET/SWIFT HDF5 IC or snapshot; a type is read when Header/NumPart_ThisFile
// counts particles of it, and particles of the other types are refused.
// `expected` gives the run's dimension (checked against Header/Dimension, default 3)
// and periodicity; the box size comes from Header/BoxSize (scalar or 3-vector).
// Accepts singular IC names and SWIFT's plural snapshot names (SmoothingLengths,
// InternalEnergies, Densities, Entropies). Note: a SWIFT snapshot's SmoothingLengths
// holds SWIFT's h = H / gamma_K; it is used as is, as an initial guess the
// smoothing-length solver iterates from. Activates `fields` plus what the file fills.
// Throws InputError (one line naming the file and dataset/attribute).
InitialConditions read_initial_conditions(const std::filesystem::path& path, const Box& expected,
                                          const FieldSet& fields = core_fields());

// Header/Dimension of an IC file (3 when absent), for runs that take the
// dimension from the file (InitialConditions:dimension = 0). Throws InputError.
int initial_conditions_dimension(const std::filesystem::path& path);
// Gas particle count from the header alone.
std::size_t initial_conditions_particle_count(const std::filesystem::path& path);

// Checks before step 0, in this order, each failure an InputError naming
// ic.source, the particle id and the dataset name: NaN/Inf in any field,
// negative id, mass <= 0, internal energy (or entropy) < 0, duplicate ids (over
// every species), outside a closed box (a periodic box wraps positions into
// [0, L)), coincident gas particles; the same for dark matter where it applies.
// Then missing or non-positive smoothing lengths get a guess from
// the local number density n (grid count): N_H = V_D H^D n, V_1 = 2, V_2 = pi,
// V_3 = 4 pi / 3, with N_H = target_neighbours.
void validate_initial_conditions(InitialConditions& ic, double target_neighbours);

// The initial guess alone (exposed for tests and for scenes): sets H for every
// particle whose H is not > 0.
void guess_smoothing_lengths(ParticleData& gas, const Box& box, double target_neighbours);

}  // namespace sphs

// Global conservation diagnostics and the statistics.txt writer
// (conventions.md "Logs and other outputs").
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>

#include "particles/particle_set.hpp"
#include "units/unit_system.hpp"

namespace sphs {

struct GlobalStatistics {
  double kinetic_energy = 0;    // sum 1/2 m v^2
  double internal_energy = 0;   // sum m u
  double potential_energy = 0;  // sum of the per-particle potential energies given
  double total_energy = 0;
  std::array<double, 3> momentum{};          // sum m v
  std::array<double, 3> angular_momentum{};  // sum m (x - centre) x v
  double mass = 0;
  double radiated_energy = 0;  // sum of Field::radiated_energy (radiative cooling)
};

// `internal_energy`: specific internal energy u_i per particle (from the EoS,
// which is physics' business). `potential_energy`: per-particle potential energy
// (e.g. m_i phi_i / 2 for self-gravity), nullptr when there is no gravity.
// Sums run in index order with long-double accumulators.
GlobalStatistics compute_statistics(const ParticleData& gas, const std::array<double, 3>& centre,
                                    const double* internal_energy,
                                    const double* potential_energy = nullptr);
// Every species: the gas (with its internal energy) first, then the others (mass,
// momentum, kinetic energy, angular momentum); with self-gravity (Field::potential)
// also the potential energy (1/2) sum m phi.
GlobalStatistics compute_statistics(const ParticleSet& particles,
                                    const std::array<double, 3>& centre,
                                    const double* internal_energy);

// statistics.txt: a header naming the columns and their units, then one line per
// call of write(), flushed at once so that a crash leaves only complete lines.
class StatisticsFile {
 public:
  // `append`: continue an existing file (restarts) without a second header. `comoving`:
  // two more columns, the scale factor a and the redshift z. `radiated`: one more after
  // the mass (before a, z), E_rad, the energy the gas has radiated (radiative cooling).
  StatisticsFile(const std::filesystem::path& file, const UnitSystem& units, bool append = false,
                 bool comoving = false, bool radiated = false);
  ~StatisticsFile();
  StatisticsFile(const StatisticsFile&) = delete;
  StatisticsFile& operator=(const StatisticsFile&) = delete;

  void write(double time, const GlobalStatistics& s, double scale_factor = 1.0);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::FILE* out_ = nullptr;
  bool comoving_ = false;
  bool radiated_ = false;
};

}  // namespace sphs

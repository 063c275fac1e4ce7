// Outputs of a comoving run (docs/cosmology.md "Outputs"): snapshots scheduled in
// scale factor with SWIFT's meanings, and the /Cosmology attributes of a snapshot.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cosmology/cosmology.hpp"
#include "particles/particle_data.hpp"

namespace sphs {

// The times of the snapshots at a_first, a_first r, a_first r^2, ... up to a_end,
// and at a_end (SWIFT: Snapshots:scale_factor_first, delta_time = r > 1; a_first 0
// means a_begin). InputError naming the key for r <= 1 or a_first outside the run.
std::vector<double> comoving_snapshot_times(const cosmology::Cosmology& c, double a_first,
                                            double ratio);

// InputError "KEY = r must be > 1 ..." unless the ratio r of successive output scale
// factors is > 1 (SWIFT's delta_time in a comoving run).
void check_output_ratio(const std::string& key, double ratio);

// The time of the output after the one at time t (itself at a_first r^k) on the
// schedule a_first r^k (statistics of a comoving run).
double comoving_output_after(const cosmology::Cosmology& c, double a_first, double ratio, double t);

// The run's velocities v' = a^2 dx/dt of p become the peculiar velocities a dx/dt
// = v' / a of files.
void to_peculiar_velocities(ParticleData& p, double a);

// SWIFT's /Cosmology group of a snapshot at scale factor a.
std::vector<std::pair<std::string, double>> cosmology_attributes(const cosmology::Cosmology& c,
                                                                 double a);

}  // namespace sphs

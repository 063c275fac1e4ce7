// The settings of the engine (built from the parameter file in one place, the
// run's settings; see engine/runner/run_setup.hpp).
#pragma once

#include <memory>

#include "cosmology/cosmology.hpp"
#include "modules/cooling/cooling_settings.hpp"
#include "modules/external_potential/external_potential_settings.hpp"
#include "modules/gravity/gravity_settings.hpp"
#include "smoothing_length/smoothing_length.hpp"
#include "space/space.hpp"

namespace sphs {

// The integer time line (docs/physics.md 7.1, 7.3; timeline/time_line.hpp):
// integer time ti in [0, ti_end], a particle on bin b has the step
// dt = dt_max / 2^b, i.e. 2^(max_bin - b) integer units; dt_max here is the longest step,
// on SWIFT's time line (time_end - time_begin) / 2^k unless TimeIntegration:time_bins is
// dt_max (RunSettings::engine_in).
struct TimeLineSettings {
  double time_begin = 0.0;
  double time_end = 1.0;
  double dt_min = 1e-10;
  double dt_max = 1e-2;
  bool limiter = true;          // Saitoh & Makino (TimeIntegration:limiter)
  double limiter_factor = 4.0;  // Delta (TimeIntegration:limiter_factor)
  int max_bin = 40;             // dt_max / 2^40 is the finest step
  // C_acc of dt <= C_acc sqrt(H/|a|) (SPH:acceleration_criterion; 0 = off): needed once
  // accelerations are not only hydrodynamic (docs/physics.md 7.2).
  double acceleration_criterion = 0.0;
  // tau of the velocity damping v <- v exp(-dt/tau) applied in every kick (TimeIntegration:
  // velocity_damping_time; 0 = off): removes the kinetic energy while a glass relaxes.
  double velocity_damping_time = 0.0;
  // Each pair is integrated on the shorter of its two particles' steps, so momentum and
  // mass are conserved to round-off with individual steps (TimeIntegration:conservative_pairs;
  // modules/hydro/conservative_pairs.hpp).
  bool conservative_pairs = false;
  // Comoving runs: dt <= factor a^2 d / v_rms, d the mean separation (capped at the
  // tree's cut-off with a mesh), v_rms of v' (TimeIntegration:max_dt_RMS_factor, SWIFT's).
  double max_dt_rms_factor = 0.25;
};

// A comoving run (section Cosmology; docs/cosmology.md): the background and its
// time integrals; nullptr without the section.
struct CosmologySettings {
  std::shared_ptr<const cosmology::Cosmology> model;
  bool comoving() const { return model != nullptr; }
};

struct EngineSettings {
  SpaceSettings space;
  SmoothingLengthSettings smoothing;
  TimeLineSettings time;
  GravitySettings gravity;
  CosmologySettings cosmology;
  CoolingSettings cooling;
  ExternalPotentialSettings external_potential;
  int threads = 1;
  bool drift_all = false;  // drift every cell every step (debugging, as SWIFT's --drift-all)
};

}  // namespace sphs

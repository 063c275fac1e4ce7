// A run's parameters as typed settings. read_run_settings() is the one place where a
// validated parameter file is read: the commands, the run set-up, the checkpoints and
// the units read these structs, never the file's keys. (Exceptions: the scenes read
// their own declared Scene keys through SceneParameters, scene_values.hpp; a restart
// compares the flattened Parameters::used_parameters() list with its checkpoint's.)
//
// Three values depend on the initial conditions and are completed by the run set-up:
// the dimension (0 below: the IC file's Header/Dimension), the neighbour number N_H
// (the kernel's recommended value depends on the dimension) and time_begin (the ICs'
// time unless TimeIntegration:time_begin is given).
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "params/parameters.hpp"
#include "runner/factory.hpp"
#include "runner/simulation.hpp"
#include "settings/scene_values.hpp"
#include "units/unit_system.hpp"

namespace sphs {

struct RunOptions;

struct InitialConditionSettings {
  std::string scene;             // Scene:name; "" = the ICs come from `file`
  SceneValues scene_values;      // the Scene section, for the scene's generator
  std::filesystem::path file;    // InitialConditions:file_name, against the parameter file's folder
  bool periodic = true;          // InitialConditions:periodic
  std::vector<double> box_size;  // replaces the file's Header/BoxSize, per dimension given
  std::vector<double> shift;     // added to every position on reading
  // Comoving runs, GADGET-style files (SWIFT's keys): lengths and masses in h^-1 units,
  // velocities u = v / sqrt(a).
  bool cleanup_h_factors = false, cleanup_velocity_factors = false;
  // Scene:dimension, else InitialConditions:dimension; 0 = the file's Header/Dimension.
  int dimension = 0;
  std::optional<double> initial_alpha;  // SPH:initial_alpha, when given
};

// SPH:neighbours, else from SPH:resolution_eta, else the kernel's recommended value.
struct NeighbourSettings {
  double neighbours = 0.0;
  double resolution_eta = 0.0;
  double in(const std::string& kernel, int dimension) const;  // N_H
  // One line naming the kernel, N_H and the kernel's recommended N_H when N_H is
  // below the recommended one (e.g. SWIFT's resolution_eta 1.2348 gives HOCT4 5.5
  // neighbours in 1D); empty otherwise.
  std::string shortfall_warning(const std::string& kernel, int dimension) const;
};

// TimeIntegration:time_begin defaults to the ICs' time, so the checks that involve it
// run once the ICs are known (RunSettings::engine_in); these keys name the file then.
struct TimeLineKeys {
  bool time_begin_given = false;
  ParameterRef time_end, dt_min, dt_max;
};

// SPH:h_min, SPH:h_max: SWIFT's smoothing length h = H / gamma_K (0 = no bound); the
// bounds on H depend on the kernel and the dimension (RunSettings::engine_in).
struct SmoothingBounds {
  double h_min = 0.0;
  double h_max = 0.0;
};

struct SnapshotSettings {
  bool enable = true;
  std::filesystem::path subdir;
  std::string basename;
  double time_first = 0.0;
  double scale_factor_first = 0.0;  // comoving runs (0: Cosmology:a_begin)
  double delta_time = 0.0;
  std::vector<double> output_list;  // Snapshots:output_times, or the output_list file's
  bool map = false;                 // a density map PNG beside each 2D/3D snapshot
  ParameterRef subdir_key;          // for errors about the folder
};

struct StatisticsSettings {
  double delta_time = 0.0;          // 0 = every step (comoving: a ratio of scale factors)
  double scale_factor_first = 0.0;  // comoving runs (0: Cosmology:a_begin)
  std::string file_name;
  ParameterRef file_name_key;
};

struct RestartSettings {
  bool enable = false;
  std::filesystem::path subdir;
  std::string basename;
  double delta_hours = 1.0;
  ParameterRef subdir_key;
};

struct ProfileSettings {
  std::string file;  // --profile, else Scheduler:profile ("" = off)
  ParameterRef key;  // Scheduler:profile, also named when the file came from --profile
};

// DomainDecomposition (docs/mpi.md "Decomposition"): SWIFT's keys, read by sphs decompose.
struct DecompositionSettings {
  std::string initial_type = "metis";  // sfc | metis | region | memory
  std::string repartition_type = "fullcosts";
  double trigger = 0.05;  // < 1: a fraction of step time; >= 2: steps
  double minfrac = 0.95;
  ParameterRef initial_type_key;
};

struct RunSettings {
  std::filesystem::path parameter_file;
  UnitSystem units;
  InitialConditionSettings ic;
  SchemeChoice scheme;  // dimension: ic.dimension when known; see scheme_in()
  NeighbourSettings neighbours;
  EngineSettings engine;  // smoothing.neighbours and time.time_begin: see engine_in()
  TimeLineKeys time_keys;
  // TimeIntegration:time_bins: run_length puts the top bin at (time_end - time_begin) / 2^k
  // <= dt_max (SWIFT's time line), dt_max at dt_max itself.
  bool time_bins_from_run_length = true;
  SmoothingBounds smoothing_bounds;
  SnapshotSettings snapshots;
  StatisticsSettings statistics;
  RestartSettings restarts;
  ProfileSettings profile;
  DecompositionSettings decomposition;
  long long max_steps = -1;  // --steps, else TimeIntegration:max_steps (-1 = no limit)

  // The scheme of a run in `dimension` (the SPHS lattice self-correction needs N_H).
  SchemeChoice scheme_in(int dimension) const;
  // The engine settings of a run in `dimension` starting at `start_time` (the ICs' or
  // the checkpoint's time, used unless time_begin is given). InputError naming the
  // key if the time line does not fit.
  // `bins_end`: the time_end the time bins were laid out for (a restart keeps the
  // checkpoint's time line when time_end changes); NaN = time_end.
  EngineSettings engine_in(int dimension, double start_time,
                           double bins_end = std::numeric_limits<double>::quiet_NaN()) const;
};

// Every setting of the run from validated parameters and the command line. Throws
// InputError naming the file and key for a value the settings cannot use.
RunSettings read_run_settings(const Parameters& params, const RunOptions& options);

}  // namespace sphs

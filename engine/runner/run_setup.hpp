// From validated parameters to what the engine needs: the scheme choice, the
// engine settings and the initial conditions (file or scene), shared by
// `sphs run`, `sphs check` and `sphs ic`.
#pragma once

#include <filesystem>
#include <string>

#include "io/initial_conditions.hpp"
#include "runner/commands.hpp"
#include "runner/factory.hpp"
#include "runner/simulation.hpp"

namespace sphs {

class Parameters;

struct RunSetup {
  SchemeChoice choice;
  EngineSettings settings;
  InitialConditions ic;
  double neighbours = 0;     // N_H used by the smoothing-length solver
  std::string profile_file;  // --profile or Scheduler:profile ("" = off)
  long long max_steps = -1;  // --steps or TimeIntegration:max_steps (-1 = no limit)
};

// Scheme, kernel, EoS and their parameters (no ICs read).
SchemeChoice scheme_choice(const Parameters& params, int dimension);
// Dimension of the run: Scene:dimension, else InitialConditions:dimension, else 3.
int run_dimension(const Parameters& params);
// Weighted neighbour number: SPH:neighbours, else from SPH:resolution_eta, else the
// kernel's recommended value in this dimension.
double target_neighbours(const Parameters& params, const SchemeChoice& choice);
// Threads: --threads (or SPHS_THREADS through the command line), else
// Scheduler:threads, else SPHS_THREADS, else all cores (0).
int resolve_threads(const Parameters& params, const RunOptions& options);

// InitialConditions:file_name, relative to the parameter file's folder.
std::filesystem::path ic_file_path(const Parameters& params);

// Everything, including reading/generating and validating the ICs.
RunSetup make_run_setup(const Parameters& params, const RunOptions& options);
// Everything but the ICs (sphs run --restart: the particles come from the
// checkpoint, so the IC file need not exist any more and a scene is not
// generated again). The box and time_begin are the checkpoint's; s.ic.gas stays empty.
RunSetup make_restart_setup(const Parameters& params, const RunOptions& options, int dimension,
                            double time_begin, const Box& box);

}  // namespace sphs

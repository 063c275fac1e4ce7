// The sub-commands of `sphs` (conventions.md "Command line"), as called
// by engine/app/main.cpp after the command line and the parameter file have
// been parsed. Each returns the process exit status; user errors are thrown as
// InputError / RunError and reported by main.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sphs {

class Parameters;
namespace mpi {
class Communicator;
}

struct RunOptions {
  int threads = 0;  // --threads (main.cpp defaults it from SPHS_THREADS); 0: Scheduler:threads,
                    // then all cores
  std::optional<long long> max_steps;  // --steps N: stop after N steps
  std::string profile_file;            // --profile FILE.csv (empty: Scheduler:profile or none)
  std::string restart_dir;             // --restart DIR (empty: fresh start)
  bool drift_all = false;              // --drift-all (SWIFT's): drift every particle every step
  std::vector<std::string> overrides;  // the -P values (for the resume command printed on a stop)
};

// Exit status of `sphs run` stopped by SIGINT or SIGTERM after writing a
// checkpoint: not 0, so that a batch script does not take the run as finished,
// and not 1 (an error): the run can be continued with --restart.
inline constexpr int exit_checkpointed = 3;

// sphs run: the simulation from parameters to the last snapshot.
int command_run(const Parameters& params, const RunOptions& options);
// sphs check: validate parameters and ICs, print the plan (key: value lines), run nothing.
int command_check(const Parameters& params, const RunOptions& options);
// sphs ic: write the initial conditions the configured scene (or IC file) starts from.
int command_ic(const Parameters& params, const std::filesystem::path& output_file);

struct DecomposeOptions {
  int ranks = 0;            // --ranks N (0: the number of processes)
  std::string method;       // --method (empty: DomainDecomposition:initial_type)
  std::string output_file;  // -o FILE: the per-rank table
  RunOptions run;           // --threads and the -P values
};

// sphs decompose: the assignment of the top-level cells to ranks and its balance,
// computed and printed on rank 0 of `world` and broadcast to every process
// (decompose_command.cpp). Collective: every process of `world` calls it.
int command_decompose(const std::filesystem::path& params_file, const DecomposeOptions& options,
                      const mpi::Communicator& world);

}  // namespace sphs

// Checkpoints of `sphs run` (restarts): the run-level content of a restart
// file around the engine's state (Simulation::save_state), and the checks that
// a checkpoint fits the run asked to continue it.
//
// Payload order: "checkpoint" (who wrote it: code, dimension, scheme, kernel,
// particle count, step, time), "setup" (time_begin, box: the ICs are not read
// again), "parameters" (every used parameter, for the mismatch check), "loop"
// (snapshot number, next statistics time, the statistics file's length), then
// the engine, then "end".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/restart_file.hpp"
#include "particles/box.hpp"

namespace sphs {

class Parameters;
class Simulation;
struct InitialConditionSettings;
struct SchemeChoice;

struct CheckpointInfo {
  std::string code_version, git_revision;
  int dimension = 3;
  std::string scheme, kernel;
  std::uint64_t particles = 0;              // gas
  std::uint64_t dark_matter_particles = 0;  // collisionless
  long long step = 0;
  double time = 0.0;

  double time_begin = 0.0;
  Box box{};

  std::vector<std::pair<std::string, std::string>> parameters;  // ("Section:key", value)

  // Where the run loop's outputs stood: the checkpoint is written after the
  // outputs due at its time, so a restart does not write them again.
  int snapshot_number = 0;             // number of the next snapshot
  double next_statistics = 0.0;        // time of the next statistics line
  std::string statistics_file;         // Statistics:file_name ...
  std::uint64_t statistics_bytes = 0;  // ... and its length: later lines are dropped on restart
};

// Writes `info` and the simulation's state to `file` (a temporary first; the
// current checkpoint is kept as <file>.prev). Returns the bytes written.
std::uint64_t write_checkpoint(const std::filesystem::path& file, const CheckpointInfo& info,
                               const Simulation& sim);

// A verified checkpoint whose run-level sections have been read; restore()
// then loads the engine's state.
class Checkpoint {
 public:
  explicit Checkpoint(const std::filesystem::path& file);
  const CheckpointInfo& info() const { return info_; }
  const std::string& source() const { return reader_.source(); }
  void restore(Simulation& sim);

 private:
  io::RestartFileReader reader_;
  CheckpointInfo info_;
};

// The checkpoint in the --restart folder: <dir>/<basename>.rst, or <basename>.rst.prev
// when only that one is there (a crash between its two renames, where hard links are
// not available). InputError naming the folder or the file.
std::filesystem::path find_checkpoint(const std::filesystem::path& dir,
                                      const std::string& basename);

// Parameters that may differ between a checkpoint and the run continuing it:
// the end time, step limit and dt_min, output cadence and names, threads,
// profiling and the restart settings themselves. Everything else would change
// the evolution (or the meaning of the saved state) and is refused.
bool restart_may_change(std::string_view section_key);

// InputError naming the checkpoint and the parameter unless the checkpoint fits
// the run: dimension, scheme, kernel, the IC file's particle count (when the
// file is still there) and every parameter that may not change. Returns the
// parameters that did change (allowed ones) as "Section:key: old -> new".
// `params` gives the flattened parameter list compared with the checkpoint's (and
// where each value came from, for the message).
std::vector<std::string> check_checkpoint_matches(const CheckpointInfo& info,
                                                  const std::string& source,
                                                  const Parameters& params,
                                                  const InitialConditionSettings& ic,
                                                  const SchemeChoice& choice);

}  // namespace sphs

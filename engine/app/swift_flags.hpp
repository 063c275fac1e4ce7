// SWIFT's run-mode flags on sphs's command line (SWIFT's main.c options): a SWIFT
// user's `--hydro --self-gravity --limiter` are accepted where they agree with the
// parameter file, and refused with one line where they contradict it or name
// physics sphs does not have. sphs itself needs none of them: the file decides.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace sphs {

class Parameters;

struct SwiftFlags {
  bool hydro = false, self_gravity = false, cosmology = false, limiter = false, cooling = false;
  bool drift_all = false;
  std::vector<std::string> unsupported;  // the flags given that name physics sphs lacks
};

// Adds SWIFT's flags to `command` (run or check).
void add_swift_flags(CLI::App* command, SwiftFlags& flags);

// InputError naming the flag and the parameter it contradicts.
void check_swift_flags(const SwiftFlags& flags, const Parameters& params);

// SWIFT's command line has no sub-command (`swift --hydro params.yml`): true when
// argv[1] starts such a command line (an option or a .yml/.yaml file, with a parameter
// file among the arguments), so that main runs it as `sphs run`.
bool is_swift_command_line(int argc, char** argv);

}  // namespace sphs

#include "app/swift_flags.hpp"

#include <array>
#include <string_view>

#include "core/error.hpp"
#include "params/parameters.hpp"

namespace sphs {
namespace {

struct Unsupported {
  const char* names;  // CLI11 spelling: "-C,--cooling"
  const char* flag;   // as reported
  const char* what;
};

constexpr std::array unsupported_flags{
    Unsupported{"-g,--external-gravity", "--external-gravity", "no external potentials"},
    Unsupported{"--temperature", "--temperature", "no temperature calculation"},
    Unsupported{"-F,--star-formation", "--star-formation", "no star formation"},
    Unsupported{"-S,--stars", "--stars", "no stars"},
    Unsupported{"-B,--black-holes", "--black-holes", "no black holes"},
    Unsupported{"-k,--sinks", "--sinks", "no sink particles"},
    Unsupported{"-u,--fof", "--fof", "no friends-of-friends"},
    Unsupported{"-x,--velociraptor", "--velociraptor", "no structure finding"},
    Unsupported{"--feedback", "--feedback", "no feedback"},
    Unsupported{"--lightcone", "--lightcone", "no lightcones"},
    Unsupported{"--rt", "--rt", "no radiative transfer"},
    Unsupported{"--power", "--power", "no power spectra"},
    Unsupported{"-M,--multipole-reconstruction", "--multipole-reconstruction",
                "the multipoles are rebuilt by Gravity:rebuild_frequency"},
};

const Unsupported* find_unsupported(std::string_view flag) {
  for (const Unsupported& u : unsupported_flags)
    if (flag == u.flag) return &u;
  return nullptr;
}

}  // namespace

void add_swift_flags(CLI::App* command, SwiftFlags& flags) {
  const char* group = "SWIFT's run-mode flags (accepted when the parameter file agrees)";
  command->add_flag("-s,--hydro", flags.hydro, "hydrodynamics (always on for gas)")->group(group);
  command->add_flag("-G,--self-gravity", flags.self_gravity, "requires a Gravity section")
      ->group(group);
  command->add_flag("-c,--cosmology", flags.cosmology, "requires a Cosmology section")
      ->group(group);
  command->add_flag("--limiter", flags.limiter, "requires TimeIntegration:limiter: true")
      ->group(group);
  command->add_flag("-C,--cooling", flags.cooling, "requires a Cooling section with a model")
      ->group(group);
  command->add_flag("-D,--drift-all", flags.drift_all, "drift every particle every step")
      ->group(group);
  for (const Unsupported& u : unsupported_flags)
    command
        ->add_flag_callback(
            u.names, [&flags, flag = u.flag] { flags.unsupported.emplace_back(flag); },
            "not supported by sphs")
        ->group(group);
}

void check_swift_flags(const SwiftFlags& flags, const Parameters& params) {
  const std::string file = params.file().string();
  if (!flags.unsupported.empty()) {
    const std::string& flag = flags.unsupported.front();
    throw InputError(flag + ": not supported by sphs (" + find_unsupported(flag)->what + ")");
  }
  if (flags.cosmology && !params.has_section("Cosmology"))
    throw InputError("--cosmology: " + file +
                     " has no Cosmology section (a run is comoving exactly when it has one)");
  if (flags.self_gravity && !params.has_section("Gravity"))
    throw InputError("--self-gravity: " + file +
                     " has no Gravity section (sphs runs self-gravity exactly when it has one)");
  if (flags.cooling &&
      (!params.has_section("Cooling") || params.get_string("Cooling", "model") == "none"))
    throw InputError("--cooling: " + file +
                     " has no Cooling section with a model (sphs cools exactly when it has one)");
  if (flags.limiter && !params.get_bool("TimeIntegration", "limiter"))
    throw InputError("--limiter: contradicts " +
                     params.message("TimeIntegration", "limiter", "false"));
}

bool is_swift_command_line(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view first = argv[1];
  for (std::string_view own : {"run", "check", "ic", "-h", "--help", "--version"})
    if (first == own) return false;
  if (!first.starts_with("-") && !first.ends_with(".yml") && !first.ends_with(".yaml"))
    return false;
  // Only with a parameter file, so that a mistyped option alone is still named as such.
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a.ends_with(".yml") || a.ends_with(".yaml")) return true;
  }
  return false;
}

}  // namespace sphs

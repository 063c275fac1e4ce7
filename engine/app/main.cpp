// The `sphs` executable: command-line parsing (CLI11) and dispatch to the
// sub-commands of engine/runner/commands.hpp (conventions.md "Command line").
// Exit status: 0 success, 1 an error of input or of the run (one line on
// stderr: "sphs: error: <message>"), 2 a malformed command line, 3 a run
// stopped by SIGINT/SIGTERM after writing a checkpoint (sphs::exit_checkpointed).
//
// Under mpirun (docs/mpi.md "Processes") every process parses the same command line;
// only rank 0 prints. `decompose` runs on every process (rank 0 computes, the others
// receive); `check`, `ic` and the listings run on rank 0 alone; `run` over more than
// one process is refused. An error on any process is printed once, by rank 0, and
// every process exits 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/scene_parameters.hpp"
#include "app/swift_flags.hpp"
#include "core/error.hpp"
#include "log/version.hpp"
#include "mpi/communicator.hpp"
#include "mpi/decomposition.hpp"
#include "params/parameters.hpp"
#include "params/schema_defaults.hpp"
#include "params/schema_docs.hpp"
#include "runner/commands.hpp"

namespace {

struct CommandLine {
  std::string params_file;
  std::vector<std::string> overrides;
  sphs::RunOptions options;
  long long steps = -1;
  bool list_parameters = false;
  bool print_defaults = false;
  bool dry_run = false;
  std::string output_file;
  sphs::SwiftFlags swift;
  sphs::DecomposeOptions decompose;
};

struct Commands {
  CLI::App* run;
  CLI::App* check;
  CLI::App* ic;
  CLI::App* decompose;
};

// CLI::NonNegativeNumber's message prints DBL_MAX in full; this one says what is meant.
CLI::Validator integer_at_least(long long least) {
  const std::string bound = "an integer >= " + std::to_string(least);
  return CLI::Validator(
      [least, bound](std::string& text) {
        std::size_t used = 0;
        long long value = least - 1;
        try {
          value = std::stoll(text, &used);
        } catch (const std::exception&) {
        }
        return (used == text.size() && value >= least) ? std::string()
                                                       : "'" + text + "' is not " + bound;
      },
      "INT>=" + std::to_string(least));
}
const CLI::Validator non_negative_integer = integer_at_least(0);

void add_params_options(CLI::App* command, CommandLine& cl, bool file_required) {
  auto* file = command->add_option("params", cl.params_file, "YAML parameter file");
  if (file_required) file->required();
  // One value per -P, so that `-P A:b=1 params.yml` does not swallow the file name.
  command->add_option("-P,--param", cl.overrides, "override one parameter: Section:key=value")
      ->allow_extra_args(false)
      ->type_name("Section:key=value");
}

void add_thread_option(CLI::App* command, CommandLine& cl) {
  command
      ->add_option("-t,--threads", cl.options.threads,
                   "worker threads (default: $SPHS_THREADS, else Scheduler:threads, else all "
                   "cores)")
      ->envname("SPHS_THREADS")
      ->check(non_negative_integer);
}

int dispatch(CLI::App& app, const Commands& c, CommandLine& cl,
             const sphs::mpi::Communicator& world) {
  CLI::App* run = c.run;
  CLI::App* check = c.check;
  if (!run->parsed() && !check->parsed() && !c.ic->parsed() && !c.decompose->parsed()) {
    if (world.is_root())
      std::cerr << "sphs: a sub-command is required (run, check, ic or decompose)\n" << app.help();
    return 2;
  }
  if (run->parsed() && !cl.dry_run && world.distributed())
    throw sphs::InputError(
        "distributed runs are not available yet: sphs run was started as " +
        std::to_string(world.size()) +
        " processes; run it as one process (threads: --threads N), and see how the cells "
        "would be shared with sphs decompose PARAMS --ranks " +
        std::to_string(world.size()));
  cl.options.overrides = cl.overrides;
  if (c.decompose->parsed()) {
    cl.decompose.run = cl.options;
    return sphs::command_decompose(cl.params_file, cl.decompose, world);
  }
  if (check->parsed() && cl.params_file.empty() && !cl.list_parameters && !cl.print_defaults)
    throw CLI::RequiredError("params (or --list-parameters)");
  if (!world.is_root()) return 0;  // the other commands run once, on rank 0
  if (check->parsed() && cl.list_parameters) {
    std::cout << sphs::schema_markdown();
    return 0;
  }
  if (check->parsed() && cl.print_defaults) {
    // uniform_box: the simplest built-in scene, so that params/defaults.yml runs as it stands.
    std::cout << sphs::schema_defaults_yaml("uniform_box");
    return 0;
  }
  const sphs::Parameters params = sphs::Parameters::load(cl.params_file, cl.overrides);
  if (run->parsed() || check->parsed()) sphs::check_swift_flags(cl.swift, params);
  cl.options.drift_all = cl.swift.drift_all;
  if (cl.steps >= 0) cl.options.max_steps = cl.steps;
  if (run->parsed() && !cl.dry_run) return sphs::command_run(params, cl.options);
  if (run->parsed()) return sphs::command_check(params, cl.options);
  if (check->parsed()) return sphs::command_check(params, cl.options);
  return sphs::command_ic(params, cl.output_file);
}

}  // namespace

int main(int argc, char** argv) {
  // Before anything else: MPI may take its own arguments out of argv.
  std::unique_ptr<sphs::mpi::Communicator> world;
  try {
    world = std::make_unique<sphs::mpi::Communicator>(argc, argv);
  } catch (const std::exception& e) {
    if (sphs::mpi::Communicator::launcher_rank() == 0)
      std::cerr << "sphs: error: " << e.what() << std::endl;
    return 1;
  }
  // SWIFT's command line (`sphs --hydro --threads=4 params.yml`) is `sphs run ...`.
  std::vector<char*> args(argv, argv + argc);
  static char run_word[] = "run";
  if (sphs::is_swift_command_line(argc, argv)) args.insert(args.begin() + 1, run_word);
  argc = static_cast<int>(args.size());
  argv = args.data();
  sphs::register_builtin_scene_parameters();  // Scene:name and its keys become valid
  CLI::App app{
      "sphs - smoothed particle hydrodynamics (SPHS, OSPH, classic SPH) on a "
      "dependency-driven task graph"};
  app.set_version_flag("--version",
                       "sphs " + sphs::version() + " (git " + sphs::git_revision() + ")");
  app.require_subcommand(0, 1);  // none: help and exit 2 (so --bogus is named first)
  CommandLine cl;

  auto* run = app.add_subcommand("run", "run the simulation described by PARAMS.yml");
  add_params_options(run, cl, true);
  add_thread_option(run, cl);
  run->add_option("-n,--steps", cl.steps, "stop after N steps")->check(non_negative_integer);
  run->add_flag("-d,--dry-run", cl.dry_run, "as sphs check: validate, print the plan, run nothing");
  add_swift_flags(run, cl.swift);
  run->add_option("--restart", cl.options.restart_dir,
                  "continue from the checkpoint DIR/<Restarts:basename>.rst");
  run->add_option("--profile", cl.options.profile_file,
                  "write per-task timings to FILE.csv (step,type,subtype,ci,cj,thread,...)");

  auto* check = app.add_subcommand(
      "check", "validate parameters and initial conditions, print the plan, run nothing");
  add_params_options(check, cl, false);
  add_thread_option(check, cl);
  add_swift_flags(check, cl.swift);
  check->add_flag("--list-parameters", cl.list_parameters,
                  "print every parameter (type, default, range, unit, description) as markdown");
  check->add_flag("--print-defaults", cl.print_defaults,
                  "print a parameter file with every key at its default (params/defaults.yml)");

  auto* ic = app.add_subcommand("ic", "write the initial conditions the run would start from");
  add_params_options(ic, cl, true);
  ic->add_option("-o,--output", cl.output_file, "output HDF5 file")->required();

  auto* decompose = app.add_subcommand(
      "decompose",
      "assign the top-level cells to N ranks (DomainDecomposition) and print the balance");
  add_params_options(decompose, cl, true);
  add_thread_option(decompose, cl);
  decompose
      ->add_option("--ranks", cl.decompose.ranks,
                   "number of ranks (default: the number of processes under mpirun, else 1)")
      ->check(integer_at_least(1));
  decompose
      ->add_option("--method", cl.decompose.method,
                   "sfc, metis, region or memory (default: DomainDecomposition:initial_type)")
      ->check(CLI::IsMember(std::vector<std::string>(sphs::mpi::method_names.begin(),
                                                     sphs::mpi::method_names.end())));
  decompose->add_option("-o,--output", cl.decompose.output_file,
                        "also write the per-rank table to FILE");

  // Every process parses the same command line; rank 0 alone prints what CLI11 says.
  std::ostream silent(nullptr);
  std::ostream& out = world->is_root() ? std::cout : silent;
  std::ostream& err = world->is_root() ? std::cerr : silent;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);  // prints help/version (code 0) or the parse error
    return code == 0 ? 0 : 2;
  }
  int status = 1;
  std::string error;
  try {
    status = dispatch(app, {run, check, ic, decompose}, cl, *world);
  } catch (const CLI::ParseError& e) {
    app.exit(e, out, err);
    return 2;
  } catch (const std::exception& e) {  // InputError, RunError and the rest alike
    error = e.what();
  }
  // Collective: every process arrives here, failed or not.
  try {
    error = world->first_error(error);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (error.empty()) return status;
  if (world->is_root()) {
    std::fflush(stdout);
    std::cerr << "sphs: error: " << error << std::endl;
  }
  return 1;
}

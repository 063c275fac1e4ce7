// sphs run / check / ic (commands.hpp, conventions.md "Command line").
#include "runner/commands.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/initial_conditions.hpp"
#include "io/restart_file.hpp"
#include "io/safe_file.hpp"
#include "io/snapshot.hpp"
#include "log/logging.hpp"
#include "log/statistics.hpp"
#include "log/step_log.hpp"
#include "log/version.hpp"
#include "params/parameters.hpp"
#include "runner/checkpoint.hpp"
#include "runner/comoving_outputs.hpp"
#include "runner/run_setup.hpp"
#include "runner/simulation.hpp"
#include "runner/snapshot_description.hpp"
#include "runner/snapshot_map.hpp"
#include "runner/stop_signal.hpp"
#include "scheduler.hpp"
#include "settings/run_settings.hpp"
#include "space/space.hpp"
#include "task_graph.hpp"
#include "task_profile.hpp"
#include "timeline/time_line.hpp"
#include "units/unit_system.hpp"

namespace sphs {

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// The plan as key: value lines (docs/conventions.md): the run's modules and task
// types as the assembled engine holds them.
std::vector<std::string> plan_lines(const RunSetup& s, const Simulation& sim,
                                    std::size_t task_cells, int threads) {
  const ParticleSet& p = sim.particle_set();
  std::vector<std::string> out;
  out.push_back("dimension: " + std::to_string(s.choice.dimension));
  if (p.size(Species::gas) > 0) {
    out.push_back("scheme: " + s.choice.scheme);
    out.push_back("kernel: " + s.choice.kernel);
    out.push_back("neighbours: " + number_text(s.neighbours));
    out.push_back("eos: " + std::string(s.choice.eos.kind_name()));
  }
  out.push_back("modules: " + joined(sim.plan_modules()));
  out.push_back("tasks: " + joined(sim.plan_task_types()));
  if (p.size(Species::dark_matter) == 0) {
    out.push_back("particles: " + std::to_string(p.size(Species::gas)));
  } else {
    std::string counts;
    for (Species sp : all_species())
      if (p.size(sp) > 0)
        counts += (counts.empty() ? "" : ", ") + std::to_string(p.size(sp)) + " " +
                  std::string(species_info(sp).name);
    out.push_back("particles: " + counts);
  }
  out.push_back("cells: " + std::to_string(task_cells));
  out.push_back("threads: " + std::to_string(threads));
  return out;
}

UnitFactors unit_factors(const UnitSystem& u) {
  UnitFactors f;
  f.mass = u.mass();
  f.length = u.length();
  f.time = u.time();
  f.current = u.current();
  f.temperature = u.temperature();
  return f;
}

std::vector<double> internal_energies(const ParticleData& gas, const EquationOfState& eos) {
  if (gas.size() == 0) return {};
  std::vector<double> u(gas.size());
  const double* rho = gas.column(Field::density);
  const double* A = gas.column(Field::entropy);
  for (std::size_t i = 0; i < gas.size(); ++i)
    u[i] = eos.internal_energy_from_entropy(rho[i], A[i]);
  return u;
}

int effective_threads(int requested) {
  return requested > 0 ? requested : static_cast<int>(tbb::info::default_concurrency());
}

}  // namespace

int command_check(const Parameters& params, const RunOptions& options) {
  const RunSettings settings = read_run_settings(params, options);
  RunSetup s = make_run_setup(settings);
  // Build the space once to count the task cells; no task runs.
  ParticleSet copy = s.ic.particles();
  Space space;
  space.rebuild(copy, s.ic.box, s.settings.space);
  const auto sim = make_simulation(s.choice, s.ic.particles(), s.ic.box, s.settings);
  for (const std::string& line :
       plan_lines(s, *sim, space.task_cells().size(), effective_threads(s.settings.threads)))
    std::cout << line << "\n";
  if (settings.snapshots.map && settings.snapshots.enable && s.choice.dimension >= 2)
    if (const std::string why = snapshot_map_problem(); !why.empty()) {
      setup_logging();
      spdlog::warn("Snapshots:map: no density maps will be drawn ({})", why);
    }
  return 0;
}

int command_ic(const Parameters& params, const std::filesystem::path& output_file) {
  const RunSettings settings = read_run_settings(params, RunOptions{});
  RunSetup s = make_run_setup(settings);
  const std::filesystem::path out = std::filesystem::absolute(output_file);
  SnapshotMetadata meta;
  if (const cosmology::Cosmology* c = s.settings.cosmology.model.get()) {
    // An initial-condition file holds peculiar velocities (the run's are v' = a v).
    const double a = c->parameters().a_begin;
    for (ParticleData* p : {&s.ic.gas, &s.ic.dark_matter}) to_peculiar_velocities(*p, a);
    meta.scale_factor = a;
    meta.cosmology = cosmology_attributes(*c, a);
  }
  meta.subdir = out.parent_path();
  meta.basename = out.stem().string() + ".ic_tmp";
  meta.number = 0;
  meta.time = s.ic.time;
  meta.box = s.ic.box;
  meta.gamma = s.choice.eos.gamma;
  meta.units = unit_factors(settings.units);
  meta.parameters_yaml = params.used_parameters_yaml();
  describe_run(meta, s, params.get_string("MetaData", "run_name"));
  // The entropy column holds u unless the scene set entropies A or pressures P. The
  // writer marks files Flag_Entropy_ICs = 0 (internal energies), so for A the density
  // (and converged H) are computed first and u = u(rho, A) is written; for P the
  // engine's start-up sets A from the scheme's pressure first (ThermalColumn).
  std::vector<double> u;
  ParticleSet particles;
  const ThermalColumn column = s.ic.thermal_column();
  if (column == ThermalColumn::internal_energy || s.ic.gas.size() == 0) {
    particles = s.ic.particles();
    if (s.ic.gas.size() > 0) {
      const double* A = particles.gas().column(Field::entropy);
      u.assign(A, A + particles.gas().size());
    }
  } else {
    auto sim = make_simulation(s.choice, s.ic.particles(), s.ic.box, s.settings);
    if (column == ThermalColumn::pressure)
      sim->start(column);  // predicted fields are left as at step 0 by kick1
    else
      sim->compute_hydro();
    particles = sim->particle_set();
    u = internal_energies(particles.gas(), s.choice.eos);
  }
  const std::filesystem::path written = write_snapshot(meta, particles, u);
  std::error_code ec;
  std::filesystem::rename(written, out, ec);
  if (ec)
    throw InputError(out.string() + ": cannot write the initial conditions (" + ec.message() + ")");
  std::filesystem::remove(xdmf_path(meta), ec);
  std::cout << "wrote " << particles.total() << " particles to " << out.string() << "\n";
  return 0;
}

namespace {

// With steps dt_max / 2^k a run that is not a whole number of dt_max ends in a cascade of
// ever shorter steps of every particle (TimeLine::remainder_steps); a few are harmless.
void warn_remainder_steps(const TimeLine& tl) {
  const int extra = tl.remainder_steps();
  if (extra > 4)
    spdlog::warn(
        "TimeIntegration:time_end: the run is not a whole number of TimeIntegration:dt_max, so "
        "its last dt_max is cut into {} steps of every particle; a time_end that is one avoids "
        "them",
        extra);
}

// The nearest existing ancestor of `file` must be a writable folder (nothing is
// created here). InputError naming the key and the path otherwise.
void check_output_location(const ParameterRef& key, const std::filesystem::path& file) {
  std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
  std::error_code ec;
  while (!std::filesystem::exists(folder, ec) && folder.has_parent_path() &&
         folder != folder.parent_path())
    folder = folder.parent_path();
  if (!std::filesystem::is_directory(folder, ec))
    throw InputError(
        key.message("cannot write " + file.string() + ": " + folder.string() + " is not a folder"));
  if (::access(folder.c_str(), W_OK) != 0)
    throw InputError(
        key.message("cannot write " + file.string() + ": " + folder.string() + " is not writable"));
}

// used_parameters.yml through a temporary name, checked after closing: a full
// disk is a clear error, never a silently truncated file.
void write_used_parameters(const std::filesystem::path& path, const std::string& yaml) {
  io::write_text_file(path, yaml);
}

// Statistics:file_name of a restarted run continues the file of the run: the
// lines written after the checkpoint (by the interrupted run, which went on)
// are dropped, so the file is the one an uninterrupted run would have written.
void continue_statistics_file(const CheckpointInfo& ck, const std::string& file) {
  std::error_code ec;
  if (ck.statistics_file != file || !std::filesystem::exists(file, ec)) return;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size >= ck.statistics_bytes) {
    std::filesystem::resize_file(file, ck.statistics_bytes, ec);
    if (ec)
      throw RunError(file + ": cannot drop the lines after the checkpoint (" + ec.message() + ")");
  } else {
    spdlog::warn("{} is shorter than at the checkpoint; appending to it", file);
  }
}

// How to continue a stopped run: the same command line with --restart.
std::string resume_command(const Parameters& params, const RunOptions& options,
                           const std::filesystem::path& restart_dir) {
  std::string text = "sphs run " + params.file().string();
  for (const std::string& o : options.overrides) text += " -P " + o;
  return text + " --restart " + restart_dir.string();
}

}  // namespace

int command_run(const Parameters& params, const RunOptions& options) {
  setup_logging();  // before the first message (a restart may warn while reading its checkpoint)
  const bool restarting = !options.restart_dir.empty();
  const RunSettings settings = read_run_settings(params, options);
  const bool restarts_on = settings.restarts.enable;
  const std::filesystem::path restart_dir = settings.restarts.subdir;
  const std::string restart_base = settings.restarts.basename;
  const std::filesystem::path restart_file = io::restart_file_path(restart_dir, restart_base);

  // A restart reads and checks the whole checkpoint, and restores the engine,
  // before any output is touched: a bad or mismatched file leaves no trace.
  RunSetup s;
  CheckpointInfo ck;
  std::vector<std::string> changed;
  std::unique_ptr<Simulation> sim;
  std::string checkpoint_source;
  if (restarting) {
    Checkpoint checkpoint(find_checkpoint(options.restart_dir, restart_base));
    ck = checkpoint.info();
    checkpoint_source = checkpoint.source();
    if (ck.code_version != version() || ck.git_revision != git_revision())
      spdlog::warn(
          "{} was written by sphs {} (git {}), this is sphs {} (git {}): the continuation need "
          "not be bitwise that of an uninterrupted run",
          checkpoint_source, ck.code_version, ck.git_revision, version(), git_revision());
    // The time bins stay those the checkpoint's run laid out (time_end may change).
    double bins_end = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [key, value] : ck.parameters)
      if (key == "TimeIntegration:time_end") bins_end = std::stod(value);
    s = make_restart_setup(settings, ck.dimension, ck.time_begin, ck.box, bins_end);
    changed = check_checkpoint_matches(ck, checkpoint_source, params, settings.ic, s.choice);
    // The engine is assembled for the checkpoint's species (their particles are read
    // from it).
    ParticleSet shell;
    shell.gas().resize(ck.particles);
    shell.dark_matter().resize(ck.dark_matter_particles);
    sim = make_simulation(s.choice, std::move(shell), ck.box, s.settings);
    checkpoint.restore(*sim);
  } else {
    s = make_run_setup(settings);
    // Before anything is written: assembling the engine checks what needs the ICs.
    sim = make_simulation(s.choice, s.ic.particles(), s.ic.box, s.settings);
    warn_remainder_steps(sim->time_line());
    s.ic.gas = ParticleData();
    s.ic.dark_matter = ParticleData();
  }
  const UnitSystem& units = settings.units;

  const bool snapshots_on = settings.snapshots.enable;
  const std::filesystem::path& subdir = settings.snapshots.subdir;
  const std::string& stats_name = settings.statistics.file_name;
  const std::string& profile_file = settings.profile.file;
  // Every output location is checked before anything is written, so a bad one
  // costs the user one message and leaves no partial output behind.
  check_output_location(settings.snapshots.subdir_key, subdir / "used_parameters.yml");
  check_output_location(settings.statistics.file_name_key, stats_name);
  if (!profile_file.empty()) check_output_location(settings.profile.key, profile_file);
  if (restarts_on) check_output_location(settings.restarts.subdir_key, restart_file);
  std::error_code ec;
  std::filesystem::create_directories(subdir, ec);
  if (ec)
    throw InputError(settings.snapshots.subdir_key.message(
        "cannot create the folder " + subdir.string() + " (" + ec.message() + ")"));
  if (!restarting) {
    write_used_parameters(subdir / "used_parameters.yml", params.used_parameters_yaml());
  } else if (!changed.empty()) {
    // used_parameters.yml stays that of the run's start; the changes get a file of their own.
    const auto file = subdir / ("used_parameters.step" + std::to_string(ck.step) + ".yml");
    write_used_parameters(file, params.used_parameters_yaml());
    for (const std::string& c : changed) spdlog::info("restart: {}", c);
    spdlog::info("restart: the parameters in force are in {}", file.string());
  }
  if (restarting) continue_statistics_file(ck, stats_name);

  std::unique_ptr<TaskProfile> profile;
  if (!profile_file.empty()) {
    profile = std::make_unique<TaskProfile>();
    // A restart continues the profile of the run (its step numbers go on).
    if (!restarting) std::filesystem::remove(profile_file, ec);
    sim->set_profile(profile.get());
    std::filesystem::path graph = profile_file;
    graph.replace_filename(graph.stem().string() + "_graph.csv");
    sim->set_graph_dump(graph.string());
  }

  // From here on SIGINT/SIGTERM end the run with a checkpoint (at the first step boundary).
  const StopSignals signals;
  if (!restarting) sim->start(s.ic.thermal_column());
  print_banner(plan_lines(s, *sim, sim->space().task_cells().size(), sim->threads()));
  if (restarting)
    spdlog::info("continuing from {} at step {}, t = {}", checkpoint_source, ck.step, ck.time);
  SnapshotMaps maps(snapshots_on && settings.snapshots.map, s.choice.dimension);
  const TaskNames names = sim->task_names();
  auto flush_profile = [&] {
    if (profile) profile->append_csv(profile_file, names);
  };
  flush_profile();

  const auto& tl = s.settings.time;
  std::vector<double> snap_times;
  if (snapshots_on && s.settings.cosmology.comoving())
    snap_times =
        comoving_snapshot_times(*s.settings.cosmology.model, settings.snapshots.scale_factor_first,
                                settings.snapshots.delta_time);
  else if (snapshots_on)
    snap_times = snapshot_times(settings.snapshots.time_first, settings.snapshots.delta_time,
                                tl.time_end, settings.snapshots.output_list);
  std::size_t next_snap = 0;
  while (next_snap < snap_times.size() && snap_times[next_snap] < tl.time_begin) ++next_snap;
  int snap_number = restarting ? ck.snapshot_number : 0;
  // A checkpoint is written after the outputs due before its next step: they are not repeated.
  if (restarting)
    while (next_snap < snap_times.size() && snap_times[next_snap] <= sim->next_time() * (1 + 1e-14))
      ++next_snap;
  const std::string& basename = settings.snapshots.basename;
  double last_snapshot_time = -std::numeric_limits<double>::infinity();
  auto write_snap = [&](double t) {
    last_snapshot_time = t;
    ParticleSet state = sim->synchronised_state(t);
    const Box& box = sim->box();
    if (box.periodic)
      for (Species sp : all_species())
        for (int d = 0; d < box.dimension && state.size(sp) > 0; ++d)
          for (std::size_t i = 0; i < state.size(sp); ++i)
            state[sp].at(Field::position, i, d) = box.wrap(state[sp].at(Field::position, i, d), d);
    SnapshotMetadata meta;
    meta.subdir = subdir;
    meta.basename = basename;
    meta.number = snap_number++;
    meta.time = t;
    if (const cosmology::Cosmology* c = s.settings.cosmology.model.get()) {
      // Comoving positions; peculiar velocities v = v' / a (SWIFT's snapshots).
      const double a = c->scale_factor_at_time(t);
      for (Species sp : all_species()) to_peculiar_velocities(state[sp], a);
      meta.scale_factor = a;
      meta.cosmology = cosmology_attributes(*c, a);
    }
    meta.box = box;
    meta.gamma = s.choice.eos.gamma;
    meta.units = unit_factors(units);
    meta.parameters_yaml = params.used_parameters_yaml();
    describe_run(meta, s, params.get_string("MetaData", "run_name"));
    const auto u = internal_energies(state.gas(), s.choice.eos);
    const auto path = write_snapshot(meta, state, u);
    spdlog::info("snapshot {} at t = {} -> {}", meta.number, t, path.string());
    maps.draw(path);
  };

  const double stats_dt = settings.statistics.delta_time;
  StatisticsFile stats(stats_name, units, restarting, s.settings.cosmology.comoving(),
                       s.settings.cooling.enabled());
  // The statistics times: time_begin + k delta_time, or in a comoving run the times of
  // a_first delta_time^k (SWIFT's meaning).
  const cosmology::Cosmology* comoving = s.settings.cosmology.model.get();
  const double stats_a_first = !comoving ? 0.0
                               : settings.statistics.scale_factor_first > 0.0
                                   ? settings.statistics.scale_factor_first
                                   : comoving->parameters().a_begin;
  if (comoving && stats_dt > 0.0) check_output_ratio("Statistics:delta_time", stats_dt);
  auto statistics_after = [&](double t) {
    if (!comoving)
      return tl.time_begin + stats_dt * std::round((t - tl.time_begin) / stats_dt + 1.0);
    return comoving_output_after(*comoving, stats_a_first, stats_dt, t);
  };
  double next_stats = restarting ? ck.next_statistics
                      : comoving ? comoving->time_since_big_bang(stats_a_first)
                                 : tl.time_begin;
  auto write_stats = [&](double t) {
    const ParticleSet state = sim->drifted_state(t);
    const auto u = internal_energies(state.gas(), s.choice.eos);
    std::array<double, 3> centre{};
    for (int d = 0; d < 3; ++d) centre[d] = 0.5 * sim->box().size[d];
    const cosmology::Cosmology* c = s.settings.cosmology.model.get();
    stats.write(t, compute_statistics(state, centre, u.data()),
                c ? c->scale_factor_at_time(t) : 1.0);
  };

  const double checkpoint_seconds = settings.restarts.delta_hours * 3600.0;
  auto last_checkpoint = std::chrono::steady_clock::now();
  auto checkpoint = [&] {
    CheckpointInfo info;
    info.code_version = version();
    info.git_revision = git_revision();
    info.dimension = s.choice.dimension;
    info.scheme = s.choice.scheme;
    info.kernel = s.choice.kernel;
    info.particles = sim->particles().size();
    info.dark_matter_particles = sim->particle_set().dark_matter().size();
    info.step = sim->steps_done();
    info.time = sim->time();
    info.time_begin = tl.time_begin;
    info.box = sim->box();
    info.parameters = params.used_parameters();
    info.snapshot_number = snap_number;
    info.next_statistics = next_stats;
    info.statistics_file = stats_name;
    std::error_code size_ec;
    const std::uintmax_t bytes = std::filesystem::file_size(stats.file(), size_ec);
    info.statistics_bytes = size_ec ? 0 : bytes;
    io::ensure_writable_folder(restart_dir);
    const std::uint64_t written = write_checkpoint(restart_file, info, *sim);
    spdlog::info("checkpoint at step {}, t = {} -> {} ({:.3g} MB)", info.step, info.time,
                 restart_file.string(), double(written) * 1e-6);
    last_checkpoint = std::chrono::steady_clock::now();
  };

  StepLog log(tl.time_begin, tl.time_end);
  log.header();
  // After a restart the outputs due at the checkpoint's time were written before it.
  bool outputs_done = restarting;
  // Cost of the run: summed over the steps only, so that start-up,
  // snapshots and statistics do not blur what one update of the hydro costs.
  std::size_t updates = 0;
  double step_wall = 0.0;
  LoopCounts counts;
  for (;;) {
    const double horizon = sim->finished() ? sim->time() : sim->next_time();
    if (!outputs_done) {
      while (next_snap < snap_times.size() && snap_times[next_snap] <= horizon * (1 + 1e-14)) {
        write_snap(std::max(snap_times[next_snap], sim->time()));
        ++next_snap;
      }
      if (stats_dt > 0.0) {
        // A statistics time that is the end of the coming step is written after that
        // step, not drifted into before it: then the particles that end their steps there
        // are closed (kicked) rather than predicted, and at a time where all of them end
        // a step the totals are those of the synchronised state (with
        // TimeIntegration:conservative_pairs its momentum and mass are conserved to
        // round-off; drifted into, every particle is a prediction).
        const auto due = [&](double t) {
          return sim->finished() ? t <= horizon * (1 + 1e-14) : t < horizon * (1 - 1e-14);
        };
        while (due(next_stats) && next_stats <= tl.time_end * (1 + 1e-14)) {
          write_stats(std::max(next_stats, sim->time()));
          next_stats = statistics_after(next_stats);
        }
      } else {
        write_stats(sim->time());
      }
    }
    outputs_done = false;
    if (sim->finished()) {
      // As SWIFT: the run's last state is always written, on the output times or not.
      if (snapshots_on && last_snapshot_time < sim->time()) write_snap(sim->time());
      break;
    }
    // Checkpoints are taken here, between the outputs of a time and the next
    // step, so that a restart continues with exactly that step.
    if (const int signal = StopSignals::received()) {
      log.finish();
      // Also with Restarts:enable false: stopping a run should not lose it.
      checkpoint();
      spdlog::info("{} received: checkpoint written to {}; resume with: {}",
                   StopSignals::name(signal), restart_dir.string(),
                   resume_command(params, options, restart_dir));
      return exit_checkpointed;
    }
    if (settings.max_steps >= 0 && sim->steps_done() >= settings.max_steps) {
      if (restarts_on) checkpoint();
      break;
    }
    if (restarts_on &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() >=
            checkpoint_seconds)
      checkpoint();
    const StepReport r = sim->step();
    updates += r.active;
    step_wall += r.wall_seconds;
    counts += r.counts;
    StepInfo info;
    info.step = r.step;
    info.time = r.time;
    info.dt = r.dt;
    info.min_bin = r.bin_min;
    info.max_bin = r.bin_max;
    info.active = r.active;
    info.wall_seconds = r.wall_seconds;
    log.line(info);
    flush_profile();
  }
  log.finish();
  const RunStatistics& rs = sim->run_statistics();
  spdlog::info("{} steps, {} rebuilds; time in task bodies {:.3f} s, scheduler overhead {:.3f} s",
               sim->steps_done(), sim->rebuild_count(), rs.total_busy_ns() * 1e-9,
               rs.total_overhead_ns() * 1e-9);
  // Per update and per interaction (all loops), and the same per core, so that a
  // user sees the speed/accuracy trade of a choice of scheme, kernel and
  // neighbour number in their own runs (bench/trade measures it over a grid).
  const double threads = sim->threads();
  const double per_update = updates > 0 ? step_wall / double(updates) : 0.0;
  const double per_interaction =
      counts.interactions > 0 ? step_wall / double(counts.interactions) : 0.0;
  spdlog::info(
      "cost: {} particle updates, {} interactions ({} candidates) in {:.6g} s of steps on {} "
      "threads: {:.4g} us per update ({:.4g} core-us), {:.4g} ns per interaction ({:.4g} core-ns)",
      updates, counts.interactions, counts.candidates, step_wall, sim->threads(), 1e6 * per_update,
      1e6 * per_update * threads, 1e9 * per_interaction, 1e9 * per_interaction * threads);
  return 0;
}

}  // namespace sphs

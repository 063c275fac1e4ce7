#include "runner/checkpoint.hpp"

#include <spdlog/spdlog.h>

#include <map>

#include "core/error.hpp"
#include "io/initial_conditions.hpp"
#include "params/parameters.hpp"
#include "runner/factory.hpp"
#include "runner/simulation.hpp"
#include "settings/run_settings.hpp"
#include "space/box_state.hpp"

namespace sphs {

namespace {

std::string run_text(int dimension, const std::string& scheme, const std::string& kernel) {
  return std::to_string(dimension) + "D " + scheme + "/" + kernel;
}

}  // namespace

std::uint64_t write_checkpoint(const std::filesystem::path& file, const CheckpointInfo& info,
                               const Simulation& sim) {
  io::RestartFileWriter out(file);
  out.tag("checkpoint");
  out.string(info.code_version);
  out.string(info.git_revision);
  out.value(info.dimension);
  out.string(info.scheme);
  out.string(info.kernel);
  out.value(info.particles);
  out.value(info.dark_matter_particles);
  out.value(info.step);
  out.value(info.time);

  out.tag("setup");
  out.value(info.time_begin);
  write_box(out, info.box);

  out.tag("parameters");
  out.value<std::uint64_t>(info.parameters.size());
  for (const auto& [key, value] : info.parameters) {
    out.string(key);
    out.string(value);
  }

  out.tag("loop");
  out.value(info.snapshot_number);
  out.value(info.next_statistics);
  out.string(info.statistics_file);
  out.value(info.statistics_bytes);

  sim.save_state(out);
  out.tag("end");
  out.commit();
  return out.bytes();
}

Checkpoint::Checkpoint(const std::filesystem::path& file) : reader_(file) {
  StateReader& in = reader_;
  CheckpointInfo& i = info_;
  in.expect_tag("checkpoint");
  i.code_version = in.string();
  i.git_revision = in.string();
  i.dimension = in.value<int>();
  i.scheme = in.string();
  i.kernel = in.string();
  i.particles = in.value<std::uint64_t>();
  i.dark_matter_particles = in.value<std::uint64_t>();
  i.step = in.value<long long>();
  i.time = in.value<double>();

  in.expect_tag("setup");
  i.time_begin = in.value<double>();
  i.box = read_box(in);

  in.expect_tag("parameters");
  const auto n = in.value<std::uint64_t>();
  if (n > in.remaining()) in.fail("restart data is cut short (truncated file?)");
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string key = in.string();
    std::string value = in.string();
    i.parameters.emplace_back(std::move(key), std::move(value));
  }

  in.expect_tag("loop");
  i.snapshot_number = in.value<int>();
  i.next_statistics = in.value<double>();
  i.statistics_file = in.string();
  i.statistics_bytes = in.value<std::uint64_t>();
}

void Checkpoint::restore(Simulation& sim) {
  sim.restore_state(reader_);
  reader_.expect_tag("end");
  reader_.finish();
}

std::filesystem::path find_checkpoint(const std::filesystem::path& dir,
                                      const std::string& basename) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec))
    throw InputError("--restart " + dir.string() + ": no such folder");
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("--restart " + dir.string() + ": not a folder");
  const std::filesystem::path file = io::restart_file_path(dir, basename);
  if (std::filesystem::exists(file, ec)) return file;
  const std::filesystem::path prev = io::previous_restart_path(file);
  if (std::filesystem::exists(prev, ec)) {
    spdlog::warn("{} is missing; continuing from the previous checkpoint {}", file.string(),
                 prev.string());
    return prev;
  }
  throw InputError(file.string() + ": no checkpoint to continue from (--restart " + dir.string() +
                   ", Restarts:basename = " + basename + ")");
}

bool restart_may_change(std::string_view key) {
  for (std::string_view prefix : {"Snapshots:", "Statistics:", "Restarts:"})
    if (key.starts_with(prefix)) return true;
  for (std::string_view k : {"TimeIntegration:time_end", "TimeIntegration:max_steps",
                             "TimeIntegration:dt_min", "Scheduler:threads", "Scheduler:profile"})
    if (key == k) return true;
  return false;
}

std::vector<std::string> check_checkpoint_matches(const CheckpointInfo& info,
                                                  const std::string& source,
                                                  const Parameters& params,
                                                  const InitialConditionSettings& ic,
                                                  const SchemeChoice& choice) {
  if (info.dimension != choice.dimension || info.scheme != choice.scheme ||
      info.kernel != choice.kernel)
    throw InputError(source + ": written by a " +
                     run_text(info.dimension, info.scheme, info.kernel) +
                     " run, but the parameters describe a " +
                     run_text(choice.dimension, choice.scheme, choice.kernel) + " run");
  if (ic.scene.empty()) {
    // The ICs are not needed to continue, so a missing or unreadable file is no
    // error; one that is there must be the one the run started from.
    std::size_t n = info.particles;
    try {
      n = initial_conditions_particle_count(ic.file);
    } catch (const InputError&) {
    }
    if (n != info.particles)
      throw InputError(source + ": holds " + std::to_string(info.particles) +
                       " particles, but the initial conditions " + ic.file.string() + " hold " +
                       std::to_string(n) + " (a checkpoint of another run?)");
  }

  std::map<std::string, std::string> before(info.parameters.begin(), info.parameters.end());
  std::map<std::string, std::string> now;
  for (const auto& [key, value] : params.used_parameters()) now[key] = value;
  std::map<std::string, int> keys;
  for (const auto& kv : before) keys[kv.first];
  for (const auto& kv : now) keys[kv.first];
  std::vector<std::string> changed;
  for (const auto& kv : keys) {
    const std::string& key = kv.first;
    const auto b = before.find(key);
    const auto a = now.find(key);
    const std::string old_text = b == before.end() ? "(not used)" : b->second;
    const std::string new_text = a == now.end() ? "(not used)" : a->second;
    if (old_text == new_text) continue;
    if (restart_may_change(key)) {
      changed.push_back(key + ": " + old_text + " -> " + new_text);
      continue;
    }
    const std::string problem =
        "is " + new_text + " but the checkpoint " + source + " was written with " + old_text +
        " (a restart may change only TimeIntegration:time_end, max_steps and dt_min, "
        "Scheduler:threads and profile, and the Snapshots, Statistics and Restarts sections)";
    const auto colon = key.find(':');
    if (a != now.end() && colon != std::string::npos)
      throw InputError(params.message(key.substr(0, colon), key.substr(colon + 1), problem));
    throw InputError(params.file().string() + ": " + key + ": " + problem);
  }
  return changed;
}

}  // namespace sphs

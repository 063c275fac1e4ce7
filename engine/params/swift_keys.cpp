// The SWIFT names sphs refuses, in one table (swift_keys.hpp). Names from SWIFT's
// examples/parameter_example.yml and its HydroTests parameter files; the sections and
// keys sphs shares with SWIFT are rows of the schema instead (schema.cpp).
#include "params/swift_keys.hpp"

#include <array>

namespace sphs {
namespace {

struct SwiftSection {
  const char* name;
  const char* what;
};

// Sections of SWIFT physics or machinery sphs does not have.
constexpr std::array swift_sections{
    SwiftSection{"PhysicalConstants", "G is Newton's in the internal units"},
    SwiftSection{"Stars", "no stars"},
    SwiftSection{"BlackHoles", "no black holes"},
    SwiftSection{"Sinks", "no sink particles"},
    SwiftSection{"ForceChecks", "exact gravity checks are tests (ctest -L gravity)"},
    SwiftSection{"FOF", "no friends-of-friends"},
    SwiftSection{"CSDS", "no particle logger"},
    SwiftSection{"StructureFinding", "no structure finder"},
    SwiftSection{"LineOfSight", "no lines of sight"},
    SwiftSection{"PowerSpectrum", "no power spectra"},
    SwiftSection{"Neutrino", "no neutrinos"},
    SwiftSection{"PointMassPotential",
                 "not available (IsothermalPotential, HernquistPotential and NFWPotential are)"},
    SwiftSection{"NFW_MNPotential",
                 "not available (IsothermalPotential, HernquistPotential and NFWPotential are)"},
    SwiftSection{"DiscPatchPotential",
                 "not available (IsothermalPotential, HernquistPotential and NFWPotential are)"},
    SwiftSection{"SineWavePotential",
                 "not available (IsothermalPotential, HernquistPotential and NFWPotential are)"},
    SwiftSection{"ConstantPotential",
                 "not available (IsothermalPotential, HernquistPotential and NFWPotential are)"},
    SwiftSection{"MWPotential2014",
                 "not available (IsothermalPotential, HernquistPotential and NFWPotential are)"},
    SwiftSection{"LambdaCooling",
                 "its keys are section Cooling's, with Cooling:model: constant_lambda"},
    SwiftSection{"ConstCooling", "the cooling models are Cooling:model"},
    SwiftSection{"EAGLECooling", "no metal cooling tables; the cooling models are Cooling:model"},
    SwiftSection{"COLIBRECooling", "no metal cooling tables; the cooling models are Cooling:model"},
    SwiftSection{"PS2020Cooling", "no metal cooling tables; the cooling models are Cooling:model"},
    SwiftSection{"GrackleCooling", "no Grackle; the cooling models are Cooling:model"},
    SwiftSection{"EAGLEChemistry", "no chemistry"},
    SwiftSection{"GEARChemistry", "no chemistry"},
    SwiftSection{"EAGLEStarFormation", "no star formation"},
    SwiftSection{"GEARStarFormation", "no star formation"},
    SwiftSection{"QLAStarFormation", "no star formation"},
    SwiftSection{"EAGLEFeedback", "no feedback"},
    SwiftSection{"GEARFeedback", "no feedback"},
    SwiftSection{"COLIBREFeedback", "no feedback"},
    SwiftSection{"EAGLEAGN", "no black holes"},
    SwiftSection{"SPINJETAGN", "no black holes"},
    SwiftSection{"EAGLEEntropyFloor", "no entropy floor"},
    SwiftSection{"COLIBREEntropyFloor", "no entropy floor"},
    SwiftSection{"GEARPressureFloor", "no pressure floor"},
    SwiftSection{"GEARRT", "no radiative transfer"},
    SwiftSection{"SPHM1RT", "no radiative transfer"},
    SwiftSection{"GEARSink", "no sink particles"},
    SwiftSection{"BasicSink", "no sink particles"},
};

struct SwiftKey {
  const char* section;
  const char* key;  // a trailing '*' matches every key with that prefix
  const char* hint;
};

constexpr std::array swift_keys{
    // SPH
    SwiftKey{"SPH", "use_mass_weighted_num_ngb", ""},
    SwiftKey{"SPH", "h_min_ratio", "the smallest h is SPH:h_min, in internal length"},
    SwiftKey{"SPH", "max_volume_change", ""},
    SwiftKey{"SPH", "particle_splitting*", ""},
    SwiftKey{"SPH", "initial_temperature", ""},
    SwiftKey{"SPH", "minimal_temperature", "the cooling's floor is Cooling:minimum_temperature"},
    SwiftKey{"SPH", "H_mass_fraction", "the cooling's is Cooling:H_mass_fraction"},
    SwiftKey{"SPH", "H_ionization_temperature", ""},
    SwiftKey{"SPH", "viscosity_length", "the switch's decay is SPH:alpha_decay, tau = H/(C v_max)"},
    SwiftKey{"SPH", "diffusion_*", "the entropy dissipation is SPH:conductivity"},
    // TimeIntegration
    SwiftKey{"TimeIntegration", "max_dt_RMS_factor", ""},
    SwiftKey{"TimeIntegration", "dt_RMS_use_gas_only", ""},
    SwiftKey{"TimeIntegration", "max_nr_rt_subcycles", ""},
    // Snapshots
    SwiftKey{"Snapshots", "invoke_*", ""},
    SwiftKey{"Snapshots", "compression", ""},
    SwiftKey{"Snapshots", "distributed", ""},
    SwiftKey{"Snapshots", "subsample*", ""},
    SwiftKey{"Snapshots", "lustre_OST_*", ""},
    SwiftKey{"Snapshots", "use_delta_from_edge", ""},
    SwiftKey{"Snapshots", "delta_from_edge", ""},
    SwiftKey{"Snapshots", "Unit*", "snapshots are written in the internal units"},
    SwiftKey{"Snapshots", "select_output*", ""},
    SwiftKey{"Snapshots", "run_on_dump", ""},
    SwiftKey{"Snapshots", "dump_command", ""},
    SwiftKey{"Snapshots", "recording_triggers_*", ""},
    // Statistics
    SwiftKey{"Statistics", "time_first", ""},
    SwiftKey{"Statistics", "energy_file_name", "the file is Statistics:file_name"},
    SwiftKey{"Statistics", "timestep_file_name", ""},
    SwiftKey{"Statistics", "rt_subcycles_file_name", ""},
    SwiftKey{"Statistics", "output_list*", ""},
    // InitialConditions
    SwiftKey{"InitialConditions", "generate_gas_in_ics", ""},
    SwiftKey{"InitialConditions", "smoothing_length_scaling", ""},
    SwiftKey{"InitialConditions", "stars_smoothing_length", ""},
    SwiftKey{"InitialConditions", "black_holes_smoothing_length", ""},
    SwiftKey{"InitialConditions", "replicate", ""},
    SwiftKey{"InitialConditions", "remap_ids", ""},
    SwiftKey{"InitialConditions", "metadata_group_name", ""},
    // Restarts
    SwiftKey{"Restarts", "save", "the previous checkpoint is always kept as .prev"},
    SwiftKey{"Restarts", "onexit", "a checkpoint is written at --steps with Restarts:enable"},
    SwiftKey{"Restarts", "stop_steps", "SIGINT/SIGTERM write a checkpoint and stop"},
    SwiftKey{"Restarts", "max_run_time", ""},
    SwiftKey{"Restarts", "resubmit_*", ""},
    SwiftKey{"Restarts", "lustre_OST_*", ""},
    // Scheduler (sphs: threads, cell_split_size, profile)
    SwiftKey{"Scheduler", "nr_queues", ""},
    SwiftKey{"Scheduler", "cell_max_size", ""},
    SwiftKey{"Scheduler", "cell_sub_size_*", ""},
    SwiftKey{"Scheduler", "grid_split_threshold", ""},
    SwiftKey{"Scheduler", "cell_subdepth_diff_grav", ""},
    SwiftKey{"Scheduler", "cell_recurse_size_*", ""},
    SwiftKey{"Scheduler", "cell_extra_*", ""},
    SwiftKey{"Scheduler", "max_top_level_cells", ""},
    SwiftKey{"Scheduler", "min_top_level_cells", ""},
    SwiftKey{"Scheduler", "tasks_per_cell", ""},
    SwiftKey{"Scheduler", "links_per_tasks", ""},
    SwiftKey{"Scheduler", "mpi_message_limit", "no distributed runs"},
    SwiftKey{"Scheduler", "engine_*", ""},
    SwiftKey{"Scheduler", "dependency_graph_*", ""},
    SwiftKey{"Scheduler", "task_level_output_frequency", ""},
    SwiftKey{"Scheduler", "free_foreign_*", "no distributed runs"},
    SwiftKey{"Scheduler", "deadlock_waiting_time_s", ""},
    // Gravity
    SwiftKey{"Gravity", "distributed_mesh", "no distributed runs"},
    SwiftKey{"Gravity", "mesh_uses_local_patches", ""},
    SwiftKey{"Gravity", "use_tree_below_softening", ""},
    SwiftKey{"Gravity", "allow_truncation_in_MAC", ""},
    SwiftKey{"Gravity", "comoving_nu_softening", "no neutrinos"},
    SwiftKey{"Gravity", "max_physical_nu_softening", "no neutrinos"},
    SwiftKey{"Gravity", "softening_ratio_background", ""},
    SwiftKey{"Gravity", "max_adaptive_softening", ""},
    SwiftKey{"Gravity", "min_adaptive_softening", ""},
    SwiftKey{"Gravity", "rebuild_active_fraction", ""},
    // DomainDecomposition (sphs: initial_type, repartition_type, trigger, minfrac)
    SwiftKey{"DomainDecomposition", "initial_grid", "the geometric split is initial_type sfc"},
    SwiftKey{"DomainDecomposition", "usemetis", "no ParMETIS: METIS runs on rank 0"},
    SwiftKey{"DomainDecomposition", "adaptive", "no ParMETIS: METIS runs on rank 0"},
    SwiftKey{"DomainDecomposition", "itr", "no ParMETIS: METIS runs on rank 0"},
    SwiftKey{"DomainDecomposition", "use_fixed_costs", ""},
    SwiftKey{"DomainDecomposition", "synchronous", ""},
    SwiftKey{"DomainDecomposition", "wedges_per_rank", ""},
    // EoS
    SwiftKey{"EoS", "barotropic_*", ""},
    SwiftKey{"EoS", "external_pressure", ""},
    SwiftKey{"EoS", "planetary_*", ""},
};

bool matches(std::string_view pattern, std::string_view key) {
  if (!pattern.empty() && pattern.back() == '*')
    return key.substr(0, pattern.size() - 1) == pattern.substr(0, pattern.size() - 1);
  return pattern == key;
}

}  // namespace

const char* swift_section_not_supported(std::string_view section) {
  for (const SwiftSection& s : swift_sections)
    if (section == s.name) return s.what;
  return nullptr;
}

const char* swift_key_not_supported(std::string_view section, std::string_view key) {
  for (const SwiftKey& k : swift_keys)
    if (section == k.section && matches(k.key, key)) return k.hint;
  return nullptr;
}

std::string_view swift_alias(std::string_view section, std::string_view key) {
  // The same bounds of the viscosity switch under SWIFT's names.
  if (section == "SPH" && key == "viscosity_alpha_max") return "alpha_max";
  if (section == "SPH" && key == "viscosity_alpha_min") return "alpha_min";
  return {};
}

std::string renamed_key_problem(std::string_view section, std::string_view key, bool is_list) {
  // Snapshots:output_list was a list of times; SWIFT's (and now sphs's) is a file name.
  if (section == "Snapshots" && key == "output_list" && is_list)
    return "is the name of a file of output times (SWIFT's meaning, used with "
           "Snapshots:output_list_on: 1); a list of times is now Snapshots:output_times";
  return {};
}

}  // namespace sphs

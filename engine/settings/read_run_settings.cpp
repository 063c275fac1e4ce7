// read_run_settings: the one place where a run's parameter file is read (run_settings.hpp).
// One helper per part of RunSettings; every problem is an InputError built with
// Parameters::message, so it names the file, line and key.
#include <cstdlib>
#include <limits>

#include "core/error.hpp"
#include "kernels/kernel_list.hpp"
#include "potentials/hydrostatic_halo.hpp"
#include "runner/commands.hpp"
#include "settings/cosmology_section.hpp"
#include "settings/output_list.hpp"
#include "settings/run_settings.hpp"
#include "units/physical_constants.hpp"
#include "units/physical_constants_cgs.hpp"

namespace sphs {
namespace {

UnitSystem read_units(const Parameters& p) {
  const char* s = "InternalUnitSystem";
  UnitSystem u;
  u.mass_in_cgs = p.get_double(s, "UnitMass_in_cgs");
  u.length_in_cgs = p.get_double(s, "UnitLength_in_cgs");
  u.velocity_in_cgs = p.get_double(s, "UnitVelocity_in_cgs");
  u.current_in_cgs = p.get_double(s, "UnitCurrent_in_cgs");
  u.temperature_in_cgs = p.get_double(s, "UnitTemp_in_cgs");
  return u;
}

// InitialConditions:file_name, relative to the parameter file's folder.
std::filesystem::path ic_file_path(const Parameters& p) {
  const std::string file = p.get_string("InitialConditions", "file_name");
  if (file.empty())
    throw InputError(p.message("InitialConditions", "file_name",
                               "give an initial-condition file or a Scene:name"));
  std::filesystem::path path(file);
  if (path.is_relative()) path = p.file().parent_path() / path;
  return path;
}

SceneValues read_scene_values(const Parameters& p) {
  SceneValues v;
  for (const ParameterSpec* spec : Schema::instance().keys("Scene", p.scene()))
    v.set("Scene", spec->key, p.get("Scene", spec->key), p.is_set("Scene", spec->key));
  v.set("EoS", "gamma", p.get("EoS", "gamma"), p.is_set("EoS", "gamma"));
  // The self-gravity scenes set up equilibria for Newton's G in internal units.
  for (const char* key : {"UnitMass_in_cgs", "UnitLength_in_cgs", "UnitVelocity_in_cgs"})
    v.set("InternalUnitSystem", key, p.get("InternalUnitSystem", key),
          p.is_set("InternalUnitSystem", key));
  // The cosmological scenes set up the run's background.
  if (p.has_section("Cosmology"))
    for (const ParameterSpec* spec : Schema::instance().keys("Cosmology", p.scene()))
      v.set("Cosmology", spec->key, p.get("Cosmology", spec->key),
            p.is_set("Cosmology", spec->key));
  // The isolated-halo scenes put their gas in equilibrium in the run's static potential.
  if (const char* N = "NFWPotential"; p.has_section(N))
    for (const ParameterSpec* spec : Schema::instance().keys(N, p.scene()))
      v.set(N, spec->key, p.get(N, spec->key), p.is_set(N, spec->key));
  return v;
}

InitialConditionSettings read_initial_conditions(const Parameters& p) {
  const char* IC = "InitialConditions";
  InitialConditionSettings ic;
  ic.scene = p.scene();
  if (!ic.scene.empty()) {
    ic.scene_values = read_scene_values(p);
    ic.dimension = static_cast<int>(p.get_int("Scene", "dimension"));
  } else {
    ic.file = ic_file_path(p);
    ic.dimension = static_cast<int>(p.get_int(IC, "dimension"));
  }
  ic.periodic = p.get_bool(IC, "periodic");
  ic.box_size = p.get_doubles(IC, "box_size");
  ic.shift = p.get_doubles(IC, "shift");
  ic.cleanup_h_factors = p.get_bool(IC, "cleanup_h_factors");
  ic.cleanup_velocity_factors = p.get_bool(IC, "cleanup_velocity_factors");
  if ((ic.cleanup_h_factors || ic.cleanup_velocity_factors) && !p.has_section("Cosmology"))
    throw InputError(
        p.message(IC, ic.cleanup_h_factors ? "cleanup_h_factors" : "cleanup_velocity_factors",
                  "needs a Cosmology section (h and a_begin)"));
  if (p.is_set("SPH", "initial_alpha")) ic.initial_alpha = p.get_double("SPH", "initial_alpha");
  return ic;
}

EquationOfState read_eos(const Parameters& p) {
  const double gamma = p.get_double("EoS", "gamma");
  if (p.get_string("EoS", "type") != "isothermal") return EquationOfState::ideal_gas(gamma);
  const double u = p.get_double("EoS", "isothermal_internal_energy");
  if (!(u > 0.0))
    throw InputError(p.message("EoS", "isothermal_internal_energy",
                               "must be > 0 for the isothermal equation of state"));
  return EquationOfState::isothermal(gamma, u);
}

// Scheme, kernel, EoS and every scheme's parameters (only the chosen scheme's are used).
SchemeChoice read_scheme(const Parameters& p) {
  SchemeChoice c;
  c.scheme = p.get_string("SPH", "scheme");
  c.kernel = p.get_string("SPH", "kernel");
  c.eos = read_eos(p);
  // SWIFT's C: dt = 2 gamma_K C h / v_sig = 2 C H / v_sig; the schemes take 2 C (their
  // dt = C_CFL H / v_sig, physics.md 7.2).
  const double cfl = 2.0 * p.get_double("SPH", "CFL_condition");
  const bool balsara = p.get_bool("SPH", "balsara");
  const double beta = p.get_double("SPH", "viscosity_beta");
  // Switch bounds: the schema's defaults are SPHS's; classic/OSPH keep their own
  // (Morris & Monaghan) defaults unless the keys are given.
  auto set_if = [&](const char* key, double& target) {
    if (p.is_set("SPH", key)) target = p.get_double("SPH", key);
  };
  c.classic.cfl = cfl;
  c.classic.balsara = balsara;
  c.classic.beta = beta;
  c.classic.alpha = p.get_double("SPH", "viscosity_alpha");
  c.classic.time_dependent_alpha = p.get_bool("SPH", "time_dependent_alpha");
  set_if("alpha_min", c.classic.alpha_min);
  set_if("alpha_max", c.classic.alpha_max);
  c.osph.cfl = cfl;
  c.osph.balsara = balsara;
  c.osph.beta = beta;
  c.osph.alpha = c.classic.alpha;
  c.osph.time_dependent_alpha = c.classic.time_dependent_alpha;
  c.osph.alpha_min = c.classic.alpha_min;
  c.osph.alpha_max = c.classic.alpha_max;
  c.sphs.cfl = cfl;
  c.sphs.balsara = balsara;
  c.sphs.beta = beta;
  c.sphs.alpha_min = p.get_double("SPH", "alpha_min");
  c.sphs.alpha_max = p.get_double("SPH", "alpha_max");
  c.sphs.alpha_min_balsara = p.get_bool("SPH", "alpha_min_balsara");
  c.sphs.noise = p.get_double("SPH", "alpha_noise");
  c.sphs.decay = p.get_double("SPH", "alpha_decay");
  c.sphs.entropy_dissipation = p.get_bool("SPH", "conductivity");
  c.sphs.energy_consistent = p.get_string("SPH", "thermal_equation") == "energy_consistent";
  c.sphs.mass_dissipation = p.get_bool("SPH", "mass_dissipation");
  const std::string frame = p.get_string("SPH", "mass_dissipation_frame");
  c.sphs.mass_dissipation_frame = frame == "pair_mean"  ? MassDissipationFrame::pair_mean
                                  : frame == "particle" ? MassDissipationFrame::particle
                                                        : MassDissipationFrame::donor_cell;
  c.sphs.max_mass_change = p.get_double("SPH", "max_mass_change");
  c.sphs.density_self_correction = p.get_bool("SPH", "density_self_correction");
  c.sphs.weighted_density = p.get_bool("SPH", "weighted_density");
  const std::string force = p.get_string("SPH", "pressure_force");
  c.sphs.pressure_force = force == "osph"              ? PressureForce::osph
                          : force == "grad_h"          ? PressureForce::grad_h
                          : force == "blended"         ? PressureForce::blended
                          : force == "osph_normalised" ? PressureForce::osph_normalised
                                                       : PressureForce::automatic;
  if (!find_kernel(c.kernel))
    throw InputError(p.message("SPH", "kernel", "unknown kernel (one of " + kernel_names() + ")"));
  return c;
}

// Threads: --threads (or SPHS_THREADS through the command line), else
// Scheduler:threads, else SPHS_THREADS, else all cores (0).
int read_threads(const Parameters& p, const RunOptions& o) {
  if (o.threads > 0) return o.threads;
  const long long t = p.get_int("Scheduler", "threads");
  if (t > 0) return static_cast<int>(t);
  if (const char* env = std::getenv("SPHS_THREADS")) {
    const int e = std::atoi(env);
    if (e > 0) return e;
  }
  return 0;
}

// Everything but N_H (smoothing.neighbours), the bounds on H and, unless given, time_begin.
EngineSettings read_engine(const Parameters& p, const RunOptions& o) {
  EngineSettings e;
  e.space.cell_split_size = static_cast<int>(p.get_int("Scheduler", "cell_split_size"));
  e.smoothing.tolerance = p.get_double("SPH", "h_tolerance");
  e.smoothing.max_iterations = static_cast<int>(p.get_int("SPH", "max_ghost_iterations"));
  const char* T = "TimeIntegration";
  e.time.time_begin = p.get_double(T, "time_begin");
  if (p.is_set(T, "time_end")) e.time.time_end = p.get_double(T, "time_end");
  e.time.dt_min = p.get_double(T, "dt_min");
  e.time.dt_max = p.get_double(T, "dt_max");
  e.time.limiter = p.get_bool(T, "limiter");
  e.time.acceleration_criterion = p.get_double("SPH", "acceleration_criterion");
  e.time.limiter_factor = static_cast<double>(p.get_int(T, "limiter_factor"));
  e.time.velocity_damping_time = p.get_double(T, "velocity_damping_time");
  e.time.conservative_pairs = p.get_bool(T, "conservative_pairs");
  e.time.max_dt_rms_factor = p.get_double(T, "max_dt_RMS_factor");
  e.threads = read_threads(p, o);
  e.drift_all = o.drift_all;
  return e;
}

GravitySettings read_gravity(const Parameters& p, const UnitSystem& units) {
  const char* G = "Gravity";
  GravitySettings g;
  g.enabled = true;
  g.newton_G = PhysicalConstants::in_units(units).newton_G;
  g.eta = p.get_double(G, "eta");
  g.mac = p.get_string(G, "MAC") == "geometric" ? MultipoleAcceptance::geometric
                                                : MultipoleAcceptance::adaptive;
  g.theta_cr = p.get_double(G, "theta_cr");
  g.epsilon_fmm = p.get_double(G, "epsilon_fmm");
  g.multipole_order = static_cast<int>(p.get_int(G, "multipole_order"));
  g.comoving_dm_softening = p.get_double(G, "comoving_DM_softening");
  g.max_physical_dm_softening = p.get_double(G, "max_physical_DM_softening");
  g.comoving_baryon_softening = p.get_double(G, "comoving_baryon_softening");
  g.max_physical_baryon_softening = p.get_double(G, "max_physical_baryon_softening");
  g.mesh_side_length = static_cast<int>(p.get_int(G, "mesh_side_length"));
  g.a_smooth = p.get_double(G, "a_smooth");
  g.r_cut_max = p.get_double(G, "r_cut_max");
  g.r_cut_min = p.get_double(G, "r_cut_min");
  g.rebuild_frequency = p.get_double(G, "rebuild_frequency");
  if (!(g.r_cut_min < g.r_cut_max))
    throw InputError(p.message(G, "r_cut_min", "must be smaller than Gravity:r_cut_max"));
  return g;
}

// Radiative cooling (docs/cooling.md): the model in cgs and the run's units in cgs.
CoolingSettings read_cooling(const Parameters& p, const UnitSystem& units) {
  const char* C = "Cooling";
  CoolingSettings c;
  cooling::CoolingParameters& m = c.physics;
  const std::string model = p.get_string(C, "model");
  m.model = model == "constant_lambda"  ? cooling::Model::constant_lambda
            : model == "primordial_cie" ? cooling::Model::primordial_cie
                                        : cooling::Model::none;
  if (m.model == cooling::Model::none) return c;
  if (p.get_string("EoS", "type") != "ideal_gas")
    throw InputError(p.message(C, "model", "cooling needs EoS:type ideal_gas"));
  m.hydrogen_mass_fraction = p.get_double(C, "H_mass_fraction");
  m.minimum_temperature = p.get_double(C, "minimum_temperature");
  m.lambda_nH2 = p.get_double(C, "lambda_nH2_cgs");
  if (m.model == cooling::Model::constant_lambda && !p.is_set(C, "lambda_nH2_cgs"))
    throw InputError(p.message(C, "model", "constant_lambda needs Cooling:lambda_nH2_cgs"));
  m.gamma = p.get_double("EoS", "gamma");
  m.constants = cooling_cgs_constants();
  c.cooling_tstep_mult = p.get_double(C, "cooling_tstep_mult");
  c.density_in_cgs = units.density();
  c.specific_energy_in_cgs = units.specific_energy();
  c.time_in_cgs = units.time();
  c.entropy_in_cgs = units.entropy(m.gamma);
  return c;
}

// The background of a comoving run and its time integrals (the hydro kick's for the
// run's gamma); one line naming the key for parameters that describe no usable universe.
CosmologySettings read_cosmology(const Parameters& p, const UnitSystem& units, double gamma) {
  const cosmology::CosmologyParameters c = cosmology_parameters(p);
  const std::vector<std::string> errors = cosmology::parameter_errors(c);
  if (!errors.empty()) throw InputError(p.file().string() + ": " + errors.front());
  const double H0 = cosmology::hubble_constant(c.h, 1e6 * cgs::parsec, units.time());
  CosmologySettings s;
  s.model = std::make_shared<const cosmology::Cosmology>(c, H0, gamma);
  return s;
}

SnapshotSettings read_snapshots(const Parameters& p) {
  const char* S = "Snapshots";
  SnapshotSettings s;
  s.enable = p.get_bool(S, "enable");
  s.subdir = p.get_string(S, "subdir");
  if (s.subdir.empty()) s.subdir = ".";  // SWIFT's default: the working directory
  s.basename = p.get_string(S, "basename");
  s.time_first = p.get_double(S, "time_first");
  s.scale_factor_first = p.get_double(S, "scale_factor_first");
  s.delta_time = p.get_double(S, "delta_time");
  s.output_list = p.get_doubles(S, "output_times");
  if (p.get_bool(S, "output_list_on")) {
    if (!s.output_list.empty())
      throw InputError(p.message(S, "output_list_on",
                                 "give either Snapshots:output_times or an output_list file"));
    std::filesystem::path file(p.get_string(S, "output_list"));
    if (file.empty())
      throw InputError(p.message(S, "output_list", "output_list_on needs a file name here"));
    if (file.is_relative()) file = p.file().parent_path() / file;
    s.output_list = read_output_list(file, p.ref(S, "output_list"));
    if (s.output_list.empty())
      throw InputError(p.message(S, "output_list", file.string() + " holds no times"));
  }
  s.map = p.get_bool(S, "map");
  s.subdir_key = p.ref(S, "subdir");
  return s;
}

StatisticsSettings read_statistics(const Parameters& p) {
  StatisticsSettings s;
  s.delta_time = p.get_double("Statistics", "delta_time");
  s.scale_factor_first = p.get_double("Statistics", "scale_factor_first");
  s.file_name = p.get_string("Statistics", "file_name");
  s.file_name_key = p.ref("Statistics", "file_name");
  return s;
}

RestartSettings read_restarts(const Parameters& p) {
  RestartSettings r;
  r.enable = p.get_bool("Restarts", "enable");
  r.subdir = p.get_string("Restarts", "subdir");
  r.basename = p.get_string("Restarts", "basename");
  r.delta_hours = p.get_double("Restarts", "delta_hours");
  r.subdir_key = p.ref("Restarts", "subdir");
  return r;
}

// A static external potential (docs/external-potentials.md): SWIFT's sections, at most
// one of them; G (and H_0 for the halo definitions) in the internal units.
ExternalPotentialSettings read_external_potential(const Parameters& p, const UnitSystem& units) {
  ExternalPotentialSettings e;
  const char* found = nullptr;
  for (const char* s : {"IsothermalPotential", "HernquistPotential", "NFWPotential"}) {
    if (!p.has_section(s)) continue;
    if (found)
      throw InputError(
          p.message(s, "position",
                    std::string("one external potential per run (") + found + " is given too)"));
    found = s;
  }
  if (!found) return e;
  if (p.has_section("Cosmology"))
    throw InputError(
        p.message(found, "position", "external potentials need a non-comoving run (no Cosmology)"));
  const std::string S = found;
  e.section = found;
  potentials::ExternalPotential& m = e.physics;
  const double G = PhysicalConstants::in_units(units).newton_G;
  // H_0 = h x 100 km/s/Mpc in internal units (SWIFT: h const_reduced_hubble).
  const auto hubble = [&](double h) {
    return cosmology::hubble_constant(h, 1e6 * cgs::parsec, units.time());
  };
  e.relative_to_box_centre = p.get_int(S, "useabspos") == 0;
  const std::vector<double> x = p.get_doubles(S, "position");
  for (int d = 0; d < 3; ++d) m.centre[d] = x[static_cast<std::size_t>(d)];
  m.epsilon = p.get_double(S, "epsilon");
  m.timestep_mult = p.get_double(S, "timestep_mult");
  const auto need = [&](const char* key) {
    if (!(p.get_double(S, key) > 0.0)) throw InputError(p.message(S, key, "must be > 0 here"));
    return p.get_double(S, key);
  };
  if (S == "IsothermalPotential") {
    m.model = potentials::Model::isothermal;
    m.vrot = p.get_double(S, "vrot");
  } else if (S == "HernquistPotential") {
    m.model = potentials::Model::hernquist;
    if (p.get_int(S, "idealizeddisk") == 0) {
      m.gm = G * need("mass");
      m.scale_length = need("scalelength");
    } else {
      // SWIFT's idealised disk (src/potential/hernquist/potential.h): the Hernquist halo
      // of the NFW halo (M200, c), minus the disk and the bulge. Halo of 200 times the
      // critical density 3 H_0^2 / (8 pi G): G M_200 = 100 H_0^2 R_200^3, V_200^2 =
      // G M_200 / R_200, so V_200 = 10 H_0 R_200.
      const double H0 = hubble(need("h"));
      double M200 = p.get_double(S, "M200"), V200 = p.get_double(S, "V200");
      double R200 = p.get_double(S, "R200");
      if (M200 > 0.0) {
        V200 = std::cbrt(10.0 * M200 * G * H0);
        R200 = V200 / (10.0 * H0);
      } else if (V200 > 0.0) {
        M200 = V200 * V200 * V200 / (10.0 * G * H0);
        R200 = V200 / (10.0 * H0);
      } else if (R200 > 0.0) {
        V200 = 10.0 * H0 * R200;
        M200 = V200 * V200 * V200 / (10.0 * G * H0);
      } else {
        throw InputError(p.message(S, "idealizeddisk", "1 needs one of M200, V200, R200 > 0"));
      }
      // The Hernquist halo with the NFW halo's mass within R_200 and its inner density
      // (rho -> M / (2 pi a^2 r) = rho_0 r_s / r): a / (R_200 + a) = sqrt(b),
      // b = 2 f(c) / c^2, i.e. a = R_200 (b + sqrt b) / (1 - b): the matching of
      // Springel, Di Matteo & Hernquist 2005 (MNRAS 361, 776; a = r_s sqrt(2 f(c)), their
      // Hernquist halo of total mass M_200) solved for M(<R_200) = M_200, as SWIFT does.
      const double c = need("concentration");
      const double b = 2.0 / (c * c) * potentials::nfw_mass_profile(c);
      m.scale_length = R200 * (b + std::sqrt(b)) / (1.0 - b);
      const double total = (R200 + m.scale_length) * (R200 + m.scale_length) / (R200 * R200) * M200;
      const double halo =
          total - M200 * (p.get_double(S, "diskfraction") + p.get_double(S, "bulgefraction"));
      if (!(halo > 0.0))
        throw InputError(p.message(S, "diskfraction", "leaves no mass in the halo"));
      m.gm = G * halo;
    }
  } else {
    const potentials::ExternalPotential halo =
        potentials::nfw_halo(G, hubble(p.get_double(S, "h")), p.get_double(S, "M_200"),
                             p.get_double(S, "concentration"), m.epsilon);
    m.model = halo.model;
    m.gm = halo.gm;
    m.concentration = halo.concentration;
    m.scale_length = halo.scale_length;
  }
  return e;
}

}  // namespace

RunSettings read_run_settings(const Parameters& p, const RunOptions& o) {
  RunSettings s;
  s.parameter_file = p.file();
  s.units = read_units(p);
  s.ic = read_initial_conditions(p);
  s.scheme = read_scheme(p);
  if (s.ic.dimension > 0) s.scheme.dimension = s.ic.dimension;
  s.neighbours.neighbours = p.get_double("SPH", "neighbours");
  s.neighbours.resolution_eta = p.get_double("SPH", "resolution_eta");
  s.engine = read_engine(p, o);
  if (p.has_section("Gravity")) s.engine.gravity = read_gravity(p, s.units);
  if (p.has_section("Cooling")) s.engine.cooling = read_cooling(p, s.units);
  s.engine.external_potential = read_external_potential(p, s.units);
  if (p.has_section("Cosmology")) {
    if (s.scheme.eos.kind == EquationOfState::Kind::isothermal)
      throw InputError(
          p.message("EoS", "type", "a comoving run needs the ideal gas, not isothermal"));
    s.engine.cosmology = read_cosmology(p, s.units, s.scheme.eos.gamma);
    // The time line is a_begin to a_end (TimeIntegration:time_begin, time_end unused).
    s.engine.time.time_begin = s.engine.cosmology.model->time_begin();
    s.engine.time.time_end = s.engine.cosmology.model->time_end();
  }
  const char* T = "TimeIntegration";
  s.time_keys = {p.is_set(T, "time_begin") || p.has_section("Cosmology"), p.ref(T, "time_end"),
                 p.ref(T, "dt_min"), p.ref(T, "dt_max")};
  s.time_bins_from_run_length = p.get_string(T, "time_bins") == "run_length";
  s.smoothing_bounds = {p.get_double("SPH", "h_min"), p.get_double("SPH", "h_max")};
  s.snapshots = read_snapshots(p);
  s.statistics = read_statistics(p);
  s.restarts = read_restarts(p);
  s.profile.file = !o.profile_file.empty() ? o.profile_file : p.get_string("Scheduler", "profile");
  s.profile.key = p.ref("Scheduler", "profile");
  const char* DD = "DomainDecomposition";
  s.decomposition = {p.get_string(DD, "initial_type"), p.get_string(DD, "repartition_type"),
                     p.get_double(DD, "trigger"), p.get_double(DD, "minfrac"),
                     p.ref(DD, "initial_type")};
  if (o.max_steps)
    s.max_steps = *o.max_steps;
  else if (p.get_int(T, "max_steps") > 0)
    s.max_steps = p.get_int(T, "max_steps");
  return s;
}

}  // namespace sphs

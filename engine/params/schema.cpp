// The built-in parameter table (contracts.md "Parameters"). One row per key,
// sorted by section; other parts of the code append rows (keep the section order).
// Names and defaults follow SWIFT's parameter files where a counterpart exists.
#include "params/schema.hpp"

#include "hydro/scheme_registry.hpp"
#include "kernels/kernel_list.hpp"

namespace sphs {

std::vector<SectionSpec> builtin_sections() {
  return {
      {"MetaData", "A name for the run, written into the snapshots (SWIFT's section)", true},
      {"InternalUnitSystem", "Internal units as cgs factors (SWIFT convention)", false},
      {"InitialConditions",
       "Initial conditions from an HDF5 file in the GADGET/SWIFT layout (or use Scene)", true},
      {"Scene",
       "Initial conditions from a built-in generator selected by Scene:name; the keys beyond "
       "the common ones depend on the scene",
       true},
      {"SPH", "Hydrodynamics scheme, kernel, neighbour number and dissipation switches", false},
      {"EoS", "Equation of state", false},
      {"TimeIntegration", "Time line: begin, end, step bounds, limiter", false},
      {"Gravity",
       "Self-gravity of gas and dark matter: a fast multipole tree, with a particle mesh for "
       "the long range in periodic boxes; a run has self-gravity exactly when this section is "
       "present",
       true},
      {"Cosmology",
       "A comoving run in an expanding background (SWIFT's keys): the time line runs in ln a "
       "from a_begin to a_end; a run is comoving exactly when this section is present",
       true},
      {"Cooling",
       "Radiative cooling of the gas (docs/cooling.md): constant Lambda / n_H^2 or primordial "
       "H/He in collisional ionisation equilibrium, integrated exactly over each step; a run "
       "cools exactly when this section is present with a model other than none",
       true},
      {"Snapshots", "HDF5 snapshots with an XDMF sidecar", false},
      {"Statistics", "Global conservation diagnostics written to a text file", false},
      {"Scheduler", "Threads, cell splitting, task profiling", false},
      {"DomainDecomposition",
       "The assignment of the top-level cells to the ranks of a run under mpirun (SWIFT's "
       "keys; sphs decompose PARAMS --ranks N shows it)",
       true},
      {"Restarts",
       "Checkpoints for continuing a run bitwise identically (sphs run PARAMS --restart DIR; "
       "README \"Restarts\"). A restart may change TimeIntegration:time_end, max_steps and "
       "dt_min, Scheduler:threads and profile, and the Snapshots, Statistics and Restarts "
       "sections; any other parameter must be as in the checkpoint",
       false},
  };
}

std::vector<ParameterSpec> builtin_parameters() {
  std::vector<std::string> kernels;  // physics/kernels/kernel_registry.hpp
  for (const KernelDescriptor& k : kernel_table) kernels.emplace_back(k.name);
  const std::string U = "InternalUnitSystem";
  const std::string IC = "InitialConditions";
  const std::string T = "TimeIntegration";
  return {
      // --- MetaData ---------------------------------------------------------------
      string_key("MetaData", "run_name", "", "name of the run, written as Header/RunName"),

      // --- InternalUnitSystem -------------------------------------------------
      real_key(U, "UnitMass_in_cgs", 1.0, "g", "internal mass unit").greater_than(0),
      real_key(U, "UnitLength_in_cgs", 1.0, "cm", "internal length unit").greater_than(0),
      real_key(U, "UnitVelocity_in_cgs", 1.0, "cm/s",
               "internal velocity unit (time unit = length / velocity)")
          .greater_than(0),
      real_key(U, "UnitCurrent_in_cgs", 1.0, "A", "internal current unit").greater_than(0),
      real_key(U, "UnitTemp_in_cgs", 1.0, "K", "internal temperature unit").greater_than(0),

      // --- InitialConditions ----------------------------------------------------
      string_key(IC, "file_name", "",
                 "HDF5 initial-condition file, relative to the parameter file's folder "
                 "(exactly one of this and Scene:name)"),
      bool_key(IC, "periodic", true, "periodic boundary conditions in every direction"),
      reals_key(IC, "box_size", {}, "internal length",
                "box side lengths (1 to 3 values); empty = the file's Header/BoxSize")
          .greater_than(0)
          .items(0, 3),
      int_key(IC, "dimension", 0, "1, 2 or 3; 0 = the file's Header/Dimension")
          .at_least(0)
          .at_most(3),
      reals_key(IC, "shift", {}, "internal length",
                "displacement added to every position on reading; empty = none")
          .items(0, 3),
      bool_key(IC, "cleanup_h_factors", false,
               "comoving runs: the file's lengths and masses carry h^-1 (GADGET's Mpc/h, "
               "Msun/h): divide them by Cosmology:h on reading (SWIFT's key)"),
      bool_key(IC, "cleanup_velocity_factors", false,
               "comoving runs: the file's velocities are GADGET's u = v / sqrt(a): multiply "
               "them by sqrt(a_begin) on reading (SWIFT's key)"),

      // --- Scene (keys common to every scene; scenes register their own) --------
      required_key("Scene", "name", ParameterType::string, "",
                   "built-in initial-condition generator (see the per-scene tables)"),
      int_key("Scene", "dimension", 3, "number of spatial dimensions").at_least(1).at_most(3),
      int_key("Scene", "particles_per_side", 32, "lattice particles along each box side")
          .at_least(1),

      // --- SPH -----------------------------------------------------------------
      string_key("SPH", "scheme", "sphs",
                 "classic (GADGET-2 density-entropy SPH), osph (Read et al. 2010) or sphs "
                 "(Read & Hayfield 2012)")
          .one_of(std::vector<std::string>(std::begin(scheme_names), std::end(scheme_names))),
      string_key("SPH", "kernel", "hoct4", "smoothing kernel").one_of(kernels),
      real_key("SPH", "neighbours", 0, "",
               "weighted neighbour number inside the support; 0 = the kernel's recommended value")
          .at_least(0),
      real_key("SPH", "resolution_eta", 0, "",
               "eta = h (rho/m)^(1/D) instead of neighbours; 0 = use neighbours")
          .at_least(0),
      // SWIFT's meanings: C of dt = 2 gamma_K C h / v_sig = 2 C H / v_sig, and the
      // smoothing length h = H / gamma_K (docs/physics-decisions.md, Courant factor).
      real_key("SPH", "CFL_condition", 0.1, "",
               "Courant factor as SWIFT's: dt = 2 gamma_K C h / v_sig = 2 C H / v_sig")
          .greater_than(0)
          .at_most(0.5),
      real_key("SPH", "h_tolerance", 1e-4, "",
               "relative tolerance on the smoothing length in its Newton-Raphson solver")
          .greater_than(0)
          .less_than(1),
      real_key("SPH", "h_min", 0, "internal length",
               "smallest smoothing length h = H / gamma_K (SWIFT's h); 0 = none")
          .at_least(0),
      real_key("SPH", "h_max", 0, "internal length",
               "largest smoothing length h = H / gamma_K (SWIFT's h); 0 = none")
          .at_least(0),
      int_key("SPH", "max_ghost_iterations", 30,
              "smoothing-length iterations before the run stops with an error")
          .at_least(1),
      real_key("SPH", "initial_alpha", 0.0, "",
               "initial viscosity alpha of every particle (switch schemes osph and sphs)")
          .at_least(0),
      // The defaults are SPHS's (SphsParameters, decision 11.7), so that the parameter record
      // of an SPHS run shows the bounds it used; classic and OSPH keep their own (0.1, 2)
      // unless the keys are given.
      real_key("SPH", "alpha_max", 1.0, "",
               "upper bound of the viscosity switch (classic/osph: 2 unless given)")
          .at_least(0),
      real_key("SPH", "alpha_min", 0.2, "",
               "lower bound of the viscosity switch (classic/osph: 0.1 unless given)")
          .at_least(0),
      bool_key("SPH", "alpha_min_balsara", true,
               "SPHS: scale the floor alpha_min of the viscosity and entropy dissipation by the "
               "Balsara factor (decision 11.17)"),
      real_key("SPH", "alpha_noise", 0.05, "",
               "n_s, noise term of the SPHS switch (Read & Hayfield 2012 eq. 21)")
          .at_least(0),
      real_key("SPH", "alpha_decay", 1.0, "", "decay constant C of the switch: tau = H / (C v_max)")
          .greater_than(0),
      bool_key("SPH", "balsara", true, "Balsara (1995) shear limiter on the viscosity"),
      real_key("SPH", "viscosity_beta", 3.0, "",
               "beta of the artificial viscosity (beta = 2 alpha for Monaghan 1997)")
          .at_least(0),
      real_key("SPH", "viscosity_alpha", 0.8, "", "constant viscosity alpha of the classic scheme")
          .at_least(0),
      bool_key("SPH", "time_dependent_alpha", false,
               "classic scheme: Morris & Monaghan (1997) time-dependent alpha"),
      bool_key("SPH", "conductivity", true, "entropy (thermal energy) dissipation"),
      string_key("SPH", "thermal_equation", "energy_consistent",
                 "SPHS: entropy = dA/dt from dissipation only (as published; total energy "
                 "conserved to truncation error only: -9% in the 2D Sedov blast); "
                 "energy_consistent = plus the term that makes the OSPH force conserve total "
                 "energy (physics.md 4.1, docs/physics-decisions.md 11.4)")
          .one_of({"entropy", "energy_consistent"}),
      bool_key("SPH", "density_self_correction", true,
               "SPHS: subtract eps m W(0,H) from the density, eps making a cubic lattice exact "
               "(removes HOCT4's 0.75-3.3% density bias)"),
      bool_key("SPH", "mass_dissipation", true,
               "SPHS multimass dissipation (Read & Hayfield 2012 eq. 36)"),
      string_key("SPH", "mass_dissipation_frame", "donor_cell",
                 "SPHS: velocity and specific energy carried by the exchanged mass: "
                 "donor_cell = the donor's own (upwind; conservative, Galilean invariant, "
                 "keeps u > 0); pair_mean = the pair's mean; particle = the paper's eqs. "
                 "39-40 (frame-dependent) (docs/physics-decisions.md 11.12, 11.16)")
          .one_of({"donor_cell", "pair_mean", "particle"}),
      real_key("SPH", "max_mass_change", 0.1, "",
               "SPHS: time-step criterion dt <= f m / |dm/dt| (mass dissipation changes no "
               "particle's mass by more than the fraction f per step); 0 = off")
          .at_least(0),
      bool_key("SPH", "weighted_density", false,
               "SPHS: OSPH's entropy-weighted density (physics.md 3.4) instead of the standard "
               "one (decision 11.1); implies pressure_force osph"),
      string_key("SPH", "pressure_force", "auto",
                 "SPHS: auto = blended in 1D, osph in 2D and 3D; osph_normalised "
                 "= the OSPH force (physics.md 4.1) scaled by the grad-h factor 1/Omega; "
                 "blended = that where the pressure is smooth, the grad-h force (physics.md "
                 "4.2) across pressure jumps; grad_h = the grad-h force alone; osph = the "
                 "OSPH force as published (docs/physics-decisions.md \"SPHS pressure force\")")
          .one_of({"auto", "osph_normalised", "blended", "grad_h", "osph"}),
      real_key("SPH", "acceleration_criterion", 0, "",
               "time-step criterion dt = C sqrt(H/|a|); 0 = off")
          .at_least(0),

      // --- EoS -----------------------------------------------------------------
      string_key("EoS", "type", "ideal_gas", "equation of state")
          .one_of({"ideal_gas", "isothermal"}),
      real_key("EoS", "gamma", 5.0 / 3.0, "", "adiabatic index of the ideal gas").greater_than(1),
      real_key("EoS", "isothermal_internal_energy", 0, "internal energy / internal mass",
               "specific internal energy of the isothermal EoS (required > 0 there)")
          .at_least(0),

      // --- TimeIntegration -------------------------------------------------------
      real_key(T, "time_begin", 0, "internal time", "start time of the simulation"),
      required_key(T, "time_end", ParameterType::real, "internal time",
                   "end time of the simulation (comoving runs: Cosmology:a_end instead)")
          .unless_section("Cosmology"),
      real_key(T, "dt_min", 1e-10, "internal time",
               "smallest allowed step; a smaller required step stops the run")
          .greater_than(0),
      real_key(T, "dt_max", 1e-2, "internal time", "largest step").greater_than(0),
      string_key(T, "time_bins", "run_length",
                 "the power-of-two steps: run_length = (time_end - time_begin) / 2^k, the longest "
                 "at most dt_max (SWIFT, GADGET); dt_max = dt_max / 2^k, the last step cut at "
                 "time_end")
          .one_of({"run_length", "dt_max"}),
      bool_key(T, "limiter", true, "Saitoh & Makino (2009) time-step limiter"),
      int_key(T, "limiter_factor", 4, "largest allowed ratio of neighbouring particles' time steps")
          .at_least(2),
      bool_key(T, "conservative_pairs", false,
               "integrate each pair on the shorter of its particles' steps: momentum and mass "
               "conserved to round-off with individual time steps (an extra reaction loop)"),
      int_key(T, "max_steps", 0, "stop after this many steps; 0 = no limit").at_least(0),
      real_key(T, "max_dt_RMS_factor", 0.25, "",
               "comoving runs: no step longer than this factor times the time a particle "
               "with the RMS velocity takes to cross the mean separation (SWIFT's)")
          .greater_than(0),
      real_key(T, "velocity_damping_time", 0, "internal time",
               "tau of a velocity damping v <- v exp(-dt/tau) in every kick (glass "
               "relaxation); 0 = off")
          .at_least(0),

      // --- Snapshots --------------------------------------------------------------
      bool_key("Snapshots", "enable", true, "write snapshots"),
      string_key("Snapshots", "basename", "snapshot",
                 "file name prefix: <subdir>/<basename>_NNNN.hdf5"),
      string_key("Snapshots", "subdir", "",
                 "output folder, relative to the working directory; empty = the working "
                 "directory (SWIFT's default)"),
      real_key("Snapshots", "time_first", 0, "internal time", "time of the first snapshot"),
      real_key("Snapshots", "scale_factor_first", 0, "",
               "comoving runs: scale factor of the first snapshot (0: Cosmology:a_begin); "
               "delta_time is then the ratio of successive scale factors")
          .at_least(0),
      real_key("Snapshots", "delta_time", 0, "internal time",
               "interval between snapshots; 0 = only the first and the last")
          .at_least(0),
      reals_key("Snapshots", "output_times", {}, "internal time",
                "explicit snapshot times; when given, replace time_first and delta_time"),
      bool_key("Snapshots", "output_list_on", false,
               "take the snapshot times from the file Snapshots:output_list (SWIFT)"),
      string_key("Snapshots", "output_list", "",
                 "file of snapshot times, SWIFT's format: a first line '# Time', then one time "
                 "per line; relative to the parameter file's folder"),
      bool_key("Snapshots", "map", false,
               "2D and 3D runs: a density map <snapshot>.png beside each snapshot (column "
               "density along z in 3D), drawn by scripts/sphs_map.py with /usr/bin/python3 and "
               "matplotlib; when it cannot be drawn, one warning and no more maps"),

      // --- Statistics -------------------------------------------------------------
      real_key("Statistics", "delta_time", 0, "internal time",
               "interval between statistics lines; 0 = every step (comoving runs: the ratio "
               "of successive scale factors, > 1)")
          .at_least(0),
      real_key("Statistics", "scale_factor_first", 0, "",
               "comoving runs: scale factor of the first statistics line (0: Cosmology:a_begin)")
          .at_least(0),
      string_key("Statistics", "file_name", "statistics.txt",
                 "statistics file, relative to the working directory"),

      // --- Scheduler ---------------------------------------------------------------
      int_key("Scheduler", "threads", 0, "worker threads; 0 = SPHS_THREADS or all cores")
          .at_least(0),
      int_key("Scheduler", "cell_split_size", 400,
              "a cell with more particles is split into octants")
          .at_least(1),
      string_key("Scheduler", "profile", "",
                 "CSV file of per-task timings (as --profile); empty = none"),

      // --- Restarts -----------------------------------------------------------------
      bool_key("Restarts", "enable", false,
               "write checkpoints every delta_hours of wall-clock time and when the run stops "
               "at --steps / TimeIntegration:max_steps (SIGINT/SIGTERM write one in any case)"),
      string_key("Restarts", "subdir", "restart",
                 "checkpoint folder (continue with sphs run PARAMS --restart FOLDER)"),
      real_key("Restarts", "delta_hours", 1.0, "hours", "wall-clock interval between checkpoints")
          .greater_than(0),
      string_key("Restarts", "basename", "sphs",
                 "checkpoint file <subdir>/<basename>.rst; the one before is kept as "
                 "<basename>.rst.prev"),
  };
}

}  // namespace sphs

# sphs parameters: every key of every section with its default value, its unit and a one-line
# comment (type, allowed range [unit]: description).
#
# Generated from the parameter schema by `sphs check --print-defaults` (CMake target
# parameters_defaults); do not edit by hand. docs/parameters.md has the same as tables.
# Units "internal ..." are those of InternalUnitSystem.
#
# A valid run as it stands (sphs check params/defaults.yml): the initial conditions come from the
# built-in scene uniform_box (Scene:name), and TimeIntegration:time_end, which has no default, is
# set to 1. Commented out: the InitialConditions section (an HDF5 file instead of a scene; give
# exactly one of them) and the keys of each scene.

# MetaData: A name for the run, written into the snapshots (SWIFT's section) (optional section, not
# used by this file)
# MetaData:
#   run_name: ""  # string: name of the run, written as Header/RunName

# InternalUnitSystem: Internal units as cgs factors (SWIFT convention)
InternalUnitSystem:
  UnitMass_in_cgs: 1      # real > 0 [g]: internal mass unit
  UnitLength_in_cgs: 1    # real > 0 [cm]: internal length unit
  UnitVelocity_in_cgs: 1  # real > 0 [cm/s]: internal velocity unit (time unit = length / velocity)
  UnitCurrent_in_cgs: 1   # real > 0 [A]: internal current unit
  UnitTemp_in_cgs: 1      # real > 0 [K]: internal temperature unit

# InitialConditions: Initial conditions from an HDF5 file in the GADGET/SWIFT layout (or use Scene)
# (optional section, not used by this file: give it instead of Scene)
# InitialConditions:
#   file_name: ""                    # string: HDF5 initial-condition file, relative to the parameter file's folder (exactly one of this and Scene:name)
#   periodic: true                   # bool: periodic boundary conditions in every direction
#   box_size: []                     # list of reals, each > 0, 0 to 3 values [internal length]: box side lengths (1 to 3 values); empty = the file's Header/BoxSize
#   dimension: 0                     # integer in [0, 3]: 1, 2 or 3; 0 = the file's Header/Dimension
#   shift: []                        # list of reals, 0 to 3 values [internal length]: displacement added to every position on reading; empty = none
#   cleanup_h_factors: false         # bool: comoving runs: the file's lengths and masses carry h^-1 (GADGET's Mpc/h, Msun/h): divide them by Cosmology:h on reading (SWIFT's key)
#   cleanup_velocity_factors: false  # bool: comoving runs: the file's velocities are GADGET's u = v / sqrt(a): multiply them by sqrt(a_begin) on reading (SWIFT's key)

# Scene: Initial conditions from a built-in generator selected by Scene:name; the keys beyond the
# common ones depend on the scene (optional section: this file's initial conditions)
Scene:
  name: uniform_box       # string, required (no default: this file's value): built-in initial-condition generator (see the per-scene tables)
  dimension: 3            # integer in [1, 3]: number of spatial dimensions
  particles_per_side: 32  # integer >= 1: lattice particles along each box side
  # The keys of each scene, valid only with that Scene:name:
  # --- blob_3d: Agertz et al. (2007) blob test: dense cloud in a Mach 2.7 wind
  # density_contrast: 10  # real >= 1: chi = rho_cloud / rho_wind
  # cloud_radius: 0.1     # real in (0, 0.5) [internal length]: cloud radius R_cl
  # wind_density: 1       # real > 0 [internal density]: wind density
  # pressure: 1           # real > 0 [internal pressure]: uniform pressure (cloud and wind)
  # wind_mach: 2.7        # real >= 0: wind Mach number with respect to the wind sound speed
  # tunnel_length: 3      # real > 0 [internal length]: box length along the wind (z); the cross-section is 1 x 1
  # cloud_z: 0.5          # real >= 0 [internal length]: z of the cloud centre
  # --- cold_collapse_3d: uniform cold sphere of dark matter: free fall in t_ff = (pi/2) sqrt(R^3/2GM)
  # particles: 5000  # integer >= 2: number of particles (equal masses)
  # mass: 1          # real > 0 [internal mass]: total mass M of the particles
  # box_size: 0      # real >= 0 [internal length]: side of the closed cubic box, the system at its centre; 0 = 10 radii
  # radius: 1        # real > 0 [internal length]: radius R of the sphere
  # virial_ratio: 0  # real in [0, 1): Q = 2K/|W| of the initial random velocities; 0 = at rest (a cold collapse)
  # seed: 1          # integer in [0, 1e+18]: seed of the random numbers (the same seed gives the same particles)
  # --- contact_2d: Square contact discontinuity in pressure equilibrium (Saitoh & Makino 2013)
  # density: 1                 # real > 0 [internal density]: density of the gas around the square
  # density_contrast: 1000     # real > 0: rho_square / rho_outside
  # pressure: 1                # real > 0 [internal pressure]: uniform pressure
  # square_size: 0.5           # real in (0, 1) [internal length]: side of the dense square centred at (0.5, 0.5)
  # spacing_ratio: 1           # real > 0: lattice spacing outside / inside the square (1: equal spacing, sqrt(contrast): equal masses)
  # scheme_equilibrium: false  # bool: true: entropies set at step 0 so that the scheme's own pressure is uniform (contact smeared over a kernel); false: A = P / rho^gamma of each phase (sharp)
  # --- cooling_halo: hot gas halo in hydrostatic equilibrium in a static NFW halo, rotating
  # particles: 20000      # integer >= 64: about this many gas particles (equal masses; the lattice inside the sphere)
  # gas_fraction: 0.1     # real in (0, 1]: gas density over the NFW density, f_b
  # gas_radius: 3         # real > 0 [R_200]: outer radius of the gas (beyond R_200 it holds the halo up, docs/cooling-halo.md)
  # spin_parameter: 0.04  # real >= 0: lambda' = J / (sqrt(2) M V_200 R_200) of the gas inside R_200 (Bullock et al. 2001)
  # box_size: 0           # real >= 0 [internal length]: side of the closed cubic box, the halo at its centre; 0 = 10 gas radii
  # glass_file: ""        # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1        # integer >= 1: copies of the glass along each side
  # --- cosmological_box: periodic box of cold dark matter (and gas with Omega_b > 0): Zel'dovich/2LPT lattice of a Gaussian field with the run's background (needs a Cosmology section)
  # box_size:                         # real > 0, required [internal length]: comoving side L of the periodic box (no h)
  # seed: 1                           # integer in [0, 1e+18]: seed of the random field (the same seed gives the same particles)
  # transfer_function: eisenstein_hu  # string: bbks (Bardeen et al. 1986) or eisenstein_hu (Eisenstein & Hu 1998, no wiggles)
  # bbks_shape: 0                     # real >= 0: BBKS shape Gamma; 0: Sugiyama's from Omega_m, Omega_b, h
  # sigma_8: 0.9                      # real > 0: rms linear density today in spheres of 8 Mpc/h
  # n_s: 1                            # real: primordial spectral index
  # second_order: true                # bool: add the second-order (2LPT) displacement
  # peak_height: 0                    # real >= 0: height nu (in sigma_R) of a peak imposed at the centre; 0: none
  # peak_radius: 0                    # real >= 0 [internal length]: Gaussian smoothing radius R of the peak
  # initial_temperature: 100          # real >= 0 [K]: temperature of the gas at a_begin (with Cosmology:Omega_b > 0)
  # hydrogen_mass_fraction: 0.76      # real in [0, 1]: X of the gas: mean molecular weight 4/(1+3X) below 1e4 K, 4/(8-5(1-X)) above
  # --- evrard_3d: Evrard (1988) collapse of a cold gas sphere, rho ~ 1/r
  # particles: 10000       # integer >= 8: about this many particles (equal masses; the lattice inside the sphere)
  # mass: 1                # real > 0 [internal mass]: total mass M of the particles
  # box_size: 0            # real >= 0 [internal length]: side of the closed cubic box, the system at its centre; 0 = 10 radii
  # radius: 1              # real > 0 [internal length]: radius R of the sphere
  # internal_energy: 0.05  # real >= 0 [G M / R]: specific internal energy u of every particle (Evrard 1988: 0.05)
  # glass_file: ""         # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1         # integer >= 1: copies of the glass along each side
  # --- glass: random start of a glass (relax it with strong damping, see README)
  # box_size: 1  # real > 0 [internal length]: side of the periodic box
  # density: 1   # real > 0 [internal density]: mean density
  # pressure: 1  # real > 0 [internal pressure]: uniform pressure (sets the sound speed of the relaxation)
  # seed: 1      # integer in [0, 1e+18]: seed of the random positions
  # --- gresho_2d: Gresho-Chan vortex in 2D (static rotating flow)
  # density: 1          # real > 0 [internal density]: uniform density
  # pressure_offset: 0  # real >= 0 [internal pressure]: constant P0 added to the pressure profile (SWIFT's option)
  # glass_file: ""      # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1      # integer >= 1: copies of the glass along each side
  # --- kelvin_helmholtz_2d: Kelvin-Helmholtz, McNally et al. (2012) smooth 1:2 set-up
  # outer_density: 1          # real > 0 [internal density]: density outside the stripe (y < 1/4 or y >= 3/4)
  # inner_density: 2          # real > 0 [internal density]: density of the stripe 1/4 <= y < 3/4
  # outer_velocity: 0.5       # real [internal velocity]: x-velocity outside the stripe
  # inner_velocity: -0.5      # real [internal velocity]: x-velocity of the stripe
  # pressure: 2.5             # real > 0 [internal pressure]: uniform pressure
  # transition_length: 0.025  # real >= 0 [internal length]: width L of the smooth transitions (0: sharp interfaces)
  # seed_amplitude: 0.01      # real [internal velocity]: amplitude of the seeded v_y = A sin(4 pi x)
  # equal_mass: true          # bool: true: equal masses, spacing ~ rho^(-1/2); false: equal spacing, masses ~ rho
  # --- kelvin_helmholtz_multimass_2d: Kelvin-Helmholtz 1:8 contrast, equal spacing, unequal masses (SPHS)
  # outer_density: 1      # real > 0 [internal density]: density outside the stripe (y < 1/4 or y >= 3/4)
  # inner_density: 8      # real > 0 [internal density]: density of the stripe 1/4 <= y < 3/4
  # outer_velocity: 0.5   # real [internal velocity]: x-velocity outside the stripe
  # inner_velocity: -0.5  # real [internal velocity]: x-velocity of the stripe
  # pressure: 2.5         # real > 0 [internal pressure]: uniform pressure
  # transition_length: 0  # real >= 0 [internal length]: width L of the smooth transitions (0: sharp interfaces)
  # seed_amplitude: 0.01  # real [internal velocity]: amplitude of the seeded v_y = A sin(4 pi x)
  # equal_mass: false     # bool: true: equal masses, spacing ~ rho^(-1/2); false: equal spacing, masses ~ rho
  # --- noh_1d: Noh implosion in 1D: two cold streams colliding at |v0|
  # density: 1       # real > 0 [internal density]: initial density rho0
  # speed: 1         # real > 0 [internal velocity]: inflow speed (magnitude of v0)
  # pressure: 1e-06  # real > 0 [internal pressure]: initial pressure P0 (cold gas)
  # box_size: 2      # real > 0 [internal length]: side of the periodic box; the flow converges on its centre
  # glass_file: ""   # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1   # integer >= 1: copies of the glass along each side
  # --- noh_2d: Noh implosion in 2D: cold gas converging radially at |v0|
  # density: 1       # real > 0 [internal density]: initial density rho0
  # speed: 1         # real > 0 [internal velocity]: inflow speed (magnitude of v0)
  # pressure: 1e-06  # real > 0 [internal pressure]: initial pressure P0 (cold gas)
  # box_size: 2      # real > 0 [internal length]: side of the periodic box; the flow converges on its centre
  # glass_file: ""   # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1   # integer >= 1: copies of the glass along each side
  # --- noh_3d: Noh implosion in 3D: cold gas converging radially at |v0|
  # density: 1       # real > 0 [internal density]: initial density rho0
  # speed: 1         # real > 0 [internal velocity]: inflow speed (magnitude of v0)
  # pressure: 1e-06  # real > 0 [internal pressure]: initial pressure P0 (cold gas)
  # box_size: 2      # real > 0 [internal length]: side of the periodic box; the flow converges on its centre
  # glass_file: ""   # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1   # integer >= 1: copies of the glass along each side
  # --- plummer_3d: Plummer sphere of dark matter in equilibrium (Aarseth, Henon & Wielen 1974)
  # particles: 10000       # integer >= 2: number of particles (equal masses)
  # mass: 1                # real > 0 [internal mass]: total mass M of the particles
  # box_size: 0            # real >= 0 [internal length]: side of the closed cubic box, the system at its centre; 0 = 4 truncation radii
  # scale_radius: 1        # real > 0 [internal length]: Plummer scale radius a
  # truncation_radius: 10  # real > 1 [scale radii]: r_t / a: no particle beyond r_t (1.5% of the untruncated mass lies beyond 10 a)
  # seed: 1                # integer in [0, 1e+18]: seed of the random numbers (the same seed gives the same particles)
  # --- sedov_1d: Sedov-Taylor blast in 1D: lattice, energy in the central particles
  # energy: 1            # real > 0 [internal energy]: blast energy E
  # density: 1           # real > 0 [internal density]: ambient density rho0
  # pressure: 1e-06      # real > 0 [internal pressure]: ambient pressure P0 (cold medium)
  # box_size: 1          # real > 0 [internal length]: side of the periodic box; the blast is at its centre
  # energy_particles: 3  # integer >= 1: number of central particles sharing the energy
  # glass_file: ""       # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1       # integer >= 1: copies of the glass along each side
  # --- sedov_2d: Sedov-Taylor blast in 2D: lattice, energy in the central particles
  # energy: 1             # real > 0 [internal energy]: blast energy E
  # density: 1            # real > 0 [internal density]: ambient density rho0
  # pressure: 1e-06       # real > 0 [internal pressure]: ambient pressure P0 (cold medium)
  # box_size: 1           # real > 0 [internal length]: side of the periodic box; the blast is at its centre
  # energy_particles: 12  # integer >= 1: number of central particles sharing the energy
  # glass_file: ""        # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1        # integer >= 1: copies of the glass along each side
  # --- sedov_3d: Sedov-Taylor blast in 3D: lattice, energy in the central particles
  # energy: 1             # real > 0 [internal energy]: blast energy E
  # density: 1            # real > 0 [internal density]: ambient density rho0
  # pressure: 1e-06       # real > 0 [internal pressure]: ambient pressure P0 (cold medium)
  # box_size: 1           # real > 0 [internal length]: side of the periodic box; the blast is at its centre
  # energy_particles: 32  # integer >= 1: number of central particles sharing the energy
  # glass_file: ""        # string: HDF5 file whose positions replace the lattice (a relaxed glass); empty = cubic lattice
  # glass_tiles: 1        # integer >= 1: copies of the glass along each side
  # --- sod_1d: Sod shock tube in 1D, equal masses, periodic [0,2) (two interfaces)
  # left_density: 1              # real > 0 [internal density]: density of the left (dense) state
  # left_pressure: 1             # real > 0 [internal pressure]: pressure of the left state
  # right_density: 0.125         # real > 0 [internal density]: density of the right state
  # right_pressure: 0.1          # real > 0 [internal pressure]: pressure of the right state
  # interface_alpha: 1           # real >= 0: initial viscosity alpha within interface_alpha_width of either interface (SPHS: 1)
  # interface_alpha_width: 0.05  # real >= 0 [internal length]: half-width of that band (SPHS: 0.05)
  # --- sod_3d: SPHS 3D Sod tube: equal-mass lattices with 8:1 number density
  # layers_per_length: 128       # integer >= 2 [1 / length]: lattice layers of the left state per unit length along x (SPHS: 800)
  # left_density: 1              # real > 0 [internal density]: density of the left (dense) state
  # left_pressure: 1             # real > 0 [internal pressure]: pressure of the left state
  # right_density: 0.125         # real > 0 [internal density]: density of the right state
  # right_pressure: 0.1          # real > 0 [internal pressure]: pressure of the right state
  # interface_alpha: 1           # real >= 0: initial viscosity alpha within interface_alpha_width of either interface (SPHS: 1)
  # interface_alpha_width: 0.05  # real >= 0 [internal length]: half-width of that band (SPHS: 0.05)
  # --- uniform_box: cubic lattice at uniform density and pressure, optional noise
  # box_size: 1      # real > 0 [internal length]: side length of the cubic box
  # density: 1       # real > 0 [internal mass / length^D]: mass density rho
  # pressure: 1      # real > 0 [internal pressure]: pressure P (entropy A = P / rho^gamma with EoS:gamma)
  # perturbation: 0  # real in [0, 0.5) [lattice spacing]: random displacement per coordinate, uniform in [-p, p] lattice spacings
  # seed: 1          # integer in [0, 1e+18]: seed of the perturbation's random numbers
  # periodic: true   # bool: periodic box
  # --- zeldovich_3d: Zel'dovich pancake: a plane wave of gas collapsing in an Einstein-de Sitter box, exact before the caustic (needs a Cosmology section)
  # box_size: 64                  # real > 0 [internal length]: comoving side L of the periodic box: the wavelength of the perturbation
  # caustic_redshift: 1           # real >= 0: z_c, when the pancake's first caustic forms
  # initial_temperature: 100      # real >= 0 [K]: temperature T_i of the gas at a_begin
  # hydrogen_mass_fraction: 0.76  # real in [0, 1]: X of the gas (mean molecular weight 4/(1+3X), neutral)

# SPH: Hydrodynamics scheme, kernel, neighbour number and dissipation switches
SPH:
  scheme: sphs                         # string, one of classic | osph | sphs: classic (GADGET-2 density-entropy SPH), osph (Read et al. 2010) or sphs (Read & Hayfield 2012)
  kernel: hoct4                        # string, one of cubic | quintic | wendland_c2 | wendland_c4 | wendland_c6 | hoct4: smoothing kernel
  neighbours: 0                        # real >= 0: weighted neighbour number inside the support; 0 = the kernel's recommended value
  resolution_eta: 0                    # real >= 0: eta = h (rho/m)^(1/D) instead of neighbours; 0 = use neighbours
  CFL_condition: 0.1                   # real in (0, 0.5]: Courant factor as SWIFT's: dt = 2 gamma_K C h / v_sig = 2 C H / v_sig
  h_tolerance: 1e-04                   # real in (0, 1): relative tolerance on the smoothing length in its Newton-Raphson solver
  h_min: 0                             # real >= 0 [internal length]: smallest smoothing length h = H / gamma_K (SWIFT's h); 0 = none
  h_max: 0                             # real >= 0 [internal length]: largest smoothing length h = H / gamma_K (SWIFT's h); 0 = none
  max_ghost_iterations: 30             # integer >= 1: smoothing-length iterations before the run stops with an error
  initial_alpha: 0                     # real >= 0: initial viscosity alpha of every particle (switch schemes osph and sphs)
  alpha_max: 1                         # real >= 0: upper bound of the viscosity switch (classic/osph: 2 unless given)
  alpha_min: 0.2                       # real >= 0: lower bound of the viscosity switch (classic/osph: 0.1 unless given)
  alpha_min_balsara: true              # bool: SPHS: scale the floor alpha_min of the viscosity and entropy dissipation by the Balsara factor (decision 11.17)
  alpha_noise: 0.05                    # real >= 0: n_s, noise term of the SPHS switch (Read & Hayfield 2012 eq. 21)
  alpha_decay: 1                       # real > 0: decay constant C of the switch: tau = H / (C v_max)
  balsara: true                        # bool: Balsara (1995) shear limiter on the viscosity
  viscosity_beta: 3                    # real >= 0: beta of the artificial viscosity (beta = 2 alpha for Monaghan 1997)
  viscosity_alpha: 0.8                 # real >= 0: constant viscosity alpha of the classic scheme
  time_dependent_alpha: false          # bool: classic scheme: Morris & Monaghan (1997) time-dependent alpha
  conductivity: true                   # bool: entropy (thermal energy) dissipation
  thermal_equation: energy_consistent  # string, one of entropy | energy_consistent: SPHS: entropy = dA/dt from dissipation only (as published; total energy conserved to truncation error only: -9% in the 2D Sedov blast); energy_consistent = plus the term that makes the OSPH force conserve total energy (physics.md 4.1, docs/physics-decisions.md 11.4)
  density_self_correction: true        # bool: SPHS: subtract eps m W(0,H) from the density, eps making a cubic lattice exact (removes HOCT4's 0.75-3.3% density bias)
  mass_dissipation: true               # bool: SPHS multimass dissipation (Read & Hayfield 2012 eq. 36)
  mass_dissipation_frame: donor_cell   # string, one of donor_cell | pair_mean | particle: SPHS: velocity and specific energy carried by the exchanged mass: donor_cell = the donor's own (upwind; conservative, Galilean invariant, keeps u > 0); pair_mean = the pair's mean; particle = the paper's eqs. 39-40 (frame-dependent) (docs/physics-decisions.md 11.12, 11.16)
  max_mass_change: 0.1                 # real >= 0: SPHS: time-step criterion dt <= f m / |dm/dt| (mass dissipation changes no particle's mass by more than the fraction f per step); 0 = off
  weighted_density: false              # bool: SPHS: OSPH's entropy-weighted density (physics.md 3.4) instead of the standard one (decision 11.1); implies pressure_force osph
  pressure_force: auto                 # string, one of auto | osph_normalised | blended | grad_h | osph: SPHS: auto = blended in 1D, osph in 2D and 3D; osph_normalised = the OSPH force (physics.md 4.1) scaled by the grad-h factor 1/Omega; blended = that where the pressure is smooth, the grad-h force (physics.md 4.2) across pressure jumps; grad_h = the grad-h force alone; osph = the OSPH force as published (docs/physics-decisions.md "SPHS pressure force")
  acceleration_criterion: 0            # real >= 0: time-step criterion dt = C sqrt(H/|a|); 0 = off

# EoS: Equation of state
EoS:
  type: ideal_gas                # string, one of ideal_gas | isothermal: equation of state
  gamma: 1.6666666666666667      # real > 1: adiabatic index of the ideal gas
  isothermal_internal_energy: 0  # real >= 0 [internal energy / internal mass]: specific internal energy of the isothermal EoS (required > 0 there)

# TimeIntegration: Time line: begin, end, step bounds, limiter
TimeIntegration:
  time_begin: 0              # real [internal time]: start time of the simulation
  time_end: 1                # real, required (no default: this file's value) [internal time]: end time of the simulation (comoving runs: Cosmology:a_end instead)
  dt_min: 1e-10              # real > 0 [internal time]: smallest allowed step; a smaller required step stops the run
  dt_max: 0.01               # real > 0 [internal time]: largest step
  time_bins: run_length      # string, one of run_length | dt_max: the power-of-two steps: run_length = (time_end - time_begin) / 2^k, the longest at most dt_max (SWIFT, GADGET); dt_max = dt_max / 2^k, the last step cut at time_end
  limiter: true              # bool: Saitoh & Makino (2009) time-step limiter
  limiter_factor: 4          # integer >= 2: largest allowed ratio of neighbouring particles' time steps
  conservative_pairs: false  # bool: integrate each pair on the shorter of its particles' steps: momentum and mass conserved to round-off with individual time steps (an extra reaction loop)
  max_steps: 0               # integer >= 0: stop after this many steps; 0 = no limit
  max_dt_RMS_factor: 0.25    # real > 0: comoving runs: no step longer than this factor times the time a particle with the RMS velocity takes to cross the mean separation (SWIFT's)
  velocity_damping_time: 0   # real >= 0 [internal time]: tau of a velocity damping v <- v exp(-dt/tau) in every kick (glass relaxation); 0 = off

# Gravity: Self-gravity of gas and dark matter: a fast multipole tree, with a particle mesh for the
# long range in periodic boxes; a run has self-gravity exactly when this section is present
# (optional section, not used by this file)
# Gravity:
#   eta: 0.025                      # real > 0: time-step factor: dt = sqrt(2 eta epsilon / |a|)
#   MAC: adaptive                   # string, one of geometric | adaptive: multipole acceptance criterion: geometric (opening angle theta_cr) or adaptive (force error epsilon_fmm, Dehnen 2014)
#   theta_cr: 0.7                   # real in (0, 1): opening angle of the geometric criterion (also the first step of the adaptive one)
#   epsilon_fmm: 0.001              # real > 0: relative force error the adaptive criterion tolerates per interaction
#   multipole_order: 4              # integer in [1, 5]: order p of the multipole and field expansions
#   comoving_DM_softening: 0        # real >= 0 [internal length]: Plummer-equivalent softening of dark matter in comoving units (cosmological runs)
#   max_physical_DM_softening:      # real > 0, required [internal length]: largest physical Plummer-equivalent softening of dark matter (the softening of a run without cosmology)
#   comoving_baryon_softening: 0    # real >= 0 [internal length]: Plummer-equivalent softening of gas in comoving units (cosmological runs)
#   max_physical_baryon_softening:  # real > 0, required [internal length]: largest physical Plummer-equivalent softening of gas (the softening of a run without cosmology)
#   mesh_side_length: 0             # integer >= 0: cells per side of the long-range (PM) mesh of a periodic box; required there, even
#   a_smooth: 1.25                  # real > 0: force split scale r_s = a_smooth L / mesh_side_length
#   r_cut_max: 4.5                  # real > 0: the tree ignores pairs farther apart than r_cut_max r_s
#   r_cut_min: 0.1                  # real >= 0: pairs closer than r_cut_min r_s skip the force-split factor
#   rebuild_frequency: 0.01         # real >= 0: rebuild the tree after this fraction of the particles has been updated

# Cosmology: A comoving run in an expanding background (SWIFT's keys): the time line runs in ln a
# from a_begin to a_end; a run is comoving exactly when this section is present (optional section,
# not used by this file)
# Cosmology:
#   h:             # real > 0, required: reduced Hubble constant: H0 = 100 h km/s/Mpc (lengths carry no h)
#   a_begin:       # real > 0, required: scale factor at the start of the run
#   a_end:         # real > 0, required: scale factor at the end of the run
#   Omega_cdm:     # real >= 0, required: cold dark matter density parameter today
#   Omega_b:       # real >= 0, required: baryon density parameter today
#   Omega_lambda:  # real >= 0, required: dark energy density parameter today
#   Omega_r: 0     # real >= 0: radiation density parameter today
#   w_0: -1        # real: dark energy equation of state today
#   w_a: 0         # real: its evolution: w(a) = w_0 + w_a (1 - a)

# Cooling: Radiative cooling of the gas (docs/cooling.md): constant Lambda / n_H^2 or primordial
# H/He in collisional ionisation equilibrium, integrated exactly over each step; a run cools exactly
# when this section is present with a model other than none (optional section, not used by this
# file)
# Cooling:
#   model:                    # string, one of none | constant_lambda | primordial_cie, required: none, constant_lambda (Lambda / n_H^2 = lambda_nH2_cgs, SWIFT's model) or primordial_cie (H/He in collisional ionisation equilibrium, the rates of Katz, Weinberg & Hernquist 1996)
#   H_mass_fraction: 0.76     # real in (0, 1]: hydrogen mass fraction X (the rest is helium)
#   minimum_temperature: 100  # real >= 0 [K]: the gas does not cool below this temperature (gas below it is not heated)
#   lambda_nH2_cgs: 0         # real >= 0 [erg cm^3 s^-1]: constant_lambda: the cooling rate divided by n_H^2 (required there, unused by the other models)
#   cooling_tstep_mult: 0     # real >= 0: time-step limit dt <= cooling_tstep_mult u / |du/dt| of the cooling; 0: no limit (the update is exact for any step)

# Snapshots: HDF5 snapshots with an XDMF sidecar
Snapshots:
  enable: true           # bool: write snapshots
  basename: snapshot     # string: file name prefix: <subdir>/<basename>_NNNN.hdf5
  subdir: ""             # string: output folder, relative to the working directory; empty = the working directory (SWIFT's default)
  time_first: 0          # real [internal time]: time of the first snapshot
  scale_factor_first: 0  # real >= 0: comoving runs: scale factor of the first snapshot (0: Cosmology:a_begin); delta_time is then the ratio of successive scale factors
  delta_time: 0          # real >= 0 [internal time]: interval between snapshots; 0 = only the first and the last
  output_times: []       # list of reals [internal time]: explicit snapshot times; when given, replace time_first and delta_time
  output_list_on: false  # bool: take the snapshot times from the file Snapshots:output_list (SWIFT)
  output_list: ""        # string: file of snapshot times, SWIFT's format: a first line '# Time', then one time per line; relative to the parameter file's folder
  map: false             # bool: 2D and 3D runs: a density map <snapshot>.png beside each snapshot (column density along z in 3D), drawn by scripts/sphs_map.py with /usr/bin/python3 and matplotlib; when it cannot be drawn, one warning and no more maps

# Statistics: Global conservation diagnostics written to a text file
Statistics:
  delta_time: 0              # real >= 0 [internal time]: interval between statistics lines; 0 = every step (comoving runs: the ratio of successive scale factors, > 1)
  scale_factor_first: 0      # real >= 0: comoving runs: scale factor of the first statistics line (0: Cosmology:a_begin)
  file_name: statistics.txt  # string: statistics file, relative to the working directory

# Scheduler: Threads, cell splitting, task profiling
Scheduler:
  threads: 0            # integer >= 0: worker threads; 0 = SPHS_THREADS or all cores
  cell_split_size: 400  # integer >= 1: a cell with more particles is split into octants
  profile: ""           # string: CSV file of per-task timings (as --profile); empty = none

# DomainDecomposition: The assignment of the top-level cells to the ranks of a run under mpirun
# (SWIFT's keys; sphs decompose PARAMS --ranks N shows it) (optional section, not used by this file)
# DomainDecomposition:
#   initial_type: metis          # string, one of sfc | metis | region | memory: the first assignment of top-level cells to ranks: sfc (the Hilbert curve through the top cells cut into pieces of equal estimated cost), metis (METIS on the cell graph, weighted by the estimated costs of cells and interactions), region (SWIFT's: METIS without weights, equal cell counts), memory (SWIFT's: METIS balancing the particle counts)
#   repartition_type: fullcosts  # string, one of none | fullcosts | memory: how a distributed run decomposes again: none, fullcosts (SWIFT's: METIS with the measured task costs of cells and interactions) or memory (particle counts)
#   trigger: 0.05                # real > 0: below 1: decompose again when the ranks' measured step times differ by more than this fraction; 2 or more: every this many steps (SWIFT's meaning)
#   minfrac: 0.95                # real in (0.5, 1]: a time-based decision is taken only after steps that updated at least this fraction of the particles

# Restarts: Checkpoints for continuing a run bitwise identically (sphs run PARAMS --restart DIR;
# README "Restarts"). A restart may change TimeIntegration:time_end, max_steps and dt_min,
# Scheduler:threads and profile, and the Snapshots, Statistics and Restarts sections; any other
# parameter must be as in the checkpoint
Restarts:
  enable: false    # bool: write checkpoints every delta_hours of wall-clock time and when the run stops at --steps / TimeIntegration:max_steps (SIGINT/SIGTERM write one in any case)
  subdir: restart  # string: checkpoint folder (continue with sphs run PARAMS --restart FOLDER)
  delta_hours: 1   # real > 0 [hours]: wall-clock interval between checkpoints
  basename: sphs   # string: checkpoint file <subdir>/<basename>.rst; the one before is kept as <basename>.rst.prev

# IsothermalPotential: A static singular isothermal sphere, softened (SWIFT's keys;
# docs/external-potentials.md) (optional section, not used by this file)
# IsothermalPotential:
#   useabspos: 0         # integer in [0, 1]: 1: position is absolute; 0: relative to the centre of the box
#   position: [0, 0, 0]  # list of reals, 3 to 3 values [internal length]: centre of the potential (see useabspos)
#   epsilon:             # real >= 0, required [internal length]: softening length of the potential
#   timestep_mult: 0     # real >= 0: dt <= timestep_mult |a| / |da/dt| along the orbit; 0: no limit
#   vrot:                # real > 0, required [internal velocity]: the circular velocity of the sphere

# HernquistPotential: A static Hernquist halo, phi = -G M / (r + a) (SWIFT's keys;
# docs/external-potentials.md) (optional section, not used by this file)
# HernquistPotential:
#   useabspos: 0         # integer in [0, 1]: 1: position is absolute; 0: relative to the centre of the box
#   position: [0, 0, 0]  # list of reals, 3 to 3 values [internal length]: centre of the potential (see useabspos)
#   epsilon:             # real >= 0, required [internal length]: softening length of the potential
#   timestep_mult:       # real > 0, required: dt <= timestep_mult x the circular period at the particle's (softened) radius
#   idealizeddisk: 0     # integer in [0, 1]: 0: mass and scalelength; 1: the halo of SWIFT's idealised disk, from one of M200, V200, R200 with concentration and h
#   mass: 0              # real >= 0 [internal mass]: idealizeddisk 0: the total mass
#   scalelength: 0       # real >= 0 [internal length]: idealizeddisk 0: the scale length a
#   M200: 0              # real >= 0 [internal mass]: idealizeddisk 1: M_200 (or V200, R200)
#   V200: 0              # real >= 0 [internal velocity]: idealizeddisk 1: V_200
#   R200: 0              # real >= 0 [internal length]: idealizeddisk 1: R_200
#   h: 0                 # real >= 0: idealizeddisk 1: H_0 / (100 km/s/Mpc)
#   concentration: 0     # real >= 0: idealizeddisk 1: the NFW concentration
#   diskfraction: 0      # real in [0, 1): idealizeddisk 1: share of M_200 in the disk (not in the halo)
#   bulgefraction: 0     # real in [0, 1): idealizeddisk 1: share of M_200 in the bulge (not in the halo)

# NFWPotential: A static NFW halo given by M_200, the concentration and h (SWIFT's keys;
# docs/external-potentials.md) (optional section, not used by this file)
# NFWPotential:
#   useabspos: 0         # integer in [0, 1]: 1: position is absolute; 0: relative to the centre of the box
#   position: [0, 0, 0]  # list of reals, 3 to 3 values [internal length]: centre of the potential (see useabspos)
#   epsilon:             # real >= 0, required [internal length]: softening length of the potential
#   timestep_mult:       # real > 0, required: dt <= timestep_mult x the circular period at the particle's (softened) radius
#   M_200:               # real > 0, required [internal mass]: mass within R_200 (mean density 200 times critical)
#   concentration:       # real > 0, required: c = R_200 / r_s
#   h:                   # real > 0, required: H_0 / (100 km/s/Mpc) of the critical density
#   bulgefraction: 0     # real in [0, 0]: SWIFT's; only 0 (see the docs)
#   diskfraction: 0      # real in [0, 0]: SWIFT's; only 0 (see the docs)

# constant_cosmo_volume — sphs run params.yml; then /usr/bin/python3 plot.py
# SWIFT's ConstantCosmoVolume: a uniform gas at rest in comoving coordinates in an
# Einstein-de Sitter universe (Omega_b = 1, h = 1) from z = 99 to 0, with self-gravity.
# Nothing may move: the comoving density stays uniform and the gas cools adiabatically,
# T = T_begin (a_begin/a)^2 for gamma = 5/3 (plot.py checks both).
InternalUnitSystem:
  UnitMass_in_cgs: 1.98841e43       # 1e10 Msun
  UnitLength_in_cgs: 3.08567758e24  # Mpc
  UnitVelocity_in_cgs: 1e5          # km/s
  UnitCurrent_in_cgs: 1.0
  UnitTemp_in_cgs: 1.0
Cosmology:
  h: 1.0
  a_begin: 0.01
  a_end: 1.0
  Omega_cdm: 0.0
  Omega_b: 1.0
  Omega_lambda: 0.0
Scene:
  name: uniform_box
  dimension: 3
  particles_per_side: 16
  box_size: 64.0                    # Mpc
  density: 27.7536627               # rho_crit for h = 1 [1e10 Msun / Mpc^3]
  pressure: 1.0e-3                  # comoving P' [internal units]
SPH:
  scheme: sphs
  kernel: hoct4
  CFL_condition: 0.1
EoS:
  gamma: 1.6666666666666667
Gravity:
  eta: 0.025
  MAC: adaptive
  epsilon_fmm: 0.001
  comoving_DM_softening: 0.1
  max_physical_DM_softening: 0.1
  comoving_baryon_softening: 0.1    # Mpc
  max_physical_baryon_softening: 0.1
  mesh_side_length: 32
TimeIntegration:
  dt_max: 0.01                      # in ln a
Snapshots:
  basename: box
  subdir: output
  scale_factor_first: 0.01
  delta_time: 1.5848931924611136    # ten snapshots per decade of a
Statistics:
  delta_time: 1.1
  file_name: statistics.txt

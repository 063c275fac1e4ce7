# zeldovich_3d — sphs run params.yml (output/ in the current folder); then /usr/bin/python3 plot.py
# SWIFT's ZeldovichPancake_3D: an Einstein-de Sitter box of gas (Omega_b = 1, h = 1),
# 64 Mpc, from z = 100; the pancake's caustic forms at z = 1. Snapshots at z = 2, 1,
# 1/3 and 0: before the caustic the gas follows the exact solution (plot.py).
InternalUnitSystem:
  UnitMass_in_cgs: 1.98841e43       # 1e10 Msun
  UnitLength_in_cgs: 3.08567758e24  # Mpc
  UnitVelocity_in_cgs: 1e5          # km/s
  UnitCurrent_in_cgs: 1.0
  UnitTemp_in_cgs: 1.0
Cosmology:
  h: 1.0
  a_begin: 0.00990099               # z = 100
  a_end: 1.0
  Omega_cdm: 0.0
  Omega_b: 1.0
  Omega_lambda: 0.0
Scene:
  name: zeldovich_3d
  particles_per_side: 32
  box_size: 64.0                    # Mpc
  caustic_redshift: 1.0
  initial_temperature: 100.0        # K
SPH:
  scheme: sphs
  kernel: hoct4
  CFL_condition: 0.1
EoS:
  gamma: 1.6666666666666667
Gravity:
  eta: 0.025
  MAC: adaptive
  epsilon_fmm: 0.0001
  comoving_DM_softening: 0.08       # Mpc (no dark matter here; required)
  max_physical_DM_softening: 0.08
  comoving_baryon_softening: 0.08   # Mpc: 1/25 of the mean separation
  max_physical_baryon_softening: 0.08
  mesh_side_length: 32
TimeIntegration:
  dt_max: 0.004                     # in ln a
Snapshots:
  basename: zeldovich
  subdir: output
  scale_factor_first: 0.3333333333333333   # z = 2
  delta_time: 1.5                   # a = 1/3, 1/2 (z = 1), 3/4, then a_end
Statistics:
  delta_time: 1.05
  file_name: statistics.txt

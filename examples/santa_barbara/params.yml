# santa_barbara — sphs run params.yml (output/ in the current folder); then
# /usr/bin/python3 ../../scripts/sphs_halo.py output/santa_barbara_NNNN.hdf5 --plot sb.png
# The Santa Barbara cluster (Frenk et al. 1999): standard CDM, Omega_m = 1 (Omega_b =
# 0.1), h = 0.5, sigma_8 = 0.9, BBKS with Gamma = 0.5, a 64 Mpc box, 2 x 32^3 particles
# (dark matter and gas from one lattice, SWIFT's split) from z = 49 to 0, with a
# Hoffman-Ribak 2.5 sigma peak of 10 Mpc at the centre; the cluster forms 8 Mpc from it.
# SPHS/HOCT4-442 here; classic: -P SPH:scheme=classic -P SPH:kernel=cubic -P SPH:neighbours=48
InternalUnitSystem:
  UnitMass_in_cgs: 1.98841e43       # 1e10 Msun
  UnitLength_in_cgs: 3.08567758e24  # Mpc
  UnitVelocity_in_cgs: 1e5          # km/s
  UnitCurrent_in_cgs: 1.0
  UnitTemp_in_cgs: 1.0
Cosmology:
  h: 0.5
  a_begin: 0.02                     # z = 49
  a_end: 1.0
  Omega_cdm: 0.9
  Omega_b: 0.1
  Omega_lambda: 0.0
Scene:
  name: cosmological_box
  particles_per_side: 32
  box_size: 64.0                    # Mpc (no h)
  seed: 5                           # its cluster forms 8 Mpc from the centre
  transfer_function: bbks
  bbks_shape: 0.5                   # standard CDM: Gamma = Omega_m h
  sigma_8: 0.9
  second_order: true
  peak_height: 2.5                  # in sigma of the field smoothed on peak_radius
  peak_radius: 10.0                 # Mpc
  initial_temperature: 100.0        # K at z = 49 (neutral)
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
  comoving_DM_softening: 0.08       # Mpc: 1/25 of the mean separation
  max_physical_DM_softening: 0.021
  comoving_baryon_softening: 0.08
  max_physical_baryon_softening: 0.021
  mesh_side_length: 64              # twice the particle grid
TimeIntegration:
  dt_max: 0.01                      # in ln a
Snapshots:
  basename: santa_barbara
  subdir: output
  scale_factor_first: 0.1
  delta_time: 2.0                   # a = 0.1, 0.2, 0.4, 0.8 and 1
Statistics:
  delta_time: 1.02
  file_name: statistics.txt

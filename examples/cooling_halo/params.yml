# cooling_halo — sphs run params.yml (output/ is written in the current folder); then
# /usr/bin/python3 plot.py. A hot gas halo (10% of a 1e12 Msun NFW halo, c = 10, spin 0.04)
# in hydrostatic equilibrium cools radiatively (primordial H/He, KWH96) for 1 Gyr
# (docs/cooling-halo.md). Resolution: Scene:particles (override with -P Scene:particles=N).
InternalUnitSystem:          # 1e10 Msun, kpc, km/s (SWIFT's galaxy units): time unit 0.978 Gyr
  UnitMass_in_cgs: 1.98841e43
  UnitLength_in_cgs: 3.0856775814913673e21
  UnitVelocity_in_cgs: 1e5
  UnitCurrent_in_cgs: 1
  UnitTemp_in_cgs: 1
Scene:
  name: cooling_halo
  particles: 60000           # gas particles, 60% of them inside R_200 (the lattice gets within a few %)
  gas_fraction: 0.1
  gas_radius: 3.0            # in R_200 (R_200 = 206 kpc): the gas beyond holds the halo up
  spin_parameter: 0.04
  box_size: 0                # 0: 10 gas radii, closed, the halo at the centre
# The dark matter: SWIFT's static NFW potential, M_200 in internal mass (1e12 Msun),
# R_200 = (G M_200 / (100 H_0^2))^(1/3) with H_0 = 100 h km/s/Mpc.
NFWPotential:
  M_200: 100.0
  concentration: 10.0
  h: 0.704
  epsilon: 1.0               # kpc
  timestep_mult: 0.01        # dt <= 0.01 of the circular period
SPH:
  scheme: sphs
  kernel: hoct4
EoS:
  gamma: 1.6666666666666667
Cooling:
  model: primordial_cie
  H_mass_fraction: 0.76
  minimum_temperature: 1e4   # K (no molecular cooling in the model)
  cooling_tstep_mult: 0      # the update is exact for any step (Townsend 2009)
TimeIntegration:
  time_end: 1.0227           # 1 Gyr
  dt_max: 0.010227           # 10 Myr: time_end is 100 of them
  time_bins: dt_max
Snapshots:
  basename: cooling_halo
  subdir: output
  time_first: 0
  delta_time: 0.10227        # every 100 Myr
Statistics:
  delta_time: 0.010227
  file_name: statistics.txt

# cooling_box: a uniform periodic box of primordial gas at rest, n_H = 0.1 cm^-3 and
# T = 1e7 K, cooling radiatively (H/He in collisional ionisation equilibrium, KWH96) for
# 245 Myr. It cools at constant density, so T(t) is the solution of du/dt = -Lambda
# n_H^2 / rho, which plot.py draws against the run. A minute at most on 2 cores.
#   sphs run params.yml && /usr/bin/python3 plot.py
InternalUnitSystem:          # kpc, Msun, km/s: the time unit is 0.978 Gyr
  UnitMass_in_cgs: 1.98841e33
  UnitLength_in_cgs: 3.0856775814913673e21
  UnitVelocity_in_cgs: 1e5
  UnitCurrent_in_cgs: 1
  UnitTemp_in_cgs: 1

Scene:
  name: uniform_box
  dimension: 3
  particles_per_side: 8
  box_size: 10.0             # kpc
  density: 3.2535e6          # Msun / kpc^3: n_H = X rho / m_p = 0.1 cm^-3
  pressure: 4.5355e11        # (gamma - 1) rho u at T = 1e7 K (mu = 0.5926, ionised)
  periodic: true

SPH:
  scheme: sphs
  kernel: hoct4
  CFL_condition: 0.1

EoS:
  gamma: 1.6666666666666667

Cooling:
  model: primordial_cie      # or constant_lambda with lambda_nH2_cgs (SWIFT's model)
  H_mass_fraction: 0.76
  minimum_temperature: 100   # K
  cooling_tstep_mult: 0      # no limit: the update is exact for any step

TimeIntegration:
  time_begin: 0
  time_end: 0.25             # 245 Myr
  dt_max: 0.01
  time_bins: dt_max

Snapshots:
  basename: cooling_box
  subdir: output
  time_first: 0
  delta_time: 0.125

Statistics:
  delta_time: 0              # every step
  file_name: statistics.txt

# comoving_sod_1d — sphs run params.yml; then sphs_validate sod output (tests/validation)
# SWIFT's ComovingSodShock: the Sod tube (examples/sod_1d) in an Einstein-de Sitter
# universe of gas. For gamma = 5/3 the comoving equations are the ordinary ones in the
# time integral dt/a^2 (docs/cosmology.md "Comoving hydrodynamics"): from z = 999 to
# a_end that integral is 0.2, and the tube must match the Sod solution at t = 0.2.
InternalUnitSystem:
  UnitMass_in_cgs: 1.98841e43
  UnitLength_in_cgs: 3.08567758149e24
  UnitVelocity_in_cgs: 1e5
  UnitCurrent_in_cgs: 1.0
  UnitTemp_in_cgs: 1.0
Cosmology:
  h: 1.0
  a_begin: 0.001
  a_end: 0.0021388
  Omega_cdm: 0.0
  Omega_b: 1.0
  Omega_lambda: 0.0
Scene:
  name: sod_1d
  dimension: 1
  particles_per_side: 400
SPH:
  scheme: sphs
  kernel: hoct4
EoS:
  gamma: 1.6666666666666667
TimeIntegration:
  dt_max: 1e-3
Snapshots:
  basename: sod_1d
  subdir: output
  scale_factor_first: 0.001
  delta_time: 3
Statistics:
  delta_time: 1.01
  file_name: statistics.txt

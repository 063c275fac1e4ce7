# contact_2d — sphs run params.yml (output/ is written in the current folder); then /usr/bin/python3 plot.py
# Resolution: Scene:particles_per_side (override with -P Scene:particles_per_side=N).
Scene:
  name: contact_2d
  dimension: 2
  particles_per_side: 64    # outer lattice per unit length; the square has the same spacing
  density_contrast: 1000.0
SPH:
  scheme: sphs
  kernel: hoct4
EoS:
  gamma: 1.6666666666666667
TimeIntegration:
  time_end: 1.0
  dt_max: 1e-2
Snapshots:
  basename: contact_2d
  subdir: output
  time_first: 0
  delta_time: 0.1
Statistics:
  delta_time: 1e-2
  file_name: statistics.txt

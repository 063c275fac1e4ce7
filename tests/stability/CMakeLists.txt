# tests/stability/: the "numerical stability at the extremes" runs of the
# flow physics, ctest label `stability` (not in the default run:
# `ctest -L stability`). Each runs `sphs run` on an example's params.yml with
# -P overrides (sphs_add_validation_run of tests/validation/ValidationRuns.cmake
# with LABEL stability) and then sphs_validate; the stated bounds, the measured
# numbers and what each run shows are in docs/stability.md.
if(NOT COMMAND sphs_add_validation_run OR NOT TARGET sphs_validate)
  return()
endif()

set(check $<TARGET_FILE:sphs_validate>)
set(ex ${PROJECT_SOURCE_DIR}/examples)
set(classic SPH:scheme=classic SPH:kernel=cubic)

# --- Sedov blast into a medium 1e6 times colder than the example's (P0 = 1e-12
# instead of 1e-6: Mach ~ 1e6 at t = 0.08). dt_max = 0.02 lets the cold gas take
# long steps (its Courant step is ~1e4), so only the limiter wakes it before the
# shock arrives. Bounds: shock radius 5%, total energy 3%.
set(cold Scene:pressure=1e-12 TimeIntegration:dt_max=0.02)
set(sedov_bounds --max-radius-error 0.05 --max-energy-error 0.03)
sphs_add_validation_run(sedov_cold_2d ${ex}/sedov_2d LABEL stability
  OVERRIDES ${cold}
  CHECKER ${check} sedov @WORK@/output ${sedov_bounds} --and sanity @WORK@/output)
sphs_add_validation_run(sedov_cold_2d_classic ${ex}/sedov_2d LABEL stability
  OVERRIDES ${cold} ${classic}
  CHECKER ${check} sedov @WORK@/output ${sedov_bounds} --and sanity @WORK@/output)
# Without the limiter (documented, not asserted as a pass): the same blast with
# TimeIntegration:limiter true and false; the check asserts that the run without
# it conserves energy measurably worse (factor 2 for SPHS, 10 for classic).
sphs_add_validation_run(sedov_cold_2d_no_limiter ${ex}/sedov_2d LABEL stability
  OVERRIDES ${cold} SWEEP TimeIntegration:limiter true false
  CHECKER ${check} compare sedov energy_error 2 @RUNS@)
sphs_add_validation_run(sedov_cold_2d_classic_no_limiter ${ex}/sedov_2d LABEL stability
  OVERRIDES ${cold} ${classic} SWEEP TimeIntegration:limiter true false
  CHECKER ${check} compare sedov energy_error 10 @RUNS@)

# --- Noh (1987) implosion in 3D to t = 0.6 at the example's resolution (20^3 in
# the box of side 2, ~4200 particles in the initially converging sphere r < 1):
# no NaN/Inf, rho, A, m, H > 0 in every snapshot; total energy within 10%.
sphs_add_validation_run(noh_3d ${ex}/noh_3d LABEL stability TIMEOUT 1200
  CHECKER ${check} sanity @WORK@/output
          --and energy_drift @WORK@/statistics.txt --max-drift 0.1)

# --- A square contact in pressure equilibrium, density ratio 1:1000, equal
# spacing (mass ratio 1000), to t = 1 (examples/contact_2d: SPHS/HOCT4 with the
# weighted density and no mass dissipation, as shipped; and OSPH). Judged from
# t = 0.5 on (after ~1 sound crossing of the light gas, time to relax the SPH
# pressure blips of a sharp initial contact): volume-weighted mean
# |P/P0 - 1| <= 5% and 99th percentile <= 10% (about 2x and 3x HOCT4's
# lattice density error x gamma, 3%), no particle scattered across the
# contact (fraction <= 1%), total energy within 1%.
set(contact_checks
  sanity @WORK@/output
  --and pressure_equilibrium @WORK@/output --from 0.5 --max-mean-pressure-error 0.05
        --max-p99-pressure-error 0.1
  --and scatter @WORK@/output --max-fraction 0.01
  --and energy_drift @WORK@/statistics.txt --max-drift 0.01)
sphs_add_validation_run(contact_2d ${ex}/contact_2d LABEL stability
  CHECKER ${check} ${contact_checks})
sphs_add_validation_run(contact_2d_osph ${ex}/contact_2d LABEL stability
  OVERRIDES SPH:scheme=osph CHECKER ${check} ${contact_checks})
# SPHS's standard density with its mass dissipation (the scheme's defaults) at the
# same contact: stable (no bad values, no particle scattered), but not in pressure
# equilibrium (mean |P/P0 - 1| ~ 2.4: docs/stability.md), so only that is asserted.
sphs_add_validation_run(contact_2d_standard_density ${ex}/contact_2d LABEL stability
  OVERRIDES SPH:weighted_density=false SPH:mass_dissipation=true
  CHECKER ${check} sanity @WORK@/output --and scatter @WORK@/output --max-fraction 0.01)

# --- Shear layer with a 1:100 mass ratio: the multimass Kelvin-Helmholtz scene
# with inner_density = 100 (equal spacing: mass ratio 100), v_x = +-0.5, to
# t = 1.5. Stable (no NaN, positive rho/A/m/H, total energy within 2%) and no
# particle scattering: at most 1% of either phase more than its support radius
# H from every particle of its own phase.
sphs_add_validation_run(shear_multimass_2d ${ex}/kelvin_helmholtz_multimass_2d LABEL stability
  OVERRIDES Scene:inner_density=100 TimeIntegration:time_end=1.5 Snapshots:delta_time=0.1
  CHECKER ${check} sanity @WORK@/output --and scatter @WORK@/output --max-fraction 0.01
          --and energy_drift @WORK@/statistics.txt --max-drift 0.02)

# --- Gresho-Chan vortex to t = 3, 48^2, SPHS/HOCT4, individual time steps with
# the limiter (the defaults). dt_max = 0.012 puts the power-of-two boundary
# 3.0e-3 inside the range of Courant steps (~2.9e-3 to 3.4e-3), so the vortex
# runs on two bins, about half the particles on each (asserted: >= 2 bins). Bound: max_t |E(t) -
# E(0)|/E(0) <= 1e-4 (E is ~99% thermal: this is ~1% of E_kin).
sphs_add_validation_run(gresho_2d ${ex}/gresho_2d LABEL stability TIMEOUT 900
  OVERRIDES TimeIntegration:time_end=3 TimeIntegration:dt_max=0.012 Snapshots:delta_time=0.5
  CHECKER ${check} energy_drift @WORK@/statistics.txt --max-drift 1e-4
          --and sanity @WORK@/output --min-time-bins 2)

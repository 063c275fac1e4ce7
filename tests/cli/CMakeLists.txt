# Command-line tests of the `sphs` executable.
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)

# sphs_cli_test(NAME ARGS a|b|c RC <0|1|2|nonzero|any> [STDOUT regex] [STDERR regex]
#               [STDERR_NOT regex] [ONE_LINE])
function(sphs_cli_test name)
  cmake_parse_arguments(T "ONE_LINE" "ARGS;RC;STDOUT;STDERR;STDERR_NOT" "" ${ARGN})
  set(defs -DSPHS=$<TARGET_FILE:sphs> "-DARGS=${T_ARGS}" -DEXPECT_RC=${T_RC})
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${T_STDERR}")
  endif()
  if(DEFINED T_STDERR_NOT)
    list(APPEND defs "-DSTDERR_NOT_REGEX=${T_STDERR_NOT}")
  endif()
  if(T_ONE_LINE)
    list(APPEND defs -DSTDERR_ONE_LINE=ON)
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_command.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

sphs_cli_test(help ARGS --help RC 0 STDOUT "Usage:.*run.*check.*ic")
sphs_cli_test(run_help ARGS run|--help RC 0 STDOUT "--threads.*--steps.*--restart.*--profile")
sphs_cli_test(version ARGS --version RC 0 STDOUT "^sphs [0-9]+\\.[0-9]+\\.[0-9]+ \\(git [^)]+\\)")
sphs_cli_test(unknown_option ARGS --no-such-option RC 2 STDERR "no-such-option")
sphs_cli_test(no_subcommand ARGS "" RC 2 STDERR "sub-command is required")
sphs_cli_test(unknown_run_option ARGS run|${_data}/valid.yml|--no-such-option RC 2
              STDERR "no-such-option")
sphs_cli_test(run_without_file ARGS run RC 2)
sphs_cli_test(bad_threads ARGS run|${_data}/valid.yml|--threads|-2 RC 2 STDERR "--threads")
sphs_cli_test(list_parameters ARGS check|--list-parameters RC 0
              STDOUT "## SPH.*`kernel`.*## TimeIntegration.*`time_end` \\| real \\| required")
sphs_cli_test(check_missing_file ARGS check|${_data}/no_such.yml RC 1 ONE_LINE
              STDERR "^sphs: error: [^\n]*no_such\\.yml: parameter file not found")
sphs_cli_test(check_unknown_key ARGS check|${_data}/bad_key.yml RC 1 ONE_LINE
              STDERR "^sphs: error: [^\n]*bad_key\\.yml:6: unknown parameter SPH:kernal \\(did you mean SPH:kernel\\?\\)")
sphs_cli_test(check_out_of_range ARGS check|${_data}/bad_range.yml RC 1 ONE_LINE
              STDERR "bad_range\\.yml:3: SPH:CFL_condition: 1\\.5 is out of range")
sphs_cli_test(check_yaml_syntax ARGS check|${_data}/bad_syntax.yml RC 1 ONE_LINE
              STDERR "bad_syntax\\.yml:4: YAML syntax error")
sphs_cli_test(check_missing_required ARGS check|${_data}/no_time_end.yml RC 1 ONE_LINE
              STDERR "missing required parameter TimeIntegration:time_end")
sphs_cli_test(check_bad_override ARGS check|${_data}/valid.yml|-P|SPH:kernel=gauss RC 1 ONE_LINE
              STDERR "\\(-P SPH:kernel=gauss\\): SPH:kernel: 'gauss' is not an allowed value")
# The override repairs the parameter; whatever follows (the engine reads ic.hdf5, which
# does not exist) must not be about that parameter.
sphs_cli_test(check_override_fixes_file ARGS check|${_data}/bad_range.yml|-P|SPH:CFL_condition=0.3
              RC any STDERR_NOT "CFL_condition")

# Scene keys are validated against the selected scene.
sphs_cli_test(check_unknown_scene_key
              ARGS check|${_data}/bad_scene_key.yml RC 1 ONE_LINE
              STDERR "bad_scene_key\\.yml:2: unknown parameter Scene:perturbaton \\(did you mean Scene:perturbation\\?\\)")

# The bad-input catalogue: one table row per case in
# bad_inputs.py, each run through the real `sphs run`/`sphs check` in a fresh folder.
add_test(NAME cli.bad_inputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.py $<TARGET_FILE:sphs>
                 ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs)
set_tests_properties(cli.bad_inputs PROPERTIES LABELS cli TIMEOUT 900)

# The run summary's cost line: present, positive, updates = sum of active per step.
add_test(NAME cli.run_cost
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_cost.py $<TARGET_FILE:sphs>
                 ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/run_cost)
set_tests_properties(cli.run_cost PROPERTIES LABELS cli TIMEOUT 300)

# The glass example relaxes: TimeIntegration:velocity_damping_time in the kicks.
add_test(NAME cli.glass_relaxation
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/glass_relaxation.py
                 $<TARGET_FILE:sphs> ${PROJECT_SOURCE_DIR}/examples
                 ${CMAKE_CURRENT_BINARY_DIR}/glass_relaxation)
set_tests_properties(cli.glass_relaxation PROPERTIES LABELS cli TIMEOUT 600)

# Dark matter before self-gravity: ballistic, in snapshots and restarts, read back; a run
# without gas has no hydro tasks.
add_test(NAME cli.dark_matter
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dark_matter.py $<TARGET_FILE:sphs>
                 ${CMAKE_CURRENT_BINARY_DIR}/dark_matter)
set_tests_properties(cli.dark_matter PROPERTIES LABELS cli TIMEOUT 300)

add_test(NAME cli.gravity
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gravity.py $<TARGET_FILE:sphs>
                 ${CMAKE_CURRENT_BINARY_DIR}/gravity)
set_tests_properties(cli.gravity PROPERTIES LABELS "cli;gravity" TIMEOUT 600)

add_test(NAME cli.cosmology
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cosmology.py $<TARGET_FILE:sphs>
                 ${CMAKE_CURRENT_BINARY_DIR}/cosmology)
set_tests_properties(cli.cosmology PROPERTIES LABELS "cli;gravity;cosmology" TIMEOUT 600)

# Snapshots:map: a density map PNG beside each snapshot, one warning when it cannot be drawn.
add_test(NAME cli.snapshot_map
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/snapshot_map.py $<TARGET_FILE:sphs>
                 ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/scripts
                 ${CMAKE_CURRENT_BINARY_DIR}/snapshot_map)
set_tests_properties(cli.snapshot_map PROPERTIES LABELS cli TIMEOUT 600)

# scripts/sphs_halo.py on a synthetic NFW halo of known M_200, f_gas and T(r), written in
# the layout of real `sphs ic` output; its one-line refusals.
add_test(NAME cli.halo_analysis
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/halo_analysis.py $<TARGET_FILE:sphs>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/halo_analysis)
set_tests_properties(cli.halo_analysis PROPERTIES LABELS "cli;cosmology" TIMEOUT 300)

# Comoving gas: the Sod tube at the rescaled time, a uniform gas cooling as a^-2, the
# Santa Barbara split, the refusals (tests/cli/comoving_hydro.py).
add_test(NAME cli.comoving_hydro
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/comoving_hydro.py $<TARGET_FILE:sphs>
                 $<TARGET_FILE:sphs_validate> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/comoving_hydro)
set_tests_properties(cli.comoving_hydro PROPERTIES LABELS "cli;cosmology" TIMEOUT 600)

# The Santa Barbara cluster at 2 x 16^3 to z = 0 with classic SPH (about 3 minutes on 2
# threads): the halo's place, M_200 and gas fraction (tests/cli/santa_barbara.py). At 16^3
# a 2 sigma peak gives Frenk et al.'s mass (docs/cosmology.md "Santa Barbara"). SPHS-442
# needs more particles than 16^3 puts in the halo.
add_test(NAME validation.santa_barbara_classic_16
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/santa_barbara.py $<TARGET_FILE:sphs>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/santa_barbara_classic_16 16 classic 2.0)
set_tests_properties(validation.santa_barbara_classic_16 PROPERTIES LABELS "validation"
                     TIMEOUT 1800)

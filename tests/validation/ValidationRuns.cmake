# Harness for the validation runs: each run executes `sphs run` on an example's
# params.yml in its own working directory and then a checker command that
# compares the last snapshot with the analytic solution and exits non-zero on
# failure. Registered with the ctest label `validation` (not in the default
# run: `ctest -L validation`), or the one given by LABEL (the long stability
# runs use `stability`); the test is named <label>_<name>.
#
#   sphs_add_validation_run(<name> <example_dir>
#       [OVERRIDES Section:key=value ...]   # passed to sphs run as -P
#       [THREADS n]                          # default 2
#       [TIMEOUT seconds]                    # default 600
#       [CHECKER command args ...]           # default: python3 <example>/plot.py --check
#       [SWEEP Section:key v1 v2 ...]        # one run per value (convergence tests)
#       [BASELINE Section:key=value ...]     # with SWEEP: each value also run with
#                                            # these overrides (a reference scheme)
#       [LABEL label])                       # ctest label and name prefix; default validation
#
# In CHECKER arguments, @WORK@ is the run directory, @EXAMPLE@ the example
# folder and, with SWEEP, @RUNS@ expands to "v1:<WORK>/v1/output v2:...", the
# form `sphs_validate convergence` takes; with BASELINE, @BASELINE_RUNS@ expands
# to "v1:<WORK>/baseline/v1/output ..." (the baseline runs, for `convergence
# ... --below`). The runs are only registered when the engine exists (TARGET sphs)
# and SPHS_VALIDATION_RUNS is ON (the default); the label keeps them out of the default run.
option(SPHS_VALIDATION_RUNS "Register the example runs (ctest label validation)" ON)


function(sphs_add_validation_run name example_dir)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "THREADS;TIMEOUT;LABEL" "OVERRIDES;CHECKER;SWEEP;BASELINE")
  if(NOT SPHS_VALIDATION_RUNS OR NOT TARGET sphs)
    return()
  endif()
  get_filename_component(example ${example_dir} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR})
  if(NOT EXISTS ${example}/params.yml)
    message(FATAL_ERROR "sphs_add_validation_run(${name}): no params.yml in ${example}")
  endif()
  if(NOT ARG_THREADS)
    set(ARG_THREADS 2)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  if(NOT ARG_LABEL)
    set(ARG_LABEL validation)
  endif()
  if(NOT ARG_CHECKER)
    set(ARG_CHECKER /usr/bin/python3 ${example}/plot.py --check)
  endif()
  # Lists travel to the driver joined with '|' (a ';' would split -D).
  string(REPLACE ";" "|" overrides "${ARG_OVERRIDES}")
  string(REPLACE ";" "|" checker "${ARG_CHECKER}")
  string(REPLACE ";" "|" baseline "${ARG_BASELINE}")
  set(sweep_key "")
  set(sweep_values "")
  if(ARG_SWEEP)
    list(POP_FRONT ARG_SWEEP sweep_key)
    string(REPLACE ";" "|" sweep_values "${ARG_SWEEP}")
  endif()
  set(work ${CMAKE_CURRENT_BINARY_DIR}/runs/${name})
  add_test(NAME ${ARG_LABEL}_${name}
           COMMAND ${CMAKE_COMMAND} -DSPHS=$<TARGET_FILE:sphs> -DEXAMPLE=${example}
                   -DWORK=${work} -DTHREADS=${ARG_THREADS} "-DOVERRIDES=${overrides}"
                   "-DCHECKER=${checker}" "-DSWEEP_KEY=${sweep_key}"
                   "-DSWEEP_VALUES=${sweep_values}" "-DBASELINE=${baseline}" -P
                   ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_validation.cmake)
  set_tests_properties(${ARG_LABEL}_${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT})
endfunction()

# cmake -DSPHS=<sphs> -DCOMMITTED=<params/defaults.yml> -DOUT=<file in the build tree>
#       -DBUILD_DIR=<build folder> -P defaults_in_sync.cmake
# Regenerates params/defaults.yml from the schema compiled into sphs and fails if the
# committed file differs: a key added, removed or changed in the schema must show there.
execute_process(COMMAND ${SPHS} check --print-defaults OUTPUT_FILE ${OUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "sphs check --print-defaults failed (${status})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${COMMITTED} ${OUT}
                RESULT_VARIABLE differs)
if(differs)
  execute_process(COMMAND diff -u ${COMMITTED} ${OUT})  # to the test's output
  # NOTICE, not FATAL_ERROR, for these lines: CMake reflows an error's text.
  message(NOTICE "${COMMITTED} is not what the parameter schema generates (${OUT}).\n"
                 "Regenerate it with: cmake --build ${BUILD_DIR} --target parameters_defaults")
  message(FATAL_ERROR "params/defaults.yml is out of date")
endif()

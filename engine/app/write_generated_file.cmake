# cmake -DSPHS=<sphs binary> -DOPTION=<--list-parameters|--print-defaults> -DOUT=<file>
#       -P write_generated_file.cmake
# Writes what `sphs check OPTION` prints from the schema compiled into sphs to OUT
# (docs/parameters.md, params/defaults.yml), through a temporary: a failed run leaves OUT as it was.
execute_process(COMMAND ${SPHS} check ${OPTION}
                OUTPUT_FILE ${OUT}.tmp RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  file(REMOVE ${OUT}.tmp)
  message(FATAL_ERROR "sphs check ${OPTION} failed (${status})")
endif()
file(RENAME ${OUT}.tmp ${OUT})

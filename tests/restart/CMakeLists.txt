# Restarts: the restart file container, and runs through the real `sphs`
# stopped at a checkpoint and continued, compared bitwise with uninterrupted runs.
add_executable(test_restart_file test_restart_file.cpp)
target_link_libraries(test_restart_file PRIVATE sphs_io GTest::gtest_main)
gtest_discover_tests(test_restart_file DISCOVERY_TIMEOUT 60 PROPERTIES LABELS restart)

foreach(_case steps sphs_hoct4 classic_3d conservative_pairs previous twice sigterm sigint)
  add_test(NAME restart.${_case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.py $<TARGET_FILE:sphs>
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch ${_case})
  set_tests_properties(restart.${_case} PROPERTIES LABELS restart TIMEOUT 300)
endforeach()

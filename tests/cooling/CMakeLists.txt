# Radiative cooling (physics/cooling, engine/modules/cooling; docs/cooling.md), label
# cooling: the thermal update against the ODE solution from the rates (GSL), the cooling
# function against an independent evaluation of KWH96 in Python, and runs through `sphs`.
add_executable(sphs_cooling_tests test_cooling_integration.cpp cooling_test_support.cpp)
target_link_libraries(sphs_cooling_tests PRIVATE sphs_physics sphs_units PkgConfig::GSL
                      GTest::gtest GTest::gtest_main)
gtest_discover_tests(sphs_cooling_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cooling)

# The cooling function and abundances as the code computes them, for the Python reference.
add_executable(cooling_table cooling_table.cpp)
target_link_libraries(cooling_table PRIVATE sphs_physics sphs_units)
add_test(NAME cooling.kwh96_reference
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kwh96_reference.py
                 $<TARGET_FILE:cooling_table>)
set_tests_properties(cooling.kwh96_reference PROPERTIES LABELS cooling TIMEOUT 60)

# Runs through the real `sphs`: the plan, the closed form of constant Lambda in a uniform
# box, energy conservation in a radiative blast, threads and restarts bitwise, the
# cooling_box example against the ODE solution.
foreach(_case plan closed_form energy threads restart comoving example)
  add_test(NAME cooling.${_case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cooling_runs.py $<TARGET_FILE:sphs>
                   ${CMAKE_CURRENT_BINARY_DIR}/scratch ${_case})
  set_tests_properties(cooling.${_case} PROPERTIES LABELS cooling TIMEOUT 120)
endforeach()

# The cooling halo: the clump finder of examples/cooling_halo on a snapshot with known
# clumps, and the example at 3000 particles through `sphs run` and plot.py.
add_test(NAME cooling.halo
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cooling_halo.py $<TARGET_FILE:sphs>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cooling_halo)
set_tests_properties(cooling.halo PROPERTIES LABELS "cooling;cli" TIMEOUT 600)

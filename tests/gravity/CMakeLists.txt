# Tests of the gravity physics layer (physics/gravity): one file per area.
set(SPHS_GRAVITY_TESTS
  test_softening.cpp
  test_periodic_reference.cpp
  test_pm_mesh.cpp
  test_direct_summation.cpp
  test_ewald.cpp
  test_ewald_table.cpp
  test_derivative_tensors.cpp
  test_multipole_operators.cpp
  test_mac.cpp
  test_cell_image.cpp
)
add_executable(sphs_gravity_tests ${SPHS_GRAVITY_TESTS})
target_include_directories(sphs_gravity_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphs_gravity_tests PRIVATE sphs_physics GTest::gtest GTest::gtest_main)
gtest_discover_tests(sphs_gravity_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gravity)

# The committed multipole_operators.hpp must be what its generator writes: run
# the generator into the build tree, then compare.
set(SPHS_OPERATORS_GENERATOR ${PROJECT_SOURCE_DIR}/physics/gravity/generate/generate_operators.py)
set(SPHS_OPERATORS_COMMITTED ${PROJECT_SOURCE_DIR}/physics/gravity/multipole_operators.hpp)
set(SPHS_OPERATORS_REGENERATED ${CMAKE_CURRENT_BINARY_DIR}/multipole_operators.hpp)
add_test(NAME GravityOperators.Regenerate
         COMMAND /usr/bin/python3 ${SPHS_OPERATORS_GENERATOR} ${SPHS_OPERATORS_REGENERATED})
add_test(NAME GravityOperators.CommittedHeaderIsGenerated
         COMMAND ${CMAKE_COMMAND} -E compare_files ${SPHS_OPERATORS_REGENERATED}
                 ${SPHS_OPERATORS_COMMITTED})
set_tests_properties(GravityOperators.Regenerate PROPERTIES
                     LABELS gravity FIXTURES_SETUP gravity_operators_regenerated)
set_tests_properties(GravityOperators.CommittedHeaderIsGenerated PROPERTIES
                     LABELS gravity FIXTURES_REQUIRED gravity_operators_regenerated)

# Unit tests of the physics layer (further test files are appended to the list below).
set(SPHS_UNIT_TESTS
  test_kernels.cpp
  test_eos_timestep.cpp
  test_smoothing_length.cpp
  test_harness_example.cpp
  test_cell_grid.cpp
)
add_executable(sphs_unit_tests ${SPHS_UNIT_TESTS})
target_include_directories(sphs_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphs_unit_tests PRIVATE sphs_physics GTest::gtest GTest::gtest_main)
gtest_discover_tests(sphs_unit_tests DISCOVERY_TIMEOUT 60)

# Tests of the hydro schemes. One executable; each test
# runs in a few seconds on small boxes.
add_executable(sphs_scheme_tests
  test_scheme_contract.cpp
  test_density_lattice.cpp
  test_conservation.cpp
  test_energy_consistency.cpp
  test_gradient_switch.cpp
  test_galilean.cpp
  test_gresho_e0.cpp
  test_time_integration.cpp
  test_hubble_flow.cpp
)
target_include_directories(sphs_scheme_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphs_scheme_tests PRIVATE sphs_physics GTest::gtest GTest::gtest_main)
gtest_discover_tests(sphs_scheme_tests DISCOVERY_TIMEOUT 60)

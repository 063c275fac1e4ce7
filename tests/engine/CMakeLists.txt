# Engine tests: space, task graph == brute force, determinism,
# overlap of loops, plan, limiter, rebuild criterion.
foreach(_d 1 2 3)
  add_executable(test_engine_brute_force_${_d}d test_brute_force_${_d}d.cpp)
  target_link_libraries(test_engine_brute_force_${_d}d PRIVATE sphs_engine_instances GTest::gtest_main)
  gtest_discover_tests(test_engine_brute_force_${_d}d DISCOVERY_TIMEOUT 60)
endforeach()

add_executable(test_engine_space test_space.cpp)
target_link_libraries(test_engine_space PRIVATE sphs_space TBB::tbb GTest::gtest_main)
gtest_discover_tests(test_engine_space DISCOVERY_TIMEOUT 60)

add_executable(test_engine_timeline test_timeline.cpp)
target_link_libraries(test_engine_timeline PRIVATE sphs_engine_instances GTest::gtest_main)
gtest_discover_tests(test_engine_timeline DISCOVERY_TIMEOUT 60)

# The small-box harness through the engine (EngineEvaluator, engine/runner/engine_evaluator.hpp).
add_executable(test_engine_harness test_harness_engine.cpp)
target_link_libraries(test_engine_harness PRIVATE sphs_driver GTest::gtest_main)
gtest_discover_tests(test_engine_harness DISCOVERY_TIMEOUT 60)

# TimeIntegration:conservative_pairs: momentum and mass to round-off on several bins.
add_executable(test_engine_conservative_pairs test_conservative_pairs.cpp)
target_link_libraries(test_engine_conservative_pairs PRIVATE sphs_engine_instances GTest::gtest_main)
gtest_discover_tests(test_engine_conservative_pairs DISCOVERY_TIMEOUT 60)

# Canonical order (shuffled ICs, restarts after rebuilds), species (dark matter beside
# the gas, a run without gas), the time line.
add_executable(test_engine_canonical_order test_canonical_order.cpp)
target_link_libraries(test_engine_canonical_order PRIVATE sphs_engine_instances GTest::gtest_main)
gtest_discover_tests(test_engine_canonical_order DISCOVERY_TIMEOUT 60)

# Self-gravity through the engine: FMM vs direct summation, every pair once, momentum,
# threads and restarts, a two-body orbit without hydro; periodic boxes against Ewald, small
# periodic boxes (lattices, few top cells), the mesh step, comoving runs.
add_executable(test_engine_gravity test_gravity.cpp test_gravity_periodic.cpp
                                   test_gravity_small_box.cpp test_gravity_mesh_step.cpp
                                   test_comoving.cpp)
target_link_libraries(test_engine_gravity PRIVATE sphs_engine_instances GTest::gtest_main)
gtest_discover_tests(test_engine_gravity DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gravity)

# Geometry extremes ("Numerical stability at the extremes"): coordinates near
# 1e6 and a bulk velocity of 100 sound speeds, smoothing lengths over four decades, fewer
# particles than neighbours in a periodic box. All through the real engine (factory, task
# graph, scheduler) against a centred/resting run or the brute force.
# The quick versions run by default (each < 10 s); the long ones carry the label stability.
# test_pressure_start: the start-up from scene pressures (contact_2d Scene:scheme_equilibrium).
add_executable(test_engine_geometry test_offset_boost.cpp test_h_range.cpp test_few_particles.cpp
               test_pressure_start.cpp)
target_link_libraries(test_engine_geometry PRIVATE sphs_engine_instances sphs_scene
                      GTest::gtest_main)
gtest_discover_tests(test_engine_geometry DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)

add_executable(test_engine_geometry_stability test_geometry_stability.cpp)
target_link_libraries(test_engine_geometry_stability PRIVATE sphs_engine_instances sphs_scene
                      GTest::gtest_main)
gtest_discover_tests(test_engine_geometry_stability DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS stability TIMEOUT 3600)

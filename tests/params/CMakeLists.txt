# Parameter schema, units, statistics and step-log tests (owner: foundation).
add_executable(params_tests
  test_scene_registration.cpp
  errors_test.cpp
  values_test.cpp
  statistics_test.cpp)
target_link_libraries(params_tests PRIVATE sphs_params sphs_units sphs_log GTest::gtest_main)
gtest_discover_tests(params_tests TEST_PREFIX "params." PROPERTIES LABELS "params")

# The built-in scenes' keys in the schema (needs the scene registry of engine/scene).
if(TARGET sphs_scene_parameters)
  add_executable(scene_schema_tests scene_schema_test.cpp)
  target_link_libraries(scene_schema_tests PRIVATE sphs_scene_parameters GTest::gtest_main)
  gtest_discover_tests(scene_schema_tests TEST_PREFIX "params." PROPERTIES LABELS "params")
endif()

# The parameter file as typed settings (engine/settings), and what they feed: the
# schemes' switch bounds against the schemes' own defaults, the units.
if(TARGET sphs_settings AND TARGET sphs_scene_parameters)
  add_executable(settings_tests
    run_settings_test.cpp
    scheme_defaults_test.cpp
    units_test.cpp
    test_scene_registration.cpp)
  target_link_libraries(settings_tests PRIVATE sphs_settings sphs_scene_parameters
                        GTest::gtest_main)
  gtest_discover_tests(settings_tests TEST_PREFIX "params." PROPERTIES LABELS "params")
endif()

# tests/io: HDF5 ICs and snapshots, IC validation, scenes.
add_executable(test_io
  ic_file_builder.cpp
  test_bad_ic.cpp
  test_round_trip.cpp
  test_snapshot_safety.cpp
  test_python_readers.cpp)
target_link_libraries(test_io PRIVATE sphs_io sphs_scene sphs_options HDF5::HDF5 GTest::gtest_main)
target_compile_definitions(test_io PRIVATE
  SPHS_IO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}" SPHS_PYTHON="/usr/bin/python3")
gtest_discover_tests(test_io DISCOVERY_MODE PRE_TEST PROPERTIES LABELS io)

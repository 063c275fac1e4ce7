# Tests of the task graph, the oneTBB scheduler, profiling and replay.
add_executable(test_tasks
  test_task_graph.cpp
  test_scheduler.cpp
  test_profile.cpp
  test_replay.cpp
  test_async.cpp
)
target_link_libraries(test_tasks PRIVATE sphs_tasks GTest::gtest_main)
gtest_discover_tests(test_tasks TEST_PREFIX "tasks." DISCOVERY_TIMEOUT 60)

# Writes a profile and a graph dump that the Python scripts below read.
add_executable(tasks_profile_demo profile_demo.cpp)
target_link_libraries(tasks_profile_demo PRIVATE sphs_tasks)

set(_demo_dir ${CMAKE_CURRENT_BINARY_DIR}/profile_demo)
add_test(NAME tasks.profile_demo
         COMMAND tasks_profile_demo ${_demo_dir}/profile.csv ${_demo_dir}/graph.csv)
set_tests_properties(tasks.profile_demo PROPERTIES FIXTURES_SETUP tasks_profile_files)
add_test(NAME tasks.plot_task_timeline
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/plot_task_timeline.py
                 ${_demo_dir}/profile.csv -o ${_demo_dir}/timeline.png --step 1)
add_test(NAME tasks.replay_profile
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/replay_profile.py
                 ${_demo_dir}/profile.csv ${_demo_dir}/graph.csv --step 1 --check)
set_tests_properties(tasks.plot_task_timeline tasks.replay_profile
                     PROPERTIES FIXTURES_REQUIRED tasks_profile_files)

# ThreadSanitizer builds (scripts/sanitize.sh tsan): the annotations of tasks/scheduler.hpp must
# hide only TBB's own hand-off, not a race between two task bodies.
if(SPHS_SANITIZE MATCHES "thread")
  add_executable(tsan_race_probe tsan_race_probe.cpp)
  target_link_libraries(tsan_race_probe PRIVATE sphs_tasks)
  add_test(NAME tasks.tsan_reports_a_race_between_independent_tasks COMMAND tsan_race_probe)
  set_tests_properties(tasks.tsan_reports_a_race_between_independent_tasks PROPERTIES
                       WILL_FAIL TRUE)
  add_test(NAME tasks.tsan_accepts_the_same_tasks_in_a_chain COMMAND tsan_race_probe ordered)
endif()

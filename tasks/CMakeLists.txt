# tasks/: task graph, oneTBB scheduler and profiling. Knows nothing of SPH.
add_library(sphs_tasks STATIC
  task_graph.cpp
  task_profile.cpp
  scheduler.cpp
  completion.cpp
  pending_events.cpp
  replay.cpp
)
target_include_directories(sphs_tasks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphs_tasks PUBLIC sphs_options TBB::tbb)

# ThreadSanitizer builds: TBB tasks are spawned from an uninstrumented unit (scheduler.hpp,
# "ThreadSanitizer builds").
if(SPHS_SANITIZE MATCHES "thread")
  target_sources(sphs_tasks PRIVATE tsan_spawn.cpp)
  set_source_files_properties(tsan_spawn.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=thread)
endif()

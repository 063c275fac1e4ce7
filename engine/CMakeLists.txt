# engine/: joins physics and tasks. One sub-library per folder, each with its own
# CMakeLists.txt; the order below is the dependency order.
add_library(sphs_engine_core INTERFACE)
target_include_directories(sphs_engine_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphs_engine_core INTERFACE sphs_options sphs_physics)

foreach(sub units params log io scene settings timeline space mpi modules driver runner app)
  add_subdirectory(${sub})
endforeach()

# engine/log: spdlog set-up, banner, step lines, progress bar, statistics.txt.
add_library(sphs_log STATIC logging.cpp step_log.cpp statistics.cpp version.cpp)
target_link_libraries(sphs_log PUBLIC sphs_engine_core sphs_units spdlog::spdlog)
# version() and git_revision() come from the top-level project (CMakeLists.txt).
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS
  "SPHS_VERSION=\"${PROJECT_VERSION}\";SPHS_GIT_REVISION=\"${SPHS_GIT_REVISION}\"")

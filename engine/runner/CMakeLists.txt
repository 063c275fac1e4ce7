# engine/runner: the factory (driver + modules of a run) and the `sphs run/check/ic`
# commands.
add_library(sphs_engine_instances STATIC factory.cpp ${SPHS_HYDRO_INSTANCE_SOURCES})
target_include_directories(sphs_engine_instances PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sphs_engine_instances PUBLIC sphs_driver)

# The commands (command_run / command_check / command_ic of commands.hpp).
add_library(sphs_runner STATIC checkpoint.cpp commands.cpp comoving_outputs.cpp
            decompose_command.cpp run_setup.cpp snapshot_description.cpp snapshot_map.cpp
            stop_signal.cpp)
# scripts/sphs_map.py is looked for in the source tree when not beside the executable.
set_source_files_properties(snapshot_map.cpp PROPERTIES COMPILE_DEFINITIONS
                            SPHS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(sphs_runner PUBLIC sphs_engine_instances sphs_settings sphs_params sphs_io
                      sphs_log sphs_scene sphs_units sphs_mpi)

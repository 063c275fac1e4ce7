# engine/app: the `sphs` executable.

# The scenes' declared keys -> parameter schema rows. A library of its own so that
# tests loading parameter files with a Scene section can link it too.
add_library(sphs_scene_parameters STATIC scene_parameters.cpp)
target_link_libraries(sphs_scene_parameters PUBLIC sphs_params sphs_scene)

add_executable(sphs main.cpp swift_flags.cpp)
target_link_libraries(sphs PRIVATE sphs_params sphs_units sphs_log sphs_scene_parameters
                      sphs_runner sphs_mpi CLI11::CLI11)
set_target_properties(sphs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Generated from the schema: docs/parameters.md (cmake --build <dir> --target parameters_doc)
# and params/defaults.yml (--target parameters_defaults; test params.defaults_in_sync).
add_custom_target(parameters_doc
  COMMAND ${CMAKE_COMMAND} -DSPHS=$<TARGET_FILE:sphs> -DOPTION=--list-parameters
          -DOUT=${PROJECT_SOURCE_DIR}/docs/parameters.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_generated_file.cmake
  DEPENDS sphs
  COMMENT "Writing docs/parameters.md from sphs check --list-parameters"
  VERBATIM)
add_custom_target(parameters_defaults
  COMMAND ${CMAKE_COMMAND} -DSPHS=$<TARGET_FILE:sphs> -DOPTION=--print-defaults
          -DOUT=${PROJECT_SOURCE_DIR}/params/defaults.yml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_generated_file.cmake
  DEPENDS sphs
  COMMENT "Writing params/defaults.yml from sphs check --print-defaults"
  VERBATIM)

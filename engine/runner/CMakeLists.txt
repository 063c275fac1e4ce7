# engine/runner (owner: engine): the task graph, its bodies, the time line, the
# factory and the `sphs run/check/ic` commands.
#
# sphs_engine_instances: the factory plus one generated translation unit per
# (scheme, kernel, dimension) = 3 x 6 x 3 = 54 small units (engine_instance.cpp.in).
set(_sphs_kernels cubic quintic wendland_c2 wendland_c4 wendland_c6 hoct4)
set(_sphs_kernel_classes CubicKernel QuinticKernel WendlandC2Kernel WendlandC4Kernel
    WendlandC6Kernel Hoct4Kernel)
set(_sphs_schemes classic osph sphs)
set(_sphs_scheme_classes ClassicScheme OsphScheme SphsScheme)
# Development builds may compile fewer kernels (e.g. -DSPHS_ENGINE_KERNELS="cubic;hoct4");
# the factory then reports the missing combinations as an input error.
set(SPHS_ENGINE_KERNELS "${_sphs_kernels}" CACHE STRING "kernels compiled into the engine")
set(_sphs_instances "")
set(SPHS_DECLARATIONS "")
set(SPHS_ENTRIES "")
foreach(SPHS_DIM 1 2 3)
  foreach(_s RANGE 2)
    list(GET _sphs_schemes ${_s} SPHS_SCHEME)
    list(GET _sphs_scheme_classes ${_s} SPHS_SCHEME_CLASS)
    foreach(_k RANGE 5)
      list(GET _sphs_kernels ${_k} _kname)
      if(NOT _kname IN_LIST SPHS_ENGINE_KERNELS)
        continue()
      endif()
      list(GET _sphs_kernel_classes ${_k} SPHS_KERNEL_CLASS)
      set(SPHS_FUNCTION make_engine_${SPHS_SCHEME}_${_kname}_${SPHS_DIM}d)
      set(_out ${CMAKE_CURRENT_BINARY_DIR}/instances/engine_${SPHS_SCHEME}_${_kname}_${SPHS_DIM}d.cpp)
      configure_file(engine_instance.cpp.in ${_out} @ONLY)
      list(APPEND _sphs_instances ${_out})
      string(APPEND SPHS_DECLARATIONS
             "std::unique_ptr<Simulation> ${SPHS_FUNCTION}(const SchemeChoice&, ParticleData, const Box&, const EngineSettings&);\n")
      string(APPEND SPHS_ENTRIES
             "      {${SPHS_DIM}, \"${SPHS_SCHEME}\", \"${_kname}\", &${SPHS_FUNCTION}},\n")
    endforeach()
  endforeach()
endforeach()
configure_file(engine_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/instances/engine_table.cpp @ONLY)
list(APPEND _sphs_instances ${CMAKE_CURRENT_BINARY_DIR}/instances/engine_table.cpp)

add_library(sphs_engine_instances STATIC factory.cpp ${_sphs_instances})
target_include_directories(sphs_engine_instances PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sphs_engine_instances PUBLIC sphs_engine_core sphs_space sphs_tasks sphs_physics)

# The commands (command_run / command_check / command_ic of commands.hpp).
if(TARGET sphs_settings AND TARGET sphs_log)
  add_library(sphs_runner STATIC checkpoint.cpp commands.cpp run_setup.cpp stop_signal.cpp)
  target_link_libraries(sphs_runner PUBLIC sphs_engine_instances sphs_settings sphs_params sphs_io
                        sphs_log sphs_scene sphs_units)
endif()

# engine/modules: what a step computes, one folder per module (module.hpp).
#
# sphs_modules: everything compiled once (time integration, dark matter, the hydro
# module's graph and bookkeeping). sphs_hydro_instances: one generated translation
# unit per (scheme, kernel, dimension) = 3 x 6 x 3 = 54 (hydro/hydro_instance.cpp.in),
# each including only its own scheme, and the table of them (hydro/hydro_table.cpp.in).
add_library(sphs_modules STATIC
  time_integration/time_integration.cpp
  time_integration/limiter_bins.cpp
  dark_matter/dark_matter_module.cpp
  gravity/gravity_layout.cpp
  gravity/gravity_module.cpp
  gravity/fmm_orders.cpp
  cooling/cooling_module.cpp
  external_potential/external_potential_module.cpp
  hydro/hydro_module.cpp)
target_link_libraries(sphs_modules PUBLIC sphs_timeline sphs_space sphs_tasks sphs_physics)

# The kernels and schemes are listed once, in physics/kernels/kernel_registry.hpp and
# physics/hydro/scheme_registry.hpp: their X(name, Class...) lines are read here.
function(sphs_read_registry file names classes)
  file(READ ${file} _text)
  string(REGEX MATCHALL "\n  X\\([a-z0-9_]+, [A-Za-z0-9]+" _entries "${_text}")
  set(_n "")
  set(_c "")
  foreach(_entry IN LISTS _entries)
    string(REGEX REPLACE ".*X\\(([a-z0-9_]+), ([A-Za-z0-9]+)" "\\1" _name "${_entry}")
    string(REGEX REPLACE ".*X\\(([a-z0-9_]+), ([A-Za-z0-9]+)" "\\2" _class "${_entry}")
    list(APPEND _n ${_name})
    list(APPEND _c ${_class})
  endforeach()
  set(${names} ${_n} PARENT_SCOPE)
  set(${classes} ${_c} PARENT_SCOPE)
endfunction()
sphs_read_registry(${PROJECT_SOURCE_DIR}/physics/kernels/kernel_registry.hpp _sphs_kernels
                   _sphs_kernel_classes)
sphs_read_registry(${PROJECT_SOURCE_DIR}/physics/hydro/scheme_registry.hpp _sphs_schemes
                   _sphs_scheme_classes)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/physics/kernels/kernel_registry.hpp
             ${PROJECT_SOURCE_DIR}/physics/hydro/scheme_registry.hpp)
list(LENGTH _sphs_kernels _sphs_kernel_count)
list(LENGTH _sphs_schemes _sphs_scheme_count)
math(EXPR _sphs_last_kernel "${_sphs_kernel_count} - 1")
math(EXPR _sphs_last_scheme "${_sphs_scheme_count} - 1")
# Development builds may compile fewer kernels (e.g. -DSPHS_ENGINE_KERNELS="cubic;hoct4");
# the factory then reports the missing combinations as an input error.
set(SPHS_ENGINE_KERNELS "${_sphs_kernels}" CACHE STRING "kernels compiled into the engine")
set(_sphs_instances "")
set(SPHS_DECLARATIONS "")
set(SPHS_ENTRIES "")
foreach(SPHS_DIM 1 2 3)
  foreach(_s RANGE ${_sphs_last_scheme})
    list(GET _sphs_schemes ${_s} SPHS_SCHEME)
    list(GET _sphs_scheme_classes ${_s} SPHS_SCHEME_CLASS)
    foreach(_k RANGE ${_sphs_last_kernel})
      list(GET _sphs_kernels ${_k} _kname)
      if(NOT _kname IN_LIST SPHS_ENGINE_KERNELS)
        continue()
      endif()
      list(GET _sphs_kernel_classes ${_k} SPHS_KERNEL_CLASS)
      set(SPHS_FUNCTION make_hydro_${SPHS_SCHEME}_${_kname}_${SPHS_DIM}d)
      set(_out ${CMAKE_CURRENT_BINARY_DIR}/instances/hydro_${SPHS_SCHEME}_${_kname}_${SPHS_DIM}d.cpp)
      configure_file(hydro/hydro_instance.cpp.in ${_out} @ONLY)
      list(APPEND _sphs_instances ${_out})
      string(APPEND SPHS_DECLARATIONS
             "std::unique_ptr<Module> ${SPHS_FUNCTION}(EngineCore&, const SchemeChoice&);\n"
             "FieldSet ${SPHS_FUNCTION}_fields(const SchemeChoice&);\n"
             "bool ${SPHS_FUNCTION}_gradient_loop();\n")
      string(APPEND SPHS_ENTRIES
             "      {${SPHS_DIM}, \"${SPHS_SCHEME}\", \"${_kname}\", &${SPHS_FUNCTION}, "
             "&${SPHS_FUNCTION}_fields, &${SPHS_FUNCTION}_gradient_loop},\n")
    endforeach()
  endforeach()
endforeach()
configure_file(hydro/hydro_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/instances/hydro_table.cpp @ONLY)
list(APPEND _sphs_instances ${CMAKE_CURRENT_BINARY_DIR}/instances/hydro_table.cpp)
set(SPHS_HYDRO_INSTANCE_SOURCES ${_sphs_instances} PARENT_SCOPE)

# examples/common/: analytic and reference solutions of the validation problems
# (docs/physics.md sections 8 and 10), pure functions without engine dependency.
# Used by the validation tests and the checker tool.
add_library(sphs_solutions STATIC
  riemann.cpp
  sedov.cpp
  noh.cpp
  kelvin_helmholtz.cpp
  kelvin_helmholtz_linear.cpp
  blob.cpp
  error_norms.cpp)
# Include root examples/: #include "common/riemann.hpp".
target_include_directories(sphs_solutions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sphs_solutions PUBLIC sphs_options)

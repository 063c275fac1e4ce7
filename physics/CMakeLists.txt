# physics/: pure numerics over particle data.
# Mostly header-only (kernels and pair functions must inline into the loops);
# the few non-hot functions (failure reports, the O(N^2) gravity references) live
# in .cpp files.
add_library(sphs_physics STATIC
  smoothing_length/smoothing_length_report.cpp
  gravity/periodic_reference.cpp
  gravity/pm_mesh.cpp
  gravity/direct_summation.cpp
  gravity/ewald.cpp
  cosmology/background.cpp
  cosmology/cosmology.cpp
  cosmology/quadrature.cpp
  cosmology/growth.cpp
  cosmology/transfer_function.cpp
  cosmology/power_spectrum.cpp
  cosmology/fourier_grid.cpp
  cosmology/random_field.cpp
  cosmology/constrained_peak.cpp
  cosmology/lagrangian_perturbations.cpp
  cosmology/initial_conditions.cpp
  cooling/ionisation_equilibrium.cpp
  cooling/cooling_function.cpp
  cooling/cooling_curve.cpp
  cooling/cooling_model.cpp
  potentials/hydrostatic_halo.cpp
)
target_include_directories(sphs_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The error types (support/errors.hpp) live in physics, the lowest layer; the engine
# re-exports them as core/error.hpp.
target_link_libraries(sphs_physics PUBLIC sphs_options)
# The particle mesh (gravity/pm_mesh.cpp); its header does not include fftw3.h.
target_link_libraries(sphs_physics PRIVATE PkgConfig::FFTW3)
# The cosmology's quadratures and ODEs (cosmology/*.cpp); no header includes GSL.
target_link_libraries(sphs_physics PRIVATE PkgConfig::GSL)
# The exact gravity references parallelise their loop over sinks with
# tbb::parallel_for (a plain loop, no tasks).
target_link_libraries(sphs_physics PRIVATE TBB::tbb)

cmake_minimum_required(VERSION 3.25)
# FindHDF5 needs the C language enabled.
project(sphs VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "SPHS smoothed particle hydrodynamics on a dependency-driven task graph")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPHS_NATIVE "Optimise for the build machine (-march=native)" ON)
option(SPHS_BUILD_TESTS "Build the tests" ON)
option(SPHS_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
set(SPHS_SANITIZE "" CACHE STRING "Sanitizers: address,undefined | thread | empty")

find_package(TBB CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(spdlog CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
# FFTW3 for the particle mesh of periodic gravity (libfftw3-dev ships a
# pkg-config file, no CMake package).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# GSL for the quadratures and ODEs of the cosmology (libgsl-dev, pkg-config file).
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
# Open MPI (libopenmpi-dev, the C API) for runs over several processes under mpirun,
# and METIS (libmetis-dev, no CMake package) for the domain decomposition
# (docs/mpi.md). Each is built in when found, unless switched off; asked for and
# missing is an error.
find_package(MPI QUIET COMPONENTS C)
find_path(METIS_INCLUDE_DIR metis.h)
find_library(METIS_LIBRARY metis)
set(_sphs_metis_found OFF)
if(METIS_INCLUDE_DIR AND METIS_LIBRARY)
  set(_sphs_metis_found ON)
endif()
# Caches written while the option was a placeholder hold OFF by default: forget that value.
get_property(_sphs_mpi_doc CACHE SPHS_ENABLE_MPI PROPERTY HELPSTRING)
if(_sphs_mpi_doc MATCHES "not implemented")
  unset(SPHS_ENABLE_MPI CACHE)
endif()
option(SPHS_ENABLE_MPI "Build with Open MPI (sphs runs under mpirun; default: ON when found)"
       ${MPI_C_FOUND})
option(SPHS_ENABLE_METIS "Build with METIS (the metis decompositions; default: ON when found)"
       ${_sphs_metis_found})
if(SPHS_ENABLE_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "SPHS_ENABLE_MPI is ON but no MPI C library was found: install "
                      "libopenmpi-dev openmpi-bin (bash scripts/install-dependencies.sh) or "
                      "configure with -DSPHS_ENABLE_MPI=OFF")
endif()
if(SPHS_ENABLE_METIS AND NOT _sphs_metis_found)
  message(FATAL_ERROR "SPHS_ENABLE_METIS is ON but metis.h or libmetis was not found: install "
                      "libmetis-dev (bash scripts/install-dependencies.sh) or configure with "
                      "-DSPHS_ENABLE_METIS=OFF")
endif()
message(STATUS "sphs: MPI ${SPHS_ENABLE_MPI}, METIS ${SPHS_ENABLE_METIS}")

# Warnings and optimisation flags shared by every target of ours.
add_library(sphs_options INTERFACE)
target_compile_options(sphs_options INTERFACE -Wall -Wextra -Wpedantic)
# Value-preserving optimisation: sqrt without the errno branch, whose
# possible libm call also stops loads being hoisted out of the pair loops, and
# if-conversion of floating-point code (sphs never traps on FP exceptions).
# Neither changes any result; -ffast-math-style reassociation is NOT used.
target_compile_options(sphs_options INTERFACE -fno-math-errno -fno-trapping-math)
if(SPHS_NATIVE)
  target_compile_options(sphs_options INTERFACE -march=native)
endif()
# Sanitizer builds (scripts/sanitize.sh): every target of ours is instrumented through
# sphs_options. UBSan aborts on the first report (no recovery) so that ctest sees a failure.
if(SPHS_SANITIZE)
  set(_sphs_sanitize_flags -fsanitize=${SPHS_SANITIZE} -fno-omit-frame-pointer -g)
  if(SPHS_SANITIZE MATCHES "undefined")
    list(APPEND _sphs_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  # GCC 12 with sanitizer instrumentation warns inside libstdc++'s <regex>
  # (_State's std::function "may be used uninitialized"): a known false positive
  # of the instrumented code, absent from normal builds.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND _sphs_sanitize_flags -Wno-maybe-uninitialized)
  endif()
  target_compile_options(sphs_options INTERFACE ${_sphs_sanitize_flags})
  target_link_options(sphs_options INTERFACE -fsanitize=${SPHS_SANITIZE})
endif()

# Git revision for the /Code group of snapshots and --version.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SPHS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SPHS_GIT_REVISION)
  set(SPHS_GIT_REVISION "unknown")
endif()

add_subdirectory(physics)
add_subdirectory(examples/common)  # the analytic solutions (validation)
add_subdirectory(tasks)
add_subdirectory(engine)

if(SPHS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SPHS_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)  # libbenchmark-dev (scripts/install-dependencies.sh)
  add_subdirectory(bench)
endif()

# The domain decomposition and the processes of a run (docs/mpi.md). Labels:
# `decomposition` (no MPI needed, in the default run) and `mpi` (under mpirun).
add_executable(test_decomposition test_decomposition.cpp)
target_link_libraries(test_decomposition PRIVATE sphs_mpi TBB::tbb GTest::gtest_main)
gtest_discover_tests(test_decomposition DISCOVERY_TIMEOUT 60 PROPERTIES LABELS decomposition)

# The communicator as one process (no MPI call at all) and, below, as 2 processes.
add_executable(test_communicator test_communicator.cpp)
target_link_libraries(test_communicator PRIVATE sphs_mpi)
add_test(NAME mpi.communicator_serial COMMAND test_communicator)
set_tests_properties(mpi.communicator_serial PROPERTIES LABELS mpi TIMEOUT 60)

# sphs decompose on one process: the report, the table file, the errors.
set(_metis no-metis)
if(SPHS_ENABLE_METIS)
  set(_metis metis)
endif()
add_test(NAME decomposition.cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/decompose_cli.py
                 $<TARGET_FILE:sphs> ${PROJECT_SOURCE_DIR}/examples
                 ${CMAKE_CURRENT_BINARY_DIR}/decompose_cli ${_metis})
set_tests_properties(decomposition.cli PROPERTIES LABELS decomposition TIMEOUT 300)

# Under mpirun -np 2 (as root: --allow-run-as-root and the OMPI_ALLOW_RUN_AS_ROOT
# variables; --oversubscribe --bind-to none for a small, shared machine).
# AddressSanitizer builds (scripts/sanitize.sh): Open MPI's components, unloaded by
# MPI_Finalize, leave ~120 KB that LeakSanitizer reports without frames (an unknown
# module), so no suppression can name them; leak checks are off for the processes mpirun
# starts, the rest of ASan and UBSan stays on (and every test without mpirun checks leaks).
set(_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
if(SPHS_SANITIZE MATCHES "address")
  list(APPEND _mpi_env
       "ASAN_OPTIONS=halt_on_error=1:detect_leaks=0:detect_stack_use_after_return=1")
endif()
if(SPHS_ENABLE_MPI)
  find_program(SPHS_MPIEXEC NAMES mpirun mpiexec)
  if(SPHS_MPIEXEC)
    add_test(NAME mpi.mpirun_smoke
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpirun_smoke.py
                     ${SPHS_MPIEXEC} $<TARGET_FILE:sphs> ${PROJECT_SOURCE_DIR}/examples
                     ${CMAKE_CURRENT_BINARY_DIR}/mpirun_smoke ${_metis})
    set_tests_properties(mpi.mpirun_smoke PROPERTIES LABELS mpi TIMEOUT 300 ENVIRONMENT
                         "${_mpi_env}")
    add_test(NAME mpi.communicator_np2
             COMMAND ${SPHS_MPIEXEC} --allow-run-as-root --oversubscribe --bind-to none -np 2
                     $<TARGET_FILE:test_communicator>)
    set_tests_properties(mpi.communicator_np2 PROPERTIES LABELS mpi TIMEOUT 120 ENVIRONMENT
                         "${_mpi_env}")
  endif()
endif()

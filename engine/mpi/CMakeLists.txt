# engine/mpi: the processes of a run (communicator) and the domain decomposition of
# the top-level cells (docs/mpi.md). MPI and METIS are private to this library: nothing
# else includes their headers, and without them the same interface runs serially
# (communicator) or refuses the METIS methods (decomposition).
add_library(sphs_mpi STATIC communicator.cpp decomposition.cpp metis_partition.cpp
            cell_graph.cpp)
target_link_libraries(sphs_mpi PUBLIC sphs_engine_core sphs_space)
if(SPHS_ENABLE_MPI)
  set_source_files_properties(communicator.cpp PROPERTIES COMPILE_DEFINITIONS
                              "SPHS_WITH_MPI;OMPI_SKIP_MPICXX;MPICH_SKIP_MPICXX")
  target_link_libraries(sphs_mpi PRIVATE MPI::MPI_C)
endif()
if(SPHS_ENABLE_METIS)
  set_source_files_properties(metis_partition.cpp PROPERTIES COMPILE_DEFINITIONS SPHS_WITH_METIS)
  target_include_directories(sphs_mpi PRIVATE ${METIS_INCLUDE_DIR})
  target_link_libraries(sphs_mpi PRIVATE ${METIS_LIBRARY})
endif()

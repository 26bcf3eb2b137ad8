ringtwist_test(studies_area_library_test area_library_test.cpp LIBS ringtwist::studies)
ringtwist_test(studies_engine_map_test engine_map_test.cpp ONE_PROCESS LIBS ringtwist::io)
ringtwist_test(studies_deactivation_test deactivation_test.cpp LIBS ringtwist::io)
# The same map under mpirun (2 ranks) and on threads: byte-identical outputs.
# (Not in the sanitizer build: OpenMPI's own allocations would be reported as leaks.)
if(RINGTWIST_HAVE_MPI AND MPIEXEC_EXECUTABLE AND NOT RINGTWIST_SANITIZE)
  add_test(NAME studies_mpi_map_same_bytes
           COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DRINGTWIST=$<TARGET_FILE:ringtwist>
                   -DCASE=${PROJECT_SOURCE_DIR}/cases/engine_5p4_v8_2000rpm.toml
                   -DOUT=${CMAKE_BINARY_DIR}/case_runs/mpi_map -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_map_compare.cmake)
  add_test(NAME studies_mpi_deactivation_same_bytes
           COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DRINGTWIST=$<TARGET_FILE:ringtwist>
                   -DCASE=${PROJECT_SOURCE_DIR}/cases/engine_5p4_v8_2000rpm.toml
                   -DOUT=${CMAKE_BINARY_DIR}/case_runs/mpi_deactivation
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_deactivation_compare.cmake)
endif()
ringtwist_test(studies_optimiser_test optimiser_test.cpp LIBS ringtwist::studies)
ringtwist_test(studies_optimisation_test optimisation_test.cpp LIBS ringtwist::io)
# The same optimisation under mpirun (2 ranks) and on threads: byte-identical history.
if(RINGTWIST_HAVE_MPI AND MPIEXEC_EXECUTABLE AND NOT RINGTWIST_SANITIZE)
  add_test(NAME studies_mpi_optimise_same_bytes
           COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DRINGTWIST=$<TARGET_FILE:ringtwist>
                   -DCASES=${PROJECT_SOURCE_DIR}/cases
                   -DOUT=${CMAKE_BINARY_DIR}/case_runs/mpi_optimise -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_optimise_compare.cmake)
endif()

# Tests under mpirun with 2 and 3 ranks: a decomposed run against one rank
# (brick_decomposition_test.cpp), and the LAMMPS parity test with crater's run shared among
# the ranks. One OpenMP thread per rank, idle threads asleep: the ranks share the machine's cores.
add_library(crater_mpi_gtest_main STATIC mpi_gtest_main.cpp)
target_link_libraries(crater_mpi_gtest_main PUBLIC GTest::gtest MPI::MPI_C)
target_compile_definitions(crater_mpi_gtest_main PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)

add_executable(test_mpi_brick_decomposition brick_decomposition_test.cpp)
target_link_libraries(test_mpi_brick_decomposition PRIVATE crater_parallel crater_physics_support crater_mpi_gtest_main)

add_executable(test_mpi_lammps_parity ../lammps_parity_test.cpp)
target_compile_definitions(test_mpi_lammps_parity PRIVATE CRATER_PARITY_OVER_RANKS)
target_link_libraries(test_mpi_lammps_parity PRIVATE crater_parallel crater_lammps_reference crater_mpi_gtest_main)

# (and 4 ranks for the decomposition: 2 x 2 bricks in 3D)
foreach(test brick_decomposition lammps_parity)
  set(rank_counts 2 3)
  if(test STREQUAL "brick_decomposition")
    list(APPEND rank_counts 4)
  endif()
  foreach(ranks IN LISTS rank_counts)
    add_test(NAME mpi_${test}_${ranks}_ranks
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:test_mpi_${test}>)
    # (a rank failing before a collective call leaves the others waiting: the timeout ends them)
    set_tests_properties(mpi_${test}_${ranks}_ranks PROPERTIES TIMEOUT 180
                         ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  endforeach()
endforeach()

# Tests under mpirun with 2 and 3 ranks: a decomposed run against one rank
# (slab_decomposition_test.cpp), and the LAMMPS parity test with crater's run shared among
# the ranks. One OpenMP thread per rank, idle threads asleep: the ranks share the machine's cores.
add_library(crater_mpi_gtest_main STATIC mpi_gtest_main.cpp)
target_link_libraries(crater_mpi_gtest_main PUBLIC GTest::gtest MPI::MPI_C)
target_compile_definitions(crater_mpi_gtest_main PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)

add_executable(test_mpi_slab_decomposition slab_decomposition_test.cpp)
target_link_libraries(test_mpi_slab_decomposition PRIVATE crater_parallel crater_physics_support crater_mpi_gtest_main)

add_executable(test_mpi_lammps_parity ../lammps_parity_test.cpp)
target_compile_definitions(test_mpi_lammps_parity PRIVATE CRATER_PARITY_OVER_RANKS)
target_link_libraries(test_mpi_lammps_parity PRIVATE crater_parallel crater_lammps_reference crater_mpi_gtest_main)

foreach(test slab_decomposition lammps_parity)
  foreach(ranks 2 3)
    add_test(NAME mpi_${test}_${ranks}_ranks
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:test_mpi_${test}>)
    # (a rank failing before a collective call leaves the others waiting: the timeout ends them)
    set_tests_properties(mpi_${test}_${ranks}_ranks PROPERTIES TIMEOUT 180
                         ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  endforeach()
endforeach()

# A decomposed run over 2 and 3 MPI ranks against one rank (slab_decomposition_test.cpp).
# One OpenMP thread per rank, idle threads asleep: the ranks share the machine's cores.
add_executable(test_mpi_slab_decomposition slab_decomposition_test.cpp)
target_link_libraries(test_mpi_slab_decomposition PRIVATE crater_parallel crater_physics_support GTest::gtest)
foreach(ranks 2 3)
  add_test(NAME mpi_slab_decomposition_${ranks}_ranks
           COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                   $<TARGET_FILE:test_mpi_slab_decomposition>)
  set_tests_properties(mpi_slab_decomposition_${ranks}_ranks PROPERTIES TIMEOUT 600
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endforeach()

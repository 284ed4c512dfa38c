include(GoogleTest)
add_executable(test_scene scene_test.cpp derived_parameters_test.cpp lammps_data_test.cpp)
target_link_libraries(test_scene PRIVATE crater_sim GTest::gtest_main)
target_compile_definitions(test_scene PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CRATER_BINARY="$<TARGET_FILE:crater>")
gtest_discover_tests(test_scene DISCOVERY_TIMEOUT 60)

# The fork guard (sim/fork_guard.hpp) with threads; also run under ThreadSanitizer
# (scripts/sanitize.sh tsan).
add_executable(test_fork_guard fork_guard_test.cpp)
target_link_libraries(test_fork_guard PRIVATE crater_sim GTest::gtest_main)
gtest_discover_tests(test_fork_guard DISCOVERY_TIMEOUT 60)

add_executable(test_lammps_parity lammps_parity_test.cpp)
target_link_libraries(test_lammps_parity PRIVATE crater_sim crater_lammps_reference GTest::gtest_main)
gtest_discover_tests(test_lammps_parity DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# LAMMPS data files both ways: LAMMPS-written beds run by the crater binary and by lmp,
# crater prepare's bed.data + bed.in read by lmp. One OpenMP thread: beds of a few hundred grains.
add_executable(test_lammps_files lammps_files_test.cpp)
target_link_libraries(test_lammps_files PRIVATE crater_io crater_sim crater_lammps_reference GTest::gtest_main)
target_compile_definitions(test_lammps_files PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CRATER_BINARY="$<TARGET_FILE:crater>")
add_dependencies(test_lammps_files crater)
gtest_discover_tests(test_lammps_files DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1")

add_subdirectory(io)

add_executable(test_app app/sweep_test.cpp app/run_guard_test.cpp app/prepare_test.cpp app/interrupt_test.cpp app/rerun_test.cpp app/resume_test.cpp
  app/mpi_ranks_test.cpp)
target_link_libraries(test_app PRIVATE crater_io GTest::gtest_main)
target_compile_definitions(test_app PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CRATER_BINARY="$<TARGET_FILE:crater>"
  CRATER_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_app crater)
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
add_subdirectory(render)
add_subdirectory(analysis)
add_subdirectory(physics)
add_subdirectory(mpi)
add_subdirectory(fuzz)

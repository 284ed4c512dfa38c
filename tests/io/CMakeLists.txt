include(GoogleTest)

# Writes frames until killed: the SIGKILL test's victim.
add_executable(archive_kill_helper archive_kill_helper.cpp)
target_link_libraries(archive_kill_helper PRIVATE crater_io crater_synthetic_frame)

add_executable(test_io
  hdf5_archive_test.cpp
  checkpoint_test.cpp
  vtu_sink_test.cpp
  lammps_dump_test.cpp
  engine_output_test.cpp
)
target_link_libraries(test_io PRIVATE crater_io crater_synthetic_frame GTest::gtest_main)
target_compile_definitions(test_io PRIVATE
  CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ARCHIVE_KILL_HELPER="$<TARGET_FILE:archive_kill_helper>")
add_dependencies(test_io archive_kill_helper)
# One OpenMP thread: the engine runs in a few tests on beds of ~200 grains, where threads
# only add waiting on a shared 2-core machine (17 s instead of 0.4 s measured).
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

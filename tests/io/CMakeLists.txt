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

# ParaView itself on a crater run's state script: Debian's paraview with its Python modules
# unpacked by scripts/install-deps.sh (python3-paraview cannot be installed beside
# python3-vtk9), run by /usr/bin/python3 under xvfb-run.
if(DEFINED ENV{PARAVIEW_PYTHON_CACHE})
  set(paraview_cache "$ENV{PARAVIEW_PYTHON_CACHE}")
else()
  set(paraview_cache "/var/cache/crater/paraview")
endif()
set(CRATER_PARAVIEW_PYTHONPATH "${paraview_cache}/usr/lib/python3/dist-packages" CACHE PATH
    "ParaView's Python modules (python3-paraview unpacked by scripts/install-deps.sh)")
add_executable(test_paraview paraview_state_test.cpp ${CMAKE_SOURCE_DIR}/tests/analysis/png_check.cpp)
target_link_libraries(test_paraview PRIVATE crater_sim VTK::IOImage GTest::gtest_main)
target_compile_definitions(test_paraview PRIVATE
  CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CRATER_BINARY="$<TARGET_FILE:crater>"
  CRATER_PARAVIEW_PYTHONPATH="${CRATER_PARAVIEW_PYTHONPATH}")
add_dependencies(test_paraview crater)
gtest_discover_tests(test_paraview DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

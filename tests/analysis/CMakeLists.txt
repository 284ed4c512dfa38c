add_executable(test_analysis
  statistics_test.cpp
  fabric_tensor_test.cpp
  power_law_fit_test.cpp
  arrival_detection_test.cpp
  drag_law_test_test.cpp
  energy_budget_test.cpp
  time_series_test.cpp
  analyze_test.cpp
  synthetic_run.cpp
  png_check.cpp
  plot_png_test.cpp
  early_peak_force_test.cpp
  scaling_over_realisations_test.cpp
  stop_and_go_test.cpp
  cross_correlation_test.cpp
  force_pulses_test.cpp
  intruder_window_test.cpp
  bottom_displacement_test.cpp
  peak_transient_test.cpp
  drag_law_leave_one_out_test.cpp
)
target_link_libraries(test_analysis PRIVATE crater_analysis GTest::gtest_main)
target_compile_definitions(test_analysis PRIVATE
  CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CRATER_BINARY="$<TARGET_FILE:crater>"
  CRATER_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_analysis crater)
gtest_discover_tests(test_analysis DISCOVERY_TIMEOUT 60)

# With io/ merged, the frames path end to end: run.h5 written by io's archive sink and
# read back by `crater analyze` through open_snapshots.
if(TARGET crater_io)
  target_sources(test_analysis PRIVATE analyze_archive_test.cpp)
  target_link_libraries(test_analysis PRIVATE crater_io)
endif()

add_executable(test_render
  headless_context_test.cpp
  force_chain_pixels_test.cpp
  displacement_pixels_test.cpp
  quantity_colour_test.cpp
  photoelastic_test.cpp
  video_sink_test.cpp
  render_options_test.cpp
  render_arguments_test.cpp
  view_camera_test.cpp
  headless_chart_test.cpp
  frame_labels_test.cpp
)
target_link_libraries(test_render PRIVATE crater_render crater_render_cli GTest::gtest_main)
target_compile_definitions(test_render PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Tests run with DISPLAY unset: no X server is involved in rendering.
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=")

# The command line: bad options -> exit 2 (runs the crater binary).
add_executable(test_render_command render_command_test.cpp)
target_link_libraries(test_render_command PRIVATE GTest::gtest_main)
target_compile_definitions(test_render_command PRIVATE CRATER_BINARY="$<TARGET_FILE:crater>" CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_render_command crater)
gtest_discover_tests(test_render_command DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=")

# The demo run's videos end to end (runs the crater binary: a poured bed, in-situ videos,
# crater render of run.h5, ffprobe).
add_executable(test_demo_videos demo_video_test.cpp)
target_link_libraries(test_demo_videos PRIVATE GTest::gtest_main)
target_compile_definitions(test_demo_videos PRIVATE CRATER_BINARY="$<TARGET_FILE:crater>" CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_demo_videos crater)
gtest_discover_tests(test_demo_videos DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=" TIMEOUT 900)

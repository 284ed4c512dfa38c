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
)
target_link_libraries(test_render PRIVATE crater_render crater_render_cli GTest::gtest_main)
target_compile_definitions(test_render PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Tests run with DISPLAY unset: no X server is involved in rendering.
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=")

# The command line itself exists once crater_io does (app/CMakeLists.txt).
if(TARGET crater_io)
  add_executable(test_render_command render_command_test.cpp)
  target_link_libraries(test_render_command PRIVATE GTest::gtest_main)
  target_compile_definitions(test_render_command PRIVATE CRATER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             CRATER_BINARY="$<TARGET_FILE:crater>")
  gtest_discover_tests(test_render_command DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=")
endif()

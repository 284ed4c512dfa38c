add_executable(crater
  main.cpp
  cmd_info.cpp
  cmd_keys.cpp
  cmd_run.cpp
  cmd_prepare.cpp
  run_directory.cpp
  bed_source.cpp
  impact.cpp
  cmd_sweep.cpp
)
target_link_libraries(crater PRIVATE crater_sim crater_io)

# `crater render`: argument parsing (a library, so tests can check it without reading
# runs) and the command, which reads frames through io/'s open_snapshots().
add_library(crater_render_cli STATIC render_arguments.cpp)
target_link_libraries(crater_render_cli PUBLIC crater_render)
target_sources(crater PRIVATE cmd_render.cpp)
target_link_libraries(crater PRIVATE crater_render_cli)

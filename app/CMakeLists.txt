add_executable(crater
  main.cpp
  cmd_info.cpp
  cmd_keys.cpp
  cmd_run.cpp
  cmd_prepare.cpp
  cmd_render.cpp
  run_directory.cpp
  bed_source.cpp
  impact.cpp
  cmd_sweep.cpp
  cmd_analyze.cpp
  run_sinks.cpp
  frame_peers.cpp
  decomposed_start.cpp
  run_footprint.cpp
  binary_identity.cpp
  run_resume.cpp
  mpi_ranks.cpp
)
# `crater render`'s argument parsing is a library of its own so tests can use it.
add_library(crater_render_cli STATIC render_arguments.cpp)
target_link_libraries(crater_render_cli PUBLIC crater_render)
target_link_libraries(crater PRIVATE crater_sim crater_parallel crater_io crater_render_cli crater_analysis MPI::MPI_C)
